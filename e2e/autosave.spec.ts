import { expect, test } from '@playwright/test';
import { idle, openEditor, selectInOutliner } from './helpers.ts';

type Hooks = { doc: { root: { children: { name: string; children: { name: string; params: Record<string, unknown> }[] }[] } }; flushAutosave(): Promise<void> };
const ballRadius = (page: import('@playwright/test').Page) => page.evaluate(() => {
  const blob = (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.find((c) => c.name === 'Blob')!;
  return blob.children.find((c) => c.name === 'Ball')!.params.radius;
});

/** The ball's radius in the open document's library entry, straight from IndexedDB. */
const storedRadius = (page: import('@playwright/test').Page) => page.evaluate(() => new Promise<unknown>((resolve) => {
  const key = sessionStorage.getItem('isoform:open-document');
  if (!key) return resolve(undefined);
  const open = indexedDB.open('isoform');
  open.onsuccess = () => {
    const get = open.result.transaction('documents').objectStore('documents').get(key);
    get.onsuccess = () => {
      const doc = get.result ? JSON.parse(get.result.json) : null;
      resolve(doc?.root.children.find((c: { name: string }) => c.name === 'Blob')?.children.find((c: { name: string }) => c.name === 'Ball')?.params.radius);
    };
  };
}));

test('an edit survives closing the tab without saving: reopening brings it back', async ({ context }) => {
  const page = await context.newPage();
  await openEditor(page);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.31');
  expect(await ballRadius(page)).toBe(0.31);
  // No save command: the autosave lands in IndexedDB by itself, half a second after the edit.
  await expect.poll(() => storedRadius(page), { timeout: 5000 }).toBe(0.31);
  await page.close({ runBeforeUnload: true });

  const again = await context.newPage();
  await openEditor(again);
  expect(await ballRadius(again)).toBe(0.31);
  await expect(again.getByRole('tree', { name: 'Scene tree' })).toContainText('Ball');
});

test('an unreadable autosave is kept as it is and reported; the editor starts from the default scene', async ({ context }) => {
  const page = await context.newPage();
  await openEditor(page);
  await page.evaluate(() => new Promise<void>((resolve, reject) => {
    const open = indexedDB.open('isoform');
    open.onsuccess = () => {
      const tx = open.result.transaction('documents', 'readwrite');
      tx.objectStore('documents').put({ key: 'doc-broken', name: 'Broken scene', json: '{"format":"isoform-scene","version":99}', savedAt: 0 });
      tx.oncomplete = () => resolve();
      tx.onerror = () => reject(tx.error);
    };
    localStorage.setItem('isoform:open-document', 'doc-broken');
  }));
  await page.close();
  const again = await context.newPage();
  await openEditor(again);
  await expect(again.locator('.diagnostics')).toContainText('The autosaved scene "Broken scene" could not be read');
  await expect(again.locator('.diagnostics')).toContainText('made by a newer Isoform');
  expect(await ballRadius(again)).toBe(0.55);
  // An edit saves into a new entry; the broken one is still there, unchanged.
  await selectInOutliner(again, 'Ball');
  await again.getByLabel('Radius', { exact: true }).fill('0.33');
  await again.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.flushAutosave());
  await again.getByRole('button', { name: 'Scenes' }).click();
  const mine = again.getByRole('list', { name: 'Your scenes' });
  await expect(mine.getByRole('listitem', { name: 'Broken scene' })).toBeVisible();
  await expect(mine.getByRole('listitem', { name: 'Untitled scene' })).toContainText('open');
  await mine.getByRole('listitem', { name: 'Broken scene' }).getByRole('button', { name: 'Open Broken scene' }).click();
  await expect(again.locator('.diagnostics')).toContainText('"Broken scene" cannot be read');
  expect(await ballRadius(again)).toBe(0.33);
  await idle(again);
});

test('a share link opens its scene in a fresh editor, keeping the work it replaces', async ({ context, browser }) => {
  const page = await context.newPage();
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openEditor(page);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.42');
  await page.getByRole('button', { name: 'Share link' }).click();
  await expect(page.locator('.diagnostics')).toContainText(/Link copied \([\d,]+ characters\)/);
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(link).toMatch(/^http:\/\/localhost:4173\/#scene=[A-Za-z0-9_-]+$/);

  // Someone else, with nothing stored: the link opens the scene, and the fragment is dropped from the address.
  const other = await (await browser.newContext()).newPage();
  await other.goto(link);
  await other.waitForFunction(() => '__isoform' in window);
  await idle(other);
  expect(await ballRadius(other)).toBe(0.42);
  expect(new URL(other.url()).hash).toBe('');
  await expect(other.locator('.diagnostics')).toContainText('Opened the scene from the link');

  // In the first person's own browser, the link replaces the open work, which is kept in storage.
  await expect.poll(() => storedRadius(page), { timeout: 5000 }).toBe(0.42);
  const mine = await context.newPage();
  await mine.goto(link);
  await mine.waitForFunction(() => '__isoform' in window);
  await idle(mine);
  await expect(mine.locator('.diagnostics')).toContainText('your previous work is kept in Scenes as "Untitled scene"');
  await mine.getByRole('button', { name: 'Scenes' }).click();
  await expect(mine.getByRole('list', { name: 'Your scenes' }).getByRole('listitem')).toHaveText([/New scene/, /Empty scene/, /Shared scene.*open/, /Untitled scene/]);
  await mine.keyboard.press('Escape');

  // A link cut short changes nothing and says so.
  const cut = await (await browser.newContext()).newPage();
  await cut.goto(link.slice(0, link.length - 40));
  await cut.waitForFunction(() => '__isoform' in window);
  await idle(cut);
  await expect(cut.locator('.diagnostics')).toContainText('damaged');
  expect(await ballRadius(cut)).toBe(0.55);
});

test('a thumbnail is taken when the scene changes, not when only the view does', async ({ page }) => {
  await openEditor(page);
  await idle(page);
  // Count the thumbnails the autosave takes from here on.
  await page.evaluate(async () => {
    const lib = await (window as unknown as { __isoform: { library: Promise<{ thumbnailer: (() => unknown) | null } | null> } }).__isoform.library;
    const take = lib!.thumbnailer!;
    (window as unknown as { thumbs: number }).thumbs = 0;
    lib!.thumbnailer = () => { (window as unknown as { thumbs: number }).thumbs++; return take(); };
  });
  const thumbs = () => page.evaluate(() => (window as unknown as { thumbs: number }).thumbs);
  const flush = () => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.flushAutosave());
  // An edit (past the three seconds a thumbnail waits after another): the entry's thumbnail shows it.
  await page.waitForTimeout(3100);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.33');
  await idle(page);
  await flush();
  const first = await thumbs();
  expect(first).toBe(1);
  // Thumbnails are at most every three seconds: wait that out, then move only the view.
  await page.waitForTimeout(3100);
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  await page.mouse.move(box.x + 20, box.y + 60);
  await page.mouse.down();
  await page.mouse.move(box.x + 90, box.y + 70, { steps: 4 });
  await page.mouse.up();
  await page.waitForTimeout(400);
  await flush();
  expect(await thumbs()).toBe(first);
  // Another edit takes one again.
  await page.getByLabel('Radius', { exact: true }).fill('0.36');
  await idle(page);
  await flush();
  expect(await thumbs()).toBe(first + 1);
});
