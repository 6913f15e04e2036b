/**
 * A triangle mesh to a signed distance grid (docs/import.md):
 *  - the distance of each sample is exact, to the triangles, through
 *    three-mesh-bvh's closest-point query, and clamped to the band;
 *  - the sign is the generalized winding number (winding.ts), so holes,
 *    flipped triangles and duplicate sheets still get the right inside;
 *  - samples go in blocks of 4³: a block whose centre is farther from the
 *    mesh than the band and its own radius is all ±band, with one winding
 *    number; a block the surface cannot cross keeps one sign; only blocks
 *    the surface may cross take a winding number per sample.
 * No DOM: the CLI runs it in Node, the editor in a worker.
 */
import { BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { GRID_ENCODING, MAX_GRID_AXIS, MAX_GRID_SAMPLES, MIN_GRID_AXIS, quantise, type MeshGrid } from '../scene/index.ts';
import { WindingTree } from './winding.ts';
import { deflateSync, strFromU8 } from 'fflate';

/**
 * Samples (one byte each, x fastest) as the `data` of a grid: deflated, base64 (scene/meshGrid.ts
 * reads it; encoding lives here, so the viewer, which only reads grids, ships no deflate).
 */
export function encodeGridSamples(samples: Uint8Array): string {
  const packed = deflateSync(samples, { level: 6 });
  let out = '';
  // btoa takes a binary string; built in pieces so no argument list grows past the engine's limit.
  for (let i = 0; i < packed.length; i += 0x8000) out += strFromU8(packed.subarray(i, i + 0x8000), true);
  return btoa(out);
}

/** The band, in cells: samples hold distances up to this far, so the march steps at most this inside the grid. */
export const BAND_CELLS = 6;
/** Cells around the mesh's box: past the band, so the grid's border reads +band everywhere. */
export const MARGIN_CELLS = BAND_CELLS + 1;
/** The resolution an import takes unless told: samples along the grid's longest axis. */
export const DEFAULT_RESOLUTION = 128;
/** An open sheet's shell, in cells, unless told. */
export const SHELL_CELLS = 2;

const BLOCK = 4;

/** A welded triangle mesh: vertices (x, y, z each) and three indices a triangle. */
export interface TriangleMesh {
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
}

export interface FieldOptions {
  /** Samples along the longest axis of the grid (its box is the mesh's and a margin). */
  readonly resolution?: number;
  /** Called now and then with the share done, 0..1. */
  readonly onProgress?: (done: number) => void;
  /** Stops the work (throws an AbortError) when aborted. */
  readonly signal?: AbortSignal;
  /** Thickness of the shell an open sheet becomes (scene units; default SHELL_CELLS cells). */
  readonly shell?: number;
  /** The file's name, kept in the grid. */
  readonly file?: string;
}

export interface FieldReport {
  readonly grid: MeshGrid;
  /** Every edge is shared by exactly two triangles. */
  readonly closed: boolean;
  /** Imported as a shell: an open mesh with no inside (no sample's winding number reached 1/2). */
  readonly shell: boolean;
  /** Samples whose distance was computed exactly (the rest were known to be past the band). */
  readonly exactSamples: number;
  readonly windingQueries: number;
  readonly milliseconds: number;
}

/** The grid a mesh of this box gets at a resolution: size, box and band. */
export function gridPlan(min: readonly number[], max: readonly number[], resolution: number): { size: [number, number, number]; min: [number, number, number]; max: [number, number, number]; cell: number; band: number } {
  if (!Number.isInteger(resolution) || resolution < 2 * MARGIN_CELLS + MIN_GRID_AXIS || resolution > MAX_GRID_AXIS) {
    throw new RangeError(`the resolution must be a whole number from ${2 * MARGIN_CELLS + MIN_GRID_AXIS} to ${MAX_GRID_AXIS}, got ${resolution}`);
  }
  const extent = [0, 1, 2].map((i) => max[i]! - min[i]!);
  const longest = Math.max(...extent);
  if (!(longest > 0)) throw new RangeError('the mesh has no extent: all its vertices are one point');
  const cell = longest / (resolution - 1 - 2 * MARGIN_CELLS);
  const size = extent.map((e) => Math.max(MIN_GRID_AXIS, Math.ceil(e / cell - 1e-9) + 1 + 2 * MARGIN_CELLS)) as [number, number, number];
  const lo = [0, 1, 2].map((i) => (min[i]! + max[i]!) / 2 - ((size[i]! - 1) * cell) / 2) as [number, number, number];
  const hi = [0, 1, 2].map((i) => lo[i]! + (size[i]! - 1) * cell) as [number, number, number];
  return { size, min: lo, max: hi, cell, band: BAND_CELLS * cell };
}

/** Bytes and a rough time an import at this resolution takes, for the dialog. */
export function gridCost(min: readonly number[], max: readonly number[], resolution: number): { size: [number, number, number]; bytes: number } {
  const { size } = gridPlan(min, max, resolution);
  return { size, bytes: size[0] * size[1] * size[2] };
}

/** Every edge shared by exactly two triangles, each way once (closed and consistently wound). */
export function isClosed(mesh: TriangleMesh): boolean {
  const I = mesh.indices;
  const edges = new Map<number, number>();
  const n = mesh.positions.length / 3;
  for (let t = 0; t < I.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = I[t + k]!, b = I[t + ((k + 1) % 3)]!;
      const key = a * n + b;
      edges.set(key, (edges.get(key) ?? 0) + 1);
    }
  }
  for (const [key, count] of edges) {
    const a = Math.floor(key / n), b = key % n;
    if (count !== 1 || edges.get(b * n + a) !== 1) return false;
  }
  return true;
}

const abortError = () => Object.assign(new Error('the import was cancelled'), { name: 'AbortError' });

/** The signed distance grid of a mesh. Throws RangeError for a resolution out of range or a mesh of no extent. */
export function meshField(mesh: TriangleMesh, options: FieldOptions = {}): FieldReport {
  const start = performance.now();
  const P = mesh.positions;
  const triangles = mesh.indices.length / 3;
  if (triangles < 1) throw new RangeError('the mesh has no triangles');
  const bmin = [Infinity, Infinity, Infinity], bmax = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i += 3) {
    for (let k = 0; k < 3; k++) { bmin[k] = Math.min(bmin[k]!, P[i + k]!); bmax[k] = Math.max(bmax[k]!, P[i + k]!); }
  }
  const plan = gridPlan(bmin, bmax, options.resolution ?? DEFAULT_RESOLUTION);
  const [nx, ny, nz] = plan.size;
  if (nx * ny * nz > MAX_GRID_SAMPLES) throw new RangeError(`the grid would be ${nx} × ${ny} × ${nz} samples; a grid holds at most ${MAX_GRID_SAMPLES}`);
  const { cell, band } = plan;

  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(P, 3));
  geometry.setIndex(new BufferAttribute(mesh.indices, 1));
  const bvh = new MeshBVH(geometry, { targetLeafSize: 8 });
  // The BVH reorders the index in place: the winding tree reads it after.
  const winding = new WindingTree(bvh, P, geometry.index!.array as Uint32Array);
  const closed = isClosed({ positions: P, indices: geometry.index!.array as Uint32Array });

  const at = new Vector3();
  const hit = { point: new Vector3(), distance: 0, faceIndex: 0 };
  const distance = (x: number, y: number, z: number, max: number): number => {
    at.set(x, y, z);
    const r = bvh.closestPointToPoint(at, hit as never, 0, max);
    return r ? r.distance : Infinity;
  };

  const bx = Math.ceil(nx / BLOCK), by = Math.ceil(ny / BLOCK), bz = Math.ceil(nz / BLOCK);
  const unsigned = new Float32Array(nx * ny * nz).fill(band);
  const inside = new Uint8Array(nx * ny * nz);
  // Per block: 0 far, 1 near but not crossed, 2 crossed; and its centre's winding number.
  let exactSamples = 0, windingQueries = 0;
  const blockWinding = new Float32Array(bx * by * bz);
  const kind = new Uint8Array(bx * by * bz);
  const x0 = plan.min[0], y0 = plan.min[1], z0 = plan.min[2];
  for (let kb = 0; kb < bz; kb++) {
    if (options.signal?.aborted) throw abortError();
    options.onProgress?.(kb / bz * 0.3);
    for (let jb = 0; jb < by; jb++) {
      for (let ib = 0; ib < bx; ib++) {
        const b = ib + bx * (jb + by * kb);
        const i1 = Math.min(nx, ib * BLOCK + BLOCK) - 1, j1 = Math.min(ny, jb * BLOCK + BLOCK) - 1, k1 = Math.min(nz, kb * BLOCK + BLOCK) - 1;
        const cx = x0 + ((ib * BLOCK + i1) / 2) * cell, cy = y0 + ((jb * BLOCK + j1) / 2) * cell, cz = z0 + ((kb * BLOCK + k1) / 2) * cell;
        const radius = (Math.hypot(i1 - ib * BLOCK, j1 - jb * BLOCK, k1 - kb * BLOCK) / 2) * cell;
        const d = distance(cx, cy, cz, band + radius);
        blockWinding[b] = winding.at(cx, cy, cz);
        windingQueries++;
        kind[b] = d >= band + radius ? 0 : d > radius ? 1 : 2;
      }
    }
  }
  // An open mesh that no block centre sees inside is a sheet: a shell of it, not a solid.
  let anyInside = false;
  for (let b = 0; b < blockWinding.length && !anyInside; b++) anyInside = blockWinding[b]! > 0.5;
  const asShell = !closed && !anyInside;
  const halfShell = asShell ? (options.shell ?? SHELL_CELLS * cell) / 2 : 0;

  for (let kb = 0; kb < bz; kb++) {
    if (options.signal?.aborted) throw abortError();
    options.onProgress?.(0.3 + (kb / bz) * 0.7);
    for (let jb = 0; jb < by; jb++) {
      for (let ib = 0; ib < bx; ib++) {
        const b = ib + bx * (jb + by * kb);
        const blockInside = !asShell && blockWinding[b]! > 0.5 ? 1 : 0;
        for (let k = kb * BLOCK; k < Math.min(nz, kb * BLOCK + BLOCK); k++) {
          for (let j = jb * BLOCK; j < Math.min(ny, jb * BLOCK + BLOCK); j++) {
            for (let i = ib * BLOCK; i < Math.min(nx, ib * BLOCK + BLOCK); i++) {
              const s = i + nx * (j + ny * k);
              if (kind[b] === 0) { inside[s] = blockInside; continue; }
              const x = x0 + i * cell, y = y0 + j * cell, z = z0 + k * cell;
              const d = distance(x, y, z, band + halfShell);
              exactSamples++;
              unsigned[s] = Math.min(d, band + halfShell);
              if (asShell) continue;
              if (kind[b] === 1) inside[s] = blockInside;
              else { inside[s] = winding.at(x, y, z) > 0.5 ? 1 : 0; windingQueries++; }
            }
          }
        }
      }
    }
  }
  const samples = new Uint8Array(nx * ny * nz);
  for (let s = 0; s < samples.length; s++) {
    const d = asShell ? unsigned[s]! - halfShell : inside[s] ? -unsigned[s]! : unsigned[s]!;
    samples[s] = quantise(d, band);
  }
  geometry.dispose();
  const grid: MeshGrid = Object.freeze({
    size: Object.freeze(plan.size), min: Object.freeze(plan.min), max: Object.freeze(plan.max), band,
    encoding: GRID_ENCODING, data: encodeGridSamples(samples), triangles, closed,
    ...(options.file ? { file: options.file } : {}), ...(asShell ? { shell: halfShell * 2 } : {}),
  }) as MeshGrid;
  options.onProgress?.(1);
  return { grid, closed, shell: asShell, exactSamples, windingQueries, milliseconds: performance.now() - start };
}
