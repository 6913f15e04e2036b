/**
 * Test cases for every op: parameter sets (the defaults and seeded random
 * valid values), the scene node that exercises the op, sample points around
 * it, and the CPU reference of the whole node.
 */
import {
  defaultParams, getModifier, getOp, modifierKinds, opKinds, type Aabb, type ParamDecl, type ParamValue, type ParamValues,
  type ModifierKind, type PrimitiveOp,
} from '../../src/ops/index.ts';
import type { NodeSpec } from '../helpers/scenes.ts';
import { combiners } from '../reference/combiners.ts';
import { modifiers, withExtent, type Field } from '../reference/modifiers.ts';
import { primitives3d } from '../reference/primitives3d.ts';
import { shapes2d } from '../reference/shapes2d.ts';
import { boxDist, type V2, type V3 } from '../reference/vec.ts';
import { rng } from '../../scripts/random.ts';

/** The shared deterministic PRNG, so failures reproduce. */
export { rng };

/** A random valid value for a parameter: within its slider range and hard limits. */
export function randomValue(decl: ParamDecl, r: () => number): ParamValue {
  const within = (lo: number, hi: number) => lo + (hi - lo) * r();
  switch (decl.type) {
    case 'float': {
      const [lo, hi] = decl.range ?? [decl.min ?? -1, decl.max ?? 1];
      let x = within(Math.max(lo, decl.min ?? -Infinity), Math.min(hi, decl.max ?? Infinity));
      if ((decl.step ?? 0) >= 1) x = Math.round(x);
      return decl.min !== undefined && x < decl.min ? decl.min : x;
    }
    case 'vec3': {
      const lo = decl.min ?? -0.7;
      const v = [0, 1, 2].map(() => within(Math.max(lo, decl.min === 0 ? 0.05 : lo), 0.7));
      return decl.unit === 'none' && decl.min === 0 ? v.map((x) => Math.round(x * 3)) : v;
    }
    case 'int':
      return Math.min(decl.min + Math.floor(r() * 3), decl.max);
    case 'enum':
      return decl.options[Math.floor(r() * decl.options.length)]!.value;
    case 'bool':
      return r() < 0.5;
    case 'points': {
      const n = 2 + Math.floor(r() * 4);
      return Array.from({ length: n }, () => [0, 1, 2].map(() => within(-0.7, 0.7)));
    }
    case 'string': {
      const words = ['Ag', 'HELLO', 'Isoform', 'a b', 'B8', 'o\ne'];
      return words[Math.floor(r() * words.length)]!;
    }
  }
}

export function randomParams(decls: readonly ParamDecl[], r: () => number): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const d of decls) out[d.name] = randomValue(d, r);
  return out;
}

/**
 * Random values that honour what an op's declaration cannot say: a quad is
 * exact only when planar and convex, so its fourth corner completes a
 * parallelogram.
 */
const fixups: Record<string, (p: Record<string, ParamValue>) => Record<string, ParamValue>> = {
  quad: (p) => {
    const [a, b, c] = [p.a, p.b, p.c] as number[][];
    return { ...p, d: a!.map((x, i) => x + c![i]! - b![i]!) };
  },
};

export interface OpCase {
  /** For messages: `box #1`. */
  readonly label: string;
  readonly kind: string;
  readonly params: ParamValues;
  /** The node under test (its function is evaluated in the node's parent frame). */
  readonly node: NodeSpec;
  /** Dimension of the node's field. */
  readonly dim: 2 | 3;
  /** The CPU reference of the node (distance), and of the colour weight for combiners. */
  readonly reference: (p: readonly number[]) => number;
  readonly weight?: (p: readonly number[]) => number;
  /** Where to sample: the op's bounds, or a default box for unbounded ops. */
  readonly region: Aabb;
  /** For modifier cases: the bounds of the field it wraps. */
  readonly innerBounds?: Aabb;
}

const SETS = 3;
const paramSets = (decls: readonly ParamDecl[], seed: number): Record<string, ParamValue>[] => {
  const r = rng(seed);
  return [defaultParams({ params: decls }), ...Array.from({ length: SETS - 1 }, () => randomParams(decls, r))];
};
const setsFor = (kind: string, decls: readonly ParamDecl[]) => paramSets(decls, hash(kind)).map((p) => fixups[kind]?.(p) ?? p);
const hash = (s: string) => [...s].reduce((h, c) => (h * 31 + c.charCodeAt(0)) >>> 0, 7);
const around = (b: Aabb | null, dim: 2 | 3): Aabb => {
  if (!b) return { min: [-1.5, -1.5, dim === 3 ? -1.5 : 0], max: [1.5, 1.5, dim === 3 ? 1.5 : 0] };
  const pad = b.max.map((x, i) => Math.max(0.3, 0.5 * (x - b.min[i]!)));
  return {
    min: [b.min[0] - pad[0]!, b.min[1] - pad[1]!, dim === 3 ? b.min[2] - pad[2]! : 0],
    max: [b.max[0] + pad[0]!, b.max[1] + pad[1]!, dim === 3 ? b.max[2] + pad[2]! : 0],
  };
};

let nextId = 2;
const id = () => `n${nextId++}`;

export function primitiveCases(category: 'primitive' | 'primitive2d'): OpCase[] {
  // A code node's field is its source's: tests/ops/code.test.ts checks it.
  // Code nodes and imported meshes take their fields from the document (tests/ops/code.test.ts, tests/import/).
  return opKinds.filter((k) => getOp(k).category === category && k !== 'code' && k !== 'mesh').flatMap((kind) => {
    const op = getOp(kind);
    const dim = category === 'primitive' ? 3 : 2;
    return setsFor(kind, op.params).map((params, i) => {
      const ref = dim === 3 ? primitives3d[kind] : shapes2d[kind];
      if (!ref) throw new Error(`no CPU reference for ${kind}`);
      return {
        label: `${kind} #${i}`, kind, params, dim, node: { kind, id: id(), params },
        reference: (p: readonly number[]) => (dim === 3 ? (ref as (p: V3, q: ParamValues) => number)(p as V3, params)
          : (ref as (p: V2, q: ParamValues) => number)([p[0]!, p[1]!], params)),
        region: around((op as PrimitiveOp).bounds(params), dim),
      } satisfies OpCase;
    });
  });
}

// The two children every combiner case combines.
const ballAt: V3 = [-0.15, 0, 0];
const brickAt: V3 = [0.15, 0.05, 0];
const brick: V3 = [0.4, 0.3, 0.35];
const ball = (p: readonly number[]) => Math.hypot(p[0]! - ballAt[0], p[1]! - ballAt[1], p[2]! - ballAt[2]) - 0.5;
/** Bounds of the two children every combiner case combines. */
export const combinerChildBounds: Aabb[] = [
  { min: [ballAt[0] - 0.5, ballAt[1] - 0.5, ballAt[2] - 0.5], max: [ballAt[0] + 0.5, ballAt[1] + 0.5, ballAt[2] + 0.5] },
  { min: [brickAt[0] - brick[0], brickAt[1] - brick[1], brickAt[2] - brick[2]], max: [brickAt[0] + brick[0], brickAt[1] + brick[1], brickAt[2] + brick[2]] },
];
const brickRef = (p: readonly number[]) => boxDist([p[0]! - brickAt[0], p[1]! - brickAt[1], p[2]! - brickAt[2]], brick);

export function combinerCases(): OpCase[] {
  return opKinds.filter((k) => getOp(k).category === 'combiner').flatMap((kind) => {
    const op = getOp(kind);
    return paramSets(op.params, hash(kind)).map((params, i) => {
      const ref = combiners[kind];
      if (!ref) throw new Error(`no CPU reference for ${kind}`);
      return {
        label: `${kind} #${i}`, kind, params, dim: 3,
        node: {
          kind, id: id(), params, color: [1, 1, 1], children: <NodeSpec[]>[
            { kind: 'sphere', id: id(), params: { radius: 0.5 }, position: ballAt, color: [1, 0, 0] },
            { kind: 'box', id: id(), params: { halfExtents: brick }, position: brickAt, color: [0, 0, 1] },
          ],
        },
        reference: (p: readonly number[]) => ref(ball(p), brickRef(p), params).d,
        weight: (p: readonly number[]) => ref(ball(p), brickRef(p), params).w,
        region: { min: [-1.3, -1, -1], max: [1.3, 1, 1] },
      } satisfies OpCase;
    });
  });
}

/** Each smooth combiner with each kernel, at the default blend. */
export function kernelCases(): OpCase[] {
  const kernels = ['quadratic', 'cubic', 'quartic', 'exponential', 'root', 'circular', 'circularGeometric'];
  const all = combinerCases();
  return ['smoothUnion', 'smoothIntersection', 'smoothSubtraction'].flatMap((kind) => kernels.map((kernel) => {
    const params = { ...defaultParams(getOp(kind)), kernel };
    const ref = combiners[kind]!;
    const base = all.find((c) => c.kind === kind)!;
    return { ...base, label: `${kind} (${kernel})`, params, reference: (p: readonly number[]) => ref(ball(p), brickRef(p), params).d };
  }));
}

// The field each modifier case wraps: a box off the origin in 3D (a sphere off the
// axis for the polar one), a rectangle in 2D.
const inner3: V3 = [0.15, 0.05, -0.05];
const inner3Size: V3 = [0.3, 0.25, 0.2];
const innerBox3: Aabb = { min: [inner3[0] - inner3Size[0], inner3[1] - inner3Size[1], inner3[2] - inner3Size[2]], max: [inner3[0] + inner3Size[0], inner3[1] + inner3Size[1], inner3[2] + inner3Size[2]] };
const inner2: V2 = [0.1, 0.05];
const inner2Size: V2 = [0.3, 0.2];
const field3: Field = (p) => boxDist([p[0]! - inner3[0], p[1]! - inner3[1], p[2]! - inner3[2]], inner3Size);
const inner2Box: Aabb = { min: [inner2[0] - inner2Size[0], inner2[1] - inner2Size[1], 0], max: [inner2[0] + inner2Size[0], inner2[1] + inner2Size[1], 0] };
const field2: Field = (p) => boxDist([p[0]! - inner2[0], p[1]! - inner2[1]], inner2Size);
const polarAt: V3 = [0.6, 0, 0];
const polarField: Field = (p) => Math.hypot(p[0]! - polarAt[0], p[1]!, p[2]!) - 0.2;

/**
 * One case per modifier and parameter set, in 3D where it takes 3D fields and
 * in 2D (then extruded) where it takes 2D ones.
 */
export function modifierCases(): OpCase[] {
  return modifierKinds.flatMap((kind) => {
    const mod = getModifier(kind);
    const ref = modifiers[kind];
    if (!ref) throw new Error(`no CPU reference for ${kind}`);
    return paramSets(mod.params, hash(kind)).flatMap((params, i): OpCase[] => {
      const out: OpCase[] = [];
      if (mod.signature.input.includes('sdf3')) {
        const polar = kind === 'polarRepeat';
        const inner = polar ? polarField : field3;
        const child: NodeSpec = polar
          ? { kind: 'sphere', id: id(), params: { radius: 0.2 }, position: polarAt }
          : { kind: 'box', id: id(), params: { halfExtents: inner3Size }, position: inner3 };
        out.push({
          label: `${kind} #${i}`, kind, params, dim: 3,
          node: { kind: 'union', id: id(), modifiers: [{ kind, params }], children: [child] },
          reference: (p) => ref(inner, [...p], withExtent(kind, params, polar ? null : innerBox3)),
          region: around(mod.bounds(params, { min: [-0.6, -0.6, -0.6], max: [0.8, 0.6, 0.6] }), 3),
        });
      }
      if (mod.signature.input.includes('sdf2')) {
        const toThree = mod.signature.output === 'sdf3';
        const child: NodeSpec = { kind: 'rectangle', id: id(), params: { halfWidth: inner2Size[0], halfHeight: inner2Size[1] }, position: [...inner2, 0] };
        const extrude = { kind: 'extrude', params: { halfHeight: 0.2 } };
        out.push({
          label: `${kind} (2D) #${i}`, kind, params, dim: 3,
          node: { kind: 'union', id: id(), modifiers: toThree ? [{ kind, params }] : [{ kind, params }, extrude], children: [child] },
          reference: (p) => (toThree ? ref(field2, [...p], withExtent(kind, params, inner2Box))
            : modifiers.extrude!((q) => ref(field2, q, params), [...p], extrude.params)),
          region: around(toThree ? mod.bounds(params, { min: [-0.3, -0.3, 0], max: [0.5, 0.3, 0] }) : null, 3),
        });
      }
      return out;
    });
  });
}

/**
 * Cases for checking what modifiers claim (exactness, bounds), with children
 * that meet each claim's condition: symmetric about the node origin, on the
 * positive side of mirror planes, a 2D disc off the axis for revolve.
 */
export function modifierClaimCases(): OpCase[] {
  return modifierKinds.map((kind) => {
    const mod = getModifier(kind);
    const ref = modifiers[kind]!;
    const params = defaultParams(mod);
    const twoD = mod.signature.output === 'sdf3' && !mod.signature.input.includes('sdf3');
    // A sweep's profile is centred on its path (the condition of its bound), revolve's off its axis.
    const at: V3 = kind === 'mirror' ? [0.4, 0.3, 0.3] : kind === 'polarRepeat' ? [0.6, 0, 0] : twoD && kind !== 'sweep' ? [0.1, 0.05, 0] : [0, 0, 0];
    const r = 0.25;
    const inner: Field = twoD ? (p) => Math.hypot(p[0]! - at[0], p[1]! - at[1]) - r : (p) => Math.hypot(p[0]! - at[0], p[1]! - at[1], p[2]! - at[2]) - r;
    const innerBox: Aabb = { min: [at[0] - r, at[1] - r, twoD ? 0 : at[2] - r], max: [at[0] + r, at[1] + r, twoD ? 0 : at[2] + r] };
    const child: NodeSpec = { kind: twoD ? 'circle' : 'sphere', id: id(), params: { radius: r }, position: at };
    return {
      label: `${kind} (defaults)`, kind, params, dim: 3,
      node: { kind: 'union', id: id(), modifiers: [{ kind, params }], children: [child] },
      reference: (p) => ref(inner, [...p], withExtent(kind, params, innerBox)),
      region: around(mod.bounds(params, innerBox), 3),
      innerBounds: innerBox,
    };
  });
}

/** Each declared end of a parameter: its hard limit, or its slider's end where it has none. */
function ends(decl: ParamDecl): ParamValue[] {
  switch (decl.type) {
    case 'float': return [decl.min ?? decl.range?.[0], decl.max ?? decl.range?.[1]].filter((x): x is number => x !== undefined);
    case 'int': return [decl.min, decl.max];
    case 'vec3': return decl.min === undefined || decl.nonZero ? [] : [[decl.min, decl.min, decl.min]];
    default: return [];
  }
}

/**
 * Every op at both ends of every numeric parameter, one parameter at a time
 * (the others at their defaults): the node of the op's default case with that
 * one value changed.
 */
export function extremeCases(): OpCase[] {
  const bases = [...primitiveCases('primitive'), ...primitiveCases('primitive2d'), ...combinerCases(), ...modifierCases()]
    .filter((c) => c.label.endsWith('#0'));
  const cases = bases.flatMap((c) => {
    const modifier = (modifierKinds as readonly string[]).includes(c.kind);
    const decls = modifier ? getModifier(c.kind as ModifierKind).params : getOp(c.kind).params;
    const base = modifier ? c.node.modifiers![0]!.params! : c.params;
    return decls.flatMap((d) => ends(d).map((value): OpCase => {
      const params = { ...base, [d.name]: value };
      const renumber = (n: NodeSpec): NodeSpec => ({ ...n, id: id(), children: n.children?.map(renumber) });
      const node = renumber(modifier
        ? { ...c.node, modifiers: [{ ...c.node.modifiers![0]!, params }, ...c.node.modifiers!.slice(1)] }
        : { ...c.node, params });
      return { ...c, label: `${c.label.replace(/ #0$/, '')} ${d.name} = ${JSON.stringify(value)}`, params, node };
    }));
  });
  // Every smooth kernel at both ends of its blend.
  const kernels = kernelCases().flatMap((c) => ends(getOp(c.kind).params.find((d) => d.name === 'k')!).map((k): OpCase => {
    const params = { ...c.params, k };
    return { ...c, label: `${c.label} k = ${k}`, params, node: { ...c.node, id: id(), params, children: c.node.children!.map((n) => ({ ...n, id: id() })) } };
  }));
  return [...cases, ...kernels];
}
