/**
 * The mesh export's GPU field (src/mesh/gpuField.ts, bundled as the editor's
 * worker loads it, run in Chromium on SwiftShader) against the JavaScript
 * target: the same distances at 4,096 points on ten examples of every kind, and the same mesh.
 */
import { build } from 'esbuild';
import { describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { compileJs, compileScene, meshAtlasData, type MeshAtlasData } from '../../src/codegen/index.ts';
import { batchOf, extractSurface, importSceneModule, type FieldBatch } from '../../src/mesh/index.ts';
import { validateDocument, visibleScene } from '../../src/scene/index.ts';
import { page } from '../helpers/gpu.ts';

const bundle = (await build({
  entryPoints: ['src/mesh/gpuField.ts'], bundle: true, format: 'iife', globalName: 'isoformGpuField', write: false,
})).outputFiles[0]!.text;

/** A FieldBatch that runs gpuField on the test page's device. */
async function pageField(wgsl: string, atlas: MeshAtlasData): Promise<FieldBatch> {
  const p = await page();
  const grids = atlas.texels ? { size: atlas.size, data: Buffer.from(atlas.texels).toString('base64') } : null;
  await p.evaluate(async ({ bundle, wgsl, grids }) => {
    type Atlas = { key: string; size: readonly number[]; texels: Uint8Array | null };
    const g = globalThis as unknown as { isoformGpuField?: { gpuField: (d: GPUDevice, w: string, a?: Atlas) => Promise<{ field: (p: Float32Array, o: Float32Array, n: number) => Promise<void> }> }; device: GPUDevice; meshField?: unknown };
    g.isoformGpuField ??= new Function(`${bundle}; return isoformGpuField;`)();
    const atlas = grids ? { key: 'test', size: grids.size, texels: Uint8Array.from(atob(grids.data), (c) => c.charCodeAt(0)) } : undefined;
    g.meshField = (await g.isoformGpuField!.gpuField(g.device, wgsl, atlas)).field;
  }, { bundle, wgsl, grids });
  return async (points, out, count) => {
    const d = await p.evaluate(async ({ pts, count }) => {
      const out = new Float32Array(count);
      await (globalThis as unknown as { meshField: (p: Float32Array, o: Float32Array, n: number) => Promise<void> }).meshField(new Float32Array(pts), out, count);
      return Array.from(out);
    }, { pts: Array.from(points.subarray(0, count * 3)), count });
    out.set(d);
  };
}

describe('the GPU field', () => {
  it('gives each example\'s distances as the JavaScript target does, and the same mesh', async () => {
    const worst: string[] = [];
    // A fixed set of every kind of field (the catalogue's gallery, with its lattices and text, an imported mesh, a
    // repetition, components, trigonometry); the thousand shapes and the boulder's thousand-call fold cost SwiftShader
    // most of a minute to compile inlined, for nothing the others do not cover.
    const some = ['default', 'hello-sdf', 'bunny', 'onion', 'organic', 'materials', 'mechanical-part', 'gallery', 'imported-gear', 'parametric-flange'];
    for (const e of examples().filter((x) => some.includes(x.id))) {
      const v = validateDocument(e.doc);
      if (!v.ok) throw new Error(`${e.id} is invalid`);
      const gpu = await pageField(compileScene(v.doc, { values: 'inline' }).wgsl, meshAtlasData(visibleScene(v.doc)));
      const js = batchOf(await importSceneModule(compileJs(v.doc)));
      const random = (() => { let x = 11; return () => ((x = (x * 16807) % 2147483647) / 2147483647); })();
      const points = Float32Array.from({ length: 4096 * 3 }, () => random() * 4 - 2);
      const a = new Float32Array(4096), b = new Float32Array(4096);
      await gpu(points, a, 4096);
      await js(points, b, 4096);
      // Relative above 1, absolute below; where the scene takes sin or cos, the GPU's own approximations.
      let off = 0;
      for (let i = 0; i < 4096; i++) off = Math.max(off, Math.abs(a[i]! - b[i]!) / Math.max(1, Math.abs(b[i]!)));
      worst.push(`${e.id} ${off.toExponential(1)}`);
      expect(off, e.id).toBeLessThan(1e-3);
    }
    console.log(`GPU field vs JavaScript, worst difference per example: ${worst.join(', ')}`);
    // Scenes without sin, cos or atan2 (rotations are inlined as matrices) agree to float rounding; the
    // Mechanical part (repeat around), twisted repetition, lathe, the debug tour and the gallery (its lattices) take the GPU's trigonometry.
    const noTrig = ['default', 'hello-sdf', 'bunny', 'onion', 'organic', 'materials'];
    const exact = worst.filter((w) => noTrig.some((id) => w.startsWith(`${id} `)));
    expect(exact.length).toBe(noTrig.length);
    for (const w of exact) expect(Number(w.split(' ')[1]), w).toBeLessThan(1e-5);

    const hello = examples().find((x) => x.id === 'hello-sdf')!;
    const v = validateDocument(hello.doc);
    if (!v.ok) throw new Error('invalid');
    const bounds = { min: [-1.5, -0.5, -1.5], max: [1.5, 1.5, 1.5] } as const;
    const fromGpu = await extractSurface(await pageField(compileScene(v.doc, { values: 'inline' }).wgsl, meshAtlasData(visibleScene(v.doc))), { bounds, resolution: 32 });
    const fromJs = await extractSurface(batchOf(await importSceneModule(compileJs(v.doc))), { bounds, resolution: 32 });
    expect(fromGpu.mesh.indices.length).toBe(fromJs.mesh.indices.length);
    let apart = 0;
    for (let i = 0; i < fromJs.mesh.positions.length; i++) apart = Math.max(apart, Math.abs(fromGpu.mesh.positions[i]! - fromJs.mesh.positions[i]!));
    expect(apart / fromJs.figures.cellSize).toBeLessThan(1e-3);
  }, 180_000);
});
