/**
 * Lattices and infill, measured on their meshes: a sheet's wall is as thick as
 * asked (rays from the surface inward along the normal to the wall's far
 * side), and an infilled part is watertight and 2-manifold.
 */
import { describe, expect, it } from 'vitest';
import { compileJs } from '../../src/codegen/index.ts';
import { importSceneModule, meshScene, type Mesh } from '../../src/mesh/index.ts';
import { wallSamples } from '../../src/mesh/walls.ts';
import { latticeKinds } from '../../src/ops/primitives/tpms.ts';
import type { OpKind } from '../../src/ops/index.ts';
import { makeDoc } from '../helpers/scenes.ts';
import { rng } from '../../scripts/random.ts';

/** Wall thickness at every 7th vertex well inside the cut box. */
const wallThickness = (m: Mesh, inside: number) =>
  wallSamples(m, { stride: 7, keep: (x, y, z) => Math.max(Math.abs(x), Math.abs(y), Math.abs(z)) <= inside }).map((w) => w.thickness);

const quantile = (xs: number[], q: number) => [...xs].sort((a, b) => a - b)[Math.floor(q * (xs.length - 1))]!;

describe('lattices on the mesh', () => {
  // At a sixth of the cell (2.4), measured once: the gyroid, P and D within 3.5 %, the lidinoid 2 %, Neovius 7 % thin.
  it('a sheet of thickness 0.4 meshes to walls 0.4 ± 5 % thick (the median of the rays), for every lattice, at a tenth of its cell', async () => {
    const figures: string[] = [];
    const bad: string[] = [];
    for (const [kind, CELL] of latticeKinds.map((k) => [k, 4] as const)) {
      const doc = makeDoc({ kind: 'intersection', id: 'root', children: [
        { kind: kind as OpKind, id: 'lattice', params: { cell: CELL, thickness: 0.4, variant: 'sheet' } },
        { kind: 'box', id: 'cut', params: { halfExtents: [1.5, 1.5, 1.5] } },
      ] });
      const { mesh } = await meshScene(doc, { resolution: 96, sharp: false });
      const walls = wallThickness(mesh, 1.2);
      const median = quantile(walls, 0.5);
      figures.push(`${kind} (cell ${CELL}): median ${median.toFixed(4)}, 10–90 % ${quantile(walls, 0.1).toFixed(3)}–${quantile(walls, 0.9).toFixed(3)} over ${walls.length} rays`);
      if (Math.abs(median - 0.4) > 0.02) bad.push(`${kind} (cell ${CELL}): median wall ${median.toFixed(4)}`);
    }
    console.log(figures.join('\n'));
    expect(bad).toEqual([]);
  }, 120_000);
});

describe('infill', () => {
  it('an infilled part (a box with a bore, a wall and a gyroid inside) meshes watertight and 2-manifold, with the lattice inside it', async () => {
    const part = (wall: number | null) => makeDoc({
      kind: wall === null ? 'subtraction' : 'infill', id: 'root', params: wall === null ? {} : { wall },
      children: wall === null ? [
        { kind: 'box', id: 'block', params: { halfExtents: [0.6, 0.4, 0.4] } },
        { kind: 'cylinder', id: 'bore', rotation: [90, 0, 0], params: { radius: 0.15, halfHeight: 0.5 } },
      ] : [
        { kind: 'subtraction', id: 'part', children: [
          { kind: 'box', id: 'block', params: { halfExtents: [0.6, 0.4, 0.4] } },
          { kind: 'cylinder', id: 'bore', rotation: [90, 0, 0], params: { radius: 0.15, halfHeight: 0.5 } },
        ] },
        { kind: 'gyroid', id: 'lattice', params: { cell: 0.3, thickness: 0.03 } },
      ],
    });
    const solid = await meshScene(part(null), { resolution: 96 });
    const filled = await meshScene(part(0.05), { resolution: 96 });
    expect(filled.report).toMatchObject({ watertight: true, manifold: true, degenerate: 0 });
    // Its box is the part's; much of the part's volume is gone, and it has far more surface (the lattice's, and the wall's inner face).
    expect(filled.bounds).toEqual(solid.bounds);
    expect(filled.report.volume).toBeGreaterThan(0.2 * solid.report.volume);
    expect(filled.report.volume).toBeLessThan(0.6 * solid.report.volume);
    expect(filled.report.area).toBeGreaterThan(3 * solid.report.area);
  }, 60_000);

  it('graded, the lattice is thicker near the wall and as it was deep inside: more volume, the core unchanged, watertight', async () => {
    const part = (grade: number) => makeDoc({
      kind: 'infill', id: 'root', params: { wall: 0.04, grade, gradeDepth: 0.15 },
      children: [
        { kind: 'box', id: 'block', params: { halfExtents: [0.5, 0.5, 0.5] } },
        { kind: 'gyroid', id: 'lattice', params: { cell: 0.25, thickness: 0.02 } },
      ],
    });
    const graded = await meshScene(part(0.05), { resolution: 96 });
    expect(graded.report).toMatchObject({ watertight: true, manifold: true, degenerate: 0 });
    const [a, b] = [await importSceneModule(compileJs(part(0))), await importSceneModule(compileJs(part(0.05)))];
    // The volumes, from the fields at 20,000 points of the box: the graded part holds at least 1.3 times the plain one's
    // (a second mesh at 96 cells gave the same ratio in twice the time), and the mesh encloses what its field does.
    const r = rng(11);
    let inPlain = 0, inGraded = 0;
    for (let i = 0; i < 20_000; i++) {
      const p = [r() - 0.5, r() - 0.5, r() - 0.5] as [number, number, number];
      if (a.sceneDistance(p) < 0) inPlain++;
      if (b.sceneDistance(p) < 0) inGraded++;
    }
    expect(inGraded).toBeGreaterThan(1.3 * inPlain);
    expect(graded.report.volume).toBeCloseTo(inGraded / 20_000, 1);
    // Deeper than the grade reaches (0.04 + 0.15 in from the faces), the field has the same sign as the plain one's.
    let same = 0, thicker = 0, n = 0;
    for (let i = 0; i < 2000; i++) {
      const p = [0, 1, 2].map((k) => Math.sin(i * (k + 1.7)) * 0.5) as [number, number, number];
      const depth = 0.5 - Math.max(...p.map(Math.abs));
      if (depth > 0.2) { n++; if (Math.sign(a.sceneDistance(p)) === Math.sign(b.sceneDistance(p))) same++; }
      if (depth > 0.045 && depth < 0.08 && b.sceneDistance(p) < 0 && a.sceneDistance(p) > 0) thicker++;
    }
    expect(n).toBeGreaterThan(50);
    expect(same).toBe(n);
    expect(thicker).toBeGreaterThan(0);
  }, 60_000);
});
