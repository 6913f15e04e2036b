import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { idle, openEditor, selectInOutliner } from './helpers.ts';

type Hooks = {
  doc: { root: { children: { name: string; children: { name: string; params: Record<string, unknown> }[] }[] } };
  flushAutosave(): Promise<void>;
};
const hooks = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.flushAutosave());
const ballRadius = (page: Page) => page.evaluate(() => {
  const blob = (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.find((c) => c.name === 'Blob');
  return blob?.children.find((c) => c.name === 'Ball')?.params.radius;
});
const index = JSON.parse(readFileSync('public/examples/index.json', 'utf8')) as { examples: { id: string; title: string }[] };
const yours = (page: Page) => page.getByRole('list', { name: 'Your scenes' });

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
});

/**
 * Examples opened from the gallery here, each against its reference image: one of each family (CSG,
 * a pruned smooth union of a thousand brushes, an imported mesh, a code node; every primitive is
 * catalogue.spec.ts's). Every example's picture is checked headless too: tests/cli/render.test.ts and
 * tests/renderer/rest.test.ts.
 */
const OPENED = ['hello-sdf', 'clay-boulder', 'imported-gear', 'gyroid-lamp'];

test('examples open from the Scenes gallery, as new scenes, and match their reference images; every thumbnail loads', async ({ page }) => {
  test.setTimeout(120_000);
  // A small canvas (320 x 200): the primitives gallery costs SwiftShader seconds per frame.
  await page.setViewportSize({ width: 820, height: 300 });
  await openEditor(page);
  expect(index.examples.filter((e: { id: string }) => OPENED.includes(e.id))).toHaveLength(OPENED.length);
  for (const ex of index.examples.filter((e: { id: string }) => OPENED.includes(e.id))) {
    await page.getByRole('button', { name: 'Scenes' }).click();
    const gallery = page.getByRole('list', { name: 'Examples' });
    await expect(gallery.getByRole('listitem')).toHaveCount(index.examples.length);
    await gallery.getByRole('button', { name: `Open ${ex.title}`, exact: true }).click();
    await expect(page.locator('.diagnostics')).toContainText(`Opened the example "${ex.title}" as a new scene`);
    await expect(page.locator('.brand')).toHaveText(`Isoform ${ex.title}`);
    await idle(page);
    await expect(page.locator('canvas.viewport-canvas'), ex.id).toHaveScreenshot(`example-${ex.id}.png`, { timeout: 30_000 });
  }
  // Every thumbnail in the gallery loaded.
  await page.getByRole('button', { name: 'Scenes' }).click();
  const widths = await page.getByRole('list', { name: 'Examples' }).locator('img').evaluateAll((imgs) => imgs.map((i) => (i as HTMLImageElement).naturalWidth));
  expect(widths).toHaveLength(index.examples.length);
  for (const w of widths) expect(w).toBeGreaterThan(0);
});

test('several scenes are kept: each has its own entry and thumbnail; switch, rename, delete, reload, new', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.31');
  await hooks(page);

  await page.getByRole('button', { name: 'Scenes' }).click();
  const first = yours(page).getByRole('listitem', { name: 'Untitled scene' });
  await expect(first).toContainText('open');
  await expect(first.locator('img')).toHaveAttribute('src', /^data:image\/jpeg;base64,/);

  // An example becomes a second scene; the first keeps its edit.
  await page.getByRole('list', { name: 'Examples' }).getByRole('button', { name: 'Open Hello SDF', exact: true }).click();
  await idle(page);
  await page.getByRole('button', { name: 'Scenes' }).click();
  await expect(yours(page).getByRole('listitem')).toHaveText([/New scene/, /Empty scene/, /Hello SDF.*open/, /Untitled scene/]);
  await expect(yours(page).getByRole('listitem', { name: 'Hello SDF' }).locator('img')).toHaveAttribute('src', /^data:image\/jpeg/);
  await yours(page).getByRole('button', { name: 'Open Untitled scene' }).click();
  await expect(page.locator('.brand')).toHaveText('Isoform Untitled scene');
  expect(await ballRadius(page)).toBe(0.31);

  // Rename the open scene: the toolbar follows, and so does a reload.
  await page.getByRole('button', { name: 'Scenes' }).click();
  await yours(page).getByRole('button', { name: 'Rename Untitled scene' }).click();
  await yours(page).getByLabel('New name for Untitled scene').fill('My blob');
  await yours(page).getByLabel('New name for Untitled scene').press('Enter');
  await expect(yours(page).getByRole('listitem', { name: 'My blob' })).toContainText('open');
  await page.keyboard.press('Escape');
  await expect(page.locator('.brand')).toHaveText('Isoform My blob');
  await hooks(page);
  await page.reload();
  await page.waitForFunction(() => '__isoform' in window);
  await idle(page);
  await expect(page.locator('.brand')).toHaveText('Isoform My blob');
  expect(await ballRadius(page)).toBe(0.31);

  // Delete asks first; a refusal keeps it.
  await page.getByRole('button', { name: 'Scenes' }).click();
  page.once('dialog', (d) => void d.dismiss());
  await yours(page).getByRole('button', { name: 'Delete Hello SDF' }).click();
  await expect(yours(page).getByRole('listitem', { name: 'Hello SDF' })).toBeVisible();
  page.once('dialog', (d) => void d.accept());
  await yours(page).getByRole('button', { name: 'Delete Hello SDF' }).click();
  await expect(yours(page).getByRole('listitem')).toHaveText([/New scene/, /Empty scene/, /My blob/]);

  // A new scene is the starter scene, in an entry of its own once it changes.
  await yours(page).getByRole('button', { name: 'Open New scene' }).click();
  await expect(page.locator('.brand')).toHaveText('Isoform Untitled scene');
  expect(await ballRadius(page)).toBe(0.55);
  await page.getByRole('button', { name: 'Scenes' }).click();
  await expect(yours(page).getByRole('listitem')).toHaveText([/New scene/, /Empty scene/, /Untitled scene.*open/, /My blob/]);
  await page.keyboard.press('Escape');
  await idle(page);
});

test('a version-1 database is upgraded: its autosaved document opens and joins the scene list', async ({ page }) => {
  // A page of the same origin that is not the editor, to leave a database the way version 1 did.
  await page.route('/blank', (r) => r.fulfill({ contentType: 'text/html', body: '<!doctype html><title>blank</title>' }));
  await page.goto('/blank');
  const old = JSON.parse(readFileSync('public/examples/default.json', 'utf8'));
  old.root.children[1].children[0].params.radius = 0.44;
  await page.evaluate((json) => new Promise<void>((resolve, reject) => {
    const open = indexedDB.open('isoform', 1);
    open.onupgradeneeded = () => open.result.createObjectStore('documents', { keyPath: 'key' });
    open.onsuccess = () => {
      const tx = open.result.transaction('documents', 'readwrite');
      tx.objectStore('documents').put({ key: 'current', json, savedAt: Date.now() });
      tx.oncomplete = () => { open.result.close(); resolve(); };
      tx.onerror = () => reject(tx.error);
    };
  }), JSON.stringify(old));
  await openEditor(page);
  expect(await ballRadius(page)).toBe(0.44);
  await expect(page.locator('.brand')).toHaveText('Isoform Autosaved scene');
  await page.getByRole('button', { name: 'Scenes' }).click();
  await expect(yours(page).getByRole('listitem')).toHaveText([/New scene/, /Empty scene/, /Autosaved scene.*open/]);
});
