/**
 * Export → Mesh…: the dialog makes each format from the starter scene (its
 * infinite ground left out), the files load back with three.js's loaders (3MF
 * by hand) with the triangles the dialog reports, the estimate is near them,
 * a changed setting disables Download, simplification works, and Cancel
 * leaves the editor as it was.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import type { BufferGeometry, Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { threeMfSoup } from '../tests/helpers/meshFiles.ts';
import { clickVisible, idle, openEditor, pipelineBuilds } from './helpers.ts';

async function openDialog(page: Page) {
  const menu = page.getByLabel('Export', { exact: true });
  await expect(menu).toBeVisible();
  await menu.selectOption('mesh');
  const dialog = page.getByRole('dialog', { name: 'Export mesh' });
  await expect(dialog).toBeVisible();
  return dialog;
}

const triangles = (g: BufferGeometry) => (g.index ? g.index.count : g.getAttribute('position').count) / 3;

async function loadedTriangles(format: string, bytes: Buffer): Promise<number> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  if (format === '3mf') return threeMfSoup(new Uint8Array(buffer)).length / 9;
  if (format === 'stl') return triangles(new STLLoader().parse(buffer));
  if (format === 'obj') return triangles((new OBJLoader().parse(bytes.toString('utf8')).children[0] as Mesh).geometry);
  if (format === 'ply') return triangles(new PLYLoader().parse(buffer));
  let n = 0;
  (await new GLTFLoader().parseAsync(buffer, '')).scene.traverse((o) => { if ((o as Mesh).isMesh) n += triangles((o as Mesh).geometry); });
  return n;
}

test('the mesh dialog makes STL, OBJ, PLY, GLB and 3MF that load back with every triangle it reports; a changed setting takes Download away', async ({ page }) => {
  await openEditor(page);
  const dialog = await openDialog(page);
  // The starter scene's ground is infinite: left out, and said so.
  await expect(dialog.locator('.mesh-infinite')).toHaveText('Left out: Ground (infinite)');
  // The default resolution comes from a coarse pass (about 300,000 triangles); the estimate follows the resolution.
  await expect(dialog.locator('.mesh-estimate')).toContainText(/about [\d,]+ triangles, [\d.]+ MB as STL/);
  await dialog.getByLabel('Resolution').fill('24');
  await expect(dialog.locator('.mesh-estimate')).toContainText('cells of');
  for (const format of ['stl', 'obj', 'ply', 'glb', '3mf']) {
    await dialog.getByLabel('Format').selectOption(format);
    if (format === 'ply') await dialog.getByLabel('Vertex colours').check();
    await clickVisible(page, dialog.getByRole('button', { name: 'Make the mesh' }));
    const status = dialog.locator('.mesh-status');
    await expect(status).toContainText('watertight: yes, manifold: yes', { timeout: 30_000 });
    const reported = Number(/([\d,]+) triangles/.exec((await status.textContent())!)![1]!.replace(/,/g, ''));
    const [download] = await Promise.all([page.waitForEvent('download'), clickVisible(page, dialog.getByRole('button', { name: 'Download' }))]);
    expect(download.suggestedFilename()).toBe(`Untitled scene.${format}`);
    expect(await loadedTriangles(format, readFileSync((await download.path())!)), format).toBe(reported);
    // The worker evaluates the field with its own WebGPU device (SwiftShader here), and sharpens by default.
    await expect(status).toContainText('field by GPU compute');
    await expect(status).toContainText('vertices on edges');
    await expect(status).toContainText('left out Ground (infinite)');
    const estimated = Number(/about ([\d,]+) triangles/.exec((await dialog.locator('.mesh-estimate').textContent())!)![1]!.replace(/,/g, ''));
    expect(estimated / reported, 'the estimate is within a factor of 1.5').toBeGreaterThan(0.67);
    expect(estimated / reported).toBeLessThan(1.5);
  }
  // Another format after a mesh was made: Download would give the old file, so it waits for a new mesh.
  await dialog.getByLabel('Format').selectOption('obj');
  await expect(dialog.getByRole('button', { name: 'Download' })).toBeDisabled();
  await expect(dialog.locator('.mesh-status')).toContainText('The settings changed');
  // Simplified: fewer triangles, within the error asked for, still closed.
  await dialog.getByLabel('Most triangles').fill('1000');
  await clickVisible(page, dialog.getByRole('button', { name: 'Make the mesh' }));
  await expect(dialog.locator('.mesh-status')).toContainText('watertight: yes, manifold: yes', { timeout: 30_000 });
  await expect(dialog.locator('.mesh-status')).toContainText(/simplified from [\d,]+ triangles, within/);
  expect(Number(/([\d,]+) triangles/.exec((await dialog.locator('.mesh-status').textContent())!)![1]!.replace(/,/g, ''))).toBeLessThanOrEqual(1000);
  await dialog.getByLabel('Most triangles').fill('');
  await dialog.getByLabel('Edges').selectOption('smooth');
  await clickVisible(page, dialog.getByRole('button', { name: 'Make the mesh' }));
  await expect(dialog.locator('.mesh-status')).toContainText('watertight: yes, manifold: yes', { timeout: 30_000 });
  await expect(dialog.locator('.mesh-status')).not.toContainText('vertices on edges');
});

test('Cancel stops the mesh and leaves the editor as it was', async ({ page }) => {
  await openEditor(page);
  const before = await page.evaluate(() => JSON.stringify((window as unknown as { __isoform: { doc: unknown } }).__isoform.doc));
  const builds = await pipelineBuilds(page);
  const dialog = await openDialog(page);
  await dialog.getByLabel('Resolution').fill('400');
  await clickVisible(page, dialog.getByRole('button', { name: 'Make the mesh' }));
  await clickVisible(page, dialog.getByRole('button', { name: 'Cancel' }));
  await expect(dialog.locator('.mesh-status')).toContainText('Cancelled');
  await expect(dialog.getByRole('button', { name: 'Download' })).toBeDisabled();
  await page.keyboard.press('Escape');
  await idle(page);
  expect(await page.evaluate(() => JSON.stringify((window as unknown as { __isoform: { doc: unknown } }).__isoform.doc))).toBe(before);
  expect(await pipelineBuilds(page)).toBe(builds);
});
