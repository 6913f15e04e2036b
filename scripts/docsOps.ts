/**
 * Writes docs/ops.md, docs/scene.schema.json and public/examples/gallery.json, and renders
 * docs/ops/<kind>.png for every op, in the
 * built editor on the system Chromium (SwiftShader). Run: npm run docs:ops.
 */
import { spawn } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { chromiumArgs, chromiumPath, assertChromium } from '../e2e/chromium.ts';
import { galleryDocument, opsMarkdown, thumbnailDocument } from '../src/cli/opsDoc.ts';
import { allDeclarations } from '../src/ops/index.ts';
import { sceneSchema } from '../src/scene/index.ts';

const port = 4175;
assertChromium();
mkdirSync('docs/ops', { recursive: true });
writeFileSync('docs/ops.md', opsMarkdown());
writeFileSync('docs/scene.schema.json', `${JSON.stringify(sceneSchema(), null, 2)}\n`);
writeFileSync('public/examples/gallery.json', `${JSON.stringify(galleryDocument(), null, 2)}\n`);

// Its own process group, so that stopping it stops vite too (npx would leave vite running).
const server = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort'], { stdio: 'ignore', detached: true });
try {
  await new Promise((r) => setTimeout(r, 1500));
  const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
  // Panels take 500 px across and 100 down: this leaves a 200 x 160 viewport.
  const page = await browser.newPage({ viewport: { width: 700, height: 260 } });
  await page.goto(`http://localhost:${port}/`);
  await page.waitForFunction(() => '__isoform' in window);
  type Hooks = { load(json: unknown): void; idle(): Promise<void> };
  for (const op of allDeclarations()) {
    await page.evaluate((doc) => (window as unknown as { __isoform: Hooks }).__isoform.load(doc), thumbnailDocument(op.kind));
    await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.idle());
    await page.locator('canvas.viewport-canvas').screenshot({ path: `docs/ops/${op.kind}.png` });
    process.stdout.write(`${op.kind} `);
  }
  process.stdout.write('\n');
  await browser.close();
} finally {
  process.kill(-server.pid!, 'SIGTERM');
}
