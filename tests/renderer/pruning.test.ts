/**
 * Region pruning changes no picture: every example, and random scenes built
 * to be pruned, drawn by the editor's raymarcher with the live module pruned
 * and unpruned, give the same pixels within the reference images' tolerance;
 * distances near the surfaces agree.
 */
import { describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import { getOp, opKinds, type OpKind } from '../../src/ops/index.ts';
import { validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { evaluateScene, renderPicture } from '../helpers/gpu.ts';
import { differingPixels, frameUniforms } from '../helpers/render.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { randomParams, rng } from '../ops/cases.ts';

const W = 64, H = 48;
/** As the reference images: a pixel differs when a channel is off by more than 0.1; at most 2 % may. */
const TOLERANCE = 26;
const MAX_SHARE = 0.02;

async function compare(doc: SceneDocument): Promise<{ differing: number; pruned: boolean }> {
  const pruned = compileScene(doc);
  const whole = compileScene(doc, { prune: false });
  if (pruned.wgsl === whole.wgsl) return { differing: 0, pruned: false };
  const frame = frameUniforms(doc, W, H);
  const a = await renderPicture(pruned.wgsl, packValues(doc, pruned.layout), frame, W, H);
  const b = await renderPicture(whole.wgsl, packValues(doc, whole.layout), frame, W, H);
  return { differing: differingPixels(a, b, TOLERANCE), pruned: true };
}

/** A union of many children of a few kinds (so it is pruned), some rotated and scaled, over a plane, with a subtree and a twisted one. */
function prunable(seed: number): SceneDocument {
  const r = rng(seed);
  const kinds = opKinds.filter((k) => getOp(k).category === 'primitive' && k !== 'plane' && k !== 'code' && k !== 'gyroid' && k !== 'infiniteCylinder' && k !== 'infiniteCone');
  const pick = Array.from({ length: 4 }, () => kinds[Math.floor(r() * kinds.length)]!);
  const children: NodeSpec[] = [{ kind: 'plane', id: 'ground', position: [0, -0.6, 0], color: [0.4, 0.4, 0.4] }];
  for (let i = 0; i < 40; i++) {
    const kind = pick[i % pick.length]! as OpKind;
    children.push({
      kind, id: `c${i}`, params: randomParams(getOp(kind).params, r), color: [r(), r(), r()],
      position: [r() * 6 - 3, r() * 1.5 - 0.5, r() * 6 - 3], rotation: [r() * 60, r() * 360, 0], scale: 0.3 + r() * 0.4,
      modifiers: i % 9 === 4 ? [{ kind: 'twist', params: { amount: 40 } }] : [],
    });
  }
  children.push({ kind: 'smoothUnion', id: 'blob', position: [0.5, 0.3, 0.5], params: { k: 0.2 }, children: [
    { kind: 'sphere', id: 'b1', position: [-0.3, 0, 0], params: { radius: 0.3 } }, { kind: 'sphere', id: 'b2', position: [0.3, 0, 0], params: { radius: 0.3 } }] });
  const doc = makeDoc({ kind: 'union', id: 'root', children });
  return { ...doc, camera: { ...doc.camera, position: [4, 3.5, 6], target: [0, 0, 0] } };
}

describe('region pruning changes no picture', () => {
  it('on every example (those with a pruned union drawn both ways)', async () => {
    const results: string[] = [];
    let drawn = 0;
    for (const e of examples()) {
      const checked = validateDocument(e.doc);
      if (!checked.ok) throw new Error(`${e.id} is invalid`);
      const { differing, pruned } = await compare(checked.doc);
      if (pruned) drawn++;
      if (differing > MAX_SHARE * W * H) results.push(`${e.id}: ${differing} of ${W * H} pixels differ`);
    }
    expect(results).toEqual([]);
    // The thousand shapes at least.
    expect(drawn).toBeGreaterThanOrEqual(1);
  }, 240_000);

  it('on random scenes built to be pruned, and their distances near the surfaces agree', async () => {
    for (const seed of [3, 17, 41]) {
      const doc = prunable(seed);
      const { differing, pruned } = await compare(doc);
      expect(pruned, `scene ${seed}`).toBe(true);
      expect(differing, `scene ${seed}`).toBeLessThanOrEqual(MAX_SHARE * W * H);
      const a = compileScene(doc), b = compileScene(doc, { prune: false });
      const r = rng(seed);
      const points = Array.from({ length: 400 }, () => [r() * 8 - 4, r() * 2.5 - 0.8, r() * 8 - 4] as [number, number, number]);
      const [x, y] = [await evaluateScene(a.wgsl, packValues(doc, a.layout), points), await evaluateScene(b.wgsl, packValues(doc, b.layout), points)];
      let near = 0;
      x.forEach((s, i) => {
        if (Math.abs(y[i]!.d) > 0.05) return;
        near++;
        expect(s.d, `scene ${seed} at ${points[i]}`).toBeCloseTo(y[i]!.d, 4);
        expect(s.id, `scene ${seed} at ${points[i]}`).toBe(y[i]!.id);
      });
      expect(near).toBeGreaterThan(5);
    }
  }, 240_000);
});
