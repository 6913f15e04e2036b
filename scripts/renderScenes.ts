/**
 * Renders scenes to PNG files for the docs scripts (op thumbnails, example
 * thumbnails) with the same headless path as `isoform render`: the viewer
 * element in the system Chromium on SwiftShader, one browser for them all.
 */
import { writeFileSync } from 'node:fs';
import { renderScenes as render } from '../src/cli/render.ts';
import { validateDocument } from '../src/scene/index.ts';

export interface SceneShot {
  readonly label: string;
  readonly doc: unknown;
  readonly path: string;
}

export async function renderScenes(viewport: { width: number; height: number }, shots: readonly SceneShot[]): Promise<void> {
  const jobs = shots.map((s) => {
    const r = validateDocument(s.doc);
    if (!r.ok) throw new Error(`${s.label}: not a valid scene`);
    return { name: s.label, doc: r.doc };
  });
  const paths = new Map(shots.map((s) => [s.label, s.path]));
  const { adapter } = await render(jobs, { ...viewport, view: 'shaded', camera: 'document', scale: 1 }, (r) => {
    writeFileSync(paths.get(r.name)!, r.png);
    process.stdout.write(`${r.name} `);
  });
  process.stdout.write(`\n(${adapter})\n`);
}
