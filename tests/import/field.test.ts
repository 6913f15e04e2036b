/**
 * The imported field against analytic distances: a sphere, a torus and a box
 * meshed finely, imported at a known resolution, then read back through the
 * JavaScript target (what `isoform mesh` and `isoform render` evaluate).
 */
import { describe, expect, it } from 'vitest';
import { BoxGeometry, IcosahedronGeometry, PlaneGeometry, TorusGeometry, type BufferGeometry } from 'three';
import { meshField, weld, type TriangleMesh } from '../../src/import/index.ts';
import { addNode, createEmptyScene, decodeGridSamples, dequantise, makeMeshNode, type MeshGrid } from '../../src/scene/index.ts';
import { compileJs } from '../../src/codegen/index.ts';
import { importSceneModule } from '../../src/mesh/index.ts';

const soupOf = (g: BufferGeometry): Float32Array => new Float32Array((g.index ? g.toNonIndexed() : g).getAttribute('position').array);
const meshOf = (g: BufferGeometry): TriangleMesh => weld(soupOf(g));

// The torus's seam is two rows of vertices a rounding apart: open, which the winding number does not mind.
const shapes: { name: string; closed: boolean; mesh: () => TriangleMesh; exact: (x: number, y: number, z: number) => number }[] = [
  { name: 'sphere', closed: true, mesh: () => meshOf(new IcosahedronGeometry(1, 24)), exact: (x, y, z) => Math.hypot(x, y, z) - 1 },
  {
    name: 'torus', closed: false, mesh: () => meshOf(new TorusGeometry(1, 0.35, 48, 96)),
    exact: (x, y, z) => Math.hypot(Math.hypot(x, y) - 1, z) - 0.35,
  },
  {
    name: 'box', closed: true, mesh: () => meshOf(new BoxGeometry(1.6, 1, 0.7)),
    exact: (x, y, z) => {
      const q = [Math.abs(x) - 0.8, Math.abs(y) - 0.5, Math.abs(z) - 0.35];
      return Math.hypot(...q.map((v) => Math.max(v, 0))) + Math.min(Math.max(...q), 0);
    },
  },
];

/** Each sample of a grid with its position. */
function* samples(grid: MeshGrid): Generator<{ p: [number, number, number]; d: number }> {
  const q = decodeGridSamples(grid);
  const [nx, ny, nz] = grid.size;
  const h = [0, 1, 2].map((i) => (grid.max[i]! - grid.min[i]!) / (grid.size[i]! - 1));
  for (let k = 0; k < nz; k++) for (let j = 0; j < ny; j++) for (let i = 0; i < nx; i++) {
    yield { p: [grid.min[0] + i * h[0]!, grid.min[1] + j * h[1]!, grid.min[2] + k * h[2]!], d: dequantise(q[i + nx * (j + ny * k)]!, grid.band) };
  }
}

const cellOf = (g: MeshGrid) => (g.max[0] - g.min[0]) / (g.size[0] - 1);

describe('mesh import: the field', () => {
  for (const s of shapes) {
    it(`${s.name}: within half a cell of the exact distance near the surface, the sign right farther than a cell, also between samples`, async () => {
      const r = meshField(s.mesh(), { resolution: 40 });
      expect(r.closed).toBe(s.closed);
      const cell = cellOf(r.grid);
      let near = 0, worst = 0, wrong = 0, far = 0;
      for (const { p, d } of samples(r.grid)) {
        const e = s.exact(...p);
        if (Math.abs(e) < r.grid.band - cell) { near++; worst = Math.max(worst, Math.abs(d - e)); }
        if (Math.abs(e) > cell) { far++; if (Math.sign(e) !== Math.sign(d)) wrong++; }
        // A bound: never above the distance (quantised down), past the band clamped.
        expect(d).toBeLessThanOrEqual(Math.max(e, -r.grid.band) + 0.03 * cell); // the facets lie a little inside the analytic shape
      }
      expect(near).toBeGreaterThan(1000);
      expect(worst / cell).toBeLessThan(0.5);
      expect(far).toBeGreaterThan(1000);
      expect(wrong).toBe(0);

      // Between samples, through the scene's JavaScript module: within half a cell near the surface too.
      // (Deeper, across a medial axis, where the distance has a ridge, trilinear interpolation may read
      // up to a cell high: docs/import.md.)
      let doc = createEmptyScene();
      const added = addNode(doc, doc.root.id, makeMeshNode(doc, r.grid));
      if (!added.ok) throw new Error(added.error);
      doc = added.doc;
      const m = await importSceneModule(compileJs(doc));
      let checked = 0, between = 0;
      for (let i = 0; i < 8000; i++) {
        const p: [number, number, number] = [0, 1, 2].map((a) => r.grid.min[a]! + Math.random() * (r.grid.max[a]! - r.grid.min[a]!)) as [number, number, number];
        const e = s.exact(...p);
        if (Math.abs(e) > 1.5 * cell) continue;
        checked++;
        between = Math.max(between, Math.abs(m.sceneDistance(p) - e));
      }
      expect(checked).toBeGreaterThan(100);
      expect(between / cell).toBeLessThan(0.5);
    });
  }

  it('a sphere with 5% of its triangles deleted: the sign is right at 99% of the points farther than a cell', () => {
    const full = meshOf(new IcosahedronGeometry(1, 16));
    const kept: number[] = [];
    for (let t = 0; t < full.indices.length / 3; t++) if ((t * 7919) % 100 >= 5) kept.push(...full.indices.subarray(t * 3, t * 3 + 3));
    const r = meshField({ positions: full.positions, indices: Uint32Array.from(kept) }, { resolution: 36 });
    expect(r.closed).toBe(false);
    expect(r.shell).toBe(false);
    let far = 0, right = 0;
    for (const { p, d } of samples(r.grid)) {
      const e = Math.hypot(...p) - 1;
      if (Math.abs(e) <= cellOf(r.grid)) continue;
      far++;
      if (Math.sign(e) === Math.sign(d)) right++;
    }
    expect(right / far).toBeGreaterThan(0.99);
  });

  it('a box with every fifth triangle flipped: the inside is still the inside', () => {
    const box = meshOf(new BoxGeometry(1.2, 1, 0.8, 6, 5, 4));
    const flipped = box.indices.slice();
    for (let t = 0; t < flipped.length / 3; t += 5) [flipped[t * 3 + 1], flipped[t * 3 + 2]] = [flipped[t * 3 + 2]!, flipped[t * 3 + 1]!];
    const r = meshField({ positions: box.positions, indices: flipped }, { resolution: 32 });
    expect(r.closed).toBe(false); // the flipped triangles' edges run the same way as their neighbours'
    const exact = shapes[2]!.exact;
    let far = 0, right = 0;
    for (const { p, d } of samples(r.grid)) {
      const e = exact(p[0] * 1.6 / 1.2, p[1], p[2] * 0.7 / 0.8);
      const e2 = (() => { const q = [Math.abs(p[0]) - 0.6, Math.abs(p[1]) - 0.5, Math.abs(p[2]) - 0.4]; return Math.hypot(...q.map((v) => Math.max(v, 0))) + Math.min(Math.max(...q), 0); })();
      void e;
      if (Math.abs(e2) <= cellOf(r.grid)) continue;
      far++;
      if (Math.sign(e2) === Math.sign(d)) right++;
    }
    expect(right / far).toBeGreaterThan(0.99);
  });

  it('one open sheet has no inside: it becomes a shell of the stated thickness, and the report says so', () => {
    const r = meshField(meshOf(new PlaneGeometry(2, 1, 8, 4)), { resolution: 40, shell: 0.1 });
    expect(r.shell).toBe(true);
    expect(r.grid.shell).toBeCloseTo(0.1, 9);
    // On the sheet the field is minus half the thickness; a cell off it, positive.
    let onSheet = 0, off = 0;
    for (const { p, d } of samples(r.grid)) {
      if (Math.abs(p[2]) < 1e-9 && Math.abs(p[0]) < 0.9 && Math.abs(p[1]) < 0.4) { onSheet++; expect(d).toBeCloseTo(-0.05, 1); }
      if (Math.abs(p[2]) > 0.1) { off++; expect(d).toBeGreaterThan(0); }
    }
    expect(onSheet).toBeGreaterThan(10);
    expect(off).toBeGreaterThan(10);
  });

  it('refuses a resolution out of range and a mesh of one point', () => {
    const m = meshOf(new IcosahedronGeometry(1, 1));
    expect(() => meshField(m, { resolution: 8 })).toThrow(/resolution must be a whole number from 18 to 512/);
    expect(() => meshField(m, { resolution: 1000 })).toThrow(/from 18 to 512/);
    expect(() => meshField({ positions: new Float32Array([1, 1, 1, 1, 1, 1, 1, 1, 1]), indices: new Uint32Array([0, 1, 2]) }, { resolution: 32 })).toThrow(/no extent/);
  });
});
