/**
 * The bench's part for what a person brings (BENCH=own):
 *  - instances: the live module's lines and a frame, for 3, 30 and 300
 *    instances of one component, beside the same shapes written out as plain
 *    nodes (the editor, Chromium on SwiftShader);
 *  - a parameter drag: from a step of the slider to the frame finished, on a
 *    scene where the parameter drives 50 spheres, beside a plain value drag of
 *    one sphere's radius in the same scene written with numbers.
 */
import type { Browser, Page } from 'playwright-core';
import { compileScene } from '../src/codegen/index.ts';
import { serializeDocument, validateDocument, type SceneDocument } from '../src/scene/index.ts';

const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;
const t = (position: unknown[], rotation: unknown[] = [0, 0, 0]) => ({ position, rotation, scale: 1 });
const node = (id: string, kind: string, params: Record<string, unknown>, extra: Record<string, unknown> = {}) => ({
  id, kind, name: id, transform: t([0, 0, 0]), material: { color: [0.7, 0.5, 0.35] }, params, modifiers: [], children: [], ...extra,
});
const doc = (json: unknown): SceneDocument => {
  const r = validateDocument(json);
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
};

/** A peg (a post and a cap, blended) placed `n` times: as instances of one component, or written out. */
function pegs(n: number, asInstances: boolean): SceneDocument {
  const peg = (h: number | { expr: string }, id: (k: string) => string) => node(id('u'), 'smoothUnion', { k: 0.04 }, { material: { color: [1, 1, 1] }, children: [
    node(id('a'), 'cappedCylinder', { a: [0, 0, 0], b: [0, h, 0], radius: 0.05 }),
    node(id('b'), 'sphere', { radius: 0.09 }, { transform: t([0, h, 0]) }),
  ] });
  const place = (i: number) => t([(i % 20) * 0.3 - 2.85, 0, Math.floor(i / 20) * 0.3 - 2], [0, i * 13, 0]);
  const children = Array.from({ length: n }, (_, i) => (asInstances
    ? node(`i${i}`, 'instance', { height: 0.2 + (i % 5) * 0.1 }, { component: 'c1', transform: place(i), material: { color: [1, 1, 1] } })
    : { ...peg(0.2 + (i % 5) * 0.1, (k) => `${k}${i}`), transform: place(i) }));
  return doc({
    format: 'isoform-scene', version: 6,
    ...(asInstances ? { components: [{ id: 'c1', name: 'Peg', parameters: { height: { value: 0.3, min: 0.05, max: 2 } }, root: peg({ expr: 'height' }, (k) => `c${k}`) }] } : {}),
    root: node('root', 'union', {}, { material: { color: [1, 1, 1] }, children: [node('ground', 'plane', { normal: [0, 1, 0], height: 0 }), ...children] }),
    camera: { position: [0, 3.5, 4.5], target: [0, 0, 0], fov: 45 },
    render: { shadows: false, ambientOcclusion: false },
  });
}

/** The median frame of a document loaded into the editor page, and its canvas. */
async function frameOf(page: Page, d: SceneDocument): Promise<{ frame: number; size: string }> {
  return page.evaluate(async (text) => {
    const h = (window as any).__isoform; // eslint-disable-line
    h.load(JSON.parse(text));
    await h.idle();
    const c = h.app.renderer.canvas as HTMLCanvasElement;
    const times = ((await h.timeFrames(6)) as number[]).slice(1).sort((a, b) => a - b);
    return { frame: times[Math.floor(times.length / 2)]!, size: `${c.width}x${c.height}` };
  }, serializeDocument(d));
}

export async function benchInstances(page: Page): Promise<void> {
  console.log('\ninstances of one component (a blended post and cap) beside the same shapes as plain nodes (Chromium, shadows and occlusion off, median of 5 frames)');
  for (const n of [3, 30, 300]) {
    const [inst, plain] = [pegs(n, true), pegs(n, false)];
    const [li, lp] = [compileScene(inst).wgsl.split('\n').length, compileScene(plain).wgsl.split('\n').length];
    const fi = await frameOf(page, inst);
    const fp = await frameOf(page, plain);
    console.log(`  ${String(n).padStart(3)} instances: live module ${li} lines, frame ${ms(fi.frame)} (canvas ${fi.size});   plain nodes: ${lp} lines, frame ${ms(fp.frame)} (${(fi.frame / fp.frame).toFixed(2)}x)`);
  }
}

/** Fifty spheres: radius and height given by `size` (parametric), or numbers (plain). */
function fifty(parametric: boolean): SceneDocument {
  const v = (x: number) => (parametric ? { expr: 'size' } : x);
  const balls = Array.from({ length: 50 }, (_, i) => node(`b${i}`, 'sphere', { radius: v(0.15) }, { transform: t([(i % 10) * 0.5 - 2.25, v(0.15), Math.floor(i / 10) * 0.5 - 1]) }));
  return doc({
    format: 'isoform-scene', version: 6, ...(parametric ? { parameters: { size: { value: 0.15, min: 0.05, max: 0.3 } } } : {}),
    root: node('root', 'union', {}, { material: { color: [1, 1, 1] }, children: [node('ground', 'plane', { normal: [0, 1, 0], height: 0 }), ...balls] }),
    camera: { position: [0, 3.2, 4.2], target: [0, 0, 0], fov: 45 },
  });
}

/** From an edit to its frame finished, for 12 drag steps (the first dropped), median; builds counted. */
async function dragSteps(page: Page, d: SceneDocument, parametric: boolean): Promise<{ step: number; builds: number }> {
  return page.evaluate(async ({ text, parametric }) => {
    const h = (window as any).__isoform; // eslint-disable-line
    h.load(JSON.parse(text));
    await h.idle();
    const before = h.pipelineBuilds;
    const times: number[] = [];
    for (let i = 0; i < 12; i++) {
      const v = 0.15 + 0.01 * ((i % 6) + 1);
      const t0 = performance.now();
      h.app.store.apply('drag', (doc: unknown) => (parametric ? h.edits.setParameterValue(doc, 'size', v) : h.edits.setParam(doc, 'b7', 'radius', v)), 'drag');
      await h.idle();
      times.push(performance.now() - t0);
    }
    const s = times.slice(1).sort((a, b) => a - b);
    return { step: s[Math.floor(s.length / 2)]!, builds: h.pipelineBuilds - before };
  }, { text: serializeDocument(d), parametric });
}

export async function benchParameterDrag(page: Page): Promise<void> {
  console.log('\na parameter drag (it drives the radius and height of 50 spheres) beside a plain value drag (one sphere\'s radius), edit to frame finished, median of 11 steps');
  const param = await dragSteps(page, fifty(true), true);
  const plain = await dragSteps(page, fifty(false), false);
  console.log(`  parameter: ${ms(param.step)} a step, ${param.builds} pipeline builds;   plain value: ${ms(plain.step)} a step, ${plain.builds} builds (${(param.step / plain.step).toFixed(2)}x)`);
}

export async function benchOwn(browser: Browser, editorPage: (b: Browser, w: number, h: number) => Promise<Page>): Promise<void> {
  const page = await editorPage(browser, 700, 420);
  await benchInstances(page);
  await benchParameterDrag(page);
  await page.close();
}
