import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { canvasShot, idle, openEditor, pipelineBuilds, pixelDifference, selectInOutliner, addFromPalette } from './helpers.ts';

test('after one visit the editor works with the network off: reload, build, edit, autosave, export, examples', async ({ context, page }) => {
  test.setTimeout(90_000);
  await openEditor(page);
  // The service worker has precached everything once it is active.
  await page.evaluate(async () => { await navigator.serviceWorker.ready; });

  await context.setOffline(true);
  await page.reload();
  await page.waitForFunction(() => '__isoform' in window);
  await idle(page);
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
  await expect(page.getByRole('tree', { name: 'Scene tree' })).toContainText('Ball');

  // Build: add a node (a structural edit: a new pipeline), then edit a value.
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  await selectInOutliner(page, 'Scene');
  await addFromPalette(page, 'Octahedron');
  await page.getByLabel('Position x').fill('-1.4');
  const after = await canvasShot(page);
  expect(await pipelineBuilds(page)).toBeGreaterThan(builds);
  expect(pixelDifference(before, after)).toBeGreaterThan(0.005);

  // Autosave still lands (IndexedDB needs no network), and export still downloads.
  await page.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  const download = page.waitForEvent('download');
  await page.getByLabel('Export', { exact: true }).selectOption('glsl');
  expect((await download).suggestedFilename()).toBe('scene.glsl');

  // And the next offline visit brings the edit back.
  await page.reload();
  await page.waitForFunction(() => '__isoform' in window);
  await idle(page);
  await expect(page.getByRole('tree', { name: 'Scene tree' })).toContainText('Octahedron');

  // The example gallery is precached too: thumbnails show and an example opens.
  await page.getByRole('button', { name: 'Scenes' }).click();
  const gallery = page.getByRole('list', { name: 'Examples' });
  const examples = (JSON.parse(readFileSync('public/examples/index.json', 'utf8')) as { examples: unknown[] }).examples.length;
  await expect(gallery.getByRole('listitem')).toHaveCount(examples);
  await expect.poll(() => gallery.locator('img').evaluateAll((imgs) => imgs.every((i) => (i as HTMLImageElement).naturalWidth > 0))).toBe(true);
  await gallery.getByRole('button', { name: 'Open Mechanical part', exact: true }).click();
  await expect(page.getByRole('tree', { name: 'Scene tree' })).toContainText('Bolt holes');
  // Its studio environment image comes from the precache too.
  await page.waitForFunction('window.__isoform.app.renderer.hasEnvironment');
  await idle(page);
});

test('the web manifest makes it installable', async ({ page }) => {
  const manifest = await (await page.request.get('/manifest.webmanifest')).json();
  expect(manifest).toMatchObject({ name: 'Isoform', display: 'standalone', start_url: '/' });
  expect(manifest.icons.map((i: { sizes: string }) => i.sizes)).toEqual(expect.arrayContaining(['192x192', '512x512']));
});
