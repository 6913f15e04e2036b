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
import { getModifier, getOp, isOpKind, type Aabb, type Exactness } from '../../src/ops/index.ts';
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
    return { exactness: op.exactness, bounds: op.bounds(c.params) };
  }
  const mod = getModifier(c.kind);
  return { exactness: mod.exactness, bounds: mod.bounds(c.params, c.innerBounds ?? null) };
}

function check(c: OpCase, seed: number): string[] {
  const dim = c.dim;
  const f: F = dim === 3 ? c.reference : (p) => c.reference([p[0]!, p[1]!, 0]);
  const { exactness, bounds } = declared(c);
  const samples = surfaceSamples(f, grow(c.region, 0.5), dim, 2500, seed);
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
