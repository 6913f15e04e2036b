import { expect, test } from '@playwright/test';
import { canvasShot, idle, luminanceSpread, openEditor, pipelineBuilds, pixelDifference, selectInOutliner, addFromPalette } from './helpers.ts';

type Hooks = { load(json: unknown): void; doc: { root: { children: { name: string; modifiers: { kind: string }[] }[] } } };

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('the gallery of every primitive and 2D shape renders and matches its reference image', async ({ page }) => {
  test.setTimeout(120_000);
  // A small canvas: 54 shapes without culling cost SwiftShader seconds per frame.
  await page.setViewportSize({ width: 820, height: 300 });
  await page.evaluate(async () => {
    const json = await (await fetch('/examples/gallery.json')).json();
    (window as unknown as { __isoform: Hooks }).__isoform.load(json);
  });
  const shot = await canvasShot(page);
  expect(luminanceSpread(shot)).toBeGreaterThan(10);
  await expect(page.locator('canvas.viewport-canvas')).toHaveScreenshot('gallery.png', { timeout: 60_000 });
  await expect(page.locator('.diagnostics')).toContainText('No problems');
});

test('modifiers: a 2D shape comes extruded, a misfit modifier is a diagnostic, values do not rebuild', async ({ page }) => {
  await addFromPalette(page, 'Heart');
  await idle(page);
  const added = await page.evaluate(() => (window as unknown as { __isoform: Hooks }).__isoform.doc.root.children.at(-1)!);
  expect(added.name).toBe('Heart');
  expect(added.modifiers.map((m) => m.kind)).toEqual(['extrude']);
  await expect(page.locator('.diagnostics')).toContainText('No problems');

  // Extrude on a 3D torus does not fit: the node gets a diagnostic, the picture stays.
  await selectInOutliner(page, 'Ring');
  const before = await canvasShot(page);
  let builds = await pipelineBuilds(page);
  await page.getByLabel('Add', { exact: true }).selectOption('extrude');
  await idle(page);
  await expect(page.locator('.diagnostics')).toContainText('Ring: Extrude needs a 2D field, but Torus gives a 3D one here; the modifier is skipped');
  await expect(page.locator('.modifier.skipped')).toHaveCount(1);
  expect(pixelDifference(before, await canvasShot(page))).toBeLessThan(0.001);
  await page.getByRole('button', { name: 'Remove Extrude' }).click();
  await idle(page);
  await expect(page.locator('.diagnostics')).toContainText('No problems');

  // Adding Bend rebuilds the shader; its amount is a value: the picture changes without a rebuild.
  builds = await pipelineBuilds(page);
  await page.getByLabel('Add', { exact: true }).selectOption('bend');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds + 1);
  const bent = await canvasShot(page);
  await page.locator('.modifier[data-modifier="bend"]').getByLabel('Bend', { exact: true }).fill('90');
  const more = await canvasShot(page);
  expect(pixelDifference(bent, more)).toBeGreaterThan(0.002);
  expect(await pipelineBuilds(page)).toBe(builds + 1);
});

test('a limited repetition with a zero period is a diagnostic until the period is set', async ({ page }) => {
  await selectInOutliner(page, 'Ball');
  await page.getByLabel('Add', { exact: true }).selectOption('limitedRepeat');
  await idle(page);
  const period = page.locator('.modifier[data-modifier="limitedRepeat"]').getByLabel('Period x');
  await period.fill('0');
  await idle(page);
  await expect(page.locator('.diagnostics')).toContainText('Ball: Repeat (limited): the period along X is 0');
  await period.fill('0.9');
  await idle(page);
  await expect(page.locator('.diagnostics')).toContainText('No problems');
});

test('the Export menu downloads the scene as a Shadertoy shader', async ({ page }) => {
  const download = page.waitForEvent('download');
  await page.getByLabel('Export', { exact: true }).selectOption('shadertoy');
  const file = await download;
  expect(file.suggestedFilename()).toBe('scene.shadertoy.glsl');
  const text = await (await file.createReadStream()).toArray().then((chunks) => Buffer.concat(chunks).toString('utf8'));
  expect(text).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
  expect(text).toContain('const float n4_radius = 0.55;');
  await expect(page.locator('.diagnostics')).toContainText('Exported scene.shadertoy.glsl');
});
