/**
 * `npm run bench`: prints figures, asserts nothing. Ratios are taken within
 * one run (these machines are shared and noisy); each timing is the fastest
 * of several rounds.
 *  - codegen (Node): compile and pack times and WGSL lines for scatter scenes of 16 to 1,024 primitives;
 *  - scene S (Chromium, offscreen, 512x512): the export module and the live module beside a
 *    hand-written WGSL module of the same scene, in the same raymarcher;
 *  - scatter scenes (offscreen, 160x120): frame time at N = 16, 64, 256, 1,024 and each over 16,
 *    pipeline build and first-frame (driver compile) times, beside a hand-written loop per kind;
 *  - editor (Chromium): structural-edit latency until the new frame is done, adding a node of a kind
 *    the union has (no build) and of a new kind (a build), at N = 16, 256, 1,024;
 *  - picking, lighting and interaction (the editor, default scene), as before;
 *  - mesh (Node): `isoform mesh` of the Hello SDF dice at 161, 256 and 512 cells (the field from the
 *    JavaScript target in two worker threads), beside fogleman/sdf's figure for 161^3 on this machine.
 *  - render: `isoform render` of the examples, a command each beside one batch (bench/render.ts).
 *  - own: instances (3, 30, 300) beside plain nodes, and a parameter drag beside a plain value drag (bench/own.ts).
 *  - brushes: one smooth union of 16 to 4,096 brushes (clay), beside a hand-written loop over every brush.
 *  - rest: every example with its buffer pipeline and its rest pipeline (values inlined), with build times.
 *  - import: `isoform import` of 100,000 and 1,000,000 triangles at 128 and 256, beside mesh2sdf and libigl (bench/import.ts).
 *  - meshfiles: every example at 64 and 128 cells in all five formats, read back: degenerate triangles and simplification (bench/meshFiles.ts).
 *  - text: 10 and 200 characters at the same screen size beside a rectangle, and the layout per keystroke (bench/text.ts).
 *  - curves: a curve of 8, 64 and 255 segments beside the same tube as a union of capsules, a sweep, the layout per drag (bench/curves.ts).
 *  - sync: a shared scene's write, read, server check and size per edit at 16 and 1,000 nodes (bench/sync.ts).
 * BENCH=codegen,shaders,brushes,rest,editor,mesh,render,own,import,meshfiles,text,curves,sync runs only the parts named.
 */
import { spawn } from 'node:child_process';
import { chromium, type Browser } from 'playwright-core';
import { compileScene, packValues, restModule } from '../src/codegen/index.ts';
import { examples } from '../scripts/examples.ts';
import { createDefaultScene, serializeDocument, setTransform, validateDocument, type SceneDocument } from '../src/scene/index.ts';
import { sceneOfSize } from '../tests/helpers/scenes.ts';
import { assertChromium, chromiumArgs, chromiumPath } from '../e2e/chromium.ts';
import { differingPixels, frameUniforms, openTimingPage, timeScene, type TimingPage, type TimingRequest } from './shaderTiming.ts';
import { brushHandWritten, brushScene, scatterHandWritten, scatterScene, sceneS, sceneSHandWritten } from './scenes.ts';
import { benchRender } from './render.ts';
import { benchOwn } from './own.ts';
import { benchImport } from './import.ts';
import { benchMeshFiles } from './meshFiles.ts';
import { benchText } from './text.ts';
import { benchCurves } from './curves.ts';
import { benchSync } from './sync.ts';

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)] ?? Number.NaN;
};
const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;
const ratio = (a: number, b: number) => `${(a / b).toFixed(2)}x`;
const SIZES = [16, 64, 256, 1024];

function benchCodegen(): void {
  console.log('codegen (Node, median of repeated runs)');
  for (const n of SIZES) {
    const doc = scatterScene(n);
    const runs = n >= 1000 ? 9 : 25;
    const compile: number[] = [];
    const pack: number[] = [];
    let lines = 0;
    for (let i = 0; i < runs; i++) {
      const t0 = performance.now();
      const c = compileScene(doc);
      const t1 = performance.now();
      packValues(doc, c.layout);
      pack.push(performance.now() - t1);
      compile.push(t1 - t0);
      lines = c.wgsl.split('\n').length;
    }
    console.log(`  ${String(n).padStart(4)} primitives: compile ${ms(median(compile))}, packValues (a drag step) ${ms(median(pack))}, ${lines} WGSL lines`);
  }
  const c = compileScene(sceneOfSize(1000));
  console.log(`  1000 nodes of six kinds in one union (tests' sceneOfSize): ${c.wgsl.split('\n').length} WGSL lines`);
}

/** The fastest of `rounds` rounds for each request, the rounds interleaved so that noise hits all alike. */
async function fastest(tp: TimingPage, requests: Record<string, TimingRequest>, rounds: number) {
  const best = new Map<string, Awaited<ReturnType<typeof timeScene>>>();
  for (let r = 0; r < rounds; r++) {
    for (const [name, req] of Object.entries(requests)) {
      const res = await timeScene(tp, req);
      if (res.error) throw new Error(`${name}: ${res.error}`);
      const prev = best.get(name);
      if (!prev || res.minMs < prev.minMs) best.set(name, { ...res, buildMs: prev?.buildMs ?? res.buildMs, firstFrameMs: prev?.firstFrameMs ?? res.firstFrameMs });
    }
  }
  return best;
}

const padded = (values: Float32Array, slots: number) => {
  const out = new Float32Array(slots * 4);
  out.set(values.subarray(0, out.length));
  return out;
};

async function benchSceneS(tp: TimingPage): Promise<void> {
  const W = 512, H = 512;
  const doc = sceneS();
  const frame = frameUniforms(doc, W, H);
  const live = compileScene(doc);
  const exported = compileScene(doc, { values: 'inline' });
  const base = { frame, width: W, height: H, frames: 4 };
  const r = await fastest(tp, {
    hand: { ...base, sceneWgsl: sceneSHandWritten(), buffers: {} },
    // The raymarcher's cost view reads the live module's counter; an export has none.
    export: { ...base, sceneWgsl: `var<private> fieldCost: f32;\n${exported.wgsl}`, buffers: {} },
    live: { ...base, sceneWgsl: live.wgsl, buffers: { 1: padded(packValues(doc, live.layout), live.layout.slotCount) } },
  }, 3);
  const hand = r.get('hand')!;
  console.log(`scene S (a plane, a rounded box and 8 spheres in one smooth union, k 0.3; ${W}x${H}, shadows and occlusion off, fastest of 3 rounds)`);
  console.log(`  hand-written WGSL        ${ms(hand.minMs)}`);
  for (const name of ['export', 'live'] as const) {
    const x = r.get(name)!;
    console.log(`  ${(name === 'export' ? 'export module (inline)' : 'live module (values buffer)').padEnd(24)} ${ms(x.minMs)}  ${ratio(x.minMs, hand.minMs)} hand-written, ${differingPixels(hand.pixels, x.pixels)} pixels differ`);
  }
}

async function benchScatter(tp: TimingPage): Promise<void> {
  const W = 160, H = 120;
  console.log(`scatter scenes (one union of a ground plane and N - 1 primitives of six kinds at constant density; ${W}x${H}, shadows and occlusion off, fastest of 2 rounds)`);
  const rows: { n: number; live: number; hand: number; build: number; first: number; lines: number }[] = [];
  for (const n of SIZES) {
    const doc = scatterScene(n);
    const frame = frameUniforms(doc, W, H);
    const live = compileScene(doc);
    const hand = scatterHandWritten(doc);
    const base = { frame, width: W, height: H, frames: 3 };
    const r = await fastest(tp, {
      live: { ...base, sceneWgsl: live.wgsl, buffers: { 1: padded(packValues(doc, live.layout), live.layout.slotCount) } },
      hand: { ...base, sceneWgsl: hand.wgsl, buffers: { 1: hand.values } },
    }, 2);
    const lv = r.get('live')!, hd = r.get('hand')!;
    rows.push({ n, live: lv.minMs, hand: hd.minMs, build: lv.buildMs, first: lv.firstFrameMs, lines: live.wgsl.split('\n').length });
  }
  const base = rows[0]!;
  for (const x of rows) {
    console.log(`  N = ${String(x.n).padStart(4)}: live ${ms(x.live).padStart(9)} (${ratio(x.live, base.live)} N=16)   hand-written loop per kind ${ms(x.hand).padStart(9)} (${ratio(x.hand, base.hand)})   `
      + `pipeline build ${ms(x.build)}, first frame ${ms(x.first)}, ${x.lines} WGSL lines`);
  }
}

/** Clay: one smooth union of N brushes (spheres and boxes alternating), pruned by region in document order. */
async function benchBrushes(tp: TimingPage): Promise<void> {
  const W = 160, H = 120;
  console.log(`smooth union of N brushes (spheres and boxes alternating, quadratic, k 0.1, a lump of constant density; ${W}x${H}, shadows and occlusion off, fastest of 2 rounds)`);
  const rows: { n: number; live: number; hand: number | null; build: number; first: number; lines: number; packMs: number; stepMs: number; diff: number | null }[] = [];
  for (const n of [16, 256, 1024, 4096]) {
    const doc = brushScene(n);
    const frame = frameUniforms(doc, W, H);
    const live = compileScene(doc);
    const t0 = performance.now();
    const values = packValues(doc, live.layout);
    const packMs = performance.now() - t0;
    // A drag step: one brush moved a little, packed after the unmoved document (its grid updated, not rebuilt).
    const id = `b${Math.floor(n / 2)}`;
    const brush = doc.root.children.find((c) => c.id === id)!;
    const p = brush.transform.position;
    const stepMs: number[] = [];
    for (let i = 1; i <= 5; i++) {
      const r = setTransform(doc, id, { position: [p[0] + 0.01 * i, p[1], p[2] - 0.01 * i] });
      if (!r.ok) throw new Error(r.error);
      const t1 = performance.now();
      packValues(r.doc, live.layout);
      stepMs.push(performance.now() - t1);
    }
    const base = { frame, width: W, height: H, frames: 3 };
    const requests: Record<string, TimingRequest> = { live: { ...base, sceneWgsl: live.wgsl, buffers: { 1: padded(values, live.layout.slotCount) } } };
    // Every brush at every step: past 256 a frame takes minutes here.
    if (n <= 256) { const hand = brushHandWritten(doc); requests.hand = { ...base, sceneWgsl: hand.wgsl, buffers: { 1: hand.values } }; }
    const r = await fastest(tp, requests, 2);
    const lv = r.get('live')!, hd = r.get('hand');
    rows.push({ n, live: lv.minMs, hand: hd?.minMs ?? null, build: lv.buildMs, first: lv.firstFrameMs, lines: live.wgsl.split('\n').length, packMs, stepMs: median(stepMs), diff: hd ? differingPixels(hd.pixels, lv.pixels) : null });
    const x = rows[rows.length - 1]!, at16 = rows[0]!;
    const hand = x.hand === null ? 'hand-written loop over every brush: not run' : `hand-written loop over every brush ${ms(x.hand).padStart(9)} (${ratio(x.hand, at16.hand!)}), ${x.diff} pixels differ`;
    console.log(`  N = ${String(x.n).padStart(4)}: live ${ms(x.live).padStart(9)} (${ratio(x.live, at16.live)} N=16)   ${hand}   `
      + `pipeline build ${ms(x.build)}, first frame ${ms(x.first)}, ${x.lines} WGSL lines; packValues with the grid ${ms(x.packMs)}, a drag step (one brush moved) ${ms(x.stepMs)}`);
  }
}

/** Every example drawn with its buffer pipeline and with its rest pipeline (values inlined), shadows and occlusion as the document says. */
async function benchRest(tp: TimingPage): Promise<void> {
  const W = 240, H = 160;
  console.log(`rest pipelines: every example with the values buffer and with its values inlined (${W}x${H}, its own settings, fastest of 2 rounds)`);
  for (const e of examples()) {
    const checked = validateDocument(e.doc);
    if (!checked.ok) continue;
    const doc = checked.doc;
    const live = compileScene(doc);
    const t0 = performance.now();
    const rest = restModule(doc, live);
    const lowerMs = performance.now() - t0;
    const frame = frameUniforms(doc, W, H, { shadows: doc.render.shadows, ao: doc.render.ambientOcclusion });
    const base = { frame, width: W, height: H, frames: 3 };
    const requests: Record<string, TimingRequest> = { buffer: { ...base, sceneWgsl: live.wgsl, buffers: { 1: padded(packValues(doc, live.layout), live.layout.slotCount) } } };
    if (rest) requests.rest = { ...base, sceneWgsl: `var<private> fieldCost: f32;\n${rest}`, buffers: {} };
    const r = await fastest(tp, requests, 2);
    const b = r.get('buffer')!, x = r.get('rest');
    const what = x
      ? `rest ${ms(x.minMs).padStart(9)} (${ratio(x.minMs, b.minMs)} buffer), lowering ${ms(lowerMs)}, build ${ms(x.buildMs)}, first frame ${ms(x.firstFrameMs)}, ${differingPixels(b.pixels, x.pixels)} pixels differ`
      : 'no rest pipeline (a pruned union: the buffer module is faster)';
    console.log(`  ${e.id.padEnd(20)} buffer ${ms(b.minMs).padStart(9)} (build ${ms(b.buildMs)})   ${what}`);
  }
}

async function withEditor(run: (browser: Browser) => Promise<void>): Promise<void> {
  assertChromium();
  const server = spawn('npx', ['vite', 'preview', '--port', '4174', '--strictPort'], { stdio: 'ignore', detached: true });
  try {
    let up = false;
    for (let i = 0; i < 50 && !up; i++) {
      try {
        up = (await fetch('http://localhost:4174/')).ok;
      } catch { /* not up yet */ }
      if (!up) await new Promise((r) => setTimeout(r, 200));
    }
    // Vite refuses a second preview of one project: the usual cause is one left running by hand.
    if (!up) throw new Error('vite preview did not start on port 4174 (is another vite preview of this project running? stop it)');
    const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
    try {
      await run(browser);
    } finally {
      await browser.close();
    }
  } finally {
    // The preview may be gone already (it failed to start, or exited): what went wrong above is what matters.
    try { if (server.pid) process.kill(-server.pid); } catch { /* not running */ }
  }
}

/** An editor page; tsx keeps function names with a helper the page does not have. */
async function editorPage(browser: Browser, width: number, height: number) {
  const page = await browser.newPage({ viewport: { width, height } });
  await page.addInitScript('globalThis.__name = (f) => f;');
  await page.goto('http://localhost:4174/');
  await page.waitForFunction(() => '__isoform' in window);
  return page;
}

/** From the edit to the new frame finished: a node of a kind the union has (a values edit) and of a new kind (a build). */
async function benchStructuralEdits(browser: Browser): Promise<void> {
  const page = await editorPage(browser, 700, 420);
  const size = await page.evaluate(async () => {
    const h = (window as any).__isoform; // eslint-disable-line
    await h.idle();
    const c = h.app.renderer.canvas as HTMLCanvasElement;
    return `${c.width}x${c.height}`;
  });
  console.log(`editor: structural edits until the new frame is finished (Chromium, canvas ${size}, the scatter scenes' settings, median of 3)`);
  const rows: { n: number; present: number; presentBuilds: number; fresh: number; freshBuilds: number }[] = [];
  for (const n of [16, 256, 1024]) {
    const r = await page.evaluate(async (text) => {
      const h = (window as any).__isoform; // eslint-disable-line
      const time = async (kind: string) => {
        h.load(JSON.parse(text));
        await h.idle();
        const builds = h.pipelineBuilds;
        const t0 = performance.now();
        h.app.store.apply('Add', (d: any) => { // eslint-disable-line
          const node = h.edits.makeNode(d, kind);
          return h.edits.addNode(d, d.root.id, { ...node, transform: { ...node.transform, position: [0.3, 0.6, 0.4] } });
        });
        await h.idle();
        return { ms: performance.now() - t0, builds: h.pipelineBuilds - builds };
      };
      const out = { present: [] as number[], presentBuilds: 0, fresh: [] as number[], freshBuilds: 0 };
      for (let i = 0; i < 3; i++) {
        const a = await time('sphere');
        out.present.push(a.ms);
        out.presentBuilds = a.builds;
        // A kind the union has none of: a new group, so a new program.
        const b = await time(i === 0 ? 'link' : i === 1 ? 'octahedron' : 'hexPrism');
        out.fresh.push(b.ms);
        out.freshBuilds = b.builds;
      }
      return out;
    }, serializeDocument(scatterScene(n)));
    rows.push({ n, present: median(r.present), presentBuilds: r.presentBuilds, fresh: median(r.fresh), freshBuilds: r.freshBuilds });
  }
  const base = rows[0]!;
  for (const x of rows) {
    console.log(`  N = ${String(x.n).padStart(4)}: add a sphere (present kind) ${ms(x.present).padStart(9)}, ${x.presentBuilds} builds (${ratio(x.present, base.present)} N=16)   `
      + `add a new kind ${ms(x.fresh).padStart(9)}, ${x.freshBuilds} build (${ratio(x.fresh, base.fresh)} N=16)`);
  }
  await page.close();
}

/** Latency of a viewport pick, from the call to the node id, on the default scene and a 1,024-primitive scatter. */
async function benchPicking(browser: Browser): Promise<void> {
  const page = await editorPage(browser, 760, 420);
  console.log('picking (Chromium, canvas centre, median of 10 after the first)');
  const scenes: [string, SceneDocument][] = [['default scene (6 nodes)', createDefaultScene()], ['25 nodes', sceneOfSize(25)], ['scatter, 1,024 primitives', scatterScene(1024)]];
  for (const [name, doc] of scenes) {
    const r = await page.evaluate(async (text) => {
      const h = (window as any).__isoform; // eslint-disable-line
      h.load(JSON.parse(text));
      await h.idle();
      const rect = (h.app.renderer.canvas as HTMLCanvasElement).getBoundingClientRect();
      const x = rect.left + rect.width / 2, y = rect.top + rect.height / 2;
      await h.app.pickAt(x, y, false);
      const first = h.app.lastPickMs as number;
      const times: number[] = [];
      for (let i = 0; i < 10; i++) {
        await h.app.pickAt(x, y, false);
        times.push(h.app.lastPickMs as number);
      }
      times.sort((a, b) => a - b);
      return { first, median: times[5]! };
    }, serializeDocument(doc));
    console.log(`  ${name.padEnd(26)} first pick ${ms(r.first)}, then ${ms(r.median)}`);
  }
  await page.close();
}

/** Frame times of the default scene with shadows and occlusion off / on, and reduced resolution against full. */
async function benchLighting(browser: Browser): Promise<void> {
  const page = await editorPage(browser, 760, 420);
  console.log('lighting and interaction (Chromium, default scene, median of 8 frames, one run)');
  const base = JSON.parse(serializeDocument(createDefaultScene()));
  const frame = (render: Record<string, unknown>, interacting: boolean) => page.evaluate(async ([text, moving]) => {
    const h = (window as any).__isoform; // eslint-disable-line
    h.load(JSON.parse(text as string));
    await h.idle();
    // An environment image arrives after the load; time the frames lit by it.
    while (JSON.parse(text as string).render.environment === 'studio' && !h.app.renderer.hasEnvironment) await new Promise((r) => setTimeout(r, 20));
    if (moving) h.app.setInteracting(true);
    await new Promise((r) => requestAnimationFrame(r));
    const c = h.app.renderer.canvas as HTMLCanvasElement;
    const size = `${c.width}x${c.height}`;
    const times = (await h.timeFrames(9)).slice(1) as number[];
    if (moving) h.app.setInteracting(false);
    times.sort((a, b) => a - b);
    return { frame: times[Math.floor(times.length / 2)]!, size };
  }, [JSON.stringify({ ...base, render: { ...base.render, ...render } }), interacting] as const);
  const off = await frame({ shadows: false, ambientOcclusion: false }, false);
  const shadows = await frame({ shadows: true, ambientOcclusion: false }, false);
  const both = await frame({ shadows: true, ambientOcclusion: true }, false);
  console.log(`  shadows and occlusion off    ${ms(off.frame)} (canvas ${off.size})`);
  console.log(`  shadows on, occlusion off    ${ms(shadows.frame)} (${(shadows.frame / off.frame).toFixed(2)}x)`);
  console.log(`  shadows and occlusion on     ${ms(both.frame)} (${(both.frame / off.frame).toFixed(2)}x)`);
  const studio = await frame({ shadows: true, ambientOcclusion: true, environment: 'studio' }, false);
  console.log(`  both on, studio environment  ${ms(studio.frame)} (${(studio.frame / both.frame).toFixed(2)}x the sky gradient)`);
  const moving = await frame({}, true);
  console.log(`  while moving (canvas ${moving.size}) ${ms(moving.frame)}: ${(both.frame / moving.frame).toFixed(2)}x faster than full resolution`);
  await page.close();
}

/** fogleman/sdf (pip `sdfcad` 0.5.2) meshing the same dice at 2^22 samples on this machine: an unwelded soup. */
const FOGLEMAN_161 = { seconds: 1.05, triangles: 291_000 };

async function benchMesh(): Promise<void> {
  const { readFileSync } = await import('node:fs');
  const { parseDocument } = await import('../src/scene/index.ts');
  const { compileJs } = await import('../src/codegen/index.ts');
  const { meshScene } = await import('../src/mesh/index.ts');
  const { workerField } = await import('../src/cli/meshWorkers.ts');
  const r = parseDocument(readFileSync('public/examples/hello-sdf.json', 'utf8'));
  if (!r.ok) throw new Error('hello-sdf.json is invalid');
  console.log('\nmesh export, Hello SDF dice (JavaScript target, 2 workers; marching tetrahedra, sparse bricks; smooth, then sharp):');
  for (const resolution of [161, 256, 512]) {
    const pool = await workerField(compileJs(r.doc), 2);
    try {
      for (const sharp of [false, true]) {
        const m = await meshScene(r.doc, { resolution, sharp, field: pool.field });
        const f = m.figures, rep = m.report;
        console.log(`  ${resolution} cells (${f.cells.join('x')}) ${sharp ? 'sharp ' : 'smooth'}: ${(m.ms / 1000).toFixed(2)} s, ${rep.triangles.toLocaleString('en')} triangles, `
          + `${f.samplesEvaluated.toLocaleString('en')} samples evaluated, ${f.samplesSkipped.toLocaleString('en')} skipped, `
          + `watertight ${rep.watertight}, manifold ${rep.manifold}${m.sharp ? `, ${m.sharp.edges.toLocaleString('en')} vertices onto edges, ${m.sharp.corners} onto corners` : ''}`);
      }
    } finally {
      await pool.close();
    }
  }
  // The editor's path: the field by GPU compute (SwiftShader here), extraction in the page's thread.
  const { build } = await import('esbuild');
  const { compileScene } = await import('../src/codegen/index.ts');
  const bundle = (await build({ entryPoints: ['src/mesh/index.ts'], bundle: true, format: 'iife', globalName: 'isoformMesh', write: false })).outputFiles[0]!.text;
  const { defaultMeshBounds } = await import('../src/mesh/index.ts');
  const bounds = defaultMeshBounds(r.doc);
  await withEditor(async (browser) => {
    const page = await browser.newPage();
    await page.addInitScript('globalThis.__name = (f) => f;');
    await page.goto('http://localhost:4174/');
    const wgsl = compileScene(r.doc, { values: 'inline' }).wgsl;
    for (const sharp of [false, true]) {
      const out = await page.evaluate(async ({ bundle, wgsl, sharp, bounds }) => {
        const m = new Function(`${bundle}; return isoformMesh;`)();
        const adapter = await navigator.gpu.requestAdapter();
        const device = await adapter!.requestDevice();
        const g = await m.gpuField(device, wgsl);
        const t0 = performance.now();
        const s = await m.surfaceOf(g.field, { bounds, resolution: 161, sharp });
        const ms = performance.now() - t0;
        device.destroy();
        return { ms, triangles: s.mesh.indices.length / 3, evaluated: s.figures.samplesEvaluated };
      }, { bundle, wgsl, sharp, bounds });
      console.log(`  editor path, GPU compute on SwiftShader, 161 cells ${sharp ? 'sharp ' : 'smooth'}: ${(out.ms / 1000).toFixed(2)} s, ${out.triangles.toLocaleString('en')} triangles, ${out.evaluated.toLocaleString('en')} samples evaluated`);
    }
    await page.close();
  });
  console.log(`  fogleman/sdf at 161^3: ${FOGLEMAN_161.seconds} s, ${FOGLEMAN_161.triangles.toLocaleString('en')} triangles, unwelded (not watertight as a mesh)`);
}

// BENCH=codegen,shaders,brushes,rest,editor,mesh,render,own,import,meshfiles,text,curves,sync (the default: all) picks parts.
const parts = new Set((process.env.BENCH ?? 'codegen,shaders,brushes,rest,editor,mesh,render,own,import,meshfiles,text,curves,sync').split(','));
if (parts.has('codegen')) benchCodegen();
if (parts.has('shaders') || parts.has('brushes') || parts.has('rest') || parts.has('text') || parts.has('curves')) {
  const tp = await openTimingPage();
  try {
    if (parts.has('shaders')) {
      await benchSceneS(tp);
      await benchScatter(tp);
    }
    if (parts.has('brushes')) await benchBrushes(tp);
    if (parts.has('rest')) await benchRest(tp);
    if (parts.has('text')) await benchText(tp);
    if (parts.has('curves')) await benchCurves(tp);
  } finally {
    await tp.close();
  }
}
if (parts.has('editor')) {
  await withEditor(async (browser) => {
    await benchStructuralEdits(browser);
    await benchPicking(browser);
    await benchLighting(browser);
  });
}
if (parts.has('mesh')) await benchMesh();
if (parts.has('render')) benchRender();
if (parts.has('own')) await withEditor((browser) => benchOwn(browser, editorPage));
if (parts.has('import')) benchImport();
if (parts.has('meshfiles')) await benchMeshFiles();
if (parts.has('sync')) benchSync();
