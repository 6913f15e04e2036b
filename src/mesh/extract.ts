/**
 * Surface extraction: a closed, welded, 2-manifold triangle mesh of a
 * field's zero set inside a box, by marching tetrahedra over a sparse grid.
 *
 * - **Sparse**: the grid is cut into bricks of BRICK cells. The field is a
 *   distance bound, so a brick whose centre is farther from the surface than
 *   its half-diagonal holds none and is never sampled (coarse blocks of
 *   BLOCK bricks are tested first). Only bricks near the surface are sampled.
 * - **Watertight and manifold by construction**: each cube is cut into six
 *   tetrahedra around its main diagonal (Kuhn's triangulation, which meets
 *   itself across every face), and the surface is the zero set of the field
 *   interpolated linearly on each tetrahedron: a piecewise-linear level set
 *   of a function with no zero at a sample (zero counts as outside), which is
 *   always a 2-manifold. A vertex is made once per grid edge (welded by its
 *   edge), and each triangle faces from the inside to the outside.
 * - **Closed at the box**: samples on the box's faces count as outside, so a
 *   shape the box cuts (a ground plane, endless repetition) is closed there.
 * - **Accurate**: each vertex starts where the line between its edge's two
 *   samples crosses zero, then moves along the edge by a few steps of false
 *   position on the field itself, clamped inside the edge.
 *
 * No DOM and no GPU: the field is a function over batches of points, so a
 * caller can evaluate it with the JavaScript target (workers in Node or a
 * browser) or with a GPU compute pass.
 */

/** Evaluates the field at `count` points (x, y, z interleaved in `points`) into `out`. */
export type FieldBatch = (points: Float32Array, out: Float32Array, count: number) => void | Promise<void>;

export interface Box {
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
}

export interface ExtractOptions {
  readonly bounds: Box;
  /** Cells along the longest side of the box (default 128). */
  readonly resolution?: number;
  /** Called as work proceeds, with the share done (0..1). */
  readonly onProgress?: (done: number) => void;
  readonly signal?: AbortSignal;
}

export interface Mesh {
  /** x, y, z per vertex. */
  readonly positions: Float32Array;
  /** Three vertex indices per triangle, counter-clockwise seen from outside. */
  readonly indices: Uint32Array;
}

export interface ExtractFigures {
  readonly cells: readonly [number, number, number];
  readonly cellSize: number;
  /** Samples the field was evaluated at (brick and block centres, brick samples, vertex refinement). */
  readonly samplesEvaluated: number;
  /** Grid samples never evaluated because their brick held no surface. */
  readonly samplesSkipped: number;
}

/** Cells per brick side, and bricks per coarse block side. */
export const BRICK = 8;
export const BLOCK = 4;
/** False-position steps per vertex. */
const REFINE_STEPS = 5;
/** A vertex stays this far (share of the edge) from either end, so no triangle degenerates. */
const EDGE_MARGIN = 1e-3;

export class MeshCancelled extends Error {
  override readonly name = 'MeshCancelled';
  constructor() { super('the mesh export was cancelled'); }
}

// The cube's corners, bit 0: +x, bit 1: +y, bit 2: +z. Kuhn's six tetrahedra: each is a path
// from corner 0 to corner 7 that adds one axis at a time.
const TETS: readonly (readonly [number, number, number, number])[] = [
  [0, 1, 3, 7], [0, 1, 5, 7], [0, 2, 3, 7], [0, 2, 6, 7], [0, 4, 5, 7], [0, 4, 6, 7],
];

/** Grid dimensions for a box and a resolution (cells along its longest side). */
export function gridFor(bounds: Box, resolution: number): { cells: [number, number, number]; h: number } {
  const size = [0, 1, 2].map((a) => bounds.max[a]! - bounds.min[a]!);
  const h = Math.max(...size) / Math.max(1, Math.round(resolution));
  const cells = size.map((s) => Math.max(1, Math.ceil(s / h - 1e-9))) as [number, number, number];
  return { cells, h };
}

/** Extracts the surface. Rejects with MeshCancelled when `signal` aborts. */
export async function extractSurface(field: FieldBatch, o: ExtractOptions): Promise<{ mesh: Mesh; figures: ExtractFigures }> {
  const { cells, h } = gridFor(o.bounds, o.resolution ?? 128);
  const [nx, ny, nz] = cells;
  const sx = nx + 1, sy = ny + 1, sz = nz + 1;
  const origin = o.bounds.min;
  const bx = Math.ceil(nx / BRICK), by = Math.ceil(ny / BRICK), bz = Math.ceil(nz / BRICK);
  let evaluated = 0;
  const check = () => { if (o.signal?.aborted) throw new MeshCancelled(); };

  const evalPoints = async (pts: Float32Array, count: number): Promise<Float32Array> => {
    const out = new Float32Array(count);
    if (count > 0) await field(pts, out, count);
    evaluated += count;
    return out;
  };

  // --- which bricks can hold surface: blocks of bricks first, then bricks inside the blocks that can
  const touchesBoundary = (x0: number, y0: number, z0: number, x1: number, y1: number, z1: number) =>
    x0 === 0 || y0 === 0 || z0 === 0 || x1 >= nx || y1 >= ny || z1 >= nz;
  /** Centres of cell ranges [c0, c1) per axis, in world units, and their half-diagonal. */
  const regionTest = async (regions: [number, number, number, number, number, number][]): Promise<boolean[]> => {
    const pts = new Float32Array(regions.length * 3);
    regions.forEach((r, i) => {
      pts[i * 3] = origin[0] + ((r[0] + r[3]) / 2) * h;
      pts[i * 3 + 1] = origin[1] + ((r[1] + r[4]) / 2) * h;
      pts[i * 3 + 2] = origin[2] + ((r[2] + r[5]) / 2) * h;
    });
    const d = await evalPoints(pts, regions.length);
    return regions.map((r, i) => {
      const half = (Math.hypot(r[3] - r[0], r[4] - r[1], r[5] - r[2]) / 2) * h * 1.0001 + 1e-6;
      if (d[i]! > half) return false;
      // Deep inside: no surface, unless the box's own faces cut it (they close the mesh).
      if (d[i]! < -half) return touchesBoundary(r[0], r[1], r[2], r[3], r[4], r[5]);
      return true;
    });
  };

  const blockCells = BRICK * BLOCK;
  const blocks: [number, number, number, number, number, number][] = [];
  for (let k = 0; k < nz; k += blockCells) for (let j = 0; j < ny; j += blockCells) for (let i = 0; i < nx; i += blockCells) {
    blocks.push([i, j, k, Math.min(i + blockCells, nx), Math.min(j + blockCells, ny), Math.min(k + blockCells, nz)]);
  }
  const liveBlocks = await regionTest(blocks);
  check();
  const candidates: [number, number, number, number, number, number][] = [];
  blocks.forEach((b, bi) => {
    if (!liveBlocks[bi]) return;
    for (let k = b[2]; k < b[5]; k += BRICK) for (let j = b[1]; j < b[4]; j += BRICK) for (let i = b[0]; i < b[3]; i += BRICK) {
      candidates.push([i, j, k, Math.min(i + BRICK, nx), Math.min(j + BRICK, ny), Math.min(k + BRICK, nz)]);
    }
  });
  const liveBricks = await regionTest(candidates);
  const bricks = candidates.filter((_, i) => liveBricks[i]);
  check();

  // --- sample the live bricks (shared faces are sampled by each brick: the field is deterministic)
  const brickSide = BRICK + 1;
  const perBrick = brickSide ** 3;
  const values = new Map<number, Float32Array>();
  const brickKey = (i: number, j: number, k: number) => (Math.floor(i / BRICK) + bx * (Math.floor(j / BRICK) + by * Math.floor(k / BRICK)));
  const BATCH = 64;
  for (let start = 0; start < bricks.length; start += BATCH) {
    const batch = bricks.slice(start, start + BATCH);
    const pts = new Float32Array(batch.length * perBrick * 3);
    let n = 0;
    for (const b of batch) {
      for (let c = 0; c < brickSide; c++) for (let bj = 0; bj < brickSide; bj++) for (let a = 0; a < brickSide; a++) {
        pts[n * 3] = origin[0] + Math.min(b[0] + a, nx) * h;
        pts[n * 3 + 1] = origin[1] + Math.min(b[1] + bj, ny) * h;
        pts[n * 3 + 2] = origin[2] + Math.min(b[2] + c, nz) * h;
        n++;
      }
    }
    const d = await evalPoints(pts, n);
    batch.forEach((b, bi) => {
      const v = d.subarray(bi * perBrick, (bi + 1) * perBrick);
      // Samples on the box's faces are outside: the mesh closes where the box cuts the shape.
      for (let c = 0; c < brickSide; c++) for (let bj = 0; bj < brickSide; bj++) for (let a = 0; a < brickSide; a++) {
        const i = b[0] + a, j = b[1] + bj, k = b[2] + c;
        if (i <= 0 || j <= 0 || k <= 0 || i >= nx || j >= ny || k >= nz) v[a + brickSide * (bj + brickSide * c)] = Math.max(h, Math.abs(v[a + brickSide * (bj + brickSide * c)]!));
      }
      values.set(brickKey(b[0], b[1], b[2]), v);
    });
    o.onProgress?.(0.8 * Math.min(1, (start + BATCH) / Math.max(1, bricks.length)));
    check();
  }

  // --- march the tetrahedra of every cell of every live brick
  const vertexOf = new Map<number, number>();
  const edgeA: number[] = []; // global sample index of each vertex's inside end
  const edgeB: number[] = [];
  const edgeVa: number[] = [];
  const edgeVb: number[] = [];
  const tris: number[] = [];
  const global = (i: number, j: number, k: number) => i + sx * (j + sy * k);
  const cornerOffset = (q: number): [number, number, number] => [q & 1, (q >> 1) & 1, (q >> 2) & 1];
  /** The vertex on the edge between corners p (inside) and q (outside) of cell (i, j, k). */
  const vertex = (i: number, j: number, k: number, p: number, q: number, vp: number, vq: number): number => {
    const op = cornerOffset(p), oq = cornerOffset(q);
    const ga = global(i + op[0], j + op[1], k + op[2]), gb = global(i + oq[0], j + oq[1], k + oq[2]);
    const lo = Math.min(ga, gb);
    // The edge, by its lower sample and its direction (one of the 7 in Kuhn's triangulation).
    const dir = (op[0] ^ oq[0]) | ((op[1] ^ oq[1]) << 1) | ((op[2] ^ oq[2]) << 2);
    const key = lo * 8 + dir;
    let id = vertexOf.get(key);
    if (id === undefined) {
      id = edgeA.length;
      vertexOf.set(key, id);
      edgeA.push(ga); edgeB.push(gb); edgeVa.push(vp); edgeVb.push(vq);
    }
    return id;
  };
  const cellValues = new Float64Array(8);
  /** Where the field interpolated on the edge p-q crosses zero, in the cell's own coordinates. */
  const local = (p: number, q: number): [number, number, number] => {
    const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, cellValues[p]! / (cellValues[p]! - cellValues[q]!)));
    const op = cornerOffset(p), oq = cornerOffset(q);
    return [op[0] + (oq[0] - op[0]) * t, op[1] + (oq[1] - op[1]) * t, op[2] + (oq[2] - op[2]) * t];
  };
  /** Adds a triangle over edges (in, out), facing from the inside corners to the outside ones. */
  const triangle = (i: number, j: number, k: number, e: readonly (readonly [number, number])[], ins: readonly number[], outs: readonly number[]) => {
    const [a, b2, c] = e.map(([p, q]) => local(p, q)) as [[number, number, number], [number, number, number], [number, number, number]];
    const u = [b2[0] - a[0], b2[1] - a[1], b2[2] - a[2]], w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    const centre = (qs: readonly number[]) => [0, 1, 2].map((ax) => qs.reduce((sum, q) => sum + ((q >> ax) & 1), 0) / qs.length);
    const ci = centre(ins), co = centre(outs);
    const outward = n[0]! * (co[0]! - ci[0]!) + n[1]! * (co[1]! - ci[1]!) + n[2]! * (co[2]! - ci[2]!) >= 0;
    const ids = e.map(([p, q]) => vertex(i, j, k, p, q, cellValues[p]!, cellValues[q]!));
    if (outward) tris.push(ids[0]!, ids[1]!, ids[2]!);
    else tris.push(ids[0]!, ids[2]!, ids[1]!);
  };
  for (const [bi, b] of bricks.entries()) {
    const v = values.get(brickKey(b[0], b[1], b[2]))!;
    for (let k = b[2]; k < b[5]; k++) for (let j = b[1]; j < b[4]; j++) for (let i = b[0]; i < b[3]; i++) {
      let inside = 0;
      for (let q = 0; q < 8; q++) {
        const x = v[(i - b[0] + (q & 1)) + brickSide * ((j - b[1] + ((q >> 1) & 1)) + brickSide * (k - b[2] + ((q >> 2) & 1)))]!;
        cellValues[q] = x;
        if (x < 0) inside++;
      }
      if (inside === 0 || inside === 8) continue;
      for (const t of TETS) {
        const ins = t.filter((q) => cellValues[q]! < 0);
        if (ins.length === 0 || ins.length === 4) continue;
        const outs = t.filter((q) => cellValues[q]! >= 0);
        if (ins.length === 1) {
          triangle(i, j, k, [[ins[0]!, outs[0]!], [ins[0]!, outs[1]!], [ins[0]!, outs[2]!]], ins, outs);
        } else if (ins.length === 3) {
          triangle(i, j, k, [[ins[0]!, outs[0]!], [ins[1]!, outs[0]!], [ins[2]!, outs[0]!]], ins, outs);
        } else {
          // Two in, two out: a quad across the tetrahedron (its edges a-c, a-d, b-d, b-c), as two triangles.
          const [a, b2] = ins as [number, number];
          const [c, d] = outs as [number, number];
          triangle(i, j, k, [[a, c], [a, d], [b2, d]], ins, outs);
          triangle(i, j, k, [[a, c], [b2, d], [b2, c]], ins, outs);
        }
      }
    }
    if (bi % 64 === 0) check();
  }
  o.onProgress?.(0.9);

  // --- place each vertex: where the edge's line crosses zero, then false position on the field
  const count = edgeA.length;
  const pa = new Float64Array(count * 3), pb = new Float64Array(count * 3);
  const point = (g: number, out: Float64Array, at: number) => {
    const i = g % sx, j = Math.floor(g / sx) % sy, k = Math.floor(g / (sx * sy));
    out[at] = origin[0] + i * h; out[at + 1] = origin[1] + j * h; out[at + 2] = origin[2] + k * h;
  };
  const ta = new Float64Array(count), tb = new Float64Array(count).fill(1);
  const fa = Float64Array.from(edgeVa), fb = Float64Array.from(edgeVb);
  const tv = new Float64Array(count);
  const kept = new Uint8Array(count);
  for (let e = 0; e < count; e++) {
    point(edgeA[e]!, pa, e * 3);
    point(edgeB[e]!, pb, e * 3);
    tv[e] = fa[e]! / (fa[e]! - fb[e]!);
  }
  // Samples forced outside at the box's faces are not the field there: the crossing is where it is cut.
  const boundaryEnd = (g: number) => {
    const i = g % sx, j = Math.floor(g / sx) % sy, k = Math.floor(g / (sx * sy));
    return i <= 0 || j <= 0 || k <= 0 || i >= nx || j >= ny || k >= nz;
  };
  const refine = Array.from({ length: count }, (_, e) => !boundaryEnd(edgeA[e]!) && !boundaryEnd(edgeB[e]!));
  for (let step = 0; step < REFINE_STEPS; step++) {
    const pts = new Float32Array(count * 3);
    for (let e = 0; e < count; e++) {
      const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
      for (let a = 0; a < 3; a++) pts[e * 3 + a] = pa[e * 3 + a]! + (pb[e * 3 + a]! - pa[e * 3 + a]!) * t;
    }
    const d = await evalPoints(pts, count);
    for (let e = 0; e < count; e++) {
      if (!refine[e]) continue;
      const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
      const f = d[e]!;
      // Illinois: an end kept twice in a row has its value halved, so the steps close in from both sides.
      if (f < 0) { ta[e] = t; fa[e] = f; if (kept[e] === 1) fb[e] = fb[e]! / 2; kept[e] = 1; }
      else { tb[e] = t; fb[e] = f; if (kept[e] === 2) fa[e] = fa[e]! / 2; kept[e] = 2; }
      const den = fa[e]! - fb[e]!;
      tv[e] = den !== 0 ? ta[e]! + (tb[e]! - ta[e]!) * (fa[e]! / den) : (ta[e]! + tb[e]!) / 2;
    }
    check();
  }
  const positions = new Float32Array(count * 3);
  for (let e = 0; e < count; e++) {
    const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
    for (let a = 0; a < 3; a++) positions[e * 3 + a] = pa[e * 3 + a]! + (pb[e * 3 + a]! - pa[e * 3 + a]!) * t;
  }
  o.onProgress?.(1);
  const total = sx * sy * sz;
  const sampled = bricks.length * perBrick;
  return {
    mesh: { positions, indices: Uint32Array.from(tris) },
    figures: { cells, cellSize: h, samplesEvaluated: evaluated, samplesSkipped: Math.max(0, total - sampled) },
  };
}

