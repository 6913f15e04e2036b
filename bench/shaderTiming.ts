/**
 * The bench's page for timing scene modules inside the real raymarcher: the
 * system Chromium (SwiftShader WebGPU), rendering offscreen
 * (tests/helpers/render.ts), so only the fragment work is timed.
 */
import { createServer, type Server } from 'node:http';
import { chromium, type Browser, type Page } from 'playwright-core';
import { assertChromium, chromiumArgs, chromiumPath } from '../e2e/chromium.ts';
import { compileScene, packValues } from '../src/codegen/index.ts';
import type { SceneDocument } from '../src/scene/index.ts';
import { frameUniforms, renderOnPage, type TimingRequest, type TimingResult } from '../tests/helpers/render.ts';

export { differingPixels, frameUniforms, type TimingRequest, type TimingResult } from '../tests/helpers/render.ts';

export interface TimingPage {
  readonly page: Page;
  close(): Promise<void>;
}

export async function openTimingPage(): Promise<TimingPage> {
  assertChromium();
  const server: Server = createServer((_q, res) => { res.setHeader('content-type', 'text/html'); res.end('<!doctype html><title>bench</title>'); });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const port = (server.address() as { port: number }).port;
  const browser: Browser = await chromium.launch({ executablePath: chromiumPath, args: [...chromiumArgs, ...(process.env.EXTRA_ARGS ? process.env.EXTRA_ARGS.split(' ') : [])], headless: true });
  const page = await browser.newPage();
  // tsx keeps function names with a helper the page does not have.
  await page.addInitScript('globalThis.__name = (f) => f;');
  await page.goto(`http://localhost:${port}/`);
  const ok = await page.evaluate(async () => {
    const adapter = await navigator.gpu?.requestAdapter();
    if (!adapter) return false;
    (globalThis as unknown as { device: GPUDevice }).device = await adapter.requestDevice();
    return true;
  });
  if (!ok) throw new Error('no WebGPU adapter in Chromium');
  return { page, close: async () => { await browser.close(); server.close(); } };
}

/** Builds the raymarch pipeline for a scene module and times its frames. */
export function timeScene(tp: TimingPage, req: TimingRequest): Promise<TimingResult> {
  return renderOnPage(tp.page, req);
}

/** A document's live module and values, timed at 160 x 120 (six frames, their median): what the text and curve parts compare. */
export async function documentFrameMs(tp: TimingPage, doc: SceneDocument): Promise<number> {
  const c = compileScene(doc);
  const values = packValues(doc, c.layout);
  const padded = new Float32Array(Number(/values: array<vec4f, (\d+)>/.exec(c.wgsl)![1]) * 4);
  padded.set(values);
  const r = await timeScene(tp, { sceneWgsl: c.wgsl, buffers: { 1: padded }, frame: frameUniforms(doc, 160, 120), width: 160, height: 120, frames: 6 });
  if (r.error) throw new Error(r.error);
  return r.frameMs;
}
