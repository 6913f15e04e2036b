import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { idle, openEditor, selectInOutliner } from './helpers.ts';

type Hooks = { doc: { root: { children: { name: string }[] } } };
const names = (page: import('@playwright/test').Page) =>
  page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.map((c) => c.name));

// These tests drive the fallback (download and file input) that browsers without the File System Access API get;
// that API's pickers are native dialogs a test cannot answer.
test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    delete (window as unknown as Record<string, unknown>).showOpenFilePicker;
    delete (window as unknown as Record<string, unknown>).showSaveFilePicker;
  });
  await openEditor(page);
});

test('an edit marks the document unsaved; Save downloads it and clears the mark', async ({ page }) => {
  await expect(page.locator('.brand')).toHaveText('Isoform Untitled scene');
  await selectInOutliner(page, 'Ring');
  await page.getByLabel('Name').fill('Halo');
  await page.getByLabel('Name').press('Enter');
  await expect(page.locator('.brand .file-name.dirty')).toHaveText(' Untitled scene •');
  expect(await page.title()).toBe('• Untitled scene — Isoform');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  const file = await download;
  expect(file.suggestedFilename()).toBe('Untitled scene.isoform.json');
  const saved = JSON.parse(readFileSync(await file.path(), 'utf8'));
  expect(saved.root.children.map((c: { name: string }) => c.name)).toContain('Halo');
  await expect(page.locator('.brand .file-name')).not.toHaveClass(/dirty/);
});

test('Open loads a scene file; a bad file is refused with its JSON path and changes nothing', async ({ page }) => {
  const scene = JSON.parse(readFileSync('public/examples/default.json', 'utf8'));
  scene.root.children[2].name = 'Loaded ring';
  let chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open' }).click();
  await (await chooser).setFiles({ name: 'ring.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene)) });
  await expect(page.locator('.diagnostics')).toContainText('Opened ring.json');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Loaded ring']);
  await expect(page.locator('.brand')).toHaveText('Isoform ring');

  const bad = JSON.parse(JSON.stringify(scene));
  bad.root.children[0].params.height = 'big';
  chooser = page.waitForEvent('filechooser');
  await page.getByRole('button', { name: 'Open' }).click();
  await (await chooser).setFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(bad)) });
  await expect(page.locator('.diagnostics')).toContainText('bad.json was not opened: root.children[0].params.height: must be a finite number, got a string');
  expect(await names(page)).toEqual(['Ground', 'Blob', 'Loaded ring']);
  await idle(page);
});

test('opening the same file again reuses its Scenes entry, which names the file', async ({ page }) => {
  const scene = readFileSync('public/examples/default.json', 'utf8');
  for (let i = 0; i < 2; i++) {
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('button', { name: 'Open' }).click();
    await (await chooser).setFiles({ name: 'ring.json', mimeType: 'application/json', buffer: Buffer.from(scene) });
    await expect(page.locator('.brand')).toHaveText('Isoform ring');
    await page.evaluate(() => (window as unknown as { __isoform: { flushAutosave(): Promise<void> } }).__isoform.flushAutosave());
  }
  await page.getByRole('button', { name: 'Scenes' }).click();
  const mine = page.getByRole('list', { name: 'Your scenes' });
  await expect(mine.getByRole('listitem', { name: 'ring' })).toHaveCount(1);
  await expect(mine.getByRole('listitem', { name: 'ring' })).toContainText('ring.json');
  await idle(page);
});
