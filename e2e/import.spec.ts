/**
 * Mesh import as a person does it: a real STL file (public/meshes/gear.stl)
 * dropped on the viewport, the dialog's facts, Import, a sphere subtracted
 * from it, the picture, undo, and a save that loads back with its grid.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { addFromPalette, canvasShot, clickVisible, idle, onScreen, openEditor, pixelDifference, pipelineBuilds, selectInOutliner } from './helpers.ts';
import { CURRENT_VERSION } from '../src/scene/types.ts';

type Node = { id: string; name: string; kind: string; children: Node[]; grid?: { size: number[] } };
const doc = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: { root: Node } } }).__isoform.doc);
const shape = (n: Node): string => `${n.kind}${n.children.length ? `[${n.children.map(shape).join(',')}]` : ''}`;

/** Drops a file on the viewport's canvas, as a drag from the desktop does. */
async function dropFile(page: Page, name: string, bytes: Buffer): Promise<void> {
  const transfer = await page.evaluateHandle(({ name, b64 }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], name));
    return dt;
  }, { name, b64: bytes.toString('base64') });
  await page.dispatchEvent('canvas.viewport-canvas', 'drop', { dataTransfer: transfer });
}

/** The picture with nothing selected (the selection tints what it holds). */
async function plainShot(page: Page): Promise<Buffer> {
  // Out of any field first: there Escape belongs to the field.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  await page.keyboard.press('Escape');
  return canvasShot(page);
}

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => { delete (window as unknown as Record<string, unknown>).showSaveFilePicker; });
});

test('an STL dropped on the viewport is imported; a sphere subtracted from it shows; undo; Save keeps its grid', async ({ page }) => {
  test.setTimeout(120_000);
  await openEditor(page);
  await clickVisible(page, page.getByRole('button', { name: 'Scenes' }));
  await clickVisible(page, page.getByRole('listitem', { name: 'Empty scene' }).getByRole('button').first());
  await idle(page);

  await dropFile(page, 'gear.stl', readFileSync('public/meshes/gear.stl'));
  const dialog = page.getByRole('dialog', { name: 'Import mesh' });
  await expect(dialog).toBeVisible();
  await expect(dialog.getByLabel('What the file holds')).toHaveText(/^584 triangles; closed; box \[-0\.9406, -0\.95, -0\.18\] to \[0\.9406, 0\.95, 0\.18\]$/);
  await expect(dialog.getByLabel('Resolution')).toHaveValue('128');
  await dialog.getByLabel('Resolution').selectOption('64');
  await clickVisible(page, dialog.getByRole('button', { name: 'Import', exact: true }));
  await expect(dialog.getByLabel('Import status')).toHaveText(/^Imported: \d+ × \d+ × \d+ samples of 0\.0\d+ in [\d.]+ s\.$/, { timeout: 60_000 });
  await clickVisible(page, dialog.getByRole('button', { name: 'Close' }));
  await idle(page);
  expect(shape((await doc(page)).root)).toBe('union[mesh]');
  await expect(page.getByRole('treeitem', { name: /^gear/ })).toBeVisible();
  await expect(page.getByLabel('Imported mesh')).toContainText('gear.stl');
  await expect(page.getByLabel('Imported mesh')).toContainText('584, closed');
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('import-gear.png', { timeout: 30_000 });

  // Moving it is a values edit.
  const builds = await pipelineBuilds(page);
  const x = page.getByLabel('Position x', { exact: true });
  await x.fill('0.1');
  await x.press('Enter');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds);
  await x.fill('0');
  await x.press('Enter');

  // A sphere cut from its face, by the node menu's Subtract from… and a click on the gear.
  const before = await plainShot(page);
  await addFromPalette(page, 'Sphere');
  for (const [label, value] of [['Position x', '0'], ['Position y', '0'], ['Position z', '0.25'], ['Radius', '0.45']] as const) {
    const f = page.getByLabel(label, { exact: true });
    await f.fill(value);
    await f.press('Enter');
  }
  const beforeCut = await plainShot(page);
  await page.getByRole('treeitem', { name: /^Sphere/ }).locator('> .tree-row').click({ button: 'right' });
  await clickVisible(page, page.getByRole('menuitem', { name: /^Subtract from/ }));
  const tooth = await onScreen(page, [0, 0.86, 0.18]);
  await page.mouse.click(tooth.x, tooth.y);
  // The click picks on the GPU: under load its answer can come after the next frame.
  await expect.poll(async () => shape((await doc(page)).root), { timeout: 30_000 }).toBe('union[subtraction[mesh,sphere]]');
  await idle(page);
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('import-gear-cut.png', { timeout: 30_000 });
  expect(pixelDifference(before, await plainShot(page))).toBeGreaterThan(0.01);

  // Undo takes the cut back; the picture is the one before it.
  await page.keyboard.press('Control+z');
  await idle(page);
  expect(shape((await doc(page)).root)).toBe('union[mesh,sphere]');
  const afterUndo = await plainShot(page);
  expect(pixelDifference(beforeCut, afterUndo)).toBeLessThan(0.01);
  await page.getByRole('treeitem', { name: /^Sphere/ }).locator('> .tree-row').click();
  await page.keyboard.press('Delete');
  await idle(page);

  // Save: the file holds the grid, and opens as it was.
  await selectInOutliner(page, 'gear');
  const download = page.waitForEvent('download');
  await page.keyboard.press('Control+s');
  const saved = JSON.parse(readFileSync(await (await download).path(), 'utf8'));
  expect(saved.version).toBe(CURRENT_VERSION);
  const grid = saved.root.children[0].grid;
  expect(grid.encoding).toBe('u8-deflate-base64');
  expect(grid.triangles).toBe(584);
  const chooser = page.waitForEvent('filechooser');
  await page.evaluate(() => { delete (window as unknown as Record<string, unknown>).showOpenFilePicker; });
  await page.getByRole('button', { name: 'Open' }).click();
  await (await chooser).setFiles({ name: 'gear-scene.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(saved)) });
  await expect(page.locator('.diagnostics')).toContainText('Opened gear-scene.json');
  await idle(page);
  const reopened = await plainShot(page);
  expect(pixelDifference(before, reopened)).toBeLessThan(0.01);
});

test('a broken mesh file is refused in the dialog with its reason, and the scene is as it was', async ({ page }) => {
  await openEditor(page);
  const shapeBefore = shape((await doc(page)).root);
  const bytes = Buffer.alloc(184);
  bytes.writeUInt32LE(100_000_000, 80);
  await dropFile(page, 'broken.stl', bytes);
  const dialog = page.getByRole('dialog', { name: 'Import mesh' });
  await expect(dialog.getByLabel('Import status')).toHaveText(/^The mesh could not be imported: broken\.stl: its header claims 100,000,000 triangles/);
  await expect(dialog.getByRole('button', { name: 'Import', exact: true })).toBeDisabled();
  expect(shape((await doc(page)).root)).toBe(shapeBefore);
});
