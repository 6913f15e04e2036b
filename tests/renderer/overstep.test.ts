/**
 * Twist and bend divide their distance by the deformation's largest stretch
 * between the point and the surface, and displacement by the noise's largest
 * slope, so marching never passes a surface:
 * the editor's Overstep view of the starter scene, twisted and bent, shows
 * no red, and on the CPU the field never exceeds the distance to its surface.
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import type { ParamValue } from '../../src/ops/index.ts';
import { createDefaultScene, mapNode, type SceneDocument, type SceneNode } from '../../src/scene/index.ts';
import { renderPicture } from '../helpers/gpu.ts';
import { frameUniforms } from '../helpers/render.ts';
import { modifiers, withExtent } from '../reference/modifiers.ts';
import { checkBound, checkLipschitz, surfaceSamples, randomIn, type F } from '../ops/fieldChecks.ts';
import { rng } from '../ops/cases.ts';

const W = 96, H = 72;
const OVERSTEP_VIEW = 8;

/** The starter scene with a modifier on the whole scene, or on its blob (the sphere and the rounded box) and its ring. */
function deformed(kind: 'twist' | 'bend' | 'displace', amount: number, on: 'root' | 'parts'): SceneDocument {
  const doc = createDefaultScene();
  const params: Record<string, ParamValue> = kind === 'displace' ? { amplitude: amount, frequency: 6, octaves: 3, noise: 'simplex' } : { amount };
  const add = (n: SceneNode): SceneNode => ({ ...n, modifiers: [...n.modifiers, { kind, params }] });
  if (on === 'root') return { ...doc, root: add(doc.root) };
  return { ...doc, root: mapNode(mapNode(doc.root, 'n3', add), 'n6', add) };
}

const redPixels = (px: Uint8Array): number => {
  let n = 0;
  for (let i = 0; i < px.length; i += 4) if (px[i]! > 240 && px[i + 1]! < 40 && px[i + 2]! < 40) n++;
  return n;
};

describe('twist, bend and strong displacement are safe to march', () => {
  it('the Overstep view of the starter scene, twisted at its default, bent, and displaced at high amplitude, has no red', async () => {
    const found: string[] = [];
    const cases = [['twist', 90, 'root'], ['twist', 90, 'parts'], ['twist', 360, 'parts'], ['bend', 30, 'root'], ['bend', 120, 'parts'], ['displace', 0.3, 'parts']] as const;
    for (const [kind, amount, on] of cases) {
      const doc = deformed(kind, amount, on);
      const c = compileScene(doc);
      const px = await renderPicture(c.wgsl, packValues(doc, c.layout), frameUniforms(doc, W, H, { debugView: OVERSTEP_VIEW }), W, H);
      const red = redPixels(px);
      if (red > 0) found.push(`${kind} ${amount} on the ${on}: ${red} red pixels`);
    }
    expect(found).toEqual([]);
  }, 120_000);

  it('on a box off the axis, the field is a bound and 1-Lipschitz (the claims a march relies on)', () => {
    // A box beside the twist axis and across the bend's: the deformation moves its surface far.
    const box = (p: readonly number[]) => {
      const q = [Math.abs(p[0]! - 0.6) - 0.3, Math.abs(p[1]! - 0.2) - 0.5, Math.abs(p[2]!) - 0.2];
      return Math.hypot(...q.map((x) => Math.max(x, 0))) + Math.min(Math.max(q[0]!, q[1]!, q[2]!), 0);
    };
    const region = { min: [-1.6, -1.4, -1.6] as [number, number, number], max: [1.6, 1.8, 1.6] as [number, number, number] };
    const problems: string[] = [];
    for (const [kind, amount] of [['twist', 90], ['twist', 360], ['bend', 60], ['bend', 180], ['displace', 0.3]] as const) {
      const params: Record<string, ParamValue> = kind === 'displace' ? { amplitude: amount, frequency: 6, octaves: 3, noise: 'simplex' } : { amount };
      const q = withExtent(kind, params, { min: [0.3, -0.3, -0.2], max: [0.9, 0.7, 0.2] });
      const f: F = (p) => modifiers[kind]!(box, [...p], q);
      const samples = surfaceSamples(f, region, 3, 1500, 11);
      const r = rng(12);
      const queries = Array.from({ length: 150 }, () => randomIn(region, 3, r));
      problems.push(...checkBound(f, queries, samples).slice(0, 2).map((m) => `${kind} ${amount}: ${m}`));
      problems.push(...checkLipschitz(f, region, 3, 300, 13).slice(0, 2).map((m) => `${kind} ${amount}: ${m}`));
    }
    expect(problems).toEqual([]);
  });
});
