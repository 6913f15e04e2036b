/**
 * The Thickness view: a plate thinner than the render settings' min wall
 * shows red, a block thicker than four times it does not; a values edit of
 * the min wall moves the threshold (a plate between two settings turns red).
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import { DEBUG_VIEWS } from '../../src/renderer/index.ts';
import type { SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, renderPicture } from '../helpers/gpu.ts';
import { frameUniforms } from '../helpers/render.ts';
import { makeDoc } from '../helpers/scenes.ts';
import { afterAll } from 'vitest';

afterAll(closeGpu);
const W = 96, H = 72;
const THICKNESS = DEBUG_VIEWS.find((v) => v.id === 'thickness')!.value;

/** A plate 0.04 thick on the left, a block 0.8 thick on the right, seen from the front. */
function scene(minWall: number): SceneDocument {
  const doc = makeDoc({ kind: 'union', id: 'root', children: [
    { kind: 'box', id: 'plate', position: [-0.6, 0, 0], params: { halfExtents: [0.4, 0.5, 0.02] } },
    { kind: 'box', id: 'block', position: [0.6, 0, 0], params: { halfExtents: [0.4, 0.5, 0.4] } },
  ] });
  return { ...doc, camera: { ...doc.camera, position: [0, 0, 3.2], target: [0, 0, 0], fov: 45 }, render: { ...doc.render, minWall } };
}

/** Red pixels in the left and right halves. */
function reds(px: Uint8Array): { left: number; right: number } {
  let left = 0, right = 0;
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) {
    const i = (y * W + x) * 4;
    if (px[i]! > 150 && px[i + 1]! < 40 && px[i + 2]! < 40) { if (x < W / 2) left++; else right++; }
  }
  return { left, right };
}

describe('the Thickness view', () => {
  it('shows a wall thinner than the min wall in red, a thick one not; the min wall is a setting', async () => {
    const draw = async (minWall: number) => {
      const doc = scene(minWall);
      const c = compileScene(doc);
      return reds(await renderPicture(c.wgsl, packValues(doc, c.layout), frameUniforms(doc, W, H, { debugView: THICKNESS }), W, H));
    };
    const strict = await draw(0.05);
    // The plate (0.04) is under 0.05: red over most of its face (about 900 pixels); the block (0.8) is not,
    // but for a pixel or two on its silhouette, where the normal turns and the march leaves by the side.
    expect(strict.left).toBeGreaterThan(600);
    expect(strict.right).toBeLessThan(5);
    // At a min wall of 0.03 the plate is thick enough.
    const loose = await draw(0.03);
    expect(loose.left).toBeLessThan(5);
    expect(loose.right).toBeLessThan(5);
  }, 60_000);
});
