/**
 * The <isoform-viewer> element from the built library (dist/viewer), on the
 * demo page: both viewers render, the host page's slider drives the second
 * through values only, a broken viewer fails alone, lazy viewers wait until
 * they are scrolled to, and all of it under `script-src 'self'`.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { pixelDifference } from './helpers.ts';

// The editor's service worker would answer the made-up pages these tests route themselves.
test.use({ serviceWorkers: 'block' });

type Viewer = HTMLElement & { isLoaded: boolean; setValue(id: string, p: string, v: unknown): boolean; document: unknown; values: Record<string, Record<string, unknown>> };

const loaded = (page: Page, id: string) => page.waitForFunction((id) => (document.getElementById(id) as Viewer | null)?.isLoaded === true, id, { timeout: 60_000 });
const stats = (page: Page) => page.evaluate(async () => {
  const m = await import('/viewer/isoform-viewer.js' as string) as { viewerStats(): Promise<{ pipelines: number; viewers: number }> };
  return m.viewerStats();
});
/** The element's picture (a settled frame). */
async function shot(page: Page, id: string): Promise<Buffer> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return page.locator(`#${id}`).screenshot();
}

async function openDemo(page: Page, csp = false): Promise<string[]> {
  const violations: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error' && /Content Security Policy/i.test(m.text())) violations.push(m.text()); });
  page.on('pageerror', (e) => violations.push(`page error: ${e.message}`));
  if (csp) {
    await page.route('**/viewer-demo.html', async (route) => {
      const response = await route.fetch();
      // An inline script as a witness: the policy must stop it.
      const body = (await response.text()).replace('</body>', '<script>window.inlineScriptRan = true</script></body>');
      await route.fulfill({ response, body, headers: { ...response.headers(), 'content-security-policy': "script-src 'self'" } });
    });
  }
  await page.setViewportSize({ width: 1000, height: 700 });
  await page.goto('/viewer-demo.html');
  await loaded(page, 'first');
  await loaded(page, 'second');
  return violations;
}

test('both viewers render the scene; two viewers of one structure build one pipeline', async ({ page }) => {
  await openDemo(page);
  await expect(page.locator('#first')).toHaveScreenshot('viewer-first.png');
  await expect(page.locator('#second')).toHaveScreenshot('viewer-second.png');
  expect((await stats(page)).pipelines).toBe(1);
  await expect(page.locator('#stats')).toHaveText(/1 pipeline built/);
  // Accessible: an image with the alt text, focusable for keyboard orbiting.
  const canvas = page.locator('#first').locator('canvas');
  await expect(canvas).toHaveAttribute('role', 'img');
  await expect(canvas).toHaveAttribute('aria-label', /Hello SDF dice/);
});

test('the host page slider changes the second viewer through values only; the first is untouched', async ({ page }) => {
  await openDemo(page);
  const firstBefore = await shot(page, 'first');
  const before = await shot(page, 'second');
  const pipelines = (await stats(page)).pipelines;
  await page.locator('#ball').fill('0.55');
  await expect.poll(async () => pixelDifference(before, await shot(page, 'second'))).toBeGreaterThan(0.01);
  expect((await stats(page)).pipelines).toBe(pipelines);
  expect(pixelDifference(firstBefore, await shot(page, 'first'))).toBe(0);
  expect(await page.evaluate(() => (document.getElementById('second') as Viewer).values.n3!.radius)).toBe(0.55);
  // A structural parameter or a bad value is refused with an error event, and nothing changes.
  const refused = await page.evaluate(() => {
    const v = document.getElementById('second') as Viewer;
    const errors: string[] = [];
    v.addEventListener('error', (e) => errors.push(`${(e as unknown as CustomEvent).detail.type}: ${(e as unknown as CustomEvent).detail.message}`));
    return { negative: v.setValue('n3', 'radius', -1), structural: v.setValue('n9', 'kernel', 'cubic'), errors };
  });
  expect(refused.negative).toBe(false);
  expect(refused.structural).toBe(false);
  expect(refused.errors).toEqual([expect.stringMatching(/^value: .*radius/i), expect.stringMatching(/^value: .*kernel/)]);
  expect(await page.evaluate(() => (document.getElementById('second') as Viewer).values.n3!.radius)).toBe(0.55);
});

test('a broken viewer fires error and shows its fallback while the others keep rendering', async ({ page }) => {
  await page.route('**/no-such-scene.json', (route) => route.fulfill({ status: 404, body: 'Not Found' }));
  await page.route('**/a-page.json', (route) => route.fulfill({ status: 200, contentType: 'text/html', body: '<!doctype html><p>Hello</p>' }));
  await openDemo(page);
  const results = await page.evaluate(async () => {
    const make = (setup: (v: Viewer) => void) => new Promise<string>((done) => {
      const v = document.createElement('isoform-viewer') as Viewer;
      v.setAttribute('loading', 'eager');
      v.innerHTML = '<p slot="fallback">No scene here</p>';
      v.addEventListener('error', (e) => done(`${(e as unknown as CustomEvent).detail.type}: ${(e as unknown as CustomEvent).detail.message}`));
      v.addEventListener('load', () => done('loaded'));
      setup(v);
      document.querySelector('main')!.prepend(v);
    });
    return [
      await make((v) => v.setAttribute('src', '/examples/no-such-scene.json')),
      await make((v) => { v.document = { format: 'isoform-scene', version: 2, root: { id: 'n1', kind: 'blob', name: 'x', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [] } }; }),
      await make((v) => { v.innerHTML += '<script type="application/json">{ not json</script>'; }),
      await make((v) => v.setAttribute('src', '/examples/a-page.json')),
    ];
  });
  expect(results[0]).toMatch(/^fetch: could not load \/examples\/no-such-scene\.json: 404/);
  expect(results[1]).toMatch(/^invalid: .*root\.kind: unknown op kind "blob"/);
  expect(results[2]).toMatch(/^parse: the inline scene is not JSON/);
  // A server that answers a wrong path with its HTML page (a single-page app's fallback) is told apart from a bad file.
  expect(results[3]).toBe('fetch: /examples/a-page.json is an HTML page, not a scene file (is the address right?)');
  // Each was put first on the page, so the 404 one is the last of them.
  const broken = page.locator('isoform-viewer:not([id])').last();
  await expect(broken.getByText('No scene here')).toBeVisible();
  await expect(broken.getByRole('alert')).toContainText('could not load');
  await page.screenshot({ path: test.info().outputPath('broken.png') });
  // The demo's viewers still respond.
  const before = await shot(page, 'second');
  await page.locator('#bars').fill('0.1');
  await expect.poll(async () => pixelDifference(before, await shot(page, 'second'))).toBeGreaterThan(0.01);
});

test('a lazy viewer below the fold starts only when scrolled into view', async ({ page }) => {
  await openDemo(page);
  await page.waitForTimeout(1000);
  expect(await page.evaluate(() => (document.getElementById('lazy') as Viewer).isLoaded)).toBe(false);
  await expect(page.locator('#lazy-state')).toHaveText('not yet');
  expect(await page.evaluate(() => (document.getElementById('lazy') as Viewer).document)).toBeNull();
  await page.locator('#lazy').scrollIntoViewIfNeeded();
  await loaded(page, 'lazy');
  await expect(page.locator('#lazy-state')).toHaveText('yes');
});

test("the page works under Content-Security-Policy script-src 'self'", async ({ page }) => {
  const violations = await openDemo(page, true);
  const before = await shot(page, 'second');
  await page.locator('#ball').fill('0.8');
  await expect.poll(async () => pixelDifference(before, await shot(page, 'second'))).toBeGreaterThan(0.01);
  // The policy was in force (the witness did not run), and nothing the viewers do was refused.
  expect(await page.evaluate(() => (window as unknown as { inlineScriptRan?: boolean }).inlineScriptRan)).toBeUndefined();
  expect(violations.filter((v) => !/inline script/i.test(v))).toEqual([]);
  expect(violations.some((v) => /inline script/i.test(v))).toBe(true);
});

test("the editor's Embed action gives a snippet with the scene inline or as a file, and a live preview", async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await page.goto('/');
  await page.waitForFunction(() => '__isoform' in window);
  await page.getByRole('button', { name: 'Embed' }).click();
  const dialog = page.getByRole('dialog', { name: 'Embed' });
  await expect(dialog).toBeVisible();
  const code = dialog.getByLabel('Embed code');
  await expect(code).toHaveValue(/<script type="module" src="http:\/\/localhost:4173\/viewer\/isoform-viewer\.js"><\/script>/);
  const inline = await code.inputValue();
  const json = /<script type="application\/json">(.*)<\/script>/.exec(inline)![1]!;
  const embedded = JSON.parse(json) as { root: { children: { name: string }[] } };
  expect(embedded.root.children.map((c) => c.name)).toEqual(['Ground', 'Blob', 'Ring']);
  // The preview is a viewer of the open scene.
  await page.waitForFunction(() => (document.querySelector('.embed-preview') as Viewer | null)?.isLoaded === true, null, { timeout: 60_000 });
  await dialog.getByLabel(/Scene as a file/).check();
  await expect(code).toHaveValue(/<isoform-viewer src="untitled-scene\.json" alt="Untitled scene"/);
  const download = page.waitForEvent('download');
  await dialog.getByRole('button', { name: 'Download the scene file' }).click();
  expect((await download).suggestedFilename()).toBe('untitled-scene.json');

  // The inline snippet works on a page of its own, served from this origin.
  await page.route('**/embed-test.html', (route) => route.fulfill({ contentType: 'text/html', body: `<!doctype html><body>${inline}</body>` }));
  await page.goto('/embed-test.html');
  await page.waitForFunction(() => (document.querySelector('isoform-viewer') as Viewer | null)?.isLoaded === true, null, { timeout: 60_000 });
});

test('scripting: a new document swaps the scene; orbiting fires camera-change; debug-view is a uniform', async ({ page }) => {
  // Still viewers: no rest pipeline (values inlined) builds in the background to add to the count below.
  await page.addInitScript(() => { (globalThis as { ISOFORM_VIEWER_STILL?: boolean }).ISOFORM_VIEWER_STILL = true; });
  await openDemo(page);
  const r = await page.evaluate(async () => {
    const v = document.getElementById('first') as Viewer & { cameraOrbit: string; debugView: string };
    const events: string[] = [];
    v.addEventListener('camera-change', (e) => events.push((e as unknown as CustomEvent).detail.cameraOrbit));
    const before = v.cameraOrbit;
    v.shadowRoot!.querySelector('canvas')!.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
    const loaded = new Promise((done) => v.addEventListener('load', done, { once: true }));
    v.document = await (await fetch('/examples/twisted-repetition.json')).json();
    await loaded;
    return { before, after: v.cameraOrbit, events, nodes: Object.keys(v.values).length };
  });
  expect(r.events).toHaveLength(1);
  expect(r.events[0]).not.toBe(r.before);
  expect(r.nodes).toBeGreaterThan(2);
  const pipelines = (await stats(page)).pipelines;
  expect(pipelines).toBe(2);
  const shaded = await shot(page, 'first');
  await page.evaluate(() => { (document.getElementById('first') as Viewer & { debugView: string }).debugView = 'normals'; });
  await expect.poll(async () => pixelDifference(shaded, await shot(page, 'first'))).toBeGreaterThan(0.1);
  expect((await stats(page)).pipelines).toBe(pipelines);
  // A scene lit by the studio image fetches it from beside the viewer's script, with no error.
  const image = page.waitForResponse((res) => /\/viewer\/environments\/studio\.png$/.test(res.url()));
  const errors = await page.evaluate(async () => {
    const v = document.getElementById('second') as Viewer;
    const seen: string[] = [];
    v.addEventListener('error', (e) => seen.push((e as unknown as CustomEvent).detail.message));
    const loaded = new Promise((done) => v.addEventListener('load', done, { once: true }));
    v.document = await (await fetch('/examples/materials.json')).json();
    await loaded;
    return seen;
  });
  expect((await image).status()).toBe(200);
  expect(errors).toEqual([]);
});

test('without WebGPU a viewer shows its fallback and the reason, and nothing throws into the page', async ({ page }) => {
  await page.addInitScript(() => { Object.defineProperty(navigator, 'gpu', { value: undefined, configurable: true }); });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/viewer-demo.html');
  const first = page.locator('#first');
  await expect(first.getByText('This browser cannot show the 3D dice')).toBeVisible();
  await expect(first.getByRole('alert')).toContainText('does not expose WebGPU');
  expect(await page.evaluate(() => (document.getElementById('first') as Viewer).isLoaded)).toBe(false);
  expect(errors).toEqual([]);
});

test('docs/viewer.md gives the sizes this build makes, to the kilobyte', () => {
  const table = readFileSync('docs/viewer.md', 'utf8');
  for (const file of ['isoform-viewer.js', 'isoform-viewer.iife.js']) {
    const row = new RegExp(`\\| \`${file.replace(/\./g, '\\.')}\` \\|[^|]*\\| (\\d+) KB, (\\d+) KB gzipped \\|`).exec(table);
    expect(row, file).not.toBeNull();
    const bytes = readFileSync(`dist/viewer/${file}`);
    const kb = bytes.length / 1024, gz = gzipSync(bytes, { level: 9 }).length / 1024;
    expect(Math.abs(Number(row![1]) - kb), `${file}: ${kb.toFixed(1)} KB`).toBeLessThanOrEqual(1);
    expect(Math.abs(Number(row![2]) - gz), `${file}: ${gz.toFixed(1)} KB gzipped`).toBeLessThanOrEqual(1);
  }
});
