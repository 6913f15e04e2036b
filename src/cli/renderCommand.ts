/**
 * `isoform render` and `isoform snapshot` (src/cli/render.ts does the work):
 *   isoform render <scene.json> --out <file.png> [options]
 *   isoform render <a.json> <b.json> … --out-dir <dir> [options]
 *   isoform snapshot <scene.json> --expect <ref.png> [--tolerance 0.02] [--diff <diff.png>] [--update] [options]
 * options: --size WxH, --view <debug view>, --camera yaw,pitch,distance | --camera-from-document, --scale 1|2.
 * Exit codes (main.ts's table): 0 done (or the snapshot matches), 1 an
 * invalid scene, or the snapshot differs (or a scene failed), 2 bad
 * arguments (a bad --param among them) or no browser to render with.
 */
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { basename, join } from 'node:path';
import type { Loaded } from './main.ts';
import { comparePngs, RENDER_VIEWS, RenderSetupError, renderScenes, type RenderJob, type RenderOptions } from './render.ts';

interface Io {
  out(text: string): void;
  err(text: string): void;
}

export const renderUsage = `  isoform render <scene.json> --out <file.png> [--size WxH] [--view ${RENDER_VIEWS.join('|')}] [--camera yaw,pitch,distance | --camera-from-document] [--scale 1|2]
  isoform render <a.json> <b.json> … --out-dir <dir> [same options]
  isoform snapshot <scene.json> --expect <ref.png> [--tolerance 0.02] [--diff <diff.png>] [--update] [same options]
    (render and snapshot take --param NAME=VALUE too)`;

export async function runRenderCommand(
  command: 'render' | 'snapshot', rest: readonly string[], io: Io, load: (path: string) => Loaded,
): Promise<number> {
  const valued = new Set(['--out', '--out-dir', '--size', '--view', '--camera', '--scale', '--expect', '--tolerance', '--diff', '--param']);
  const flags = new Set(['--camera-from-document', '--update']);
  const unknown = rest.filter((a, i) => a.startsWith('--') && !valued.has(a) && !flags.has(a) && !valued.has(rest[i - 1]!));
  const bad = (text: string) => { io.err(`${text}\nusage:\n${renderUsage}`); return 2; };
  if (unknown.length > 0) return bad(`unknown option ${unknown.join(', ')}`);
  const option = (name: string) => { const i = rest.indexOf(name); return i >= 0 ? rest[i + 1] : undefined; };
  const files = rest.filter((a, i) => !a.startsWith('--') && !valued.has(rest[i - 1]!));
  if (files.length === 0) return bad('missing <scene.json>');

  const size = option('--size') ?? '640x480';
  const m = /^(\d+)x(\d+)$/.exec(size);
  const width = Number(m?.[1]), height = Number(m?.[2]);
  if (!m || width < 16 || height < 16 || width > 4096 || height > 4096) return bad(`--size ${JSON.stringify(size)}: give WxH, each 16 to 4096 (for example 640x480)`);
  const view = option('--view') ?? 'shaded';
  if (!RENDER_VIEWS.includes(view)) return bad(`--view ${JSON.stringify(view)}: one of ${RENDER_VIEWS.join(', ')}`);
  const scale = Number(option('--scale') ?? 1);
  if (scale !== 1 && scale !== 2) return bad(`--scale ${JSON.stringify(option('--scale'))}: 1 or 2`);
  let camera: RenderOptions['camera'] = 'document';
  const cameraText = option('--camera');
  if (cameraText !== undefined) {
    if (rest.includes('--camera-from-document')) return bad('--camera and --camera-from-document: give one');
    const parts = cameraText.split(',').map(Number);
    if (parts.length !== 3 || !parts.every(Number.isFinite) || parts[2]! <= 0) return bad(`--camera ${JSON.stringify(cameraText)}: give yaw,pitch,distance (degrees, degrees, units; for example 30,20,5)`);
    camera = { yaw: parts[0]!, pitch: parts[1]!, distance: parts[2]! };
  }
  const options: RenderOptions = { width, height, view, camera, scale };

  // Where each picture goes.
  let targets: string[];
  let expect: string | undefined, tolerance = 0.02;
  if (command === 'render') {
    const out = option('--out'), dir = option('--out-dir');
    if (out && dir) return bad('--out and --out-dir: give one');
    if (out) {
      if (files.length > 1) return bad('several scenes: give --out-dir <dir> (one PNG each), not --out');
      targets = [out];
    } else if (dir) {
      mkdirSync(dir, { recursive: true });
      const names = files.map((f) => basename(f).replace(/(\.isoform)?\.json$/i, ''));
      const twice = names.find((n, i) => names.indexOf(n) !== i);
      if (twice) return bad(`two scenes would both write ${twice}.png in ${dir}`);
      targets = names.map((n) => join(dir, `${n}.png`));
    } else {
      return bad('missing --out <file.png> (or --out-dir <dir> for several scenes)');
    }
  } else {
    if (files.length > 1) return bad('snapshot takes one scene');
    expect = option('--expect');
    if (!expect) return bad('missing --expect <ref.png>');
    const t = Number(option('--tolerance') ?? 0.02);
    if (!Number.isFinite(t) || t < 0 || t > 1) return bad(`--tolerance ${JSON.stringify(option('--tolerance'))}: a share of pixels from 0 to 1 (0.02: 2 %)`);
    tolerance = t;
    if (!rest.includes('--update') && !existsSync(expect)) {
      io.err(`${expect}: no reference picture yet; run again with --update to make it`);
      return 1;
    }
    targets = [expect];
  }

  const jobs: RenderJob[] = [];
  for (const f of files) {
    const loaded = load(f);
    if (!('doc' in loaded)) return loaded.status;
    jobs.push({ name: f, doc: loaded.doc });
  }

  let status = 0;
  try {
    let i = 0;
    const t0 = performance.now();
    const { adapter, startMs } = await renderScenes(jobs, options, async (r) => {
      const target = targets[i++]!;
      if (command === 'render' || rest.includes('--update')) {
        writeFileSync(target, r.png);
        io.out(`${r.name} → ${target} (${width * scale}x${height * scale}, ${Math.round(r.ms)} ms)`);
        return;
      }
      const { share, diff, sizeMismatch } = await comparePngs(r.png, readFileSync(target));
      const diffPath = option('--diff');
      if (sizeMismatch) {
        io.err(`${r.name}: ${sizeMismatch} (${target})`);
        status = 1;
        return;
      }
      const percent = `${(share * 100).toFixed(2)} %`;
      if (share > tolerance) {
        if (diffPath) writeFileSync(diffPath, diff);
        io.err(`${r.name}: ${percent} of pixels differ from ${target} (tolerance ${(tolerance * 100).toFixed(2)} %)${diffPath ? `; the differences are red in ${diffPath}` : ''}`);
        status = 1;
      } else {
        io.out(`${r.name}: matches ${target} (${percent} of pixels differ; tolerance ${(tolerance * 100).toFixed(2)} %)`);
      }
    });
    io.out(`${jobs.length} scene${jobs.length === 1 ? '' : 's'} in ${((performance.now() - t0) / 1000).toFixed(1)} s (browser start ${(startMs / 1000).toFixed(1)} s) on ${adapter}`);
  } catch (e) {
    if (e instanceof RenderSetupError) {
      io.err(`isoform ${command}: ${e.message}`);
      return 2;
    }
    io.err(`isoform ${command}: ${(e as Error).message}`);
    return 1;
  }
  return status;
}
