/**
 * Writes docs/ops.md, docs/scene.schema.json and public/examples/gallery.json, and renders
 * docs/ops/<kind>.png for every op, with the
 * viewer element in the system Chromium (SwiftShader), as isoform render does. Run: npm run docs:ops.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { assertChromium } from '../e2e/chromium.ts';
import { galleryDocument, opsMarkdown, thumbnailDocument } from '../src/cli/opsDoc.ts';
import { allDeclarations } from '../src/ops/index.ts';
import { sceneSchema } from '../src/scene/index.ts';
import { renderScenes } from './renderScenes.ts';

assertChromium();
mkdirSync('docs/ops', { recursive: true });
writeFileSync('docs/ops.md', opsMarkdown());
writeFileSync('docs/scene.schema.json', `${JSON.stringify(sceneSchema(), null, 2)}\n`);
writeFileSync('public/examples/gallery.json', `${JSON.stringify(galleryDocument(), null, 2)}\n`);

// Thumbnails 200 x 160, by `isoform render`'s path.
await renderScenes({ width: 200, height: 160 }, allDeclarations().map((op) => ({
  label: op.kind, doc: thumbnailDocument(op.kind), path: `docs/ops/${op.kind}.png`,
})));
