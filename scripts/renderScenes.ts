/**
 * Renders scenes to PNG files in the built editor (vite preview) on the
 * system Chromium (SwiftShader), for the docs scripts: each scene is loaded,
 * drawn, and its canvas saved without the overlays drawn over it (the same
 * style the e2e reference images use).
 */
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { chromium } from 'playwright-core';
import { chromiumArgs, chromiumPath, assertChromium } from '../e2e/chromium.ts';

export interface SceneShot {
  readonly label: string;
  readonly doc: unknown;
  readonly path: string;
}

export async function renderScenes(port: number, viewport: { width: number; height: number }, shots: readonly SceneShot[]): Promise<void> {
  assertChromium();
  const style = readFileSync('e2e/screenshot.css', 'utf8');
  // Its own process group, so that stopping it stops vite too (npx would leave vite running).
  const server = spawn('npx', ['vite', 'preview', '--port', String(port), '--strictPort'], { stdio: 'ignore', detached: true });
  try {
    await new Promise((r) => setTimeout(r, 1500));
    const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
    const page = await browser.newPage({ viewport });
    await page.goto(`http://localhost:${port}/`);
    await page.waitForFunction(() => '__isoform' in window);
    type Hooks = { load(json: unknown): void; idle(): Promise<void> };
    for (const shot of shots) {
      await page.evaluate((doc) => (window as unknown as { __isoform: Hooks }).__isoform.load(doc), shot.doc);
      await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.idle());
      await page.locator('canvas.viewport-canvas').screenshot({ path: shot.path, style });
      process.stdout.write(`${shot.label} `);
    }
    process.stdout.write('\n');
    await browser.close();
  } finally {
    process.kill(-server.pid!, 'SIGTERM');
  }
}
