/**
 * Writes the gallery's example scenes (scripts/examples.ts) to
 * public/examples/<id>.json with public/examples/index.json, and renders each
 * one's thumbnail, public/examples/<id>.png, in the built editor on the system
 * Chromium (SwiftShader). Run: npm run docs:examples.
 */
import { spawn } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { chromiumArgs, chromiumPath, assertChromium } from '../e2e/chromium.ts';
import { examples, examplesIndex } from './examples.ts';

const port = 4176;
assertChromium();
const list = examples();
for (const e of list) writeFileSync(`public/examples/${e.id}.json`, `${JSON.stringify(e.doc, null, 2)}\n`);
writeFileSync('public/examples/index.json', `${JSON.stringify(examplesIndex(list), null, 2)}\n`);

// Its own process group, so that stopping it stops vite too.
const server = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort'], { stdio: 'ignore', detached: true });
try {
  await new Promise((r) => setTimeout(r, 1500));
  const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
  // Panels take 500 px across and 100 down: this leaves a 240 x 160 viewport.
  const page = await browser.newPage({ viewport: { width: 740, height: 260 } });
  await page.goto(`http://localhost:${port}/`);
  await page.waitForFunction(() => '__isoform' in window);
  type Hooks = { load(json: unknown): void; idle(): Promise<void> };
  for (const e of list) {
    await page.evaluate((doc) => (window as unknown as { __isoform: Hooks }).__isoform.load(doc), e.doc);
    await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.idle());
    await page.locator('canvas.viewport-canvas').screenshot({ path: `public/examples/${e.id}.png` });
    process.stdout.write(`${e.id} `);
  }
  process.stdout.write('\n');
  await browser.close();
} finally {
  process.kill(-server.pid!, 'SIGTERM');
}
