/**
 * Every op, compiled to WGSL and run on a real WebGPU implementation (Chromium
 * on SwiftShader), agrees with its CPU reference at 256 random points for each of
 * three parameter sets (the defaults and two random valid ones), to 1e-4
 * relative (absolute below 1). One module per category keeps it to four
 * GPU runs.
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import { getOp } from '../../src/ops/index.ts';
import { evaluateNodes } from '../helpers/gpu.ts';
import { makeDoc } from '../helpers/scenes.ts';
import { combinerCases, modifierCases, primitiveCases, rng, type OpCase } from './cases.ts';

const POINTS = 256;

/**
 * WGSL promises sin and cos only to an absolute 2^-11 and atan2 to 4096 ULP,
 * so ops that take trigonometric functions (of the point, or of an angle
 * parameter the shader converts) are held to
 * 1e-3; everything else to 1e-4.
 */
const trigonometric = new Set([
  'twist', 'bend', 'polarRepeat', 'star', 'regularPolygon', 'gyroid', 'schwarzP', 'schwarzD', 'neovius', 'lidinoid', 'cappedTorus', 'cone', 'infiniteCone', 'solidAngle', 'pie', 'arc',
]);
const tolerance = (kind: string) => (trigonometric.has(kind) ? 1e-3 : 1e-4);

function pointsIn(c: OpCase, seed: number): number[][] {
  const r = rng(seed);
  return Array.from({ length: POINTS }, () => [0, 1, 2].map((i) => c.region.min[i]! + (c.region.max[i]! - c.region.min[i]!) * r()));
}

async function runCases(cases: OpCase[]) {
  // 2D shapes sit in a union whose extrusion makes it 3D: its core, where they are evaluated, is 2D.
  const flat = cases.every((c) => c.dim === 2 && getOp(c.node.kind).category === 'primitive2d');
  const doc = makeDoc({
    kind: 'union', id: 'n1',
    children: flat ? [{ kind: 'union', id: 'flat', modifiers: [{ kind: 'extrude' }], children: cases.map((c) => c.node) }] : cases.map((c) => c.node),
  });
  const compiled = compileScene(doc, { nodeEntries: true });
  const calls = cases.map((c) => ({ fn: compiled.nodeEntries.get(c.node.id)!, dim: c.node.kind === 'union' || c.dim === 3 ? 3 as const : 2 as const }));
  // A 2D primitive's node function takes the point's xy.
  cases.forEach((c, i) => { if (c.dim === 2) calls[i] = { ...calls[i]!, dim: 2 }; });
  const points = cases.map((c, i) => pointsIn(c, 1000 + i));
  const results = await evaluateNodes(compiled.wgsl, packValues(doc, compiled.layout), calls, points);
  const failures: string[] = [];
  cases.forEach((c, ci) => {
    let worst = 0, worstAt: number[] = [], worstGot = 0, worstWant = 0;
    results[ci]!.forEach((s, i) => {
      const p = points[ci]![i]!;
      const want = c.reference(p);
      const err = Math.abs(s.d - want) / Math.max(1, Math.abs(want));
      if (!(err <= worst)) { worst = Number.isNaN(err) ? Infinity : err; worstAt = p; worstGot = s.d; worstWant = want; }
      if (c.weight) {
        // Colours run from the first child's red (weight 0) to the second's blue (weight 1).
        const w = c.weight(p);
        if (Math.abs(s.color[0] - (1 - w)) > 2e-3 || Math.abs(s.color[2] - w) > 2e-3) {
          failures.push(`${c.label}: colour ${s.color.map((x) => x.toFixed(4))} at ${p.map((x) => x.toFixed(3))}, want weight ${w.toFixed(4)}`);
        }
      }
    });
    if (worst > tolerance(c.kind)) {
      failures.push(`${c.label} ${JSON.stringify(c.params)}: got ${worstGot} want ${worstWant} at [${worstAt.map((x) => x.toFixed(4))}] (error ${worst.toExponential(2)})`);
    }
  });
  return failures;
}

describe('generated WGSL computes what the CPU references compute', () => {
  it('3D primitives', async () => {
    expect(await runCases(primitiveCases('primitive'))).toEqual([]);
  }, 180_000);
  it('2D shapes', async () => {
    expect(await runCases(primitiveCases('primitive2d'))).toEqual([]);
  }, 180_000);
  it('combiners, colours included', async () => {
    expect(await runCases(combinerCases())).toEqual([]);
  }, 180_000);
  it('modifiers, in 3D and in 2D', async () => {
    expect(await runCases(modifierCases())).toEqual([]);
  }, 180_000);
});
