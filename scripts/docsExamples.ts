/**
 * Writes the gallery's example scenes (scripts/examples.ts) to
 * public/examples/<id>.json with public/examples/index.json, and renders each
 * one's thumbnail, public/examples/<id>.png, with the viewer element in the
 * system Chromium (SwiftShader), as isoform render does. Run: npm run docs:examples.
 */
import { writeFileSync } from 'node:fs';
import { assertChromium } from '../e2e/chromium.ts';
import { examples, examplesIndex } from './examples.ts';
import { renderScenes } from './renderScenes.ts';

assertChromium();
const list = examples();
for (const e of list) writeFileSync(`public/examples/${e.id}.json`, `${JSON.stringify(e.doc, null, 2)}\n`);
writeFileSync('public/examples/index.json', `${JSON.stringify(examplesIndex(list), null, 2)}\n`);

// Thumbnails 240 x 160, by `isoform render`'s path.
await renderScenes({ width: 240, height: 160 }, list.map((e) => ({ label: e.id, doc: e.doc, path: `public/examples/${e.id}.png` })));
