/**
 * A value the validator accepts gives a finite field in every target: every
 * op with each numeric parameter at either end of its declared range (one at
 * a time), evaluated by the JavaScript target (what `isoform mesh` uses) and
 * on the GPU, at 64 points around it.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compileJs, compileScene, packValues } from '../../src/codegen/index.ts';
import { importSceneModule } from '../../src/mesh/jsField.ts';
import { getOp } from '../../src/ops/index.ts';
import { closeGpu, evaluateNodes } from '../helpers/gpu.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { extremeCases, rng, type OpCase } from './cases.ts';

afterAll(closeGpu);

const POINTS = 64;
const cases = extremeCases();
const flat = (c: OpCase) => c.dim === 2 && getOp(c.node.kind).category === 'primitive2d';
/** A 2D shape is extruded to make a scene of it. */
const rooted = (c: OpCase): NodeSpec => (flat(c) ? { kind: 'union', id: `${c.node.id}x`, modifiers: [{ kind: 'extrude' }], children: [c.node] } : c.node);
const pointsOf = (c: OpCase, seed: number) => {
  const r = rng(seed);
  return Array.from({ length: POINTS }, () => [0, 1, 2].map((i) => c.region.min[i]! + (c.region.max[i]! - c.region.min[i]!) * r()));
};

describe('every op at the ends of its ranges', () => {
  it(`gives finite distances in the JavaScript target (${cases.length} cases)`, async () => {
    const bad: string[] = [];
    for (const [i, c] of cases.entries()) {
      const m = await importSceneModule(compileJs(makeDoc(rooted(c))));
      const points = pointsOf(c, 500 + i);
      const nan = points.filter((p) => !Number.isFinite(m.sceneDistance(p)) || !Number.isFinite(m.sceneSample(p).d)).length;
      if (nan) bad.push(`${c.label}: ${nan} of ${POINTS} points`);
    }
    expect(bad).toEqual([]);
  }, 120_000);

  it('gives finite distances on the GPU', async () => {
    const bad: string[] = [];
    // Modules of a few dozen node functions: SwiftShader's compile time grows faster than their number.
    const chunk = <T>(xs: T[]) => Array.from({ length: Math.ceil(xs.length / 30) }, (_, i) => xs.slice(i * 30, i * 30 + 30));
    const groups = [...chunk(cases.filter(flat)).map((g) => ({ g, flat: true })), ...chunk(cases.filter((c) => !flat(c))).map((g) => ({ g, flat: false }))];
    for (const { g: group, flat: twoD } of groups) {
      const doc = makeDoc({
        kind: 'union', id: 'n1',
        children: twoD ? [{ kind: 'union', id: 'flat', modifiers: [{ kind: 'extrude' }], children: group.map((c) => c.node) }] : group.map((c) => c.node),
      });
      const compiled = compileScene(doc, { nodeEntries: true });
      const calls = group.map((c) => ({ fn: compiled.nodeEntries.get(c.node.id)!, dim: c.dim === 2 && flat(c) ? 2 as const : 3 as const }));
      const points = group.map((c) => pointsOf(c, 500 + cases.indexOf(c)));
      const results = await evaluateNodes(compiled.wgsl, packValues(doc, compiled.layout), calls, points);
      group.forEach((c, ci) => {
        const nan = results[ci]!.filter((s) => !Number.isFinite(s.d)).length;
        if (nan) bad.push(`${c.label}: ${nan} of ${POINTS} points`);
      });
    }
    expect(bad).toEqual([]);
  }, 180_000);
});
