/**
 * An imported mesh's distance grid, as a `mesh` node holds it (format
 * version 7, docs/scene-format.md and docs/import.md): the samples,
 * quantised to one byte each, compressed with deflate (fflate) and written
 * as base64, with the box they span and what the import found.
 *
 * Sample (i, j, k) lies at min + (i, j, k) (max - min) / (size - 1); byte
 * i + size[0] (j + size[1] k) holds it as q in 0..255 for the distance
 * (q / 255 * 2 - 1) * band, rounded down when stored so that the stored
 * value never exceeds the distance.
 */
import { inflateSync, strToU8 } from 'fflate';
import type { GridInfo } from '../ops/index.ts';

export const GRID_ENCODING = 'u8-deflate-base64';

export interface MeshGrid extends GridInfo {
  readonly encoding: typeof GRID_ENCODING;
  /** The samples: base64 of the deflated bytes. */
  readonly data: string;
  /** Triangles of the mesh it was made from. */
  readonly triangles: number;
  /** Whether that mesh was closed (every edge shared by two triangles). */
  readonly closed: boolean;
  /** The file's name (no folders), for the inspector. */
  readonly file?: string;
  /**
   * An open sheet (no inside) imported as a shell this thick: the samples
   * are the unsigned distance less half of it.
   */
  readonly shell?: number;
}

/** Fewest and most samples along one axis. */
export const MIN_GRID_AXIS = 4;
export const MAX_GRID_AXIS = 512;
/** Most samples in one grid (256³). */
export const MAX_GRID_SAMPLES = 256 ** 3;
/** Longest `data`, in characters (48 MiB of base64). */
export const MAX_GRID_DATA = 48 * 2 ** 20;
/**
 * The atlas stacks every distinct grid of a document along z: their depths
 * together at most this (WebGPU's guaranteed 3D texture size).
 */
export const MAX_ATLAS_DEPTH = 2048;

/** The byte a distance is stored as: rounded down, so that it never reads larger. */
export function quantise(d: number, band: number): number {
  const q = Math.floor(((d / band + 1) / 2) * 255);
  return q < 0 ? 0 : q > 255 ? 255 : q;
}

/** The distance a stored byte stands for. */
export function dequantise(q: number, band: number): number {
  return (q / 255 * 2 - 1) * band;
}

const decoded = new Map<string, Uint8Array>();
const DECODED_KEPT = 8;

/**
 * The samples of a grid (shared and cached: do not write to them). Throws
 * with what is wrong when `data` is not base64 of deflated bytes, or holds
 * another count than its size says.
 */
export function decodeGridSamples(grid: Pick<MeshGrid, 'data' | 'size'>): Uint8Array {
  const hit = decoded.get(grid.data);
  const count = grid.size[0] * grid.size[1] * grid.size[2];
  if (hit && hit.length === count) return hit;
  let bytes: Uint8Array;
  try {
    bytes = inflateSync(strToU8(atob(grid.data), true), { out: new Uint8Array(count) });
  } catch (e) {
    throw new Error(`the grid's data is not base64 of deflated bytes (${(e as Error).message})`);
  }
  if (bytes.length !== count) throw new Error(`the grid's data holds ${bytes.length} samples; its size ${grid.size.join(' × ')} needs ${count}`);
  decoded.set(grid.data, bytes);
  while (decoded.size > DECODED_KEPT) decoded.delete(decoded.keys().next().value!);
  return bytes;
}

/** Bytes the GPU holds for a grid (one per sample). */
export const gridBytes = (g: Pick<GridInfo, 'size'>): number => g.size[0] * g.size[1] * g.size[2];

/** The grid's cell: the spacing of its samples on each axis. */
export function gridCell(g: GridInfo): [number, number, number] {
  return [0, 1, 2].map((i) => (g.max[i]! - g.min[i]!) / (g.size[i]! - 1)) as [number, number, number];
}

interface Failer {
  fail(path: string, message: string): void;
}

const describe = (v: unknown): string => (typeof v === 'string' ? JSON.stringify(v.length > 40 ? `${v.slice(0, 40)}…` : v) : JSON.stringify(v) ?? String(v));

/** Checks a parsed `grid` field; reports each problem at its path and returns the grid, or null. */
export function checkMeshGrid(c: Failer, v: unknown, path: string): MeshGrid | null {
  if (typeof v !== 'object' || v === null || Array.isArray(v)) {
    c.fail(path, `an imported mesh holds its grid here, an object; got ${describe(v)}`);
    return null;
  }
  const o = v as Record<string, unknown>;
  let ok = true;
  const bad = (field: string, message: string) => { c.fail(`${path}.${field}`, message); ok = false; };
  const known = ['size', 'min', 'max', 'band', 'encoding', 'data', 'triangles', 'closed', 'file', 'shell'];
  for (const k of Object.keys(o)) if (!known.includes(k)) bad(k, `is not a field of a grid (known: ${known.join(', ')})`);
  const vec = (field: string, int: boolean): number[] | null => {
    const x = o[field];
    if (!Array.isArray(x) || x.length !== 3 || !x.every((n) => typeof n === 'number' && Number.isFinite(n) && (!int || Number.isInteger(n)))) {
      bad(field, `must be three ${int ? 'whole numbers' : 'finite numbers'}, got ${describe(x)}`);
      return null;
    }
    return x as number[];
  };
  const size = vec('size', true), min = vec('min', false), max = vec('max', false);
  if (size) {
    if (size.some((n) => n < MIN_GRID_AXIS || n > MAX_GRID_AXIS)) bad('size', `each axis holds ${MIN_GRID_AXIS} to ${MAX_GRID_AXIS} samples, got ${size.join(' × ')}`);
    else if (size[0]! * size[1]! * size[2]! > MAX_GRID_SAMPLES) bad('size', `${size.join(' × ')} is ${size[0]! * size[1]! * size[2]!} samples; a grid holds at most ${MAX_GRID_SAMPLES} (256³)`);
  }
  if (min && max && min.some((m, i) => !(m < max[i]!))) bad('max', 'must be above min on every axis');
  if ([...(min ?? []), ...(max ?? [])].some((x) => Math.abs(x) > 1e6)) bad('min', 'the grid box lies within ±1e6');
  if (typeof o.band !== 'number' || !(o.band > 0) || !Number.isFinite(o.band)) bad('band', `must be a positive number, got ${describe(o.band)}`);
  if (o.encoding !== GRID_ENCODING) bad('encoding', `must be "${GRID_ENCODING}", got ${describe(o.encoding)}`);
  if (typeof o.triangles !== 'number' || !Number.isInteger(o.triangles) || o.triangles < 1) bad('triangles', `must be a whole number of at least 1, got ${describe(o.triangles)}`);
  if (typeof o.closed !== 'boolean') bad('closed', `must be true or false, got ${describe(o.closed)}`);
  if (o.file !== undefined && (typeof o.file !== 'string' || o.file.length > 200)) bad('file', 'must be a file name of at most 200 characters');
  if (o.shell !== undefined && (typeof o.shell !== 'number' || !(o.shell > 0) || !Number.isFinite(o.shell))) bad('shell', `must be a positive thickness, got ${describe(o.shell)}`);
  if (typeof o.data !== 'string') bad('data', `must be the samples as base64, got ${describe(o.data)}`);
  else if (o.data.length > MAX_GRID_DATA) bad('data', `is ${o.data.length} characters; a grid's data holds at most ${MAX_GRID_DATA}`);
  else if (ok && size) {
    try {
      decodeGridSamples({ data: o.data, size: size as [number, number, number] });
    } catch (e) {
      bad('data', (e as Error).message);
    }
  }
  if (!ok) return null;
  return Object.freeze({
    size: Object.freeze(size!) as unknown as MeshGrid['size'], min: Object.freeze(min!) as unknown as MeshGrid['min'], max: Object.freeze(max!) as unknown as MeshGrid['max'],
    band: o.band as number, encoding: GRID_ENCODING, data: o.data as string, triangles: o.triangles as number, closed: o.closed as boolean,
    ...(typeof o.file === 'string' ? { file: o.file } : {}), ...(typeof o.shell === 'number' ? { shell: o.shell } : {}),
  });
}
