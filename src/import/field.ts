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

/** The grid a mesh gets, before any sample: its box, size, cell and band. Throws RangeError as meshField does. */
export function planFor(mesh: TriangleMesh, resolution = DEFAULT_RESOLUTION): ReturnType<typeof gridPlan> {
  const P = mesh.positions;
  if (mesh.indices.length < 3) throw new RangeError('the mesh has no triangles');
  const bmin = [Infinity, Infinity, Infinity], bmax = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < P.length; i += 3) {
    for (let k = 0; k < 3; k++) { bmin[k] = Math.min(bmin[k]!, P[i + k]!); bmax[k] = Math.max(bmax[k]!, P[i + k]!); }
  }
  const plan = gridPlan(bmin, bmax, resolution);
  const [nx, ny, nz] = plan.size;
  if (nx * ny * nz > MAX_GRID_SAMPLES) throw new RangeError(`the grid would be ${nx} × ${ny} × ${nz} samples; a grid holds at most ${MAX_GRID_SAMPLES}`);
  return plan;
}

/** Blocks of 4³ samples along each axis of a grid. */
export const blocksOf = (size: readonly number[]): [number, number, number] =>
  [Math.ceil(size[0]! / BLOCK), Math.ceil(size[1]! / BLOCK), Math.ceil(size[2]! / BLOCK)];

/**
 * One mesh's distance and winding queries, and the grid's passes over
 * slabs of blocks (kb0 <= kb < kb1 along z), so that workers can share the
 * grid between them (cli/importWorkers.ts): first `blocks` (each block far,
 * near or crossed, and its centre's winding number), then, once every
 * block is known (an open sheet has none inside), `samples`.
 */
export class FieldSlabs {
  readonly plan: ReturnType<typeof gridPlan>;
  readonly blocks3: [number, number, number];
  /** Per block: 0 far, 1 near but not crossed, 2 crossed; and its centre's winding number. */
  readonly kind: Uint8Array;
  readonly blockWinding: Float32Array;
  /** Per sample: the unsigned distance (clamped), and whether it is inside. */
  readonly unsigned: Float32Array;
  readonly inside: Uint8Array;
  exactSamples = 0;
  windingQueries = 0;
  private readonly bvh: MeshBVH;
  private readonly winding: WindingTree;
  private readonly geometry: BufferGeometry;
  private readonly at = new Vector3();
  private readonly hit = { point: new Vector3(), distance: 0, faceIndex: 0 };

  constructor(mesh: TriangleMesh, resolution: number) {
    this.plan = planFor(mesh, resolution);
    const [nx, ny, nz] = this.plan.size;
    this.blocks3 = blocksOf(this.plan.size);
    const [bx, by, bz] = this.blocks3;
    this.kind = new Uint8Array(bx * by * bz);
    this.blockWinding = new Float32Array(bx * by * bz);
    this.unsigned = new Float32Array(nx * ny * nz).fill(this.plan.band);
    this.inside = new Uint8Array(nx * ny * nz);
    this.geometry = new BufferGeometry();
    this.geometry.setAttribute('position', new BufferAttribute(mesh.positions, 3));
    // The BVH reorders the index in place (a copy: the caller's stays as it was); the winding tree reads it after.
    this.geometry.setIndex(new BufferAttribute(mesh.indices.slice(), 1));
    this.bvh = new MeshBVH(this.geometry, { targetLeafSize: 8 });
    this.winding = new WindingTree(this.bvh, mesh.positions, this.geometry.index!.array as Uint32Array);
  }

  private distance(x: number, y: number, z: number, max: number): number {
    this.at.set(x, y, z);
    const r = this.bvh.closestPointToPoint(this.at, this.hit as never, 0, max);
    return r ? r.distance : Infinity;
  }

  /** Classifies the blocks of slabs kb0..kb1 and takes their centres' winding numbers. */
  blocks(kb0: number, kb1: number, tick?: (kb: number) => void): void {
    const [nx, ny, nz] = this.plan.size;
    const [bx, by] = this.blocks3;
    const { cell, band } = this.plan;
    const [x0, y0, z0] = this.plan.min;
    for (let kb = kb0; kb < kb1; kb++) {
      tick?.(kb);
      for (let jb = 0; jb < by; jb++) {
        for (let ib = 0; ib < bx; ib++) {
          const b = ib + bx * (jb + by * kb);
          const i1 = Math.min(nx, ib * BLOCK + BLOCK) - 1, j1 = Math.min(ny, jb * BLOCK + BLOCK) - 1, k1 = Math.min(nz, kb * BLOCK + BLOCK) - 1;
          const cx = x0 + ((ib * BLOCK + i1) / 2) * cell, cy = y0 + ((jb * BLOCK + j1) / 2) * cell, cz = z0 + ((kb * BLOCK + k1) / 2) * cell;
          const radius = (Math.hypot(i1 - ib * BLOCK, j1 - jb * BLOCK, k1 - kb * BLOCK) / 2) * cell;
          const d = this.distance(cx, cy, cz, band + radius);
          this.blockWinding[b] = this.winding.at(cx, cy, cz);
          this.windingQueries++;
          this.kind[b] = d >= band + radius ? 0 : d > radius ? 1 : 2;
        }
      }
    }
  }

  /** The samples of slabs kb0..kb1 (every block classified first); `halfShell` > 0 for a sheet taken as a shell. */
  samples(kb0: number, kb1: number, asShell: boolean, halfShell: number, tick?: (kb: number) => void): void {
    const [nx, ny, nz] = this.plan.size;
    const [bx, by] = this.blocks3;
    const { cell, band } = this.plan;
    const [x0, y0, z0] = this.plan.min;
    const reach = band + halfShell;
    for (let kb = kb0; kb < kb1; kb++) {
      tick?.(kb);
      for (let jb = 0; jb < by; jb++) {
        for (let ib = 0; ib < bx; ib++) {
          const b = ib + bx * (jb + by * kb);
          const blockInside = !asShell && this.blockWinding[b]! > 0.5 ? 1 : 0;
          for (let k = kb * BLOCK; k < Math.min(nz, kb * BLOCK + BLOCK); k++) {
            for (let j = jb * BLOCK; j < Math.min(ny, jb * BLOCK + BLOCK); j++) {
              // Along a row, the distance grows at most a cell from one sample to the next: that bound
              // prunes the closest-point search (three-mesh-bvh skips nodes farther than it).
              let previous = Infinity;
              for (let i = ib * BLOCK; i < Math.min(nx, ib * BLOCK + BLOCK); i++) {
                const s = i + nx * (j + ny * k);
                if (this.kind[b] === 0) { this.inside[s] = blockInside; continue; }
                const x = x0 + i * cell, y = y0 + j * cell, z = z0 + k * cell;
                let d = this.distance(x, y, z, Math.min(reach, previous + cell * 1.0001));
                if (d === Infinity && previous + cell < reach) d = this.distance(x, y, z, reach);
                previous = d;
                this.exactSamples++;
                this.unsigned[s] = Math.min(d, reach);
                if (asShell) continue;
                if (this.kind[b] === 1) this.inside[s] = blockInside;
                else { this.inside[s] = this.winding.at(x, y, z) > 0.5 ? 1 : 0; this.windingQueries++; }
              }
            }
          }
        }
      }
    }
  }

  dispose(): void {
    this.geometry.dispose();
  }
}

/** Whether a mesh is taken as a shell: open, and no block centre sees inside it. */
export function isSheet(closed: boolean, blockWinding: Float32Array): boolean {
  if (closed) return false;
  for (let b = 0; b < blockWinding.length; b++) if (blockWinding[b]! > 0.5) return false;
  return true;
}

/** The grid from its samples' unsigned distances and sides: quantised (rounded down), deflated, base64. */
export function finishGrid(
  plan: ReturnType<typeof gridPlan>, unsigned: Float32Array, inside: Uint8Array, asShell: boolean, halfShell: number,
  triangles: number, closed: boolean, file?: string,
): MeshGrid {
  const samples = new Uint8Array(unsigned.length);
  for (let s = 0; s < samples.length; s++) {
    const d = asShell ? unsigned[s]! - halfShell : inside[s] ? -unsigned[s]! : unsigned[s]!;
    samples[s] = quantise(d, plan.band);
  }
  return Object.freeze({
    size: Object.freeze(plan.size), min: Object.freeze(plan.min), max: Object.freeze(plan.max), band: plan.band,
    encoding: GRID_ENCODING, data: encodeGridSamples(samples), triangles, closed,
    ...(file ? { file } : {}), ...(asShell ? { shell: halfShell * 2 } : {}),
  }) as MeshGrid;
}

/** The signed distance grid of a mesh, on this thread. Throws RangeError for a resolution out of range or a mesh of no extent. */
export function meshField(mesh: TriangleMesh, options: FieldOptions = {}): FieldReport {
  const start = performance.now();
  const f = new FieldSlabs(mesh, options.resolution ?? DEFAULT_RESOLUTION);
  const closed = isClosed(mesh);
  const bz = f.blocks3[2];
  const tick = (share: number, offset: number) => (kb: number) => {
    if (options.signal?.aborted) throw abortError();
    options.onProgress?.(offset + (kb / bz) * share);
  };
  f.blocks(0, bz, tick(0.3, 0));
  // An open mesh that no block centre sees inside is a sheet: a shell of it, not a solid.
  const asShell = isSheet(closed, f.blockWinding);
  const halfShell = asShell ? (options.shell ?? SHELL_CELLS * f.plan.cell) / 2 : 0;
  f.samples(0, bz, asShell, halfShell, tick(0.7, 0.3));
  f.dispose();
  const grid = finishGrid(f.plan, f.unsigned, f.inside, asShell, halfShell, mesh.indices.length / 3, closed, options.file);
  options.onProgress?.(1);
  return { grid, closed, shell: asShell, exactSamples: f.exactSamples, windingQueries: f.windingQueries, milliseconds: performance.now() - start };
}
