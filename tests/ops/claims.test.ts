/**
 * Every op's declaration holds numerically, on its CPU reference (which the
 * GPU tests prove equal to the generated code):
 *   exact  -> |∇f| = 1 ± 1e-3 where the field is smooth; stepping |f| down the
 *             gradient lands on the surface (so the surface is no farther
 *             than |f|), and no surface sample is nearer than |f|;
 *   bound  -> |f| never exceeds that distance, and f is 1-Lipschitz;
 *   bounds -> the declared box holds every surface sample.
 */
import { describe, expect, it } from 'vitest';
import { getModifier, getOp, isOpKind, type Aabb, type Exactness, type PrimitiveOp } from '../../src/ops/index.ts';
import { primitives3d } from '../reference/primitives3d.ts';
import { shapes2d } from '../reference/shapes2d.ts';
import { combinerCases, combinerChildBounds, kernelCases, modifierClaimCases, primitiveCases, rng, type OpCase } from './cases.ts';
import {
  checkBound, checkContains, checkDistance, checkGradients, checkLipschitz, randomIn, surfaceSamples, type F,
} from './fieldChecks.ts';

const grow = (b: Aabb, g: number): Aabb => ({
  min: b.min.map((x) => x - g) as [number, number, number], max: b.max.map((x) => x + g) as [number, number, number],
});

function declared(c: OpCase): { exactness: Exactness; bounds: Aabb | null } {
  if (isOpKind(c.kind)) {
    const op = getOp(c.kind);
    if (op.category === 'combiner') {
      return { exactness: op.exactnessFor?.(c.params) ?? op.exactness, bounds: op.bounds(c.params, combinerChildBounds) };
    }
    if (op.category === 'instance') throw new Error('an instance has no field of its own');
    return { exactness: op.exactness, bounds: op.bounds(c.params) };
  }
  const mod = getModifier(c.kind);
  return { exactness: mod.exactness, bounds: mod.bounds(c.params, c.innerBounds ?? null) };
}

function check(c: OpCase, seed: number): string[] {
  const dim = c.dim;
  const f: F = dim === 3 ? c.reference : (p) => c.reference([p[0]!, p[1]!, 0]);
  const { exactness, bounds } = declared(c);
  const samples = surfaceSamples(f, grow(c.region, 0.5), dim, 1500, seed);
  // Parameters can leave nothing (a blend wider than the overlap, a wall thicker than the cell): nothing to check.
  if (samples.length === 0) return [];
  if (samples.length < 200) return [`only ${samples.length} surface samples found`];
  const problems: string[] = [];
  if (bounds) problems.push(...checkContains(bounds, samples));
  if (exactness === 'approximate') return problems;
  const r = rng(seed + 1);
  const queries = Array.from({ length: 120 }, () => randomIn(c.region, dim, r));
  problems.push(...checkLipschitz(f, c.region, dim, 300, seed + 2).slice(0, 3));
  if (exactness === 'bound') {
    problems.push(...checkBound(f, queries, samples).slice(0, 3));
  } else {
    problems.push(...checkDistance(f, queries, samples).slice(0, 3));
    const g = checkGradients(f, queries);
    problems.push(...g.problems.slice(0, 3));
    if (g.checkedGradients < queries.length / 3) problems.push(`only ${g.checkedGradients} smooth points for the gradient check`);
  }
  return problems;
}

function runAll(cases: OpCase[]): string[] {
  return cases.flatMap((c, i) => check(c, 5000 + i * 7).map((p) => `${c.label} ${JSON.stringify(c.params)}: ${p}`));
}

/**
 * Codegen folds a primitive's scale into its length parameters (a leaf
 * without modifiers is evaluated as f(R(p - c); s θ) instead of
 * s f(R(p - c) / s; θ)): that is the same field only if f is homogeneous in
 * the point and its `length` parameters, which the units must say right.
 */
function homogeneityProblems(c: OpCase, seed: number): string[] {
  const op = getOp(c.kind);
  const r = rng(seed);
  const s = 0.3 + 2 * r();
  const scaled = Object.fromEntries(op.params.map((d) => {
    const v = c.params[d.name]!;
    if (d.structural || !('unit' in d) || d.unit !== 'length') return [d.name, v];
    if (d.type === 'points') return [d.name, (v as number[][]).map((q) => q.map((x) => x * s))];
    return [d.name, Array.isArray(v) ? (v as number[]).map((x) => x * s) : (v as number) * s];
  }));
  const folded = (p: readonly number[]) => (c.dim === 3
    ? primitives3d[c.kind]!([p[0]!, p[1]!, p[2]!], scaled) : shapes2d[c.kind]!([p[0]!, p[1]!], scaled));
  for (let i = 0; i < 40; i++) {
    const p = randomIn(c.region, c.dim, r).map((x) => x * s);
    const want = s * c.reference(p.map((x) => x / s));
    const got = folded(p);
    if (Math.abs(got - want) > 1e-6 * Math.max(1, Math.abs(want))) {
      return [`${c.label}: scale ${s.toFixed(3)}: folded ${got}, scaled ${want} at ${p.map((x) => x.toFixed(3))}`];
    }
  }
  return [];
}

describe('primitives are homogeneous in the point and their lengths (what scale folding needs)', () => {
  it('3D primitives and 2D shapes', () => {
    const cases = [...primitiveCases('primitive'), ...primitiveCases('primitive2d')];
    expect(cases.flatMap((c, i) => homogeneityProblems(c, 900 + i))).toEqual([]);
  });
});

describe('a primitive that claims an outside factor keeps to it (smooth-blend pruning needs it)', () => {
  it('outside its box its field is at least that many times the distance to the box', () => {
    const problems: string[] = [];
    const cases = primitiveCases('primitive').filter((c) => (getOp(c.kind) as PrimitiveOp).outsideFactor);
    expect(cases.length).toBeGreaterThan(0);
    cases.forEach((c, i) => {
      const op = getOp(c.kind) as PrimitiveOp;
      const box = op.bounds(c.params)!;
      const factor = op.outsideFactor!(c.params);
      const r = rng(700 + i);
      for (let j = 0; j < 4000; j++) {
        const p = [0, 1, 2].map((k) => (r() * 2 - 1) * 4 * Math.max(1, box.max[k]! - box.min[k]!));
        const gap = Math.hypot(...p.map((x, k) => Math.max(0, box.min[k]! - x, x - box.max[k]!)));
        if (gap < 1e-3) continue;
        const f = c.reference(p);
        if (f < factor * gap - 1e-6) { problems.push(`${c.label}: ${f} < ${factor} x ${gap} at ${p.map((x) => x.toFixed(3))}`); break; }
      }
    });
    expect(problems).toEqual([]);
  });
});

describe('declared exactness and bounds hold', () => {
  it('3D primitives', () => {
    expect(runAll(primitiveCases('primitive'))).toEqual([]);
  }, 120_000);
  it('2D shapes', () => {
    expect(runAll(primitiveCases('primitive2d'))).toEqual([]);
  }, 120_000);
  it('combiners, and the smooth ones with every kernel', () => {
    expect(runAll(combinerCases())).toEqual([]);
    expect(runAll(kernelCases())).toEqual([]);
  }, 120_000);
  it('modifiers', () => {
    expect(runAll(modifierClaimCases())).toEqual([]);
  }, 120_000);
});
