/**
 * Materials, the environment and the viewport's light and slice handles, as a
 * person uses them: a ball made polished metal in the inspector, the studio
 * image chosen in the Render panel, the sun dragged round the view, the slice
 * plane tilted by its handle. Every one of them is a value: no pipeline build.
 */
import { expect, test, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { canvasShot, idle, onScreen, openEditor, pipelineBuilds, pixelDifference, selectInOutliner } from './helpers.ts';

const app = 'window.__isoform.app';

/** The canvas pixel under a page point, as RGB 0..255. */
async function pixelAt(page: Page, at: { x: number; y: number }): Promise<[number, number, number]> {
  const png = PNG.sync.read(await canvasShot(page));
  const rect = await page.locator('canvas.viewport-canvas').boundingBox();
  const x = Math.round(at.x - rect!.x), y = Math.round(at.y - rect!.y);
  const o = (y * png.width + x) * 4;
  return [png.data[o]!, png.data[o + 1]!, png.data[o + 2]!];
}

async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, finish = true): Promise<void> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move((from.x + to.x) / 2, (from.y + to.y) / 2, { steps: 3 });
  await page.mouse.move(to.x, to.y, { steps: 3 });
  if (finish) await page.mouse.up();
}

const handlePoint = async (page: Page, id: string) => {
  const pts = await page.evaluate(`${app}.viewHandles.screenPoints()`) as { id: string; x: number; y: number }[];
  const p = pts.find((q) => q.id === id);
  expect(p, `${id} handle on screen`).toBeTruthy();
  return p!;
};

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('a polished metal ball and the studio environment: values, no build; the finish view shows them; undo puts them back', async ({ page }) => {
  const ball = await onScreen(page, [-0.45, 0.7, 0]);
  await selectInOutliner(page, 'Ball');
  await idle(page);
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  for (const [label, value] of [['Roughness', '0.1'], ['Metalness', '1']] as const) {
    await page.getByLabel(label, { exact: true }).fill(value);
    await page.getByLabel(label, { exact: true }).press('Enter');
  }
  await idle(page);
  expect(await page.evaluate(`${app}.store.doc.root.children[1].children[0].material`)).toMatchObject({ roughness: 0.1, metalness: 1 });
  const metal = await canvasShot(page);
  expect(pixelDifference(before, metal)).toBeGreaterThan(0.02);

  // Roughness in red, metalness in green: the ball is green, the block (defaults) half red.
  await page.getByLabel('Debug view').selectOption('10');
  await idle(page);
  const finish = await pixelAt(page, ball);
  expect(finish[1]).toBeGreaterThan(150);
  expect(finish[0]).toBeLessThan(finish[1] * 0.8);
  await page.getByLabel('Debug view').selectOption('0');

  await page.getByRole('button', { name: 'Render', exact: true }).click();
  const panel = page.getByRole('region', { name: 'Render settings' });
  await panel.getByLabel('Environment', { exact: true }).selectOption('studio');
  await page.waitForFunction(`${app}.renderer.hasEnvironment`);
  await page.getByRole('button', { name: 'Render', exact: true }).click();
  await idle(page);
  // The studio's grey walls replace the blue sky behind the scene.
  const corner = await page.locator('canvas.viewport-canvas').boundingBox();
  const sky = await pixelAt(page, { x: corner!.x + 8, y: corner!.y + 8 });
  expect(Math.abs(sky[2] - sky[0])).toBeLessThan(12);
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('environment-studio.png');
  expect(await pipelineBuilds(page)).toBe(builds);

  // Undo the environment, then the two finish edits (one step each): the first picture again.
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  let steps = 0;
  for (; steps < 10 && await page.evaluate(`${app}.store.canUndo`); steps++) await page.keyboard.press('Control+z');
  expect(steps).toBe(3);
  await page.waitForFunction(`!${app}.renderer.hasEnvironment`);
  await idle(page);
  expect(pixelDifference(before, await canvasShot(page))).toBeLessThan(0.001);
});

test('the sun drags the light round the view and the slice plane tilts by its handle; Esc and undo put them back', async ({ page }) => {
  // Wide enough that the Render panel (on the left, where the light seldom is) leaves the sun in view.
  await page.setViewportSize({ width: 1180, height: 520 });
  await idle(page);
  const builds = await pipelineBuilds(page);
  await page.getByRole('button', { name: 'Render', exact: true }).click();
  await idle(page);
  const lit = await canvasShot(page);
  const sun = await handlePoint(page, 'light');
  const start = await page.evaluate(`${app}.store.doc.render.lightDirection`) as number[];
  // Half way, Esc: the light is where it was.
  await drag(page, sun, { x: sun.x - 80, y: sun.y + 30 }, false);
  expect(await page.evaluate(`${app}.store.doc.render.lightDirection`)).not.toEqual(start);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect(await page.evaluate(`${app}.store.doc.render.lightDirection`)).toEqual(start);
  await drag(page, sun, { x: sun.x - 120, y: sun.y + 20 });
  await idle(page);
  const moved = await page.evaluate(`${app}.store.doc.render.lightDirection`) as number[];
  expect(Math.hypot(...moved)).toBeCloseTo(1, 2);
  expect(moved[0]).toBeLessThan(start[0]!);
  expect(pixelDifference(lit, await canvasShot(page))).toBeGreaterThan(0.01);
  // The panel's fields follow, and one undo step takes the whole drag back.
  const panel = page.getByRole('region', { name: 'Render settings' });
  await expect(panel.getByLabel('Light direction x')).toHaveValue(String(moved[0]));
  await page.locator('canvas.viewport-canvas').hover();
  await page.keyboard.press('Control+z');
  expect(await page.evaluate(`${app}.store.doc.render.lightDirection`)).toEqual(start);
  await page.getByRole('button', { name: 'Render', exact: true }).click();

  await page.getByLabel('Debug view').selectOption('7');
  await idle(page);
  const flat = await canvasShot(page);
  const offset = await handlePoint(page, 'slice-offset');
  const tip = await handlePoint(page, 'slice-tilt');
  await drag(page, tip, { x: tip.x + 60, y: tip.y - 30 });
  await idle(page);
  const tilted = await page.evaluate(`${app}.slicePlane`) as { normal: number[]; offset: number };
  expect(tilted.normal.filter((c) => Math.abs(c) > 0.05).length).toBeGreaterThan(1);
  await expect(page.getByLabel('Slice plane facing')).toHaveValue('tilted');
  const tiltedShot = await canvasShot(page);
  expect(pixelDifference(flat, tiltedShot)).toBeGreaterThan(0.05);
  // The dot on the plane slides it along its normal.
  const along = await handlePoint(page, 'slice-offset');
  await drag(page, along, { x: along.x, y: along.y - 40 });
  await idle(page);
  expect((await page.evaluate(`${app}.slicePlane`) as { offset: number }).offset).not.toBeCloseTo(tilted.offset, 2);
  expect(offset).toBeTruthy();
  // Back to an axis from the panel.
  await page.getByLabel('Slice plane facing').selectOption('z');
  expect(await page.evaluate(`${app}.slicePlane.normal`)).toEqual([0, 0, 1]);
  expect(await pipelineBuilds(page)).toBe(builds);
});
