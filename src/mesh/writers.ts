/**
 * Mesh files: binary STL and OBJ through three.js's exporters; PLY, GLB and 3MF (threemf.ts)
 * (glTF 2.0 binary) written here, since three.js's PLYExporter needs
 * requestAnimationFrame and its GLTFExporter a FileReader, which Node lacks
 * (the tests read all four back with three.js's loaders). Each writer takes welded, indexed meshes; STL, which
 * has no indices, repeats the vertices per triangle as its format requires.
 */
import { BufferAttribute, BufferGeometry, Mesh as ThreeMesh, MeshBasicMaterial } from 'three';
import { OBJExporter } from 'three/examples/jsm/exporters/OBJExporter.js';
import { STLExporter } from 'three/examples/jsm/exporters/STLExporter.js';
import type { Mesh } from './extract.ts';
import { write3mf } from './threemf.ts';

export const meshFormats = ['stl', 'obj', 'ply', 'glb', '3mf'] as const;
export type MeshFormat = (typeof meshFormats)[number];

/** The format a file name asks for, by its extension. */
export function formatOf(fileName: string): MeshFormat | null {
  const ext = /\.([a-z0-9]+)$/i.exec(fileName)?.[1]?.toLowerCase();
  return (meshFormats as readonly string[]).includes(ext ?? '') ? ext as MeshFormat : null;
}

/** Linear RGB per vertex (0..1), optional. */
export interface ColoredMesh extends Mesh {
  readonly colors?: Float32Array;
}

function threeMesh(m: ColoredMesh): ThreeMesh {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(m.positions, 3));
  g.setIndex(new BufferAttribute(m.indices, 1));
  if (m.colors) g.setAttribute('color', new BufferAttribute(m.colors, 3));
  g.computeVertexNormals();
  return new ThreeMesh(g, new MeshBasicMaterial({ vertexColors: !!m.colors }));
}

/** The file's bytes. */
export function writeMesh(m: ColoredMesh, format: MeshFormat): Uint8Array {
  switch (format) {
    case 'stl': {
      const view = new STLExporter().parse(threeMesh(m), { binary: true }) as DataView;
      return new Uint8Array(view.buffer, view.byteOffset, view.byteLength);
    }
    case 'obj':
      return new TextEncoder().encode(new OBJExporter().parse(threeMesh(m)));
    case 'ply':
      return writePly(m);
    case 'glb':
      return writeGlb(m);
    case '3mf':
      return write3mf(m);
  }
}

/** A named piece of a multi-part file (GLB: one node each). */
export interface MeshPart {
  readonly name: string;
  readonly mesh: ColoredMesh;
}

/** glTF 2.0 binary: one node and mesh per part, positions (with their bounds), optional COLOR_0, 32-bit indices. */
export function writeGlb(input: ColoredMesh | readonly MeshPart[]): Uint8Array {
  const partsIn: readonly MeshPart[] = 'positions' in input ? [{ name: 'Isoform mesh', mesh: input }] : input;
  const parts: Uint8Array[] = [];
  const views: Record<string, unknown>[] = [];
  let offset = 0;
  const add = (bytes: Uint8Array, target: number) => {
    views.push({ buffer: 0, byteOffset: offset, byteLength: bytes.byteLength, target });
    parts.push(bytes);
    offset += bytes.byteLength;
    const pad = (4 - (offset % 4)) % 4;
    if (pad) { parts.push(new Uint8Array(pad)); offset += pad; }
    return views.length - 1;
  };
  const bytesOf = (a: Float32Array | Uint32Array) => new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
  const ARRAY_BUFFER = 34962, ELEMENT_ARRAY_BUFFER = 34963, FLOAT = 5126, UNSIGNED_INT = 5125;
  const accessors: Record<string, unknown>[] = [];
  const meshes: Record<string, unknown>[] = [];
  for (const { mesh: m } of partsIn) {
    const count = m.positions.length / 3;
    const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < count; i++) for (let a = 0; a < 3; a++) {
      const v = m.positions[i * 3 + a]!;
      if (v < min[a]!) min[a] = v;
      if (v > max[a]!) max[a] = v;
    }
    // (An empty part keeps its node, with bounds at the origin.)
    if (count === 0) { min.fill(0); max.fill(0); }
    accessors.push({ bufferView: add(bytesOf(m.positions), ARRAY_BUFFER), componentType: FLOAT, count, type: 'VEC3', min, max });
    const attributes: Record<string, number> = { POSITION: accessors.length - 1 };
    if (m.colors) {
      accessors.push({ bufferView: add(bytesOf(m.colors), ARRAY_BUFFER), componentType: FLOAT, count, type: 'VEC3' });
      attributes.COLOR_0 = accessors.length - 1;
    }
    accessors.push({ bufferView: add(bytesOf(m.indices), ELEMENT_ARRAY_BUFFER), componentType: UNSIGNED_INT, count: m.indices.length, type: 'SCALAR' });
    meshes.push({ primitives: [{ attributes, indices: accessors.length - 1, mode: 4 }] });
  }
  const json = {
    asset: { version: '2.0', generator: 'Isoform' },
    scene: 0, scenes: [{ nodes: partsIn.map((_, i) => i) }], nodes: partsIn.map((p, i) => ({ mesh: i, name: p.name })),
    meshes, buffers: [{ byteLength: offset }], bufferViews: views, accessors,
  };
  let text = new TextEncoder().encode(JSON.stringify(json));
  const jsonPad = (4 - (text.byteLength % 4)) % 4;
  if (jsonPad) text = Uint8Array.from([...text, ...new Array(jsonPad).fill(0x20)]);
  const total = 12 + 8 + text.byteLength + 8 + offset;
  const out = new Uint8Array(total);
  const dv = new DataView(out.buffer);
  dv.setUint32(0, 0x46546c67, true); dv.setUint32(4, 2, true); dv.setUint32(8, total, true);
  dv.setUint32(12, text.byteLength, true); dv.setUint32(16, 0x4e4f534a, true);
  out.set(text, 20);
  let at = 20 + text.byteLength;
  dv.setUint32(at, offset, true); dv.setUint32(at + 4, 0x004e4942, true);
  at += 8;
  for (const p of parts) { out.set(p, at); at += p.byteLength; }
  return out;
}

/** Binary little-endian PLY: float positions, optional 8-bit sRGB colours, triangles as uchar-counted int lists. */
export function writePly(m: ColoredMesh): Uint8Array {
  const count = m.positions.length / 3, faces = m.indices.length / 3;
  const header = [
    'ply', 'format binary_little_endian 1.0', 'comment Isoform mesh', `element vertex ${count}`,
    'property float x', 'property float y', 'property float z',
    ...(m.colors ? ['property uchar red', 'property uchar green', 'property uchar blue'] : []),
    `element face ${faces}`, 'property list uchar int vertex_indices', 'end_header', '',
  ].join('\n');
  const head = new TextEncoder().encode(header);
  const vertexBytes = 12 + (m.colors ? 3 : 0);
  const out = new Uint8Array(head.byteLength + count * vertexBytes + faces * 13);
  out.set(head, 0);
  const dv = new DataView(out.buffer);
  let at = head.byteLength;
  // Colours are linear; files hold display (sRGB-like, gamma 2.2) values.
  const byte = (c: number) => Math.round(Math.max(0, Math.min(1, c)) ** (1 / 2.2) * 255);
  for (let v = 0; v < count; v++) {
    dv.setFloat32(at, m.positions[v * 3]!, true); dv.setFloat32(at + 4, m.positions[v * 3 + 1]!, true); dv.setFloat32(at + 8, m.positions[v * 3 + 2]!, true);
    at += 12;
    if (m.colors) {
      out[at] = byte(m.colors[v * 3]!); out[at + 1] = byte(m.colors[v * 3 + 1]!); out[at + 2] = byte(m.colors[v * 3 + 2]!);
      at += 3;
    }
  }
  for (let f = 0; f < faces; f++) {
    out[at] = 3;
    dv.setInt32(at + 1, m.indices[f * 3]!, true); dv.setInt32(at + 5, m.indices[f * 3 + 1]!, true); dv.setInt32(at + 9, m.indices[f * 3 + 2]!, true);
    at += 13;
  }
  return out;
}
