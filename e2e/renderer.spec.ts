/**
 * The renderer as a person uses it: every debug view and both projections
 * against reference images (switching costs no pipeline build), the Render
 * panel's settings as values, a lost GPU device recovered to the same
 * picture, the old picture kept while a structural edit compiles, and the
 * lower resolution while the camera moves.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { canvasShot, idle, luminanceSpread, onScreen, openEditor, pipelineBuilds, pixelDifference } from './helpers.ts';

const views = [
  ['shaded', 0], ['albedo', 3], ['normals', 1], ['ids', 4], ['steps', 2], ['cost', 9], ['depth', 5], ['ao', 6], ['slice', 7], ['overstep', 8], ['finish', 10], ['thickness', 11],
] as const;
const app = 'window.__isoform.app';
const canvasSize = (page: Page) => page.evaluate(() => {
  const c = document.querySelector('canvas.viewport-canvas') as HTMLCanvasElement;
  return [c.width, c.height];
});

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('every debug view and both projections match their reference images, with no pipeline build', async ({ page }) => {
  const builds = await pipelineBuilds(page);
  const shots = new Map<string, Buffer>();
  for (const [id, value] of views) {
    await page.getByLabel('Debug view').selectOption(String(value));
    if (id === 'slice') {
      // The plane through the ball's centre, facing Z, contours every 0.1.
      await page.getByLabel('Slice plane facing').selectOption('z');
      await page.getByLabel('Slice plane offset').fill('0');
    }
    await idle(page);
    await expect(page.locator('canvas.viewport-canvas'), id).toHaveScreenshot(`view-${id}.png`);
    shots.set(id, await canvasShot(page));
  }
  // Each view shows something of its own.
  const ids = [...shots.keys()];
  for (let i = 0; i < ids.length; i++) {
    for (let j = i + 1; j < ids.length; j++) {
      expect(pixelDifference(shots.get(ids[i]!)!, shots.get(ids[j]!)!), `${ids[i]} vs ${ids[j]}`).toBeGreaterThan(0.02);
    }
  }
  // The step and cost views explain their colours.
  await page.getByLabel('Debug view').selectOption('2');
  await expect(page.locator('.view-legend')).toContainText('Steps');
  await expect(page.locator('.view-legend')).toContainText('128');

  // The grid over the shaded view, and the orthographic projection (O).
  await page.getByLabel('Debug view').selectOption('0');
  await page.keyboard.press('g');
  await idle(page);
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('view-grid.png');
  await page.keyboard.press('g');
  await page.keyboard.press('o');
  await idle(page);
  await expect(page.getByRole('button', { name: 'Projection' })).toHaveText('Ortho');
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('projection-orthographic.png');
  const ortho = await canvasShot(page);
  await page.keyboard.press('o');
  await idle(page);
  expect(pixelDifference(ortho, await canvasShot(page))).toBeGreaterThan(0.05);
  expect(pixelDifference(shots.get('shaded')!, await canvasShot(page))).toBeLessThan(0.005);
  expect(await pipelineBuilds(page)).toBe(builds);
});

test('the Render panel changes shadows, occlusion and exposure as values: no build, one undo step each', async ({ page }) => {
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  await page.getByRole('button', { name: 'Render', exact: true }).click();
  const panel = page.getByRole('region', { name: 'Render settings' });
  await panel.getByLabel('Shadows', { exact: true }).uncheck();
  await idle(page);
  const noShadows = await canvasShot(page);
  expect(pixelDifference(before, noShadows)).toBeGreaterThan(0.01);
  await panel.getByLabel('Occlusion', { exact: true }).uncheck();
  await panel.getByLabel('Exposure', { exact: true }).fill('1.6');
  await panel.getByLabel('Exposure', { exact: true }).press('Enter');
  await idle(page);
  expect(pixelDifference(noShadows, await canvasShot(page))).toBeGreaterThan(0.05);
  expect(await page.evaluate(`${app}.store.doc.render`)).toMatchObject({ shadows: false, ambientOcclusion: false, exposure: 1.6 });
  expect(await pipelineBuilds(page)).toBe(builds);
  // A value out of range is refused with the reason, and the document keeps the last good one.
  await panel.getByLabel('Exposure', { exact: true }).fill('99');
  await expect(panel).toContainText('exposure');
  expect(await page.evaluate(`${app}.store.doc.render.exposure`)).toBe(1.6);
  await panel.getByLabel('Exposure', { exact: true }).fill('1.6');
  // Out of the field (where Ctrl+Z undoes typing), then undo every step.
  await panel.getByLabel('Exposure', { exact: true }).blur();
  for (let i = 0; i < 10 && await page.evaluate(`${app}.store.canUndo`); i++) await page.keyboard.press('Control+z');
  await idle(page);
  expect(pixelDifference(before, await canvasShot(page))).toBeLessThan(0.001);
});

test('a lost GPU device is replaced: the same picture comes back, with a notice, and editing goes on', async ({ page }) => {
  const before = await canvasShot(page);
  await page.evaluate(`${app}.loseDevice()`);
  await expect.poll(() => page.evaluate(`${app}.deviceLosses`)).toBe(1);
  await expect(page.locator('.diagnostics')).toContainText('the view was restored on a new one', { timeout: 30_000 });
  await idle(page);
  expect(pixelDifference(before, await canvasShot(page))).toBeLessThan(0.001);
  // The new device draws edits and picks.
  await page.getByRole('treeitem', { name: /^Ring/ }).locator('> .tree-row').click();
  await page.getByLabel('Ring radius', { exact: true }).fill('0.7');
  await idle(page);
  expect(pixelDifference(before, await canvasShot(page))).toBeGreaterThan(0.005);
});

test('while a structural edit compiles, the old picture stays: never a blank frame', async ({ page }) => {
  await page.getByRole('treeitem', { name: /^Ring/ }).locator('> .tree-row').click();
  const before = await canvasShot(page);
  await page.getByLabel('Kind').selectOption('box');
  // Frames until the new pipeline is in: each is the old picture or the new one, never empty.
  const during: Buffer[] = [];
  const style = readFileSync('e2e/screenshot.css', 'utf8');
  for (let i = 0; i < 4; i++) during.push(await page.locator('canvas.viewport-canvas').screenshot({ style }));
  await idle(page);
  const after = await canvasShot(page);
  expect(pixelDifference(before, after)).toBeGreaterThan(0.005);
  for (const shot of during) {
    expect(luminanceSpread(shot)).toBeGreaterThan(10);
    expect(Math.min(pixelDifference(shot, before), pixelDifference(shot, after))).toBeLessThan(0.02);
  }
  expect(await page.evaluate(`${app}.renderer.stats.lastSwapMs`)).toBeGreaterThan(0);
});

test('the camera moving draws at half resolution, and full resolution comes back when it rests', async ({ page }) => {
  const full = await canvasSize(page);
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  // Orbit from the sky in the top left corner (no node there, no gizmo).
  await page.mouse.move(box.x + 20, box.y + 60);
  await page.mouse.down();
  await page.mouse.move(box.x + 60, box.y + 70, { steps: 4 });
  const half = await canvasSize(page);
  half.forEach((x, i) => expect(Math.abs(x - full[i]! / 2)).toBeLessThanOrEqual(1));
  await page.mouse.up();
  await idle(page);
  expect(await canvasSize(page)).toEqual(full);
});

test('a reference mesh half inside an SDF sphere is cut by it: depth is shared with the raymarch', async ({ page }) => {
  // A red ball of radius 0.5 at the origin, seen from +Z; a box from x = 0 to 1 through it.
  const t = { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 };
  await page.evaluate((t) => (window as unknown as { __isoform: { load(d: unknown): void } }).__isoform.load({
    format: 'isoform-scene', version: 3,
    root: { id: 'n1', kind: 'union', name: 'Scene', transform: t, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [
      { id: 'n2', kind: 'sphere', name: 'Ball', transform: t, material: { color: [0.8, 0.1, 0.1] }, params: { radius: 0.5 }, modifiers: [], children: [] },
    ] },
    camera: { position: [0.3, 0, 3], target: [0.3, 0, 0], fov: 45 },
  }), t);
  await idle(page);
  const obj = [
    'v 0 -0.2 -0.2', 'v 1 -0.2 -0.2', 'v 1 0.2 -0.2', 'v 0 0.2 -0.2', 'v 0 -0.2 0.2', 'v 1 -0.2 0.2', 'v 1 0.2 0.2', 'v 0 0.2 0.2',
    'f 1 2 3 4', 'f 5 6 7 8', 'f 1 2 6 5', 'f 2 3 7 6', 'f 3 4 8 7', 'f 4 1 5 8',
  ].join('\n');
  await page.getByLabel('Reference mesh file').setInputFiles({ name: 'box.obj', mimeType: 'text/plain', buffer: Buffer.from(obj) });
  await expect(page.locator('.diagnostics')).toContainText('Showing box.obj (12 triangles) as a reference');
  await idle(page);
  const colour = async (p: [number, number, number]) => {
    const s = await onScreen(page, p);
    const png = PNG.sync.read(await page.screenshot({ clip: { x: Math.round(s.x), y: Math.round(s.y), width: 1, height: 1 }, style: readFileSync('e2e/screenshot.css', 'utf8') }));
    return [png.data[0]!, png.data[1]!, png.data[2]!];
  };
  // Outside the ball the box is in front: its green. Inside, the ball's surface is nearer: red.
  const outside = await colour([0.8, 0, 0.2]);
  const inside = await colour([0.15, 0, 0.2]);
  expect(outside[1]!).toBeGreaterThan(outside[0]! + 40);
  expect(inside[0]!).toBeGreaterThan(inside[1]! + 40);
  // Ref. mesh ✕ takes the box away: the sky (blue over green) is back there.
  await page.getByRole('button', { name: 'Ref. mesh ✕' }).click();
  await idle(page);
  const gone = await colour([0.8, 0, 0.2]);
  expect(gone[1]!).toBeLessThan(gone[2]! + 10);
});

test('orbiting draws with a rest pipeline (values inlined); a value edit draws with the buffer at once, and the picture agrees', async ({ page }) => {
  const stats = () => page.evaluate(`({ ...${app}.renderer.stats, atRest: ${app}.renderer.atRest })`) as Promise<{ restBuilds: number; restFrames: number; pipelineBuilds: number; atRest: boolean }>;
  await page.evaluate(`${app}.renderer.restDelayMs = 300`);
  const still = await canvasShot(page);
  const before = await stats();
  const box = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  const orbit = async (dx: number) => {
    await page.mouse.move(box.x + 20, box.y + 60);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) {
      await page.mouse.move(box.x + 20 + (dx * i) / 6, box.y + 60, { steps: 2 });
      await page.waitForTimeout(120);
    }
    await page.mouse.up();
  };
  await orbit(40);
  await orbit(-40);
  await expect.poll(async () => (await stats()).atRest, { timeout: 20_000 }).toBe(true);
  await page.evaluate(`${app}.renderer.requestRender()`);
  await idle(page);
  const rested = await stats();
  expect(rested.restBuilds).toBeGreaterThan(before.restBuilds);
  expect(rested.restFrames).toBeGreaterThan(0);
  // A rest pipeline is not a structural build.
  expect(rested.pipelineBuilds).toBe(before.pipelineBuilds);
  // Back where it started, the rest pipeline's picture is the buffer pipeline's.
  expect(pixelDifference(still, await canvasShot(page))).toBeLessThan(0.01);
  // A value edit: the next frame is the buffer pipeline's, with the new value.
  await page.getByRole('treeitem', { name: /^Ring/ }).locator('> .tree-row').click();
  await page.getByLabel('Ring radius', { exact: true }).fill('0.7');
  expect((await stats()).atRest).toBe(false);
  await idle(page);
  expect((await stats()).atRest).toBe(false);
  expect(pixelDifference(still, await canvasShot(page))).toBeGreaterThan(0.005);
  expect((await stats()).pipelineBuilds).toBe(before.pipelineBuilds);
});
