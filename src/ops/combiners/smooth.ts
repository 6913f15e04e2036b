/**
 * The smooth combiners: union, intersection and subtraction blended with a
 * selectable smooth-minimum kernel (k = blend thickness for every kernel).
 */
import { call, member, neg, type Expr, type Requirement } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { blendParam } from '../params.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp, EmitContext, Exactness, ParamValues } from '../types.ts';
import { blendSamples, unionBounds } from './blend.ts';
import { kernelFor, kernelParam } from './kernels.ts';

type Mode = 'Union' | 'Intersection' | 'Subtraction';

// Sample-level helpers, one per (mode, kernel), built once so each name has one requirement.
const cache = new Map<string, Requirement>();
function sampleHelper(mode: Mode, kernel: Requirement): Requirement {
  const suffix = kernel.name.replace(/^smin/, '');
  const name = `opSmooth${mode}${suffix}`;
  let req = cache.get(name);
  if (req) return req;
  const k = kernel.name;
  const body = mode === 'Union'
    ? `return blendSamples(a, b, ${k}(a.d, b.d, k));`
    : `let r: vec2f = ${k}(-a.d, ${mode === 'Intersection' ? '-b.d' : 'b.d'}, k);\n  return blendSamples(a, b, vec2f(-r.x, r.y));`;
  const doc = mode === 'Union' ? `Smooth union, ${suffix.toLowerCase()} kernel, blend thickness k.`
    : mode === 'Intersection' ? `Smooth intersection, ${suffix.toLowerCase()} kernel: -smin(-a, -b).`
      : `Smooth subtraction of b from a, ${suffix.toLowerCase()} kernel: -smin(-a, b).`;
  req = wgslHelper(doc, `fn ${name}(a: Sample, b: Sample, k: f32) -> Sample {\n  ${body}\n}`, [sampleStruct, kernel, blendSamples]);
  cache.set(name, req);
  return req;
}

function smoothCombine(mode: Mode) {
  return (ctx: EmitContext, acc: Expr, next: Expr) => {
    const req = sampleHelper(mode, kernelFor(ctx.option('kernel')));
    ctx.require(req);
    return call(req.name, acc, next, ctx.param('k'));
  };
}

/** The same blends on distances: smin(a, b), -smin(-a, -b), -smin(-a, b). */
function smoothDistance(mode: Mode) {
  return (ctx: EmitContext, acc: Expr, next: Expr): Expr => {
    const kernel = kernelFor(ctx.option('kernel'));
    ctx.require(kernel);
    if (mode === 'Union') return member(call(kernel.name, acc, next, ctx.param('k')), 'x');
    return neg(member(call(kernel.name, neg(acc), mode === 'Intersection' ? neg(next) : next, ctx.param('k')), 'x'));
  };
}

/**
 * How far above the accumulated distance a child still changes a smooth
 * union, per unit of k: the polynomial kernels have h = 0 beyond it, the
 * circular and circular-geometric ones beyond k / (1 - √½); the exponential and root
 * kernels reach everywhere.
 */
const reachPerK: Record<string, number | null> = {
  quadratic: 4, cubic: 6, quartic: 16 / 3, circular: 1 / (1 - Math.SQRT1_2), circularGeometric: 1 / (1 - Math.SQRT1_2), exponential: null, root: null,
};
function smoothReach(params: ParamValues): number | null {
  const r = reachPerK[params.kernel as string];
  return r == null ? null : r * (params.k as number);
}

// Measured (tests/ops/claims.test.ts): every kernel keeps the field 1-Lipschitz
// except the circular-geometric one, whose gradient reaches √2 where the two
// surfaces face the same way (it is exact only where they meet at right angles).
const kernelExactness = (p: ParamValues): Exactness => (p.kernel === 'circularGeometric' ? 'approximate' : 'bound');
const kernelNote = 'approximate with the circular-geometric kernel, whose gradient reaches √2 where the surfaces are parallel';

const citation = 'Inigo Quilez, "smooth minimum", normalised kernels — https://iquilezles.org/articles/smin/';
const signature = { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' } as const;

export const smoothUnion: CombinerOp = {
  kind: 'smoothUnion',
  category: 'combiner',
  label: 'Smooth union',
  description: 'All children, blended where they meet; colours blend with the shapes.',
  signature,
  params: [blendParam, kernelParam],
  exactness: 'bound',
  exactnessNote: kernelNote,
  exactnessFor: kernelExactness,
  citation,
  combine: smoothCombine('Union'),
  combineDistance: smoothDistance('Union'),
  grouping: { kind: 'any', identity: 'outside', ordered: true },
  reach: smoothReach,
  // The blend adds up to k where the children meet.
  bounds: (params, children) => unionBounds(children, params.k as number),
};

export const smoothIntersection: CombinerOp = {
  kind: 'smoothIntersection',
  category: 'combiner',
  label: 'Smooth intersection',
  description: 'Where all children overlap, with rounded seams.',
  signature,
  params: [blendParam, kernelParam],
  exactness: 'bound',
  exactnessNote: kernelNote,
  exactnessFor: kernelExactness,
  citation,
  combine: smoothCombine('Intersection'),
  combineDistance: smoothDistance('Intersection'),
  grouping: { kind: 'any', identity: 'inside', ordered: true },
  bounds: (_params, children) => unionBounds(children),
};

export const smoothSubtraction: CombinerOp = {
  kind: 'smoothSubtraction',
  category: 'combiner',
  label: 'Smooth subtraction',
  description: 'The first child with later children carved out, with rounded edges.',
  signature,
  params: [blendParam, kernelParam],
  exactness: 'bound',
  exactnessNote: kernelNote,
  exactnessFor: kernelExactness,
  citation,
  combine: smoothCombine('Subtraction'),
  combineDistance: smoothDistance('Subtraction'),
  grouping: { kind: 'afterFirst', ordered: true },
  bounds: (params, children) => unionBounds(children.slice(0, 1), params.k as number),
};
