import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { idle, onScreen, openEditor, pipelineBuilds, selectInOutliner } from './helpers.ts';

type Node = { id: string; name: string; kind: string; hidden?: boolean; modifiers: { kind: string }[]; children: Node[] };
interface Hooks { app: { store: { doc: { root: Node }; solo: readonly string[]; selected: readonly string[]; canUndo: boolean }; picks: number } }
const hooks = 'window.__isoform.app';

const tree = (page: Page) => page.evaluate(() => {
  const show = (n: Node): string => `${n.name}${n.hidden ? '(hidden)' : ''}${n.children.length ? `[${n.children.map(show).join(',')}]` : ''}`;
  return show((window as unknown as { __isoform: Hooks }).__isoform.app.store.doc.root);
});
const docText = (page: Page) => page.evaluate(() => JSON.stringify((window as unknown as { __isoform: Hooks }).__isoform.app.store.doc));
const row = (page: Page, name: string) => page.getByRole('treeitem', { name: new RegExp(`^${name}`) });

/** The viewport's colour (RGB) at a page point, overlays hidden. */
async function pixelAt(page: Page, at: { x: number; y: number }): Promise<number[]> {
  const png = await page.screenshot({ clip: { x: Math.round(at.x) - 1, y: Math.round(at.y) - 1, width: 3, height: 3 }, style: '.gizmo-canvas, .viewport-bar, .solo-banner { display: none !important; }' });
  const img = PNG.sync.read(png);
  const i = (1 * img.width + 1) * 4;
  return [img.data[i]!, img.data[i + 1]!, img.data[i + 2]!];
}

/** Where the ring's tube is nearest the camera (the starter scene's torus at (0, 0.2, 1.1), radius 0.45). */
const ringFront = (page: Page) => onScreen(page, [0, 0.2 + 0.13, 1.1 + 0.45]);
const orange = (rgb: number[]) => rgb[0]! > 140 && rgb[0]! > rgb[2]! + 60;

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('the eye hides a node from the picture and from picking; H shows it again; both undo', async ({ page }) => {
  const at = await ringFront(page);
  expect(orange(await pixelAt(page, at))).toBe(true);
  const builds = await pipelineBuilds(page);
  await row(page, 'Ring').locator('> .tree-row').hover();
  await page.getByRole('button', { name: 'Hide Ring' }).click();
  await idle(page);
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring(hidden)]');
  // Hiding changes the code: one build, and the ring is gone from the picture.
  expect(await pipelineBuilds(page)).toBe(builds + 1);
  expect(orange(await pixelAt(page, at))).toBe(false);
  await expect(row(page, 'Ring')).toHaveClass(/is-hidden/);
  await expect(row(page, 'Ring')).toHaveAttribute('aria-description', 'hidden');

  // A click where it was picks what is behind it: the ground.
  const before = await page.evaluate(`${hooks}.picks`);
  await page.mouse.click(at.x, at.y);
  await expect.poll(() => page.evaluate(`${hooks}.picks`)).toBe((before as number) + 1);
  expect(await page.evaluate(`${hooks}.store.selected`)).toEqual(['n2']);

  // H on the selected hidden node shows it.
  await selectInOutliner(page, 'Ring');
  await page.keyboard.press('h');
  await idle(page);
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring]');
  expect(orange(await pixelAt(page, at))).toBe(true);
  await page.keyboard.press('Control+z');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring(hidden)]');
  await page.keyboard.press('Control+z');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring]');

  // Alt+H shows every hidden node in one step; H in a text field types.
  await selectInOutliner(page, 'Ball');
  await page.keyboard.press('h');
  await selectInOutliner(page, 'Block');
  await page.keyboard.press('h');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball(hidden),Block(hidden)],Ring]');
  await page.keyboard.press('Alt+h');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring]');
  await page.getByLabel('Name').focus();
  await page.keyboard.press('End');
  await page.keyboard.press('h');
  await expect(page.getByLabel('Name')).toHaveValue('Blockh');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring]');
});

test('Shift+H shows only the selection without changing the document; again shows everything', async ({ page }) => {
  const at = await ringFront(page);
  const text = await docText(page);
  await selectInOutliner(page, 'Ball');
  await page.keyboard.press('Shift+H');
  await idle(page);
  await expect(page.getByRole('status').filter({ hasText: 'Solo: Ball' })).toBeVisible();
  expect(await page.evaluate(`${hooks}.store.solo`)).toEqual(['n4']);
  expect(orange(await pixelAt(page, at))).toBe(false);
  await expect(row(page, 'Ring')).toHaveClass(/out-of-solo/);
  await expect(row(page, 'Ball')).not.toHaveClass(/out-of-solo/);
  // A view, not an edit: the document and its history are as they were.
  expect(await docText(page)).toBe(text);
  expect(await page.evaluate(`${hooks}.store.canUndo`)).toBe(false);

  await page.keyboard.press('Shift+H');
  await idle(page);
  await expect(page.getByRole('status').filter({ hasText: 'Solo' })).toBeHidden();
  expect(orange(await pixelAt(page, at))).toBe(true);
});

test('the node menu wraps a node in a combiner and adds a modifier, each one undo step', async ({ page }) => {
  await row(page, 'Block').locator('> .tree-row').click({ button: 'right' });
  const menu = page.getByRole('menu', { name: 'Node' });
  await expect(menu).toBeVisible();
  await menu.getByRole('menuitem', { name: /Wrap in/ }).click();
  await menu.getByRole('menuitem', { name: /^Smooth subtraction/ }).click();
  await expect(menu).toBeHidden();
  await idle(page);
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Smooth subtraction[Block]],Ring]');
  await expect(page.getByLabel('Kind')).toHaveValue('smoothSubtraction');

  // Keyboard: Shift+F10 on the focused row opens it; arrows and Enter choose.
  await selectInOutliner(page, 'Ring');
  await row(page, 'Ring').focus();
  await page.keyboard.press('Shift+F10');
  await expect(menu).toBeVisible();
  await menu.getByRole('menuitem', { name: /Add modifier/ }).click();
  await menu.getByRole('menuitem', { name: /^Twist/ }).click();
  await idle(page);
  const ring = await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.doc.root.children[2]!);
  expect(ring.modifiers.map((m) => m.kind)).toEqual(['twist']);

  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  expect(await tree(page)).toBe('Scene[Ground,Blob[Ball,Block],Ring]');
  expect((await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.doc.root.children[2]!)).modifiers).toEqual([]);
  // Esc closes the menu without clearing the selection.
  await row(page, 'Ring').locator('> .tree-row').click({ button: 'right' });
  await page.keyboard.press('Escape');
  await expect(menu).toBeHidden();
  expect(await page.evaluate(`${hooks}.store.selected`)).toEqual(['n6']);
});
