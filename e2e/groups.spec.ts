/**
 * Groups and region pruning as a person meets them: duplicating, adding and
 * deleting a shape of a kind its union already has builds no pipeline, and a
 * shape dragged across a pruned union's grid cells looks as a fresh load of
 * the document does.
 */
import { expect, test, type Page } from '@playwright/test';
import { canvasShot, idle, openEditor, pipelineBuilds, pixelDifference, selectInOutliner, addFromPalette } from './helpers.ts';

type Json = Record<string, unknown>;
const node = (name: string, kind: string, position: number[], params: Json, color: number[]): Json => ({
  id: name.replace(/\W/g, ''), kind, name, transform: { position, rotation: [0, 0, 0], scale: 1 }, material: { color }, params, modifiers: [], children: [],
});

/** A ground and `n` pebbles (spheres) in one union: from 12 children on, the union is pruned by region. */
function pebbles(n: number): Json {
  const children = [node('Ground', 'plane', [0, 0, 0], { normal: [0, 1, 0], height: 0 }, [0.35, 0.37, 0.4])];
  for (let i = 0; i < n; i++) {
    const a = (i / n) * Math.PI * 2;
    const r = 0.6 + 0.5 * (i % 3);
    children.push(node(`Pebble ${i + 1}`, 'sphere', [Number((r * Math.cos(a)).toFixed(3)), 0.2, Number((r * Math.sin(a)).toFixed(3))], { radius: 0.2 }, [0.8, 0.3 + 0.02 * i, 0.2]));
  }
  return {
    format: 'isoform-scene', version: 4, root: { ...node('Scene', 'union', [0, 0, 0], {}, [1, 1, 1]), children },
    camera: { position: [2.4, 2.2, 3.2], target: [0, 0.2, 0], fov: 45, projection: 'perspective' },
    render: { maxSteps: 128, maxDistance: 60, hitEpsilon: 0.3, lightDirection: [0.5, 0.8, 0.3], background: [0.62, 0.7, 0.8], shadows: true, shadowSoftness: 8, ambientOcclusion: true, aoStrength: 1, exposure: 1, fog: 0.0008, environment: 'sky', environmentIntensity: 1 },
  };
}

const load = (page: Page, json: unknown) => page.evaluate((j) => (window as unknown as { __isoform: { load(j: unknown): void } }).__isoform.load(j), json);
const current = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: unknown } }).__isoform.doc);
const childNames = (page: Page) => page.evaluate(() => (window as unknown as { __isoform: { doc: { root: { children: { name: string }[] } } } }).__isoform.doc.root.children.map((c) => c.name));

/** The picture a fresh editor draws for the document `page` shows now. */
async function freshShot(page: Page): Promise<Buffer> {
  const json = await current(page);
  const other = await page.context().newPage();
  await openEditor(other);
  await load(other, json);
  const shot = await canvasShot(other);
  await other.close();
  return shot;
}

test.beforeEach(async ({ page }) => {
  page.on('pageerror', (e) => console.log(`page error: ${e.message}`));
  await openEditor(page);
});

test('duplicating, adding and deleting a shape of a kind the union has builds no pipeline; the picture is a fresh load\'s', async ({ page }) => {
  await load(page, pebbles(4));
  await idle(page);
  const builds = await pipelineBuilds(page);
  const before = await canvasShot(page);

  await selectInOutliner(page, 'Pebble 2');
  await page.keyboard.press('Shift+D');
  await expect(page.getByRole('treeitem', { name: /^Pebble 2 copy/ })).toBeVisible();
  // Move the copy with the inspector, as a person would: a values edit.
  const x = page.getByLabel('Position x');
  await x.fill('0.1');
  await x.press('Enter');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds);

  await selectInOutliner(page, 'Scene');
  await addFromPalette(page, 'Sphere');
  await idle(page);
  expect(await childNames(page)).toContain('Sphere');
  expect(await pipelineBuilds(page)).toBe(builds);

  await selectInOutliner(page, 'Pebble 4');
  await page.keyboard.press('Delete');
  await idle(page);
  expect(await childNames(page)).not.toContain('Pebble 4');
  expect(await pipelineBuilds(page)).toBe(builds);

  const after = await canvasShot(page);
  expect(pixelDifference(before, after)).toBeGreaterThan(0.005);
  expect(pixelDifference(after, await freshShot(page))).toBeLessThan(0.001);

  // A kind the union has none of is a new group: one build.
  await addFromPalette(page, 'Torus');
  await idle(page);
  expect(await pipelineBuilds(page)).toBe(builds + 1);
});

test('a pebble dragged across the grid cells of a pruned union looks as a fresh load does, with no build', async ({ page }) => {
  await load(page, pebbles(24));
  await idle(page);
  const builds = await pipelineBuilds(page);
  // A drag: many small moves of one node, coalesced into one undo step, each a values edit.
  await page.evaluate(async () => {
    const h = (window as unknown as { __isoform: { app: { store: { apply(label: string, f: (d: never) => unknown, key: string): unknown; commit(): void } }; edits: { setTransform(d: never, id: string, t: unknown): unknown }; idle(): Promise<void> } }).__isoform;
    for (let i = 0; i <= 12; i++) {
      const t = i / 12;
      h.app.store.apply('Move Pebble 1', (d) => h.edits.setTransform(d, 'Pebble1', { position: [1.1 - 2.6 * t, 0.2 + 0.4 * Math.sin(t * Math.PI), -0.9 + 1.8 * t] }), 'drag');
      await h.idle();
    }
    h.app.store.commit();
  });
  expect(await pipelineBuilds(page)).toBe(builds);
  const dragged = await canvasShot(page);
  // The same picture: a pebble missing from one cell's list would show here.
  expect(pixelDifference(dragged, await freshShot(page))).toBeLessThan(0.001);
});
