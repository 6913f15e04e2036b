/**
 * Mesh export: every mesh is closed, welded and 2-manifold (checked here and
 * by manifold-3d as an independent judge), with no degenerate triangles, the
 * right topology and volume, vertices on the surface; each file format loads
 * back with three.js's loader; the command line writes them.
 */
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import Module from 'manifold-3d';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { BufferGeometry, Mesh as ThreeMesh } from 'three';
import { describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { runCli } from '../../src/cli/main.ts';
import { compileJs } from '../../src/codegen/index.ts';
import { checkMesh, importSceneModule, meshScene, writeMesh, type Mesh, type MeshResult } from '../../src/mesh/index.ts';
import { validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { randomScenes } from '../helpers/randomScenes.ts';
import { mechanicalPart, offEdge } from './mechanicalPart.ts';

const wasm = await Module();
wasm.setup();

/** manifold-3d's verdict: 'NoError' for a valid closed manifold. */
function judge(m: Mesh): string {
  try {
    const manifold = new wasm.Manifold(new wasm.Mesh({ numProp: 3, vertProperties: m.positions, triVerts: m.indices }));
    const status = manifold.status();
    manifold.delete();
    return status;
  } catch (e) {
    return (e as Error).message;
  }
}

const problems = (label: string, r: MeshResult): string[] => {
  const out: string[] = [];
  if (r.report.triangles === 0) out.push(`${label}: no triangles`);
  if (!r.report.watertight) out.push(`${label}: not watertight`);
  if (!r.report.manifold) out.push(`${label}: not manifold`);
  if (r.report.degenerate > 0) out.push(`${label}: ${r.report.degenerate} degenerate triangles`);
  if (r.report.volume <= 0) out.push(`${label}: volume ${r.report.volume} (inside out?)`);
  const verdict = judge(r.mesh);
  if (verdict !== 'NoError') out.push(`${label}: manifold-3d says ${verdict}`);
  return out;
};

/** Whether the field is negative anywhere on a 24³ grid over the random scenes' box. */
async function hasInside(doc: SceneDocument): Promise<boolean> {
  const m = await importSceneModule(compileJs(doc));
  for (let i = 0; i < 24; i++) for (let j = 0; j < 24; j++) for (let k = 0; k < 24; k++) {
    if (m.sceneDistance([-3 + i / 23 * 6, -3 + j / 23 * 6, -3 + k / 23 * 6]) < 0) return true;
  }
  return false;
}

const one = (spec: NodeSpec): SceneDocument => makeDoc({ kind: 'union', id: 'root', children: [spec] });

describe('mesh export', () => {
  it('meshes every example the issue names, and random scenes, closed and manifold', async () => {
    const wanted = ['hello-sdf', 'mechanical-part', 'bunny', 'onion', 'twisted-repetition', 'lathe-and-extrude', 'organic'];
    const found: string[] = [];
    for (const e of examples().filter((x) => wanted.includes(x.id))) {
      const r = validateDocument(e.doc);
      if (!r.ok) throw new Error(`${e.id} is invalid`);
      found.push(...problems(e.id, await meshScene(r.doc, { resolution: 40 })));
    }
    // Random trees can leave nothing (a subtraction of everything): those have no surface to mesh, so three with one are meshed.
    let meshed = 0;
    for (const [i, doc] of randomScenes(8, 17).entries()) {
      if (meshed === 3) break;
      const r = await meshScene(doc, { resolution: 32, bounds: { min: [-3, -3, -3], max: [3, 3, 3] } });
      if (r.mesh.indices.length === 0 && !(await hasInside(doc))) continue;
      meshed++;
      found.push(...problems(`random ${i}`, r));
    }
    expect(meshed).toBe(3);
    expect(found).toEqual([]);
  }, 240_000);

  it('a sphere: volume within 0.5 % at 128 cells, Euler characteristic 2, every vertex within 0.01 cell of the surface', async () => {
    const r = await meshScene(one({ kind: 'sphere', id: 's', params: { radius: 1 } }), { resolution: 128 });
    expect(Math.abs(r.report.volume / ((4 / 3) * Math.PI) - 1)).toBeLessThan(0.005);
    expect(r.report.euler).toBe(2);
    const h = r.figures.cellSize;
    let worst = 0;
    for (let v = 0; v < r.mesh.positions.length / 3; v++) {
      worst = Math.max(worst, Math.abs(Math.hypot(r.mesh.positions[v * 3]!, r.mesh.positions[v * 3 + 1]!, r.mesh.positions[v * 3 + 2]!) - 1));
    }
    expect(worst / h).toBeLessThan(0.01);
    // Mesh to surface: no triangle's centre is half a cell off (chords of a unit sphere at this size are far nearer).
    let far = 0;
    const p = r.mesh.positions, ix = r.mesh.indices;
    for (let t = 0; t < ix.length / 3; t++) {
      const c = [0, 1, 2].map((a) => (p[ix[t * 3]! * 3 + a]! + p[ix[t * 3 + 1]! * 3 + a]! + p[ix[t * 3 + 2]! * 3 + a]!) / 3);
      far = Math.max(far, Math.abs(Math.hypot(...c) - 1));
    }
    expect(far / h).toBeLessThan(0.5);
    expect(problems('sphere', r)).toEqual([]);
  }, 120_000);

  it('a sphere: the surface is within half a cell of the mesh (rays from the centre meet the mesh near radius 1)', async () => {
    const r = await meshScene(one({ kind: 'sphere', id: 's', params: { radius: 1 } }), { resolution: 48 });
    const p = r.mesh.positions, ix = r.mesh.indices;
    const random = (() => { let x = 7; return () => ((x = (x * 16807) % 2147483647) / 2147483647); })();
    let worst = 0;
    for (let k = 0; k < 300; k++) {
      // A direction uniform on the sphere, and the nearest triangle the ray from the centre crosses (Moller-Trumbore).
      const z = random() * 2 - 1, a = random() * Math.PI * 2, s2 = Math.sqrt(1 - z * z);
      const d = [s2 * Math.cos(a), s2 * Math.sin(a), z];
      let hit = Infinity;
      for (let t = 0; t < ix.length / 3; t++) {
        const v0 = ix[t * 3]! * 3, v1 = ix[t * 3 + 1]! * 3, v2 = ix[t * 3 + 2]! * 3;
        const e1 = [p[v1]! - p[v0]!, p[v1 + 1]! - p[v0 + 1]!, p[v1 + 2]! - p[v0 + 2]!];
        const e2 = [p[v2]! - p[v0]!, p[v2 + 1]! - p[v0 + 1]!, p[v2 + 2]! - p[v0 + 2]!];
        const q = [d[1]! * e2[2]! - d[2]! * e2[1]!, d[2]! * e2[0]! - d[0]! * e2[2]!, d[0]! * e2[1]! - d[1]! * e2[0]!];
        const det = e1[0]! * q[0]! + e1[1]! * q[1]! + e1[2]! * q[2]!;
        if (Math.abs(det) < 1e-12) continue;
        const o = [-p[v0]!, -p[v0 + 1]!, -p[v0 + 2]!];
        const u = (o[0]! * q[0]! + o[1]! * q[1]! + o[2]! * q[2]!) / det;
        if (u < 0 || u > 1) continue;
        const w = [o[1]! * e1[2]! - o[2]! * e1[1]!, o[2]! * e1[0]! - o[0]! * e1[2]!, o[0]! * e1[1]! - o[1]! * e1[0]!];
        const v = (d[0]! * w[0]! + d[1]! * w[1]! + d[2]! * w[2]!) / det;
        if (v < 0 || u + v > 1) continue;
        const tt = (e2[0]! * w[0]! + e2[1]! * w[1]! + e2[2]! * w[2]!) / det;
        if (tt > 0 && tt < hit) hit = tt;
      }
      worst = Math.max(worst, Math.abs(hit - 1));
    }
    expect(worst / r.figures.cellSize).toBeLessThan(0.5);
  }, 120_000);

  it('topology: a box 2, a torus 0, a two-holed plate -2', async () => {
    const box = await meshScene(one({ kind: 'box', id: 'b', params: { halfExtents: [0.5, 0.3, 0.4] } }), { resolution: 48 });
    const torus = await meshScene(one({ kind: 'torus', id: 't', params: { majorRadius: 0.6, minorRadius: 0.2 } }), { resolution: 48 });
    const plate = await meshScene(one({ kind: 'subtraction', id: 'p', children: [
      { kind: 'box', id: 'slab', params: { halfExtents: [1, 0.15, 0.5] } },
      { kind: 'cylinder', id: 'h1', params: { radius: 0.2, halfHeight: 0.5 }, position: [-0.5, 0, 0] },
      { kind: 'cylinder', id: 'h2', params: { radius: 0.2, halfHeight: 0.5 }, position: [0.5, 0, 0] },
    ] }), { resolution: 64 });
    expect([box.report.euler, torus.report.euler, plate.report.euler]).toEqual([2, 0, -2]);
    expect([...problems('box', box), ...problems('torus', torus), ...problems('plate', plate)]).toEqual([]);
  }, 120_000);

  it('sharp features: on the Mechanical part every vertex moved onto an edge is within 0.05 cells of the true edge', async () => {
    const e = examples().find((x) => x.id === 'mechanical-part')!;
    const v = validateDocument(e.doc);
    if (!v.ok) throw new Error('invalid example');
    // The part without the ground: the box's floor is below the plate and above the ground.
    const bounds = { min: [-0.9, 0.02, -0.9], max: [0.9, 0.72, 0.9] } as const;
    const smooth = await meshScene(v.doc, { resolution: 64, bounds, sharp: false });
    const sharp = await meshScene(v.doc, { resolution: 64, bounds });
    const h = sharp.figures.cellSize;
    expect(smooth.sharp).toBeNull();
    // The bore's and hub's rims, the chamfers' edges: thousands of vertices at 64 cells.
    expect(sharp.sharp!.edges).toBeGreaterThan(1000);
    const offs = (r: MeshResult, only: boolean) => {
      const out: number[] = [];
      const p = r.mesh.positions;
      for (let i = 0; i < p.length / 3; i++) if (!only || r.features![i]) out.push(offEdge(mechanicalPart(p[i * 3]!, p[i * 3 + 1]!, p[i * 3 + 2]!)) / h);
      return out;
    };
    const moved = offs(sharp, true);
    expect(moved.length).toBe(sharp.sharp!.edges + sharp.sharp!.corners);
    expect(Math.max(...moved)).toBeLessThan(0.05);
    // The edges are drawn by vertices on them: more than twice as many as the smooth mesh has there.
    const onEdge = (r: MeshResult) => offs(r, false).filter((x) => x < 0.05).length;
    expect(onEdge(sharp)).toBeGreaterThan(2 * onEdge(smooth));
    expect(problems('sharp part', sharp)).toEqual([]);
  }, 120_000);

  it('sharp features: a box keeps its corners and edges, and its volume', async () => {
    const c = [0.013, 0.021, -0.017], b = [0.5, 0.3, 0.4];
    const doc = one({ kind: 'box', id: 'b', params: { halfExtents: b as [number, number, number] }, position: c as [number, number, number] });
    const smooth = await meshScene(doc, { resolution: 32, sharp: false });
    const sharp = await meshScene(doc, { resolution: 32 });
    const h = sharp.figures.cellSize, p = sharp.mesh.positions;
    const exact = 8 * b[0]! * b[1]! * b[2]!;
    expect(Math.abs(sharp.report.volume - exact)).toBeLessThan(Math.abs(smooth.report.volume - exact) / 2);
    for (let i = 0; i < p.length / 3; i++) {
      if (!sharp.features![i]) continue;
      const q = [0, 1, 2].map((a) => Math.abs(Math.abs(p[i * 3 + a]! - c[a]!) - b[a]!)).sort((x, y) => x - y);
      expect(q[1]! / h).toBeLessThan(0.05);
    }
    // Each of the eight corners has a vertex on it.
    for (let k = 0; k < 8; k++) {
      const corner = [0, 1, 2].map((a) => c[a]! + ((k >> a) & 1 ? b[a]! : -b[a]!));
      let nearest = Infinity;
      for (let i = 0; i < p.length / 3; i++) nearest = Math.min(nearest, Math.hypot(p[i * 3]! - corner[0]!, p[i * 3 + 1]! - corner[1]!, p[i * 3 + 2]! - corner[2]!));
      expect(nearest / h).toBeLessThan(0.05);
    }
    expect(problems('sharp box', sharp)).toEqual([]);
  }, 60_000);

  it('a ground plane, included, is clipped to the box and closed there; colours come from the scene', async () => {
    const doc = makeDoc({ kind: 'union', id: 'root', children: [
      { kind: 'plane', id: 'g', color: [0.2, 0.2, 0.2] }, { kind: 'sphere', id: 's', params: { radius: 0.5 }, position: [0, 0.3, 0], color: [1, 0, 0] },
    ] });
    const r = await meshScene(doc, { resolution: 32, bounds: { min: [-1, -0.5, -1], max: [1, 1, 1] }, colors: true, includeInfinite: true });
    expect(r.clipped).toBe(true);
    expect(problems('clipped ground', r)).toEqual([]);
    const top = [...Array(r.mesh.positions.length / 3).keys()].find((v) => r.mesh.positions[v * 3 + 1]! > 0.75)!;
    expect(r.mesh.colors![top * 3]).toBeCloseTo(1, 3);
  }, 60_000);

  it('each format loads back with three.js\'s loader, with every triangle', async () => {
    const r = await meshScene(one({ kind: 'torus', id: 't', params: { majorRadius: 0.6, minorRadius: 0.25 } }), { resolution: 24, colors: true });
    const n = r.report.triangles;
    const buffer = (b: Uint8Array) => b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
    const triangles = (g: BufferGeometry) => (g.index ? g.index.count : g.getAttribute('position').count) / 3;
    expect(triangles(new STLLoader().parse(buffer(writeMesh(r.mesh, 'stl'))))).toBe(n);
    const obj = new OBJLoader().parse(new TextDecoder().decode(writeMesh(r.mesh, 'obj')));
    expect(triangles((obj.children[0] as ThreeMesh).geometry)).toBe(n);
    const ply = new PLYLoader().parse(buffer(writeMesh(r.mesh, 'ply')));
    expect(triangles(ply)).toBe(n);
    expect(ply.getAttribute('color')).toBeTruthy();
    const gltf = await new GLTFLoader().parseAsync(buffer(writeMesh(r.mesh, 'glb')), '');
    let glbTriangles = 0;
    gltf.scene.traverse((o) => { if ((o as ThreeMesh).isMesh) glbTriangles += triangles((o as ThreeMesh).geometry); });
    expect(glbTriangles).toBe(n);
  }, 60_000);

  it('the CPU field is the scene: the JavaScript module\'s distance at a vertex is near zero', async () => {
    const doc = one({ kind: 'roundBox', id: 'r', params: { halfExtents: [0.4, 0.3, 0.2], radius: 0.05 }, rotation: [20, 30, 0] });
    const r = await meshScene(doc, { resolution: 48 });
    const m = await importSceneModule(compileJs(doc));
    let worst = 0;
    for (let v = 0; v < r.mesh.positions.length / 3; v++) {
      worst = Math.max(worst, Math.abs(m.sceneDistance([r.mesh.positions[v * 3]!, r.mesh.positions[v * 3 + 1]!, r.mesh.positions[v * 3 + 2]!])));
    }
    expect(worst / r.figures.cellSize).toBeLessThan(0.01);
  }, 60_000);
});

describe('the mesh checks', () => {
  const tet = (o: number[]) => [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]].flatMap((v) => v.map((x, i) => x + o[i]!));
  const faces = (k: number) => [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3].map((i) => i + k);
  it('a tetrahedron is closed and manifold; one face less is open; two sharing a corner are closed but not manifold', () => {
    const one = checkMesh({ positions: new Float32Array(tet([0, 0, 0])), indices: new Uint32Array(faces(0)) });
    expect([one.watertight, one.manifold, one.euler, one.degenerate]).toEqual([true, true, 2, 0]);
    const open = checkMesh({ positions: new Float32Array(tet([0, 0, 0])), indices: new Uint32Array(faces(0).slice(3)) });
    expect(open.watertight).toBe(false);
    // The second tetrahedron's corner 0 is the first's corner 3: one vertex, two fans.
    const p = new Float32Array([...tet([0, 0, 0]), ...tet([0, 0, 1]).slice(3)]);
    // Its vertices 4, 5, 6 follow the first's four; its corner 0 is vertex 3.
    const second = faces(3).map((i) => (i === 3 ? 3 : i));
    const bowtie = checkMesh({ positions: p, indices: new Uint32Array([...faces(0), ...second]) });
    // (manifold-3d accepts a pinched vertex like this one, so this check is ours alone.)
    expect([bowtie.watertight, bowtie.manifold]).toEqual([true, false]);
  });
});

describe('isoform mesh', () => {
  const dir = mkdtempSync(join(tmpdir(), 'isoform-mesh-'));
  const run = async (...args: string[]) => {
    const out: string[] = [];
    const err: string[] = [];
    const code = await runCli(args, { out: (t) => out.push(t), err: (t) => err.push(t) });
    return { code, out: out.join('\n'), err: err.join('\n') };
  };

  it('writes an STL of an example and prints its figures', async () => {
    const out = join(dir, 'hello.stl');
    const r = await run('mesh', 'public/examples/hello-sdf.json', '--out', out, '--resolution', '32', '--workers', '2');
    expect(r.code, r.err).toBe(0);
    expect(r.out).toMatch(/triangles/);
    expect(r.out).toMatch(/watertight: yes, manifold: yes, degenerate triangles: 0/);
    const bytes = readFileSync(out);
    expect(bytes.readUInt32LE(80) * 50 + 84).toBe(bytes.byteLength);
  }, 60_000);

  it('--parts writes a GLB with one mesh per top-level child, each closed, in the scene\'s places', async () => {
    const out = join(dir, 'parts.glb');
    const r = await run('mesh', 'public/examples/mechanical-part.json', '--out', out, '--parts', '--resolution', '24', '--workers', '1');
    expect(r.code, r.err).toBe(0);
    expect(r.out).toMatch(/2 parts/);
    const bytes = readFileSync(out);
    const gltf = await new GLTFLoader().parseAsync(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer, '');
    const names: string[] = [];
    gltf.scene.traverse((o) => { if ((o as ThreeMesh).isMesh) names.push(o.name); });
    expect(names).toEqual(['Ground', 'Flange']);
    expect((await run('mesh', 'public/examples/mechanical-part.json', '--out', join(dir, 'parts.stl'), '--parts')).err).toMatch(/which GLB and 3MF hold/);
  }, 60_000);

  it('refuses bad options with a message and exit code 2', async () => {
    expect((await run('mesh', 'public/examples/hello-sdf.json')).code).toBe(2);
    expect((await run('mesh', 'public/examples/hello-sdf.json', '--out', join(dir, 'x.fbx'))).err).toMatch(/unknown mesh format/);
    expect((await run('mesh', 'public/examples/hello-sdf.json', '--out', join(dir, 'x.stl'), '--bounds', '1,2,3')).code).toBe(2);
    expect((await run('mesh', 'public/examples/hello-sdf.json', '--out', join(dir, 'x.stl'), '--resolution', 'lots')).code).toBe(2);
  });
});
