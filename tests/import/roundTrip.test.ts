/**
 * The round trip: the gallery's gear STL (made with manifold-3d) imported,
 * then meshed again by the mesh export. manifold-3d judges the result
 * watertight and manifold; its volume is the original's within 1 %; every
 * vertex lies within a cell of the original triangles, and every original
 * vertex within a cell of the result (a Hausdorff distance under a cell).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import Module from 'manifold-3d';
import { BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { meshField, readBinaryStl, weld, type TriangleMesh } from '../../src/import/index.ts';
import { addNode, createEmptyScene, makeMeshNode } from '../../src/scene/index.ts';
import { meshScene } from '../../src/mesh/index.ts';

const wasm = await Module();
wasm.setup();


/** The largest distance from any vertex of `from` to the triangles of `to`. */
function oneSided(from: Float32Array, to: TriangleMesh): number {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(to.positions, 3));
  g.setIndex(new BufferAttribute(to.indices.slice(), 1));
  const bvh = new MeshBVH(g);
  const p = new Vector3();
  let worst = 0;
  for (let i = 0; i < from.length; i += 3) worst = Math.max(worst, bvh.closestPointToPoint(p.set(from[i]!, from[i + 1]!, from[i + 2]!))!.distance);
  return worst;
}

const volumeOf = (m: TriangleMesh): number => {
  const manifold = new wasm.Manifold(new wasm.Mesh({ numProp: 3, vertProperties: m.positions, triVerts: m.indices }));
  const v = manifold.volume();
  manifold.delete();
  return v;
};

describe('mesh import: the round trip', () => {
  it('the gear imported and meshed again: watertight, the volume within 1 %, within a cell of the original both ways', async () => {
    const original = weld(readBinaryStl(new Uint8Array(readFileSync('public/meshes/gear.stl')))!);
    const grid = meshField(original, { resolution: 96 }).grid;
    const cell = (grid.max[0] - grid.min[0]) / (grid.size[0] - 1);
    let doc = createEmptyScene();
    const added = addNode(doc, doc.root.id, makeMeshNode(doc, grid));
    if (!added.ok) throw new Error(added.error);
    doc = added.doc;
    const r = await meshScene(doc, { cell: cell / 1.5 });
    expect(r.report.watertight).toBe(true);
    expect(r.report.manifold).toBe(true);
    const again = { positions: r.mesh.positions, indices: r.mesh.indices };
    const m = new wasm.Manifold(new wasm.Mesh({ numProp: 3, vertProperties: again.positions, triVerts: again.indices }));
    expect(m.status()).toBe('NoError');
    m.delete();
    const v0 = volumeOf(original), v1 = volumeOf(again);
    expect(Math.abs(v1 - v0) / v0).toBeLessThan(0.01);
    expect(oneSided(again.positions, original)).toBeLessThan(cell);
    expect(oneSided(original.positions, again)).toBeLessThan(cell);
  }, 120_000);
});
