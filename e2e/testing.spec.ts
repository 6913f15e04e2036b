/**
 * isoform/testing, as a user's snapshot test would use it: a page of theirs
 * with two viewers (one set to auto-rotate) gives the same pictures run after
 * run, and a viewer that cannot render fails the wait with its own message.
 */
import { expect, test, type Page } from '@playwright/test';
import { prepareViewerPage, waitForViewers } from 'isoform/testing';

// The editor's service worker would answer the made-up pages these tests route themselves.
test.use({ serviceWorkers: 'block' });

const page = (body: string) => `<!doctype html><html><head><meta charset="utf-8">
<script type="module" src="/viewer/isoform-viewer.js"></script>
<style>body { margin: 0; background: #fff; } isoform-viewer { display: inline-block; width: 300px; height: 180px; }</style>
</head><body>${body}</body></html>`;

const twoViewers = page(`
<isoform-viewer id="dice" src="/examples/hello-sdf.json" loading="eager" auto-rotate alt="The dice"></isoform-viewer>
<isoform-viewer id="part" src="/examples/mechanical-part.json" loading="eager" camera-orbit="30deg 25deg 5m" alt="The part"></isoform-viewer>`);

async function serve(p: Page, path: string, html: string): Promise<void> {
  await p.route(`**${path}`, (route) => route.fulfill({ contentType: 'text/html', body: html }));
}

test('a page with two viewers gives the same pictures three times over', async ({ page: p }) => {
  test.setTimeout(120_000);
  await serve(p, '/product.html', twoViewers);
  await prepareViewerPage(p);
  const shots: Buffer[][] = [];
  for (let run = 0; run < 3; run++) {
    await p.goto('/product.html');
    await waitForViewers(p);
    // Auto-rotate stays still, and the pixel ratio is 1 whatever the screen.
    expect(await p.evaluate(() => window.devicePixelRatio)).toBe(1);
    await expect(p.locator('#dice')).toHaveScreenshot('testing-dice.png');
    await expect(p.locator('#part')).toHaveScreenshot('testing-part.png');
    shots.push([await p.locator('#dice').screenshot(), await p.locator('#part').screenshot()]);
  }
  for (const run of shots.slice(1)) {
    expect(run[0]!.equals(shots[0]![0]!), 'the dice, byte for byte').toBe(true);
    expect(run[1]!.equals(shots[0]![1]!), 'the part, byte for byte').toBe(true);
  }
});

test('waitForViewers fails with the viewer\'s own message when one cannot render', async ({ page: p }) => {
  await serve(p, '/broken.html', page('<isoform-viewer id="gone" src="/examples/no-such-scene.json" loading="eager"></isoform-viewer>'));
  await prepareViewerPage(p);
  await p.goto('/broken.html');
  await expect(waitForViewers(p)).rejects.toThrow(/#gone: \/examples\/no-such-scene\.json is an HTML page, not a scene file/);
});
