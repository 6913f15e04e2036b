import { expect, test, type Page } from '@playwright/test';
import { idle, onScreen, openEditor, pipelineBuilds, selectInOutliner, type Vec3 } from './helpers.ts';

interface Hooks {
  app: {
    gizmo: { controls: { axis: string | null; dragging: boolean } } | null;
    camera: { state(): unknown };
    store: { selected: readonly string[]; doc: { root: { children: { id: string; children: { id: string; transform: { position: Vec3; rotation: Vec3; scale: number } }[] }[] } } };
  };
}

const ball = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.doc.root.children[1]!.children[0]!.transform);
const axis = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.gizmo?.controls.axis ?? null);
const cameraState = (page: Page) => page.evaluate(() => JSON.stringify((window as unknown as { __isoform: Hooks }).__isoform.app.camera.state()));

/** A point on the gizmo's handle for `want` along `dir` from `centre`: hover outwards until the gizmo says so. */
async function findHandle(page: Page, centre: Vec3, dir: Vec3, want: string): Promise<number> {
  for (let t = 0.15; t < 1.5; t += 0.05) {
    const s = await onScreen(page, [centre[0] + dir[0] * t, centre[1] + dir[1] * t, centre[2] + dir[2] * t]);
    await page.mouse.move(s.x, s.y);
    if (await axis(page) === want) return t;
  }
  throw new Error(`no ${want} handle found`);
}

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('dragging the move gizmo along X moves the node that far, as one undo step, without a pipeline build', async ({ page }) => {
  await selectInOutliner(page, 'Ball');
  await idle(page);
  const centre: Vec3 = [-0.45, 0.7, 0];
  const t = await findHandle(page, centre, [1, 0, 0], 'X');
  const builds = await pipelineBuilds(page);
  const view = await cameraState(page);

  await page.mouse.down();
  const shift = 0.6;
  for (let i = 1; i <= 10; i++) {
    const s = await onScreen(page, [centre[0] + t + (shift * i) / 10, centre[1], centre[2]]);
    await page.mouse.move(s.x, s.y);
  }
  await page.mouse.up();
  await idle(page);
  const moved = await ball(page);
  expect(moved.position[0]).toBeCloseTo(centre[0] + shift, 1);
  expect(Math.abs(moved.position[0] - (centre[0] + shift))).toBeLessThan(0.03);
  expect(moved.position[1]).toBe(0.7);
  expect(moved.position[2]).toBe(0);
  expect(await pipelineBuilds(page)).toBe(builds);
  // The drag neither orbited the camera nor picked something else.
  expect(await cameraState(page)).toBe(view);
  expect(await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.app.store.selected)).toEqual(['n4']);
  await expect(page.getByLabel('Position x')).toHaveValue(String(moved.position[0]));
  expect(String(moved.position[0]).length).toBeLessThan(8); // rounded, no float noise

  // One undo step takes the whole drag back.
  await page.keyboard.press('Control+z');
  expect((await ball(page)).position).toEqual(centre);
  await page.keyboard.press('Control+Shift+z');
  expect((await ball(page)).position).toEqual(moved.position);
});

test('the scale gizmo scales uniformly; W/E/R switch modes, but not while typing in a field', async ({ page }) => {
  await selectInOutliner(page, 'Ball');
  const pressed = (name: string) => page.getByRole('toolbar', { name: 'Transform gizmo' }).getByRole('button', { name, exact: true });
  await page.keyboard.press('r');
  await expect(pressed('Scale')).toHaveAttribute('aria-pressed', 'true');
  await page.getByLabel('Name').focus();
  await page.keyboard.press('End');
  await page.keyboard.press('w');
  await expect(pressed('Scale')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByLabel('Name')).toHaveValue('Ballw');
  await page.getByLabel('Name').fill('Ball');
  await page.getByLabel('Name').press('Enter');
  await page.getByLabel('Name').blur();

  const centre: Vec3 = [-0.45, 0.7, 0];
  const t = await findHandle(page, centre, [0, 1, 0], 'Y');
  const builds = await pipelineBuilds(page);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) {
    const s = await onScreen(page, [centre[0], centre[1] + t + (0.4 * i) / 8, centre[2]]);
    await page.mouse.move(s.x, s.y);
  }
  await page.mouse.up();
  await idle(page);
  const scaled = await ball(page);
  expect(scaled.scale).toBeGreaterThan(1.2);
  expect(scaled.position).toEqual(centre);
  expect(await pipelineBuilds(page)).toBe(builds);

  await page.keyboard.press('e');
  await expect(pressed('Rotate')).toHaveAttribute('aria-pressed', 'true');
  await page.keyboard.press('w');
  await expect(pressed('Move')).toHaveAttribute('aria-pressed', 'true');
});
