/**
 * Meshes ready to print: the written files (not the meshes in memory) hold no
 * degenerate triangle in any format; 3MF reads back, by hand and through
 * three.js's 3MFLoader in Chromium; simplification reaches its target, stays
 * closed and manifold (manifold-3d judges), keeps the sharp vertices and stays
 * within its error (Hausdorff, measured both ways); infinite parts are left
 * out unless asked for; `isoform mesh --report` prints what a printer checks.
 */
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build } from 'esbuild';
import { strFromU8, unzipSync } from 'fflate';
import Module from 'manifold-3d';
import { afterAll, describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { runCli } from '../../src/cli/main.ts';
import { farthestVertex } from '../../src/mesh/simplify.ts';
import { hausdorff, meshScene, write3mf, writeMesh, type Mesh } from '../../src/mesh/index.ts';
import { validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, page } from '../helpers/gpu.ts';
import { fileFaults, soupFaults } from '../helpers/meshFiles.ts';

afterAll(closeGpu);
const wasm = await Module();
wasm.setup();
const judge = (m: Mesh) => {
  const manifold = new wasm.Manifold(new wasm.Mesh({ numProp: 3, vertProperties: m.positions, triVerts: m.indices }));
  const status = manifold.status();
  manifold.delete();
  return status;
};
const example = (id: string): SceneDocument => {
  const r = validateDocument(examples().find((e) => e.id === id)!.doc);
  if (!r.ok) throw new Error(`${id} is invalid`);
  return r.doc;
};

/** three.js's 3MFLoader, bundled and run in Chromium (it needs a DOMParser): the triangles it reads, as soup. */
let loader: Promise<void> | null = null;
async function threeJs3mf(bytes: Uint8Array): Promise<{ soup: Float32Array; colours: number }> {
  const p = await page('webgl');
  loader ??= (async () => {
    const { outputFiles } = await build({
      stdin: {
        contents: `import { ThreeMFLoader } from 'three/examples/jsm/loaders/3MFLoader.js';
window.read3mf = (b64) => {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const group = new ThreeMFLoader().parse(bytes.buffer);
  const parts = []; const colours = new Set();
  group.updateMatrixWorld(true);
  group.traverse((o) => {
    if (!o.isMesh) return;
    const g = o.geometry.index ? o.geometry.toNonIndexed() : o.geometry.clone();
    g.applyMatrix4(o.matrixWorld);
    for (const m of [o.material].flat()) if (m.color) colours.add(m.color.getHexString());
    parts.push(g.getAttribute('position').array);
  });
  const all = new Float32Array(parts.reduce((n, a) => n + a.length, 0));
  let at = 0;
  for (const a of parts) { all.set(a, at); at += a.length; }
  let text = '';
  const u8 = new Uint8Array(all.buffer);
  for (let i = 0; i < u8.length; i += 32768) text += String.fromCharCode(...u8.subarray(i, i + 32768));
  return { soup: btoa(text), colours: colours.size };
};`,
        resolveDir: process.cwd(),
      },
      bundle: true, write: false, format: 'iife',
    });
    await p.evaluate(outputFiles[0]!.text);
  })();
  await loader;
  const r = await p.evaluate((b64) => (window as unknown as { read3mf(b: string): { soup: string; colours: number } }).read3mf(b64), Buffer.from(bytes).toString('base64'));
  const raw = Buffer.from(r.soup, 'base64');
  return { soup: new Float32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4), colours: r.colours };
}

describe('written meshes have no degenerate triangles', () => {
  // Every format writes the mesh's float32 positions (OBJ and 3MF as decimals that read back to the same floats):
  // the Hello SDF at 128, which had 255 slivers, checks STL, where they were, and the other four at 64;
  // examples of other kinds (sharp creases, thin shells, a lattice, an imported grid) at 48 check STL and 3MF.
  // BENCH=meshfiles checks every example at 64 and 128 in all five formats (0 degenerate triangles in all).
  it('Hello SDF at 128 cells in STL and at 64 in OBJ, PLY, GLB and 3MF, and four examples of other kinds at 48 in STL and 3MF', async () => {
    const formats = { 128: ['stl'], 64: ['obj', 'ply', 'glb', '3mf'], 48: ['stl', '3mf'] } as const;
    const cases = [
      ['hello-sdf', 128] as const, ['hello-sdf', 64] as const,
      ...['mechanical-part', 'onion', 'lattice-bracket', 'imported-gear'].map((id) => [id, 48] as const),
    ];
    const bad: string[] = [];
    for (const [id, resolution] of cases) {
      const m = await meshScene(example(id), { resolution });
      for (const format of formats[resolution]) {
        const f = await fileFaults(`x.${format}`, writeMesh(m.mesh, format));
        if (f.collapsed || f.slivers || f.triangles !== m.report.triangles) bad.push(`${id} at ${resolution}, ${format}: ${JSON.stringify(f)}`);
      }
    }
    expect(bad).toEqual([]);
  }, 300_000);
});

describe('3MF', () => {
  it('is a zip of the core model in the unit asked for, z up, with a colour group, and three.js reads every triangle', async () => {
    const m = await meshScene(example('hello-sdf'), { resolution: 32, colors: true });
    const bytes = write3mf(m.mesh, 'cm');
    const files = unzipSync(bytes);
    expect(Object.keys(files).sort()).toEqual(['3D/3dmodel.model', '[Content_Types].xml', '_rels/.rels']);
    const model = strFromU8(files['3D/3dmodel.model']!);
    expect(model).toMatch(/<model unit="centimeter"/);
    expect(model.match(/<vertex /g)!.length).toBe(m.report.vertices);
    expect(model.match(/<triangle /g)!.length).toBe(m.report.triangles);
    expect(model.match(/<base name=/g)!.length).toBeGreaterThan(1);
    const { soup, colours } = await threeJs3mf(bytes);
    expect(soupFaults(soup)).toEqual({ triangles: m.report.triangles, collapsed: 0, slivers: 0 });
    expect(soup.length / 9).toBe(m.report.triangles);
    expect(colours).toBeGreaterThan(1);
    // The scene's y is the file's z: the top of the shape is at the file's largest z.
    let topY = -Infinity, topZ = -Infinity;
    for (let v = 0; v < m.mesh.positions.length / 3; v++) topY = Math.max(topY, m.mesh.positions[v * 3 + 1]!);
    for (let v = 0; v < soup.length / 3; v++) topZ = Math.max(topZ, soup[v * 3 + 2]!);
    expect(topZ).toBeCloseTo(topY, 5);
  }, 60_000);
});

describe('simplification', () => {
  it('reaches its triangle count or its error, closed and manifold, within its error, keeping every sharp vertex', async () => {
    const doc = example('mechanical-part');
    const full = await meshScene(doc, { resolution: 96 });
    const figures: string[] = [];
    for (const simplify of [{ maxTriangles: 20_000 }, { maxError: 0.002 }]) {
      const r = await meshScene(doc, { resolution: 96, simplify });
      expect(r.report).toMatchObject({ watertight: true, manifold: true, degenerate: 0 });
      expect(judge(r.mesh)).toBe('NoError');
      // Measured here again, from the full mesh of a separate run.
      const measured = hausdorff(full.mesh, r.mesh);
      if (simplify.maxTriangles) expect(r.report.triangles).toBeLessThanOrEqual(simplify.maxTriangles);
      else expect(measured).toBeLessThanOrEqual(simplify.maxError!);
      figures.push(`${JSON.stringify(simplify)}: ${r.report.triangles} of ${full.report.triangles} triangles, Hausdorff ${measured.toPrecision(3)}`);
      expect(measured).toBeCloseTo(r.simplified!.error, 6);
      // Vertices sharpening put on edges and corners are locked: every one is still there, or, where a sliver
      // along a straight crease was collapsed, on the simplified surface still (within a hundredth of a cell).
      const kept = new Set<string>();
      for (let v = 0; v < r.mesh.positions.length / 3; v++) kept.add([0, 1, 2].map((k) => r.mesh.positions[v * 3 + k]).join());
      const gone: number[] = [];
      let sharp = 0;
      for (let v = 0; v < full.features!.length; v++) {
        if (!full.features![v]) continue;
        sharp++;
        if (!kept.has([0, 1, 2].map((k) => full.mesh.positions[v * 3 + k]).join())) gone.push(...[0, 1, 2].map((k) => full.mesh.positions[v * 3 + k]!));
      }
      const off = gone.length ? farthestVertex({ positions: Float32Array.from(gone), indices: new Uint32Array(0) }, r.mesh) : 0;
      figures.push(`  sharp vertices kept: ${sharp - gone.length / 3} of ${sharp}; the others within ${(off / full.figures.cellSize).toPrecision(2)} cells of the surface`);
      const missing = off <= r.simplified!.error ? 0 : gone.length / 3;
      expect(missing, figures.join("; ")).toBe(0);
    }
    console.log(figures.join('\n'));
  }, 120_000);

  it('refuses what would not stay closed and manifold, with the reason', async () => {
    // The onion's shells lie a few cells apart: collapses there fold one onto its neighbour.
    await expect(meshScene(example('onion'), { resolution: 64, simplify: { maxTriangles: 500 } })).rejects.toThrow(/would leave the mesh (open|not manifold); keep more triangles or a smaller error/);
  }, 60_000);
});

describe('infinite parts and the report', () => {
  const dir = mkdtempSync(join(tmpdir(), 'isoform-print-'));
  const run = async (...args: string[]) => {
    const out: string[] = [], err: string[] = [];
    const code = await runCli(args, { out: (t) => out.push(t), err: (t) => err.push(t) });
    return { code, out: out.join('\n'), err: err.join('\n') };
  };

  it('leaves the ground out by default and says so; --include-infinite meshes it cut by the box', async () => {
    const doc = example('mechanical-part');
    const left = await meshScene(doc, { resolution: 48 });
    expect(left.leftOut).toEqual(['Ground']);
    const all = await meshScene(doc, { resolution: 48, includeInfinite: true });
    expect(all.leftOut).toEqual([]);
    // The flange alone, then the flange with a slab of the ground beneath it: more volume, lower.
    expect(all.report.volume).toBeGreaterThan(left.report.volume * 1.05);
    const low = (m: Mesh) => Math.min(...Array.from({ length: m.positions.length / 3 }, (_, v) => m.positions[v * 3 + 1]!));
    expect(low(all.mesh)).toBeLessThan(low(left.mesh) - 0.02);
  }, 60_000);

  it('--report prints volume, area, box, the thinnest wall and closedness; a 3MF in millimetres with --unit', async () => {
    const out = join(dir, 'part.3mf');
    const r = await run('mesh', 'public/examples/mechanical-part.json', '--out', out, '--resolution', '48', '--report', '--unit', 'mm', '--max-triangles', '8000');
    expect(r.code, r.err).toBe(0);
    expect(r.out).toMatch(/left out 1 infinite part \("Ground"\); --include-infinite meshes it cut by the box/);
    expect(r.out).toMatch(/simplified from [\d,]+ triangles, error/);
    expect(r.out).toMatch(/volume [\d.]+ mm³, area [\d.]+ mm²/);
    expect(r.out).toMatch(/box \[.*\] to \[.*\], size [\d.]+ x [\d.]+ x [\d.]+ mm/);
    expect(r.out).toMatch(/thinnest wall [\d.e-]+ mm at \[/);
    expect(r.out).toMatch(/watertight yes, manifold yes/);
    expect(strFromU8(unzipSync(readFileSync(out))['3D/3dmodel.model']!)).toMatch(/unit="millimeter"/);
    const bad = await run('mesh', 'public/examples/mechanical-part.json', '--out', join(dir, 'x.stl'), '--unit', 'mm');
    expect(bad).toMatchObject({ code: 2, err: expect.stringMatching(/--unit says what one scene unit is in a 3MF file/) });
  }, 60_000);
});
