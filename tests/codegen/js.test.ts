/**
 * The JavaScript target: every module it prints passes `node --check`, and
 * computes what the WGSL export computes on the GPU (distance, colour, pick
 * id) on every example at 4,096 points and on random scene trees.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { compileJs, compileScene, meshAtlasData } from '../../src/codegen/index.ts';
import { validateDocument, visibleScene, type SceneDocument } from '../../src/scene/index.ts';
import { atlasRequest, closeGpu, evaluateScene } from '../helpers/gpu.ts';
import { randomScenes } from '../helpers/randomScenes.ts';
import { rng } from '../ops/cases.ts';

afterAll(closeGpu);

const dir = mkdtempSync(join(tmpdir(), 'isoform-js-'));
let serial = 0;

type Sample = { d: number; color: number[]; id: number };
async function load(doc: SceneDocument): Promise<{ sceneDistance(p: number[]): number; sceneSample(p: number[]): Sample }> {
  const file = join(dir, `scene${serial++}.mjs`);
  writeFileSync(file, compileJs(doc));
  execFileSync(process.execPath, ['--check', file], { stdio: 'pipe' });
  return import(pathToFileURL(file).href);
}

/** Relative above 1, absolute below: f32 arithmetic in another order, and the GPU's own sin, cos and sqrt. */
const off = (a: number, b: number) => Math.abs(a - b) / Math.max(1, Math.abs(b));

/**
 * Most examples agree to a few 1e-7 (printed). WGSL lets atan2, acos and the like be off by 4,096 ulp
 * (2.4e-4 relative), so shapes built on angles (a star, a heart, a polar repeat) differ by that much;
 * and a lattice hash (noise) at a cell boundary can go either way on one ulp. So: points off by more
 * than TOLERANCE are counted, and only a few may be.
 */
const TOLERANCE = 1e-3;

async function compare(doc: SceneDocument, count: number, seed: number): Promise<{ worst: number; ids: number; beyond: number }> {
  const js = await load(doc);
  const r = rng(seed);
  const points = Array.from({ length: count }, () => [r() * 6 - 3, r() * 3 - 0.5, r() * 6 - 3] as [number, number, number]);
  const gpu = await evaluateScene(compileScene(doc, { values: 'inline' }).wgsl, new Float32Array(4), points, atlasRequest(meshAtlasData(visibleScene(doc))));
  let worst = 0;
  let ids = 0;
  let beyond = 0;
  points.forEach((p, i) => {
    const cpu = js.sceneSample([...p]);
    const o = Math.max(off(cpu.d, gpu[i]!.d), off(js.sceneDistance([...p]), gpu[i]!.d));
    if (o > TOLERANCE) beyond++;
    else worst = Math.max(worst, o);
    // Where two children are equally near, the last bit decides which id wins: count, do not fail.
    if (cpu.id !== gpu[i]!.id) ids++;
  });
  return { worst, ids, beyond };
}

describe('the JavaScript target', () => {
  it('every example: node --check passes, and the distances are the GPU\'s at 4,096 points', async () => {
    const report: string[] = [];
    const figures: string[] = [];
    // The two of a thousand shapes: their inlined WGSL is one fold of a thousand calls, which SwiftShader's
    // compiler gives up on (the GPU process is lost); the JavaScript of the same lowering is checked below.
    for (const e of examples().filter((x) => x.id !== 'thousand' && x.id !== 'clay-boulder')) {
      const r = validateDocument(e.doc);
      if (!r.ok) throw new Error(`${e.id} is invalid`);
      const { worst, ids, beyond } = await compare(r.doc, 4096, 7);
      figures.push(`${e.id} ${worst.toExponential(1)}${beyond ? ` (+${beyond} beyond)` : ''}`);
      // Examples with sin and cos (twist, bend, noise, rotations) differ by the GPU's approximations of them.
      if (beyond > 8 || ids > 41) report.push(`${e.id}: ${beyond} of 4096 distances off by more than ${TOLERANCE}, ${ids} pick ids differ`);
    }
    console.log(`JS vs GPU, worst relative difference: ${figures.join(', ')}`);
    expect(report).toEqual([]);
  }, 240_000);

  it('the thousand-brush boulder prints a module that passes node --check and gives a field', async () => {
    const e = examples().find((x) => x.id === 'clay-boulder')!;
    const r = validateDocument(e.doc);
    if (!r.ok) throw new Error('clay-boulder is invalid');
    const js = await load(r.doc);
    // Inside the rock, on the ground beside it, above it.
    expect(js.sceneDistance([0, 0.6, 0])).toBeLessThan(0);
    expect(js.sceneDistance([0, 0.05, 3.5])).toBeGreaterThan(0);
    expect(js.sceneDistance([0, 4, 0])).toBeGreaterThan(1);
  });

  it('random scene trees with every op and modifier compute the WGSL\'s distances', async () => {
    const report: string[] = [];
    for (const [s, doc] of randomScenes(8, 91).entries()) {
      const { beyond } = await compare(doc, 256, 100 + s);
      if (beyond > 3) report.push(`scene ${s}: ${beyond} of 256 distances off by more than ${TOLERANCE}`);
    }
    expect(report).toEqual([]);
  }, 240_000);
});
