/**
 * Export → Mesh…: the dialog makes each format from the starter scene, the
 * files load back with three.js's loaders with the triangles the dialog
 * reports, and Cancel leaves the editor as it was.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import type { BufferGeometry, Mesh } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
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
  if (format === 'stl') return triangles(new STLLoader().parse(buffer));
  if (format === 'obj') return triangles((new OBJLoader().parse(bytes.toString('utf8')).children[0] as Mesh).geometry);
  if (format === 'ply') return triangles(new PLYLoader().parse(buffer));
  let n = 0;
  (await new GLTFLoader().parseAsync(buffer, '')).scene.traverse((o) => { if ((o as Mesh).isMesh) n += triangles((o as Mesh).geometry); });
  return n;
}

test('the mesh dialog makes STL, OBJ, PLY and GLB that load back with every triangle it reports', async ({ page }) => {
  await openEditor(page);
  const dialog = await openDialog(page);
  await dialog.getByLabel('Resolution').fill('24');
  await expect(dialog.locator('.mesh-estimate')).toContainText('cells of');
  for (const format of ['stl', 'obj', 'ply', 'glb']) {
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
  }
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
