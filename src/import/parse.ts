/**
 * Mesh files to triangle soups (nine floats a triangle, in the file's own
 * coordinates: no recentring, no scaling), with one clear message for each
 * thing that can be wrong with a file (docs/import.md). ASCII STL, OBJ, PLY
 * and glTF go through three.js's loaders; binary STL is read here, straight
 * into the soup, so a big file is held once beside its bytes.
 */
import { Mesh, type BufferGeometry, type Object3D } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';

/** The largest file the importer reads. */
export const MAX_FILE_BYTES = 200 * 2 ** 20;
/** The largest coordinate a vertex may have (the scene's number limit). */
export const MAX_COORDINATE = 1e6;

export const MESH_EXTENSIONS = ['.stl', '.obj', '.ply', '.glb', '.gltf'] as const;

/** A file the importer cannot read; `message` says what is wrong, for a person. */
export class MeshFileError extends Error {
  override readonly name = 'MeshFileError';
}

export interface ParsedMesh {
  /** Triangles, nine floats each. */
  readonly soup: Float32Array;
  readonly format: 'stl' | 'obj' | 'ply' | 'gltf';
}

const mb = (n: number) => `${(n / 2 ** 20).toFixed(n < 2 ** 20 ? 2 : 0)} MB`;

/** The format a file name says, or null. */
export function meshFormatOf(name: string): ParsedMesh['format'] | null {
  const n = name.toLowerCase();
  if (n.endsWith('.stl')) return 'stl';
  if (n.endsWith('.obj')) return 'obj';
  if (n.endsWith('.ply')) return 'ply';
  if (n.endsWith('.glb') || n.endsWith('.gltf')) return 'gltf';
  return null;
}

/** Reads a mesh file. Throws MeshFileError with what is wrong with it. */
export async function parseMeshFile(name: string, bytes: Uint8Array): Promise<ParsedMesh> {
  const format = meshFormatOf(name);
  if (!format) throw new MeshFileError(`${name} is not a mesh file Isoform reads (${MESH_EXTENSIONS.join(', ')})`);
  if (bytes.length === 0) throw new MeshFileError(`${name} is empty`);
  if (bytes.length > MAX_FILE_BYTES) throw new MeshFileError(`${name} is ${mb(bytes.length)}; the importer reads files up to ${mb(MAX_FILE_BYTES)}`);
  let soup: Float32Array;
  try {
    if (format === 'stl') soup = stl(name, bytes);
    else if (format === 'obj') soup = obj(name, bytes);
    else if (format === 'ply') soup = soupOf(geometryRoot(new PLYLoader().parse(copyBuffer(bytes))), name);
    else soup = soupOf(await gltf(name, bytes), name);
  } catch (e) {
    if (e instanceof MeshFileError) throw e;
    throw new MeshFileError(`${name} could not be read as ${format.toUpperCase()}: ${(e as Error).message || String(e)}`);
  }
  if (soup.length === 0) throw new MeshFileError(`${name} holds no triangles`);
  checkCoordinates(name, soup);
  return { soup, format };
}

function copyBuffer(bytes: Uint8Array): ArrayBuffer {
  return bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes.buffer as ArrayBuffer : bytes.slice().buffer;
}

function checkCoordinates(name: string, soup: Float32Array): void {
  for (let i = 0; i < soup.length; i++) {
    const v = soup[i]!;
    if (!Number.isFinite(v) || Math.abs(v) > MAX_COORDINATE) {
      const what = Number.isNaN(v) ? 'NaN' : !Number.isFinite(v) ? 'infinite (past the float range, like 1e39)' : `${v}`;
      throw new MeshFileError(`${name}: triangle ${Math.floor(i / 9) + 1} has a coordinate that is ${what}; coordinates must be finite and within ±${MAX_COORDINATE}`);
    }
  }
}

const text = (bytes: Uint8Array, n = bytes.length) => new TextDecoder().decode(bytes.subarray(0, n));

function stl(name: string, bytes: Uint8Array): Float32Array {
  const head = text(bytes, Math.min(bytes.length, 512)).trimStart();
  const looksAscii = head.startsWith('solid') && /facet|endsolid/.test(text(bytes, Math.min(bytes.length, 4096)));
  if (bytes.length >= 84) {
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    const count = view.getUint32(80, true);
    const need = 84 + 50 * count;
    if (need === bytes.length) return binaryStl(view, count);
    if (!looksAscii) {
      throw new MeshFileError(`${name}: its header claims ${count.toLocaleString('en')} triangles, which take ${mb(need)}, but the file holds ${mb(bytes.length)} (truncated, or not an STL)`);
    }
  } else if (!looksAscii) throw new MeshFileError(`${name} is ${bytes.length} bytes: too short for a binary STL (84 bytes of header) and not ASCII STL`);
  if (!/facet/.test(text(bytes))) throw new MeshFileError(`${name} holds no triangles`);
  // three.js's loader reads a binary header's worth of bytes first: a short ASCII file is padded to it.
  const geometry = new STLLoader().parse(`${text(bytes)}${' '.repeat(100)}`);
  return soupOf(geometryRoot(geometry), name);
}

/** A binary STL's triangles (nine floats each), or null when the bytes are not one (a size its header's count does not give). */
export function readBinaryStl(bytes: Uint8Array): Float32Array | null {
  if (bytes.length < 84) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const count = view.getUint32(80, true);
  return 84 + 50 * count === bytes.length ? binaryStl(view, count) : null;
}

function binaryStl(view: DataView, count: number): Float32Array {
  const soup = new Float32Array(count * 9);
  for (let t = 0; t < count; t++) {
    const at = 84 + t * 50 + 12;
    for (let k = 0; k < 9; k++) soup[t * 9 + k] = view.getFloat32(at + k * 4, true);
  }
  return soup;
}

/** OBJ: faces are checked against the vertices before three.js reads the file, which would make NaN of a bad index. */
function obj(name: string, bytes: Uint8Array): Float32Array {
  const source = text(bytes);
  let vertices = 0;
  const lines = source.split(/\r?\n/);
  for (let l = 0; l < lines.length; l++) {
    const line = lines[l]!.trim();
    if (line.startsWith('v ')) {
      vertices++;
      for (const part of line.slice(2).trim().split(/\s+/).slice(0, 3)) {
        const v = Number(part);
        if (!Number.isFinite(v) || Math.abs(v) > MAX_COORDINATE) {
          const what = Number.isNaN(v) ? `${part}, not a number` : !Number.isFinite(v) || Math.abs(v) > 3.4e38 ? `${part}, past the float range` : part;
          throw new MeshFileError(`${name}, line ${l + 1}: vertex ${vertices} has the coordinate ${what}; coordinates must be finite and within ±${MAX_COORDINATE}`);
        }
      }
    }
    else if (line.startsWith('f ')) {
      for (const part of line.slice(2).trim().split(/\s+/)) {
        const i = Number.parseInt(part.split('/')[0]!, 10);
        const resolved = i < 0 ? vertices + 1 + i : i;
        if (!Number.isInteger(i) || i === 0 || resolved < 1 || resolved > vertices) {
          throw new MeshFileError(`${name}, line ${l + 1}: the face names vertex ${part.split('/')[0]}, but ${vertices} vertices are defined before it`);
        }
      }
    }
  }
  return soupOf(new OBJLoader().parse(source), name);
}

async function gltf(name: string, bytes: Uint8Array): Promise<Object3D> {
  if (name.toLowerCase().endsWith('.gltf')) {
    let json: { buffers?: { uri?: string }[]; images?: { uri?: string }[] };
    try {
      json = JSON.parse(text(bytes));
    } catch (e) {
      throw new MeshFileError(`${name} is not glTF JSON: ${(e as Error).message}`);
    }
    const external = [...(json.buffers ?? []), ...(json.images ?? [])].find((b) => b.uri !== undefined && !b.uri.startsWith('data:'));
    if (external) throw new MeshFileError(`${name} refers to the external file ${external.uri}; export it as .glb, or as .gltf with embedded buffers`);
  }
  const loaded = await new GLTFLoader().parseAsync(copyBuffer(bytes), '');
  return loaded.scene;
}

function geometryRoot(g: BufferGeometry): Object3D {
  return new Mesh(g);
}

/** Every mesh under `root` as world-space triangles. */
function soupOf(root: Object3D, name: string): Float32Array {
  root.updateMatrixWorld(true);
  const parts: Float32Array[] = [];
  root.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    let g = o.geometry as BufferGeometry;
    const position = g.getAttribute('position');
    if (!position) return;
    if (g.index) g = g.toNonIndexed();
    else g = g.clone();
    g.applyMatrix4(o.matrixWorld);
    const p = g.getAttribute('position');
    const n = p.count - (p.count % 3);
    const out = new Float32Array(n * 3);
    for (let i = 0; i < n; i++) { out[i * 3] = p.getX(i); out[i * 3 + 1] = p.getY(i); out[i * 3 + 2] = p.getZ(i); }
    parts.push(out);
  });
  if (parts.length === 0) throw new MeshFileError(`${name} has no triangle mesh with vertex positions in it`);
  const total = parts.reduce((s, p) => s + p.length, 0);
  const soup = new Float32Array(total);
  let at = 0;
  for (const p of parts) { soup.set(p, at); at += p.length; }
  return soup;
}
