import { expect, test } from '@playwright/test';
import { idle, openEditor, selectInOutliner } from './helpers.ts';

type Hooks = { doc: { root: { children: { name: string; children: { name: string; params: Record<string, unknown> }[] }[] } }; flushAutosave(): Promise<void> };
const ballRadius = (page: import('@playwright/test').Page) => page.evaluate(() => {
  const blob = (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.find((c) => c.name === 'Blob')!;
  return blob.children.find((c) => c.name === 'Ball')!.params.radius;
});

test('an edit survives closing the tab without saving: reopening brings it back', async ({ context }) => {
  const page = await context.newPage();
  await openEditor(page);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Radius', { exact: true }).fill('0.31');
  expect(await ballRadius(page)).toBe(0.31);
  // Closing fires pagehide, which writes the pending autosave at once (no waiting for the debounce).
  await page.close({ runBeforeUnload: true });

  const again = await context.newPage();
  await openEditor(again);
  expect(await ballRadius(again)).toBe(0.31);
  await expect(again.getByRole('tree', { name: 'Scene tree' })).toContainText('Ball');
});

test('an unreadable autosave is kept aside and reported; the editor starts from the default scene', async ({ context }) => {
  const page = await context.newPage();
  await openEditor(page);
  await page.evaluate(() => new Promise<void>((resolve, reject) => {
    const open = indexedDB.open('isoform', 1);
    open.onsuccess = () => {
      const tx = open.result.transaction('documents', 'readwrite');
      tx.objectStore('documents').put({ key: 'current', json: '{"format":"isoform-scene","version":99}', savedAt: 0 });
      tx.oncomplete = () => resolve();
      tx.onerror = () => reject(tx.error);
    };
  }));
  await page.close();
  const again = await context.newPage();
  await openEditor(again);
  await expect(again.locator('.diagnostics')).toContainText('The autosaved scene could not be read (kept aside as "unreadable-1970-01-01T00:00:00.000Z")');
  await expect(again.locator('.diagnostics')).toContainText('made by a newer Isoform');
  expect(await ballRadius(again)).toBe(0.55);
  await idle(again);
});
