import { expect, test } from '@playwright/test';
import { canvasShot, idle, luminanceSpread, openEditor, pipelineBuilds, pixelDifference, selectInOutliner, addFromPalette } from './helpers.ts';

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('the default scene renders and matches its reference image', async ({ page }) => {
  const shot = await canvasShot(page);
  expect(luminanceSpread(shot)).toBeGreaterThan(10);
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('default-scene.png');
  expect(await pipelineBuilds(page)).toBe(1);
  await expect(page.getByRole('tree', { name: 'Scene tree' })).toContainText('Ball');
});

test('a runtime edit in the inspector changes the picture without a pipeline build', async ({ page }) => {
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  await selectInOutliner(page, 'Ball');
  const radius = page.getByLabel('Radius', { exact: true });
  await radius.fill('0.8');
  const after = await canvasShot(page);
  expect(pixelDifference(before, after)).toBeGreaterThan(0.01);
  expect(await pipelineBuilds(page)).toBe(builds);
  // The slider follows too, on every input event.
  await page.getByLabel('Radius slider').fill('0.3');
  const smaller = await canvasShot(page);
  expect(pixelDifference(after, smaller)).toBeGreaterThan(0.01);
  expect(await pipelineBuilds(page)).toBe(builds);
});

test('a structural edit builds exactly one pipeline', async ({ page }) => {
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Kind').selectOption('box');
  const after = await canvasShot(page);
  expect(await pipelineBuilds(page)).toBe(builds + 1);
  expect(pixelDifference(before, after)).toBeGreaterThan(0.005);
  await expect(page.getByRole('treeitem', { name: /^Ball/ })).toContainText('Box');
});

test('adding and deleting a node', async ({ page }) => {
  const before = await canvasShot(page);
  await selectInOutliner(page, 'Scene');
  await addFromPalette(page, 'Capsule');
  await expect(page.getByRole('treeitem', { name: /^Capsule/ })).toBeVisible();
  await page.getByLabel('Position x').fill('-1.2');
  const added = await canvasShot(page);
  expect(pixelDifference(before, added)).toBeGreaterThan(0.005);
  await page.getByRole('button', { name: 'Delete', exact: true }).click();
  await expect(page.getByRole('treeitem', { name: /^Capsule/ })).toHaveCount(0);
  const deleted = await canvasShot(page);
  expect(pixelDifference(before, deleted)).toBeLessThan(0.002);
});

test('an invalid value is refused with a message and changes nothing', async ({ page }) => {
  await selectInOutliner(page, 'Ball');
  const before = await page.evaluate(() => JSON.stringify((window as any).__isoform.doc)); // eslint-disable-line
  const radius = page.getByLabel('Radius', { exact: true });
  await radius.fill('abc');
  await expect(page.locator('.field.invalid .field-error')).toHaveText('"abc" is not a number (unknown name "abc" at character 1)');
  await radius.fill('-1');
  await expect(page.locator('.field.invalid .field-error')).toHaveText('Radius: -1 is below the minimum 0');
  expect(await page.evaluate(() => JSON.stringify((window as any).__isoform.doc))).toBe(before); // eslint-disable-line
});

test('a shader that fails to compile is reported and the last picture stays', async ({ page }) => {
  await selectInOutliner(page, 'Blob');
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  await page.evaluate(() => (window as any).__isoform.breakNextCompile()); // eslint-disable-line
  await page.getByLabel('Kind').selectOption('union');
  await expect(page.locator('.diagnostics')).toContainText('WGSL compile error');
  await expect(page.locator('.diagnostics')).toContainText('The last good picture is kept');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds);
  expect(pixelDifference(before, await canvasShot(page))).toBeLessThan(0.001);
  // The next edit compiles again.
  await page.getByLabel('Kind').selectOption('smoothIntersection');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds + 1);
  await expect(page.locator('.diagnostics')).not.toContainText('WGSL compile error');
});

test('without WebGPU the viewport says what works', async ({ page }) => {
  await page.addInitScript(() => {
    Object.defineProperty(Navigator.prototype, 'gpu', { get: () => undefined });
  });
  await page.goto('/');
  await expect(page.locator('.viewport-message')).toContainText('does not expose WebGPU');
  await expect(page.locator('.viewport-message')).toContainText('Chrome or Edge 113');
  // The panels still work.
  await selectInOutliner(page, 'Ball');
  await expect(page.getByLabel('Radius', { exact: true })).toHaveValue('0.55');
});

test('orbiting and zooming the camera redraws without a pipeline build', async ({ page }) => {
  const canvas = page.locator('canvas.viewport-canvas');
  const before = await canvasShot(page);
  const builds = await pipelineBuilds(page);
  const box = (await canvas.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 10, { steps: 4 });
  await page.mouse.up();
  const orbited = await canvasShot(page);
  expect(pixelDifference(before, orbited)).toBeGreaterThan(0.02);
  await page.mouse.wheel(0, -300);
  const zoomed = await canvasShot(page);
  expect(pixelDifference(orbited, zoomed)).toBeGreaterThan(0.02);
  expect(await pipelineBuilds(page)).toBe(builds);
});
