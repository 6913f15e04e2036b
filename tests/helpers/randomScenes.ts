/**
 * Random scene trees for property tests: depth at least 4 along a spine,
 * every op and modifier handed out in turn, random valid parameters and
 * transforms, and now and then a modifier that does not type-check.
 */
import { getModifier, getOp, modifierKinds, opKinds, type FieldType, type OpKind } from '../../src/ops/index.ts';
import type { SceneDocument } from '../../src/scene/index.ts';
import { randomParams, rng } from '../ops/cases.ts';
import { makeDoc, type NodeSpec } from './scenes.ts';

// Code nodes and instances need more than parameters (a source, a component): their own tests build them.
const kindsOf = (category: string) => opKinds.filter((k) => getOp(k).category === category && k !== 'code' && k !== 'mesh');
const prims3 = kindsOf('primitive');
const prims2 = kindsOf('primitive2d');
const combiners = kindsOf('combiner');

/** Hands out kinds so that every one is used before any repeats. */
function roundRobin<T>(items: readonly T[], r: () => number): () => T {
  let queue: T[] = [];
  return () => {
    if (queue.length === 0) queue = [...items].sort(() => r() - 0.5);
    return queue.pop()!;
  };
}

function randomScene(seed: number, nextMod: () => string, next: Record<string, () => OpKind>): SceneDocument {
  const r = rng(seed);
  let id = 1;
  const node = (kind: OpKind, depth: number, type: FieldType): NodeSpec => {
    const op = getOp(kind);
    const spec: NodeSpec = {
      kind, id: `n${id++}`, params: randomParams(op.params, r),
      position: [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1].map((x) => x * 0.5) as [number, number, number],
      rotation: [r() * 360, r() * 360, r() * 360].map((x) => (r() < 0.5 ? 0 : x)) as [number, number, number],
      scale: 0.5 + r(), modifiers: [],
    };
    if (op.category !== 'combiner') {
      // A finish from the id, not from r(), so the rest of each scene stays as it was.
      spec.roughness = ((id * 37) % 100) / 100;
      spec.metalness = id % 3 === 0 ? 1 : 0;
    }
    if (op.category === 'combiner') {
      // A spine: one child goes on down, the others are leaves, so depth grows without the node count exploding.
      const n = Math.min(op.signature.maxChildren ?? 3, 2 + Math.floor(r() * 2));
      spec.children = Array.from({ length: n }, (_, i) => subtree(i === 0 ? depth - 1 : 0, type));
    }
    return spec;
  };
  const withModifiers = (spec: NodeSpec, type: FieldType): NodeSpec => {
    for (let i = 0; i < 2; i++) {
      const kind = nextMod();
      const mod = getModifier(kind);
      // Now and then keep a modifier that does not fit: it must be a diagnostic, not a broken shader.
      const fits = mod.signature.input.includes(type) && (mod.signature.output === 'same' || mod.signature.output === type);
      const params = randomParams(mod.params, r);
      // Neighbour checking multiplies the subtree's cost by eight; keep it to leaves.
      if (kind === 'limitedRepeat' && spec.children) params.neighbours = false;
      if (fits || r() < 0.1) spec.modifiers!.push({ kind, params });
    }
    return spec;
  };
  const subtree = (depth: number, type: FieldType): NodeSpec => {
    if (type === 'sdf3' && r() < 0.2) {
      // A 2D subtree made 3D.
      const s = subtree(Math.max(depth - 1, 0), 'sdf2');
      s.modifiers!.push({ kind: r() < 0.5 ? 'extrude' : 'revolve', params: {} });
      return s;
    }
    const leaf = depth <= 0;
    const kind = leaf ? (type === 'sdf3' ? next.prim3!() : next.prim2!()) : next.combiner!();
    return withModifiers(node(kind, depth, type), type);
  };
  const root: NodeSpec = { kind: 'union', id: `n${id++}`, children: [subtree(4, 'sdf3'), subtree(4, 'sdf3')] };
  return makeDoc(root);
}


/** `count` random scenes that between them use every op and modifier. */
export function randomScenes(count: number, seed = 42): SceneDocument[] {
  const r = rng(seed);
  const next = { prim3: roundRobin(prims3, r), prim2: roundRobin(prims2, r), combiner: roundRobin(combiners, r) };
  const nextMod = roundRobin(modifierKinds, r);
  return Array.from({ length: count }, (_, s) => randomScene(1000 + s, nextMod, next));
}
