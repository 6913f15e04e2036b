/**
 * A curve as a person edits it: Add palette → Curve; drag a point's handle,
 * Alt+click the curve to add a point, Alt+click a point to delete it, and
 * "+ Add point" in the inspector: the picture follows each time and no
 * pipeline is built.
 */
import { expect, test, type Page } from '@playwright/test';
import { addFromPalette, canvasShot, clickVisible, idle, loadEmptyScene, onScreen, openEditor, pipelineBuilds, pixelDifference, type Vec3 } from './helpers.ts';

interface Shown { param: string; label: string; x: number; y: number }
type Child = { name: string; kind: string; transform: { position: Vec3 }; params: { points: Vec3[] } };
const handles = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { app: { handles: { screenPoints(): Shown[] } } } }).__isoform.app.handles.screenPoints());
const curve = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: { root: { children: Child[] } } } }).__isoform.doc.root.children.at(-1)!);
const pointHandles = async (page: Page) => (await handles(page)).filter((h) => h.param === 'points');

test('add a curve, drag a point, Alt+click to add and delete points, add one from the inspector: no rebuild', async ({ page }) => {
  test.setTimeout(150_000);
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
  await loadEmptyScene(page, 'Curves');
  await addFromPalette(page, 'Curve');
  const added = await curve(page);
  expect(added.kind).toBe('curve');
  expect(added.params.points).toHaveLength(4);
  expect((await pointHandles(page)).map((h) => h.label)).toEqual(['Points 1', 'Points 2', 'Points 3', 'Points 4']);
  const builds = await pipelineBuilds(page);
  const first = await canvasShot(page);

  // Drag the second point up by 0.3 (in the plane facing the camera).
  const at = added.transform.position;
  const p2 = added.params.points[1]!;
  const from = (await pointHandles(page))[1]!;
  const world = (d: number): Vec3 => [at[0] + p2[0], at[1] + p2[1] + d, at[2] + p2[2]];
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (const d of [0.1, 0.2, 0.3]) {
    const s = await onScreen(page, world(d));
    await page.mouse.move(s.x, s.y, { steps: 2 });
  }
  await page.mouse.up();
  await idle(page);
  const dragged = (await curve(page)).params.points[1]!;
  expect(Math.abs(dragged[1] - (p2[1] + 0.3))).toBeLessThan(0.03);
  const draggedShot = await canvasShot(page);
  expect(pixelDifference(first, draggedShot)).toBeGreaterThan(0.002);

  // Alt+click the tube half-way along its last segment (from the middle of points 2 and 3, by point 3, to point 4; away from
  // the gizmo at the node's origin): a point there.
  const [, , p3, p4] = added.params.points as [Vec3, Vec3, Vec3, Vec3];
  const half: Vec3 = [0, 1, 2].map((k) => at[k]! + 0.25 * (dragged[k]! + p3[k]!) / 2 + 0.5 * p3[k]! + 0.25 * p4[k]!) as Vec3;
  const middle = await onScreen(page, half);
  const top = await page.evaluate(([x, y]) => document.elementFromPoint(x!, y!)?.tagName, [middle.x, middle.y]);
  expect(top).toBe('CANVAS');
  await page.keyboard.down('Alt');
  await page.mouse.click(middle.x, middle.y);
  await page.keyboard.up('Alt');
  await idle(page);
  await expect.poll(async () => (await curve(page)).params.points.length).toBe(5);
  const inserted = (await curve(page)).params.points[3]!;
  expect(Math.hypot(inserted[0] - (half[0] - at[0]), inserted[1] - (half[1] - at[1]))).toBeLessThan(0.1);
  expect(await pointHandles(page)).toHaveLength(5);

  // Alt+click the new point's handle: deleted again.
  const h3 = (await pointHandles(page))[3]!;
  await page.keyboard.down('Alt');
  await page.mouse.click(h3.x, h3.y);
  await page.keyboard.up('Alt');
  await idle(page);
  await expect.poll(async () => (await curve(page)).params.points.length).toBe(4);

  // The inspector's list: + Add point puts one after the last.
  await clickVisible(page, page.getByRole('button', { name: '+ Add point' }));
  await idle(page);
  expect((await curve(page)).params.points).toHaveLength(5);
  await expect(page.locator('.points-row')).toHaveCount(5);
  expect(pixelDifference(draggedShot, await canvasShot(page))).toBeGreaterThan(0.001);
  expect(await pipelineBuilds(page)).toBe(builds);
  if (process.env.CURVE_SHOTS) await page.screenshot({ path: `${process.env.CURVE_SHOTS}/curve.png` });

  // Each was one undo step.
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await page.keyboard.press('Control+z');
  await idle(page);
  expect((await curve(page)).params.points).toHaveLength(4);
  expect((await curve(page)).params.points[1]).toEqual(dragged);
});
