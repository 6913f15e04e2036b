/**
 * Text as a person makes it: Add palette → Text comes extruded in the sans
 * font; typing in the inspector changes the picture with no new pipeline
 * (the glyphs are values); another font and alignment likewise; and the
 * extruded word exports as a 3MF whose triangles load back.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { threeMfSoup } from '../tests/helpers/meshFiles.ts';
import { addFromPalette, canvasShot, clickVisible, idle, loadEmptyScene, openEditor, pipelineBuilds, pixelDifference } from './helpers.ts';

type Hooks = { doc: { root: { children: { name: string; kind: string; params: Record<string, unknown>; modifiers: { kind: string }[] }[] } } };
const lastChild = (page: import('@playwright/test').Page) =>
  page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.at(-1)!);

test('add text from the palette, type in the inspector, see it change without a rebuild, export a 3MF', async ({ page }) => {
  test.setTimeout(180_000);
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
  // A sign on its own: an empty scene (the starter's shapes would be meshed with it), then Add → Text.
  await loadEmptyScene(page, 'Sign');
  await addFromPalette(page, 'Text');
  await idle(page);
  const added = await lastChild(page);
  expect(added.kind).toBe('text');
  expect(added.modifiers.map((m) => m.kind)).toEqual(['extrude']);
  await expect(page.locator('.diagnostics')).toContainText('No problems');
  const first = await canvasShot(page);
  if (process.env.TEXT_SHOTS) await page.screenshot({ path: `${process.env.TEXT_SHOTS}/text-added.png` });

  // Typing: each keystroke is a values edit.
  const builds = await pipelineBuilds(page);
  const field = page.getByRole('textbox', { name: 'Text', exact: true });
  await expect(field).toBeVisible();
  const box = (await field.boundingBox())!;
  const hit = await page.evaluate(([x, y]) => document.elementFromPoint(x!, y!)?.tagName, [box.x + box.width / 2, box.y + box.height / 2]);
  expect(hit).toBe('TEXTAREA');
  await field.click();
  await page.keyboard.press('Control+A');
  await page.keyboard.type('Hi 8');
  await idle(page);
  const typed = await canvasShot(page);
  expect(pixelDifference(first, typed)).toBeGreaterThan(0.002);
  expect((await lastChild(page)).params.text).toBe('Hi 8');
  await page.getByLabel('Font', { exact: true }).selectOption('serif');
  await page.getByLabel('Align', { exact: true }).selectOption('left');
  await idle(page);
  expect(pixelDifference(typed, await canvasShot(page))).toBeGreaterThan(0.002);
  expect(await pipelineBuilds(page)).toBe(builds);
  await expect(page.locator('.field-note', { hasText: '/ 1000' })).toHaveText('4 / 1000');
  if (process.env.TEXT_SHOTS) await page.screenshot({ path: `${process.env.TEXT_SHOTS}/text-typed.png` });

  // Export → Mesh… → 3MF: the word's triangles come back from the file.
  const menu = page.getByLabel('Export', { exact: true });
  await menu.selectOption('mesh');
  const dialog = page.getByRole('dialog', { name: 'Export mesh' });
  await expect(dialog).toBeVisible();
  await dialog.getByLabel('Resolution').fill('40');
  await dialog.getByLabel('Format').selectOption('3mf');
  await clickVisible(page, dialog.getByRole('button', { name: 'Make the mesh' }));
  const status = dialog.locator('.mesh-status');
  await expect(status).toContainText('watertight: yes, manifold: yes', { timeout: 60_000 });
  const reported = Number(/([\d,]+) triangles/.exec((await status.textContent())!)![1]!.replace(/,/g, ''));
  const [download] = await Promise.all([page.waitForEvent('download'), clickVisible(page, dialog.getByRole('button', { name: 'Download' }))]);
  expect(download.suggestedFilename()).toMatch(/\.3mf$/);
  const bytes = readFileSync((await download.path())!);
  expect(threeMfSoup(new Uint8Array(bytes.buffer, bytes.byteOffset, bytes.byteLength)).length / 9).toBe(reported);
});
