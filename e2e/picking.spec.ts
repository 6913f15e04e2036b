import { expect, test, type Page } from '@playwright/test';
import { canvasShot, idle, onScreen, openEditor, pipelineBuilds, pixelDifference, type Vec3 } from './helpers.ts';

interface Hooks {
  app: {
    picks: number;
    store: { selected: readonly string[] };
  };
}

const selected = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.selected);
const selectedRows = (page: Page) => page.locator('[role="treeitem"][aria-selected="true"] > .tree-row .tree-name').allTextContents();

const picks = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.picks);

async function clickScreen(page: Page, x: number, y: number, modifiers: ('Shift')[] = []): Promise<void> {
  const before = await picks(page);
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.click(x, y);
  for (const m of modifiers) await page.keyboard.up(m);
  // The pick reads back from the GPU; wait until it has finished.
  await expect.poll(() => picks(page)).toBe(before + 1);
}

const overGizmo = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { app: { gizmo: { active: boolean } | null } } }).__isoform.app.gizmo?.active ?? false);

/**
 * Clicks the first of `points` that is not under a handle of the selection's
 * gizmo (a press there drags the gizmo instead of picking, as it should).
 */
async function clickAt(page: Page, points: Vec3 | Vec3[], modifiers: ('Shift')[] = []): Promise<void> {
  const list = (Array.isArray(points[0]) ? points : [points]) as Vec3[];
  for (const p of list) {
    const { x, y } = await onScreen(page, p);
    await page.mouse.move(x, y);
    if (await overGizmo(page)) continue;
    await clickScreen(page, x, y, modifiers);
    return;
  }
  throw new Error(`every point of ${JSON.stringify(list)} is under the gizmo`);
}

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('clicking the rendered surface selects the node under the cursor; Shift adds; the sky clears', async ({ page }) => {
  // The default scene: the ball (n4) and the block (n5) blended in "Blob", the ring (n6), the ground (n2).
  const ball: Vec3[] = [[-0.6, 0.85, 0.3], [-0.75, 0.95, 0.05], [-0.5, 0.45, 0.35], [-0.8, 0.6, 0.15]];
  const block: Vec3[] = [[0.75, 0.55, 0.3], [0.8, 0.3, 0.2], [0.55, 0.2, 0.4]];
  const ring: Vec3[] = [[0.45, 0.2, 1.1], [-0.45, 0.2, 1.1], [0, 0.2, 1.55]];
  const ground: Vec3[] = [[1.6, 0, 2.2], [-1.8, 0, 2.0], [2.2, 0, 0.5]];
  const targets: [string, Vec3[], string][] = [['n4', ball, 'Ball'], ['n5', block, 'Block'], ['n6', ring, 'Ring'], ['n2', ground, 'Ground']];
  const builds = await pipelineBuilds(page);
  for (const [id, point, name] of targets) {
    await clickAt(page, point);
    expect(await selected(page), name).toEqual([id]);
    expect(await selectedRows(page)).toEqual([name]);
  }
  await clickAt(page, ring, ['Shift']);
  await clickAt(page, ball, ['Shift']);
  expect(await selected(page)).toEqual(['n2', 'n6', 'n4']);
  expect(await selectedRows(page)).toEqual(['Ground', 'Ball', 'Ring']);
  await clickAt(page, ball, ['Shift']);
  expect(await selected(page)).toEqual(['n2', 'n6']);
  // The sky: look up a little, then click above the scene.
  await page.evaluate(() => (window as unknown as { __isoform: { app: { camera: { setState(s: unknown): void } } } }).__isoform.app.camera.setState({ position: [3.2, 0.6, 4.2], target: [0, 1.6, 0], fov: 45 }));
  await idle(page);
  await clickAt(page, [0, 2.4, 0]);
  expect(await selected(page)).toEqual([]);
  // Picking and selecting never rebuild the shader.
  expect(await pipelineBuilds(page)).toBe(builds);
});

test('in a smooth blend the heavier side wins; the selection is tinted without a rebuild', async ({ page }) => {
  // Just inside the ball, and just inside the block, near where they blend.
  await clickAt(page, [-0.2, 0.95, 0.35]);
  expect(await selected(page)).toEqual(['n4']);
  await page.keyboard.press('Escape');
  await clickAt(page, [0.4, 0.8, 0.3]);
  expect(await selected(page)).toEqual(['n5']);

  await page.keyboard.press('Escape');
  await idle(page);
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  // Selecting the blend tints both of its children.
  await page.getByRole('treeitem', { name: /Blob/ }).locator('> .tree-row').click();
  const tinted = await canvasShot(page);
  expect(pixelDifference(before, tinted)).toBeGreaterThan(0.05);
  expect(await pipelineBuilds(page)).toBe(builds);
  await page.keyboard.press('Escape');
  expect(pixelDifference(before, await canvasShot(page))).toBe(0);
});
