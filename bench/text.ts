/**
 * The bench's part for text (BENCH=text): frames of an extruded text of 10
 * and of 200 characters drawn at the same size on screen (the longer one's
 * em a twentieth as big, in 20 lines of 10 characters), beside an extruded
 * rectangle of the 10 characters' box, in the offscreen raymarcher at 160 x
 * 120 (shadows and occlusion off); and the layout and block time on the CPU
 * (Node) for 10, 200 and 1,000 characters, which every keystroke pays.
 */
import { loadFontsSync } from '../src/cli/fonts.ts';
import { textSpecOf } from '../src/ops/shapes2d/text.ts';
import { validateDocument, type SceneDocument } from '../src/scene/index.ts';
import { textBlock } from '../src/text/block.ts';
import { layoutText } from '../src/text/layout.ts';
import { documentFrameMs, type TimingPage } from './shaderTiming.ts';

const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;
const TEN = 'Isoform ok';

function scene(child: Record<string, unknown>): SceneDocument {
  const r = validateDocument({
    format: 'isoform-scene', version: 10,
    root: { id: 'root', kind: 'union', name: 'root', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [
      { id: 'n', name: 'n', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [0.8, 0.6, 0.4] }, modifiers: [{ kind: 'extrude', params: { halfHeight: 0.1 } }], children: [], ...child },
    ] },
    camera: { position: [0, 0.3, 3.2], target: [0, 0.3, 0], fov: 45 },
    render: { shadows: false, ambientOcclusion: false },
  });
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
}

const frame = documentFrameMs;

export async function benchText(tp: TimingPage): Promise<void> {
  loadFontsSync();
  console.log('\ntext (Chromium offscreen, 160x120, median of 5 frames): the same screen size at 10 and 200 characters, beside a rectangle of the box');
  const ten = { kind: 'text', params: { text: TEN, font: 'sans', size: 0.5, align: 'centre', spacing: 0 } };
  // Twenty lines of the ten characters, their em chosen so that the block fits the ten's box.
  const many = { kind: 'text', params: { text: Array.from({ length: 20 }, () => TEN).join('\n'), font: 'sans', size: 1, align: 'centre', spacing: 0 } };
  const box = layoutText(textSpecOf(ten.params)).box!;
  const manyBox = layoutText(textSpecOf({ ...many.params, size: 1 })).box!;
  const size = Math.min((box[2] - box[0]) / (manyBox[2] - manyBox[0]), (box[3] - box[1]) / (manyBox[3] - manyBox[1]));
  many.params.size = size;
  const rect = { kind: 'rectangle', params: { halfWidth: (box[2] - box[0]) / 2, halfHeight: (box[3] - box[1]) / 2 }, transform: { position: [(box[0] + box[2]) / 2, (box[1] + box[3]) / 2, 0], rotation: [0, 0, 0], scale: 1 } };
  const best = async (child: Record<string, unknown>) => Math.min(await frame(tp, scene(child)), await frame(tp, scene(child)));
  const [fr, f10, f200] = [await best(rect), await best(ten), await best(many)];
  console.log(`  rectangle of the box: ${ms(fr)};   10 characters: ${ms(f10)} (${(f10 / fr).toFixed(2)}x the rectangle);   200 characters at the same size: ${ms(f200)} (${(f200 / f10).toFixed(2)}x the 10)`);
  console.log('  layout and block on the CPU (Node, fresh text each run, median of 9): what a keystroke costs before the values are written');
  for (const n of [10, 200, 1000]) {
    const times: number[] = [];
    for (let i = 0; i < 9; i++) {
      const text = Array.from({ length: n }, (_, k) => String.fromCharCode(97 + ((k * 7 + i) % 26)) + ((k + 1) % 40 === 0 ? '\n' : '')).join('').slice(0, n);
      const t0 = performance.now();
      const spec = textSpecOf({ text, font: 'serif', size: 0.2, align: 'left', spacing: 0 });
      const block = textBlock(layoutText(spec), spec.size);
      times.push(performance.now() - t0);
      if (i === 0) console.log(`    ${String(n).padStart(4)} characters: ${block.length.toLocaleString('en')} words`);
    }
    times.sort((a, b) => a - b);
    console.log(`    ${String(n).padStart(4)} characters: ${ms(times[4]!)}`);
  }
}
