import { expect, test, type Page } from '@playwright/test';
import { idle, onScreen, openEditor, pipelineBuilds, selectInOutliner, type Vec3 } from './helpers.ts';

interface Shown { param: string; component: number | null; modifier: number | null; label: string; x: number; y: number }
type Node = { id: string; name: string; params: Record<string, unknown>; modifiers: { kind: string; params: Record<string, unknown> }[]; children: Node[] };

const handles = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { app: { handles: { screenPoints(): Shown[] } } } }).__isoform.app.handles.screenPoints());
const node = (page: Page, name: string) => page.evaluate((name) => {
  const find = (n: Node): Node | null => (n.name === name ? n : n.children.map(find).find(Boolean) ?? null);
  return find((window as unknown as { __isoform: { app: { store: { doc: { root: Node } } } } }).__isoform.app.store.doc.root)!;
}, name);
const cameraState = (page: Page) => page.evaluate(() => JSON.stringify((window as unknown as { __isoform: { app: { camera: { state(): unknown } } } }).__isoform.app.camera.state()));

/** Presses at `from`, moves in steps through world points to `to`, releases. */
async function drag(page: Page, from: { x: number; y: number }, path: Vec3[]): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (const p of path) {
    const s = await onScreen(page, p);
    await page.mouse.move(s.x, s.y, { steps: 2 });
  }
  await page.mouse.up();
}

const along = (c: Vec3, d: Vec3, t: number): Vec3 => {
  const l = Math.hypot(...d);
  return [c[0] + (d[0] / l) * t, c[1] + (d[1] / l) * t, c[2] + (d[2] / l) * t];
};

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('dragging the sphere radius handle sets the radius, without a pipeline build, as one undo step', async ({ page }) => {
  await selectInOutliner(page, 'Ball');
  await idle(page);
  const centre: Vec3 = [-0.45, 0.7, 0];
  const [h] = await handles(page);
  expect(h).toMatchObject({ param: 'radius', label: 'Radius' });
  // The handle sits on the ball's surface (radius 0.55 along (1, 1, -1)), where the document says.
  const expected = await onScreen(page, along(centre, [1, 1, -1], 0.55));
  expect(Math.hypot(h!.x - expected.x, h!.y - expected.y)).toBeLessThan(1.5);

  const builds = await pipelineBuilds(page);
  const view = await cameraState(page);
  await drag(page, h!, [0.6, 0.65, 0.7, 0.75, 0.8].map((t) => along(centre, [1, 1, -1], t)));
  await idle(page);
  const radius = (await node(page, 'Ball')).params.radius as number;
  expect(Math.abs(radius - 0.8)).toBeLessThan(0.02);
  await expect(page.getByLabel('Radius', { exact: true })).toHaveValue(String(radius));
  expect(await pipelineBuilds(page)).toBe(builds);
  // Neither an orbit nor a pick: the camera and the selection are as they were.
  expect(await cameraState(page)).toBe(view);
  await expect(page.getByRole('treeitem', { name: /^Ball/ })).toHaveAttribute('aria-selected', 'true');
  // The handle followed the surface out.
  const [after] = await handles(page);
  const there = await onScreen(page, along(centre, [1, 1, -1], radius));
  expect(Math.hypot(after!.x - there.x, after!.y - there.y)).toBeLessThan(1.5);

  await page.keyboard.press('Control+z');
  expect((await node(page, 'Ball')).params.radius).toBe(0.55);
});

test('a box face handle writes only its own half extent; Esc puts a drag back', async ({ page }) => {
  await selectInOutliner(page, 'Block');
  await idle(page);
  const shown = await handles(page);
  expect(shown.map((s) => s.label)).toEqual(['Half extents X', 'Half extents Y', 'Half extents Z', 'Rounding']);
  // Block: a round box at (0.5, 0.5, 0), turned 30 degrees about Y, half extents 0.4.
  const top = shown[1]!;
  await drag(page, top, [[0.5, 0.95, 0], [0.5, 1.0, 0], [0.5, 1.1, 0]]);
  await idle(page);
  const half = (await node(page, 'Block')).params.halfExtents as number[];
  expect(half[0]).toBe(0.4);
  expect(half[2]).toBe(0.4);
  expect(Math.abs(half[1]! - 0.6)).toBeLessThan(0.02);

  // Esc in the middle of a drag restores the value the drag started from, and leaves the selection alone.
  const side = (await handles(page))[0]!;
  await page.mouse.move(side.x, side.y);
  await page.mouse.down();
  const far = await onScreen(page, [1.4, 0.5, -0.3]);
  await page.mouse.move(far.x, far.y, { steps: 4 });
  expect(((await node(page, 'Block')).params.halfExtents as number[])[0]).not.toBe(0.4);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect(((await node(page, 'Block')).params.halfExtents as number[])[0]).toBe(0.4);
  await expect(page.getByRole('treeitem', { name: /^Block/ })).toHaveAttribute('aria-selected', 'true');
});

test('modifier handles: a twist dial turns the twist amount', async ({ page }) => {
  await selectInOutliner(page, 'Block');
  await page.getByLabel('Add', { exact: true }).selectOption('twist');
  await idle(page);
  const dial = (await handles(page)).find((s) => s.modifier === 0 && s.param === 'amount')!;
  expect(dial.label).toBe('Twist: Twist');
  const builds = await pipelineBuilds(page);
  // The dial turns about the node's Y axis one unit up, radius 0.5: drag it a little way round.
  const centre: Vec3 = [0.5, 1.5, 0];
  const angles = [100, 115, 130, 145, 160];
  const path = angles.map((deg): Vec3 => {
    // Node frame turned 30 degrees about Y: the dial's zero is the node's +X, growing toward its -Z.
    const a = ((deg + 30) * Math.PI) / 180;
    return [centre[0] + 0.5 * Math.cos(a), centre[1], centre[2] - 0.5 * Math.sin(a)];
  });
  await drag(page, dial, path);
  await idle(page);
  const amount = (await node(page, 'Block')).modifiers[0]!.params.amount as number;
  expect(Math.abs(amount - 160)).toBeLessThan(4);
  expect(await pipelineBuilds(page)).toBe(builds);
});
