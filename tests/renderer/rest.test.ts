/**
 * Frames at rest draw with the values inlined (codegen's restModule): on
 * every example that gets one, the rest module and the buffer module give
 * the same picture in the editor's raymarcher, shadows and occlusion on;
 * a program with a pruned union or a text keeps its buffer module.
 */
import { describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { compileScene, meshAtlasData, packValues, restModule } from '../../src/codegen/index.ts';
import { shownScene, validateDocument } from '../../src/scene/index.ts';
import { readsData } from '../../src/codegen/plan.ts';
import { renderPicture } from '../helpers/gpu.ts';
import { differingPixels, frameUniforms } from '../helpers/render.ts';

const W = 64, H = 48;
/** As the reference images: a pixel differs when a channel is off by more than 0.1; at most 1 % may. */
const TOLERANCE = 26;

describe('rest pipelines', () => {
  it('draw what the buffer pipeline draws, on every example that has one', async () => {
    const problems: string[] = [];
    let drawn = 0, kept = 0;
    for (const e of examples()) {
      const checked = validateDocument(e.doc);
      if (!checked.ok) throw new Error(`${e.id} is invalid`);
      const doc = checked.doc;
      const live = compileScene(doc);
      const rest = restModule(doc, live);
      if (rest === null) {
        kept++;
        expect(live.layout.plan.plans.some((p) => p.grid !== null || readsData(p)), `${e.id} keeps its buffer module only for its pruned union, its text or its paths`).toBe(true);
        continue;
      }
      drawn++;
      const frame = frameUniforms(doc, W, H);
      const atlas = meshAtlasData(shownScene(doc));
      const a = await renderPicture(live.wgsl, packValues(doc, live.layout), frame, W, H, atlas);
      const b = await renderPicture(`var<private> fieldCost: f32;\n${rest}`, new Float32Array(4), frame, W, H, atlas);
      const differing = differingPixels(a, b, TOLERANCE);
      if (differing > 0.01 * W * H) problems.push(`${e.id}: ${differing} of ${W * H} pixels differ`);
    }
    expect(problems).toEqual([]);
    expect(drawn).toBeGreaterThanOrEqual(12);
    expect(kept).toBeGreaterThanOrEqual(1);
  }, 240_000);
});
