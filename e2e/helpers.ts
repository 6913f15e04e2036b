/** Shared steps for the editor's end-to-end tests. */
import { expect, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { CURRENT_VERSION } from '../src/scene/types.ts';

export async function openEditor(page: Page): Promise<void> {
  await page.goto('/');
  await page.waitForFunction(() => '__isoform' in window);
  await idle(page);
  // Rest pipelines (values inlined, built in the background while frames come with unchanged values)
  // would compile after every drag here, on the same two cores as the tests: only the test of them
  // (renderer.spec.ts) lets them build.
  await page.evaluate(() => {
    const r = (window as unknown as { __isoform: { app: { renderer: { restDelayMs: number } | null } } }).__isoform.app.renderer;
    if (r) r.restDelayMs = 1e9;
  });
}

/** Opens an empty scene (a union named `name` with no children) through the test hook, as a fresh start for one feature. */
export async function loadEmptyScene(page: Page, name: string): Promise<void> {
  await page.evaluate(([name, version]) => (window as unknown as { __isoform: { load(json: unknown): void } }).__isoform.load({
    format: 'isoform-scene', version,
    root: { id: 'root', kind: 'union', name, transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [] },
  }), [name, CURRENT_VERSION] as const);
  await idle(page);
}

/** Waits until builds have settled and the last frame is on screen. */
export async function idle(page: Page): Promise<void> {
  await page.evaluate(() => (window as unknown as { __isoform: { idle(): Promise<void> } }).__isoform.idle());
}

export async function pipelineBuilds(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __isoform: { pipelineBuilds: number } }).__isoform.pipelineBuilds);
}

/** The raymarched picture, without the overlays drawn over it (as the reference images are taken). */
export async function canvasShot(page: Page): Promise<Buffer> {
  await idle(page);
  return page.locator('canvas.viewport-canvas').screenshot({ style: readFileSync('e2e/screenshot.css', 'utf8') });
}

/** Fraction of pixels that differ by more than `tolerance` (0..255) in any channel. */
export function pixelDifference(a: Buffer, b: Buffer, tolerance = 8): number {
  const pa = PNG.sync.read(a);
  const pb = PNG.sync.read(b);
  expect(pa.width).toBe(pb.width);
  expect(pa.height).toBe(pb.height);
  let differing = 0;
  for (let i = 0; i < pa.data.length; i += 4) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(pa.data[i + c]! - pb.data[i + c]!) > tolerance) {
        differing++;
        break;
      }
    }
  }
  return differing / (pa.width * pa.height);
}

/** Standard deviation of luminance: near zero for a blank or single-colour image. */
export function luminanceSpread(png: Buffer): number {
  const p = PNG.sync.read(png);
  let sum = 0;
  let sq = 0;
  const n = p.width * p.height;
  for (let i = 0; i < p.data.length; i += 4) {
    const y = 0.2126 * p.data[i]! + 0.7152 * p.data[i + 1]! + 0.0722 * p.data[i + 2]!;
    sum += y;
    sq += y * y;
  }
  return Math.sqrt(sq / n - (sum / n) ** 2);
}

export async function selectInOutliner(page: Page, name: string): Promise<void> {
  await page.getByRole('treeitem', { name: new RegExp(`^${name}`) }).locator('> .tree-row').click();
}

export type Vec3 = [number, number, number];

/** Where a world point appears on screen (page coordinates), with the editor's own camera. */
export async function onScreen(page: Page, p: Vec3): Promise<{ x: number; y: number }> {
  return page.evaluate((point) => {
    const app = (window as unknown as { __isoform: { app: { camera: { camera: { matrixWorldInverse: { elements: number[] }; projectionMatrix: { elements: number[] }; updateMatrixWorld(): void } } } } }).__isoform.app;
    const cam = app.camera.camera;
    cam.updateMatrixWorld();
    const mul = (m: number[], v: number[]) => [0, 1, 2, 3].map((r) => m[r]! * v[0]! + m[4 + r]! * v[1]! + m[8 + r]! * v[2]! + m[12 + r]! * v[3]!);
    const clip = mul(cam.projectionMatrix.elements, mul(cam.matrixWorldInverse.elements, [...point, 1]));
    const ndc = [clip[0]! / clip[3]!, clip[1]! / clip[3]!];
    const rect = document.querySelector('canvas.viewport-canvas')!.getBoundingClientRect();
    return { x: rect.left + (ndc[0]! * 0.5 + 0.5) * rect.width, y: rect.top + (0.5 - ndc[1]! * 0.5) * rect.height };
  }, p);
}

/** Asserts the element is visible and on top at its centre, then clicks it, as a person would. */
export async function clickVisible(page: Page, locator: ReturnType<Page['locator']>): Promise<void> {
  await expect(locator).toBeVisible();
  const box = (await locator.boundingBox())!;
  const onTop = await locator.evaluate((el, p) => {
    const top = document.elementFromPoint(p.x, p.y);
    return top === el || el.contains(top);
  }, { x: box.x + box.width / 2, y: box.y + box.height / 2 });
  expect(onTop).toBe(true);
  await locator.click();
}

/**
 * Adds a node as a person does: the toolbar's Add button, the name typed into
 * the add palette, a click on the match (each checked visible and on top).
 */
export async function addFromPalette(page: Page, label: string, query = label): Promise<void> {
  await clickVisible(page, page.getByRole('button', { name: 'Add…', exact: true }));
  const palette = page.getByRole('dialog', { name: 'Add palette' });
  await palette.getByRole('combobox').fill(query);
  await clickVisible(page, palette.getByRole('option', { name: label, exact: true }).first());
  await expect(palette).toBeHidden();
  await idle(page);
}
