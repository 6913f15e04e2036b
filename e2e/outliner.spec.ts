import { expect, test, type Page } from '@playwright/test';
import { idle, openEditor } from './helpers.ts';

interface Node { id: string; name: string; children: Node[] }
const tree = async (page: Page) => {
  const root = await page.evaluate(() => (window as unknown as { __isoform: { doc: { root: Node } } }).__isoform.doc.root);
  const show = (n: Node): string => (n.children.length ? `${n.name}(${n.children.map(show).join(' ')})` : n.name);
  return show(root);
};
const row = (page: Page, name: string) => page.locator(`[role="treeitem"] > .tree-row:has(> .tree-name:text-is("${name}"))`);

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('drag and drop reorders and reparents, as one undo step each; a drop into its own subtree is refused', async ({ page }) => {
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block) Ring)');
  // Onto the middle of a combiner: into it, last.
  await row(page, 'Ring').dragTo(row(page, 'Blob'), { targetPosition: { x: 40, y: 12 } });
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block Ring))');
  // Onto the upper edge of a row: before it.
  await row(page, 'Ring').dragTo(row(page, 'Ground'), { targetPosition: { x: 40, y: 2 } });
  expect(await tree(page)).toBe('Scene(Ring Ground Blob(Ball Block))');
  await page.keyboard.press('Control+z');
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block Ring))');

  // Into its own subtree: nothing moves.
  await row(page, 'Blob').dragTo(row(page, 'Ball'), { targetPosition: { x: 40, y: 2 } });
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block Ring))');
  // A primitive holds no children: a drop on one goes beside it (its lower half: after it).
  await row(page, 'Ground').dragTo(row(page, 'Block'), { targetPosition: { x: 40, y: 20 } });
  expect(await tree(page)).toBe('Scene(Blob(Ball Block Ground Ring))');
  await idle(page);
});

test('a 3D node cannot be dropped into a 2D combiner: the drop is marked and refused', async ({ page }) => {
  const json = JSON.parse(JSON.stringify(await page.evaluate(() => fetch('/examples/lathe-and-extrude.json').then((r) => r.json()))));
  await page.evaluate((j) => (window as unknown as { __isoform: { load(j: unknown): void } }).__isoform.load(j), json);
  await idle(page);
  const before = await tree(page);
  expect(before).toContain('Profile(Foot Body Collar Head)');
  // Hover first, to see the mark, then drop.
  await row(page, 'Star').hover();
  await page.mouse.down();
  const target = (await row(page, 'Profile').boundingBox())!;
  await page.mouse.move(target.x + 40, target.y + target.height / 2, { steps: 4 });
  await page.mouse.up();
  expect(await tree(page)).toBe(before);
  await row(page, 'Star').dragTo(row(page, 'Profile'), { targetPosition: { x: 40, y: 12 } });
  expect(await tree(page)).toBe(before);
  // A 2D shape into the same combiner is fine.
  await row(page, 'Head').dragTo(row(page, 'Foot'), { targetPosition: { x: 40, y: 2 } });
  expect(await tree(page)).toContain('Profile(Head Foot Body Collar)');
});

test('rename in place, and keyboard navigation of the tree', async ({ page }) => {
  await row(page, 'Ring').dblclick();
  const input = page.getByLabel('Rename Ring');
  await input.fill('Halo');
  await input.press('Enter');
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block) Halo)');

  await row(page, 'Ground').click();
  await page.getByRole('treeitem', { name: /Ground/ }).focus();
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('[role="treeitem"][aria-selected="true"] > .tree-row .tree-name')).toHaveText('Blob');
  await page.keyboard.press('ArrowLeft');
  await expect(page.getByRole('treeitem', { name: /Blob/ })).toHaveAttribute('aria-expanded', 'false');
  await page.keyboard.press('ArrowDown');
  await expect(page.locator('[role="treeitem"][aria-selected="true"] > .tree-row .tree-name')).toHaveText('Halo');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('[role="treeitem"][aria-selected="true"] > .tree-row .tree-name')).toHaveText('Ball');
  await page.keyboard.press('F2');
  await page.keyboard.press('Escape');
  expect(await tree(page)).toBe('Scene(Ground Blob(Ball Block) Halo)');
});
