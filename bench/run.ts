/**
 * `npm run bench`: prints figures, asserts nothing.
 *  - codegen (Node): lower + print time for scenes of 10, 100 and 1000 nodes, and packValues time;
 *  - editor (Chromium): median frame time at a fixed size for standard scenes, and the time from
 *    a structural edit to the first frame drawn with the new pipeline;
 *  - picking (Chromium): click-to-node latency of a viewport pick (the first builds the pick pipeline);
 *  - lighting (Chromium): frame time with shadows and occlusion off and on, with the studio
 *    environment image against the sky gradient, and at the reduced
 *    resolution used while the camera moves against full resolution.
 */
import { spawn } from 'node:child_process';
import { chromium } from 'playwright-core';
import { compileScene, packValues } from '../src/codegen/index.ts';
import { createDefaultScene, serializeDocument } from '../src/scene/index.ts';
import { sceneOfSize } from '../tests/helpers/scenes.ts';
import { assertChromium, chromiumArgs, chromiumPath } from '../e2e/chromium.ts';

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)] ?? Number.NaN;
};
const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;

function benchCodegen(): void {
  console.log('codegen (Node, median of repeated runs)');
  for (const n of [10, 100, 1000]) {
    const doc = sceneOfSize(n);
    const runs = n >= 1000 ? 15 : 60;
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
    console.log(`  ${String(n).padStart(4)} nodes: compile ${ms(median(compile))}, packValues ${ms(median(pack))}, ${lines} WGSL lines`);
  }
}

async function benchEditor(): Promise<void> {
  assertChromium();
  const server = spawn('npx', ['vite', 'preview', '--port', '4174', '--strictPort'], { stdio: 'ignore', detached: true });
  try {
    for (let i = 0; i < 50; i++) {
      try {
        if ((await fetch('http://localhost:4174/')).ok) break;
      } catch { /* not up yet */ }
      await new Promise((r) => setTimeout(r, 200));
    }
    const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
    for (const cull of [false, true]) await benchScenes(browser, cull);
    await benchPicking(browser);
    await benchLighting(browser);
    await browser.close();
  } finally {
    if (server.pid) process.kill(-server.pid);
  }
}

/** Frame times of the bench scenes, with the shader's bounding-sphere culling off or on (`?cull`). */
async function benchScenes(browser: Awaited<ReturnType<typeof chromium.launch>>, cull: boolean): Promise<void> {
  {
    const page = await browser.newPage({ viewport: { width: 760, height: 420 } });
    await page.goto(`http://localhost:4174/${cull ? '?cull' : ''}`);
    await page.waitForFunction(() => '__isoform' in window);
    const size = await page.evaluate(async () => {
      const h = (window as any).__isoform; // eslint-disable-line
      await h.idle();
      const c = h.app.renderer.canvas as HTMLCanvasElement;
      return `${c.width}x${c.height}`;
    });
    const adapter = await page.locator('.diag-status').textContent();
    console.log(`editor (Chromium, ${adapter}, canvas ${size}, median of 8 frames, culling ${cull ? 'on' : 'off'})`);
    const scenes: [string, string][] = [
      ['default scene (6 nodes)', serializeDocument(createDefaultScene())],
      ['10 nodes', serializeDocument(sceneOfSize(10))],
      ['25 nodes', serializeDocument(sceneOfSize(25))],
    ];
    for (const [name, json] of scenes) {
      if (page.isClosed()) break;
      const r = await page.evaluate(async (text) => {
        const h = (window as any).__isoform; // eslint-disable-line
        h.load(JSON.parse(text));
        await h.idle();
        const swap = h.stats.lastSwapMs as number;
        const times = (await h.timeFrames(9)).slice(1) as number[];
        times.sort((a, b) => a - b);
        return { frame: times[Math.floor(times.length / 2)], swap };
      }, json).catch((e: Error) => ({ error: e.message.split('\n')[0] }));
      if ('error' in r) {
        console.log(`  ${name.padEnd(24)} failed: ${r.error}`);
        continue;
      }
      console.log(`  ${name.padEnd(24)} frame ${ms(r.frame!)}, structural edit to first new frame ${ms(r.swap)}`);
    }
    await page.close();
  }
}

/** Latency of a viewport pick, from the call to the node id, on the default and the 25-node scene. */
async function benchPicking(browser: Awaited<ReturnType<typeof chromium.launch>>): Promise<void> {
  const page = await browser.newPage({ viewport: { width: 760, height: 420 } });
  await page.goto('http://localhost:4174/');
  await page.waitForFunction(() => '__isoform' in window);
  console.log('picking (Chromium, canvas centre, median of 10 after the first)');
  for (const [name, json] of [['default scene (6 nodes)', serializeDocument(createDefaultScene())], ['25 nodes', serializeDocument(sceneOfSize(25))]] as const) {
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
    }, json);
    console.log(`  ${name.padEnd(24)} first pick ${ms(r.first)}, then ${ms(r.median)}`);
  }
  await page.close();
}

/** Frame times of the default scene with shadows and occlusion off / on, and reduced resolution against full. */
async function benchLighting(browser: Awaited<ReturnType<typeof chromium.launch>>): Promise<void> {
  const page = await browser.newPage({ viewport: { width: 760, height: 420 } });
  await page.goto('http://localhost:4174/');
  await page.waitForFunction(() => '__isoform' in window);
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

benchCodegen();
await benchEditor();
