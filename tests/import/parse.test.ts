/**
 * Reading mesh files: every format Isoform takes, and one clear message for
 * each thing that can be wrong with a file (docs/import.md).
 */
import { describe, expect, it } from 'vitest';
import { BoxGeometry } from 'three';
import { importMeshFile, MAX_FILE_BYTES, MeshFileError, parseMeshFile } from '../../src/import/index.ts';

const enc = (s: string) => new TextEncoder().encode(s);

/** A binary STL of the triangles (nine floats each). */
export function binaryStl(soup: readonly number[], claimed = soup.length / 9): Uint8Array {
  const n = soup.length / 9;
  const bytes = new Uint8Array(84 + 50 * n);
  const v = new DataView(bytes.buffer);
  v.setUint32(80, claimed, true);
  for (let t = 0; t < n; t++) for (let k = 0; k < 9; k++) v.setFloat32(84 + t * 50 + 12 + k * 4, soup[t * 9 + k]!, true);
  return bytes;
}

const tetra = [0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1];
const tetraObj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n';
const asciiStl = `solid t\n${[0, 1, 2, 3].map((t) => `facet normal 0 0 0\nouter loop\n${[0, 1, 2].map((k) => `vertex ${tetra.slice(t * 9 + k * 3, t * 9 + k * 3 + 3).join(' ')}`).join('\n')}\nendloop\nendfacet`).join('\n')}\nendsolid t\n`;
const plyAscii = 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n';

/** A GLB of one node (translated to x = 5) holding a 1 x 2 x 3 box's 12 triangles. */
function glb(): Uint8Array {
  const g = new BoxGeometry(1, 2, 3).toNonIndexed();
  const positions = new Float32Array(g.getAttribute('position').array);
  const json = {
    asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0, translation: [5, 0, 0] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: positions.length / 3, type: 'VEC3', min: [-0.5, -1, -1.5], max: [0.5, 1, 1.5] }],
    bufferViews: [{ buffer: 0, byteLength: positions.byteLength }], buffers: [{ byteLength: positions.byteLength }],
  };
  let text = JSON.stringify(json);
  while (text.length % 4) text += ' ';
  const jsonBytes = enc(text);
  const total = 12 + 8 + jsonBytes.length + 8 + positions.byteLength;
  const out = new Uint8Array(total);
  const v = new DataView(out.buffer);
  v.setUint32(0, 0x46546c67, true); v.setUint32(4, 2, true); v.setUint32(8, total, true);
  v.setUint32(12, jsonBytes.length, true); v.setUint32(16, 0x4e4f534a, true); out.set(jsonBytes, 20);
  const bin = 20 + jsonBytes.length;
  v.setUint32(bin, positions.byteLength, true); v.setUint32(bin + 4, 0x004e4942, true); out.set(new Uint8Array(positions.buffer), bin + 8);
  return out;
}

const message = async (name: string, bytes: Uint8Array): Promise<string> => {
  try {
    await parseMeshFile(name, bytes);
  } catch (e) {
    expect(e).toBeInstanceOf(MeshFileError);
    return (e as Error).message;
  }
  throw new Error(`${name} was read`);
};

describe('mesh import: reading files', () => {
  it('reads binary and ASCII STL, OBJ, PLY and GLB in the file\'s own coordinates', async () => {
    for (const [name, bytes] of [['t.stl', binaryStl(tetra)], ['a.stl', enc(asciiStl)], ['t.obj', enc(tetraObj)], ['t.ply', enc(plyAscii)]] as const) {
      const m = await parseMeshFile(name, bytes);
      expect(m.soup.length, name).toBe(36);
      expect(Math.max(...m.soup), name).toBe(1);
    }
    const g = await parseMeshFile('box.glb', glb());
    expect(g.soup.length / 9).toBe(12);
    // No recentring: the node's translation is kept.
    const xs = Array.from(g.soup).filter((_, i) => i % 3 === 0);
    expect(Math.min(...xs)).toBeCloseTo(4.5, 6);
    expect(Math.max(...xs)).toBeCloseTo(5.5, 6);
  });

  it('an empty or truncated file, and a binary STL whose header claims 100 million triangles', async () => {
    expect(await message('e.stl', new Uint8Array())).toBe('e.stl is empty');
    expect(await message('short.stl', new Uint8Array(40))).toMatch(/too short for a binary STL/);
    expect(await message('cut.stl', binaryStl(tetra).subarray(0, 150))).toMatch(/claims 4 triangles, which take 0\.00 MB, but the file holds 0\.00 MB \(truncated/);
    expect(await message('huge.stl', binaryStl(tetra, 100_000_000))).toMatch(/header claims 100,000,000 triangles, which take 4768 MB, but the file holds 0\.00 MB/);
  });

  it('OBJ with NaN or 1e39 coordinates, or indices out of range', async () => {
    expect(await message('nan.obj', enc(tetraObj.replace('v 1 0 0', 'v nan 0 0')))).toBe('nan.obj, line 2: vertex 2 has the coordinate nan, not a number; coordinates must be finite and within ±1000000');
    expect(await message('nan.stl', binaryStl([Number.NaN, ...tetra.slice(1)]))).toMatch(/nan\.stl: triangle 1 has a coordinate that is NaN/);
    expect(await message('big.obj', enc(tetraObj.replace('v 1 0 0', 'v 1e39 0 0')))).toBe('big.obj, line 2: vertex 2 has the coordinate 1e39, past the float range; coordinates must be finite and within ±1000000');
    expect(await message('far.obj', enc(tetraObj.replace('v 1 0 0', 'v 2e6 0 0')))).toMatch(/line 2: vertex 2 has the coordinate 2e6; coordinates must be finite and within ±1000000/);
    expect(await message('idx.obj', enc(`${tetraObj}f 1 2 9\n`))).toBe('idx.obj, line 9: the face names vertex 9, but 4 vertices are defined before it');
    expect(await message('zero.obj', enc(`${tetraObj}f 0 1 2\n`))).toMatch(/names vertex 0/);
  });

  it('zero triangles, a PLY of an unknown layout, a glTF with external files, a file over the limit, an unknown extension', async () => {
    expect(await message('none.obj', enc('v 0 0 0\nv 1 0 0\n'))).toMatch(/none\.obj (holds no triangles|has no triangle mesh)/);
    expect(await message('none.stl', enc('solid x\nendsolid x\n'))).toMatch(/holds no triangles|has no triangle mesh/);
    const weird = 'ply\nformat ascii 1.0\nelement point 2\nproperty float a\nproperty float b\nend_header\n1 2\n3 4\n';
    expect(await message('weird.ply', enc(weird))).toMatch(/weird\.ply (could not be read as PLY|has no triangle mesh|holds no triangles)/);
    const gltf = JSON.stringify({ asset: { version: '2.0' }, buffers: [{ uri: 'mesh.bin', byteLength: 100 }] });
    expect(await message('ext.gltf', enc(gltf))).toBe('ext.gltf refers to the external file mesh.bin; export it as .glb, or as .gltf with embedded buffers');
    expect(await message('big.stl', new Uint8Array(MAX_FILE_BYTES + 1))).toBe('big.stl is 200 MB; the importer reads files up to 200 MB');
    expect(await message('part.step', enc('ISO-10303-21;'))).toMatch(/part\.step is not a mesh file Isoform reads \(\.stl, \.obj, \.ply, \.glb, \.gltf\)/);
  });

  it('a file of degenerate triangles only is refused after welding', async () => {
    const flat = [0, 0, 0, 0, 0, 0, 1, 0, 0];
    await expect(importMeshFile('flat.stl', binaryStl(flat), { resolution: 24 })).rejects.toThrow(/all its 1 triangles are degenerate/);
  });
});
