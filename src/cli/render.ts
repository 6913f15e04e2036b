/**
 * Headless rendering: `isoform render` and `isoform snapshot`. The scenes
 * are drawn by the `<isoform-viewer>` element (the same renderer as the
 * editor) in the system Chromium on SwiftShader WebGPU, so no GPU is needed.
 * One browser session renders every scene given, one after another in one
 * page (its pipeline cache shared); each picture is taken once the viewer
 * says its first frame is finished (`rendered`), so it is the same, byte for
 * byte, run after run on one machine.
 */
import { existsSync, readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { fileURLToPath } from 'node:url';
import { DEBUG_VIEWS } from '../renderer/raymarchShader.ts';
import { documentJson, type SceneDocument } from '../scene/index.ts';
import { chromiumArgs, missingChromium } from './chromium.ts';

const root = fileURLToPath(new URL('../..', import.meta.url));

/** `--view` names: the viewer's debug views, and short forms. */
export const RENDER_VIEWS: readonly string[] = [...DEBUG_VIEWS.map((v) => v.id), 'id'];

export interface RenderOptions {
  readonly width: number;
  readonly height: number;
  /** A `debug-view` id ("shaded", "normals", "depth", "ids", …). */
  readonly view: string;
  /** Yaw (azimuth) and pitch (elevation) in degrees and distance, or the document's own camera. */
  readonly camera: { readonly yaw: number; readonly pitch: number; readonly distance: number } | 'document';
  /** Device pixels per CSS pixel: the PNG is width x height times this. */
  readonly scale: number;
}

export interface RenderJob {
  readonly name: string;
  readonly doc: SceneDocument;
}

export interface RenderedScene {
  readonly name: string;
  readonly png: Buffer;
  readonly ms: number;
}

/** Why rendering cannot start (exit code 2): no browser, no Playwright. */
export class RenderSetupError extends Error {}

/** The browser: CHROMIUM_PATH, default /usr/bin/chromium (read when called, so a caller's environment counts). */
export function chromiumExecutable(): string {
  return process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
}

type Playwright = typeof import('playwright-core');

async function playwright(): Promise<Playwright> {
  try {
    return await import('playwright-core');
  } catch {
    throw new RenderSetupError('isoform render needs playwright-core to drive the browser (an optional peer dependency): npm install --save-dev playwright-core');
  }
}

/**
 * The viewer element as one ES module: bundled from the source now (so it is
 * the code of this checkout), or the built library where esbuild is not
 * installed.
 */
async function viewerScript(): Promise<string> {
  let esbuild: typeof import('esbuild') | null = null;
  try {
    esbuild = await import('esbuild');
  } catch {
    esbuild = null;
  }
  if (esbuild && existsSync(`${root}src/viewer/index.ts`)) {
    const r = await esbuild.build({ entryPoints: [`${root}src/viewer/index.ts`], bundle: true, format: 'esm', write: false, target: 'es2022', logLevel: 'silent' });
    return r.outputFiles[0]!.text;
  }
  const built = `${root}dist/viewer/isoform-viewer.js`;
  if (existsSync(built)) return readFileSync(built, 'utf8');
  throw new RenderSetupError('the viewer library is not built: run npm run build first');
}

const page = (width: number, height: number) => `<!doctype html>
<html><head><meta charset="utf-8"><style>
  html, body { margin: 0; background: #000; overflow: hidden; }
  isoform-viewer { display: block; width: ${width}px; height: ${height}px; }
</style><script>globalThis.ISOFORM_VIEWER_STILL = true;</script>
<script type="module" src="/viewer.js"></script></head><body></body></html>`;

/** Serves the page, the viewer script and the environment images on 127.0.0.1 (WebGPU wants a secure context). */
async function serve(script: string, html: string): Promise<Server> {
  const server = createServer((req, res) => {
    const url = (req.url ?? '/').split('?')[0]!;
    if (url === '/') {
      res.writeHead(200, { 'content-type': 'text/html' }).end(html);
    } else if (url === '/viewer.js') {
      res.writeHead(200, { 'content-type': 'text/javascript' }).end(script);
    } else if (/^\/environments\/[a-z0-9-]+\.png$/.test(url) && existsSync(`${root}public${url}`)) {
      res.writeHead(200, { 'content-type': 'image/png' }).end(readFileSync(`${root}public${url}`));
    } else if (/^\/fonts\/[A-Za-z0-9-]+\.ttf$/.test(url) && existsSync(`${root}public${url}`)) {
      res.writeHead(200, { 'content-type': 'font/ttf' }).end(readFileSync(`${root}public${url}`));
    } else {
      res.writeHead(404).end();
    }
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  return server;
}

/**
 * Renders each scene to a PNG. Calls `each` as each picture is done; returns
 * the adapter's name. Throws RenderSetupError when it cannot start, and an
 * Error naming the scene when one fails.
 */
export async function renderScenes(
  jobs: readonly RenderJob[], options: RenderOptions, each: (r: RenderedScene) => void | Promise<void>,
): Promise<{ adapter: string; startMs: number }> {
  const executable = chromiumExecutable();
  if (!existsSync(executable)) throw new RenderSetupError(missingChromium(executable));
  const pw = await playwright();
  const t0 = performance.now();
  const server = await serve(await viewerScript(), page(options.width, options.height));
  const browser = await pw.chromium.launch({ executablePath: executable, args: chromiumArgs, headless: true });
  try {
    const context = await browser.newContext({ viewport: { width: options.width, height: options.height }, deviceScaleFactor: options.scale });
    const tab = await context.newPage();
    const problems: string[] = [];
    tab.on('pageerror', (e) => problems.push(e.message));
    await tab.goto(`http://127.0.0.1:${(server.address() as AddressInfo).port}/`);
    await tab.waitForFunction(() => customElements.get('isoform-viewer') !== undefined);
    const adapter = await tab.evaluate(async () => {
      const a = await (navigator as unknown as { gpu?: { requestAdapter(): Promise<{ info?: { vendor: string; architecture: string; description: string } } | null> } }).gpu?.requestAdapter();
      if (!a) return '';
      const i = a.info;
      return i ? [i.vendor, i.architecture, i.description].filter(Boolean).join(' ') : 'unknown adapter';
    });
    if (!adapter) throw new RenderSetupError(`this Chromium (${executable}) offers no WebGPU adapter: it needs the Vulkan loader (apt-get install -y libvulkan1) and SwiftShader, which Debian's chromium ships`);
    const startMs = performance.now() - t0;
    const view = options.view === 'id' ? 'ids' : options.view;
    const orbit = options.camera === 'document' ? null : `${options.camera.yaw}deg ${options.camera.pitch}deg ${options.camera.distance}m`;
    for (const job of jobs) {
      const started = performance.now();
      const error = await tab.evaluate(async ({ doc, view, orbit }) => {
        document.querySelector('isoform-viewer')?.remove();
        const v = document.createElement('isoform-viewer') as HTMLElement & { document: unknown; rendered: Promise<void> };
        v.setAttribute('loading', 'eager');
        v.setAttribute('debug-view', view);
        if (orbit) v.setAttribute('camera-orbit', orbit);
        let failed = '';
        v.addEventListener('error', (e) => { failed ||= (e as unknown as CustomEvent<{ message: string }>).detail.message; });
        document.body.append(v);
        v.document = doc;
        try {
          await v.rendered;
        } catch (e) {
          return failed || (e as Error).message;
        }
        // The picture that finished is on screen after the next frame.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        return failed;
      }, { doc: documentJson(job.doc) as unknown, view, orbit });
      if (error) throw new Error(`${job.name}: ${error}`);
      const png = await tab.locator('isoform-viewer').screenshot({ animations: 'disabled', caret: 'hide' });
      await each({ name: job.name, png, ms: performance.now() - started });
    }
    if (problems.length > 0) throw new Error(`the page reported: ${problems.join('; ')}`);
    return { adapter, startMs };
  } finally {
    await browser.close();
    server.close();
  }
}

/** The share of pixels that differ by more than `threshold` (0..255) in any channel, and a diff image (red where they do). */
export async function comparePngs(actual: Buffer, expected: Buffer, threshold = 8): Promise<{ share: number; diff: Buffer; sizeMismatch: string | null }> {
  const { PNG } = await import('pngjs');
  const a = PNG.sync.read(actual), b = PNG.sync.read(expected);
  if (a.width !== b.width || a.height !== b.height) {
    return { share: 1, diff: actual, sizeMismatch: `the picture is ${a.width}x${a.height}, the reference ${b.width}x${b.height}` };
  }
  const out = new PNG({ width: a.width, height: a.height });
  let differing = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[i + c]! - b.data[i + c]!));
    const lum = (0.3 * b.data[i]! + 0.59 * b.data[i + 1]! + 0.11 * b.data[i + 2]!) * 0.35 + 160;
    if (d > threshold) {
      differing++;
      out.data.set([255, 0, 40, 255], i);
    } else {
      out.data.set([lum, lum, lum, 255], i);
    }
  }
  return { share: differing / (a.width * a.height), diff: PNG.sync.write(out), sizeMismatch: null };
}
