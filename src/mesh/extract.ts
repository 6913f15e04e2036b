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
 *   position (Illinois) on the field itself, clamped inside the edge, until it
   is within 1e-4 cell of the surface.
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
/** False-position steps per vertex at most (most reach the surface in one or two). */
const REFINE_STEPS = 8;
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

/**
 * For tetrahedron t and the mask of its inside corners (bit n: its n-th corner), the triangles to
 * emit: three (inside corner, outside corner) pairs each, flattened, in the order that faces from
 * the inside to the outside. Built once from the tetrahedra's geometry at the edges' midpoints; the
 * orientation holds wherever on its edges each vertex lands.
 */
const TET_CASES: readonly (readonly number[])[] = (() => {
  const pos = (q: number) => [q & 1, (q >> 1) & 1, (q >> 2) & 1];
  const out: number[][] = [];
  for (const tet of TETS) {
    for (let mask = 0; mask < 16; mask++) {
      const ins = tet.filter((_, n) => (mask >> n) & 1), outs = tet.filter((_, n) => !((mask >> n) & 1));
      const tris: [number, number][][] = [];
      if (ins.length === 1) tris.push([[ins[0]!, outs[0]!], [ins[0]!, outs[1]!], [ins[0]!, outs[2]!]]);
      else if (ins.length === 3) tris.push([[ins[0]!, outs[0]!], [ins[1]!, outs[0]!], [ins[2]!, outs[0]!]]);
      else if (ins.length === 2) {
        // A quad across the tetrahedron (its edges a-c, a-d, b-d, b-c), as two triangles.
        const [a, b] = ins as [number, number], [c, d] = outs as [number, number];
        tris.push([[a, c], [a, d], [b, d]], [[a, c], [b, d], [b, c]]);
      }
      const flat: number[] = [];
      const centre = (qs: readonly number[]) => [0, 1, 2].map((ax) => qs.reduce((sum, q) => sum + pos(q)[ax]!, 0) / qs.length);
      for (const tri of tris) {
        const [p0, p1, p2] = tri.map(([p, q]) => pos(p).map((x, ax) => (x + pos(q)[ax]!) / 2)) as [number[], number[], number[]];
        const u = p1.map((x, ax) => x - p0[ax]!), w = p2.map((x, ax) => x - p0[ax]!);
        const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
        const ci = centre(ins), co = centre(outs);
        const outward = n[0]! * (co[0]! - ci[0]!) + n[1]! * (co[1]! - ci[1]!) + n[2]! * (co[2]! - ci[2]!) >= 0;
        const ordered = outward ? tri : [tri[0]!, tri[2]!, tri[1]!];
        for (const [p, q] of ordered) flat.push(p, q);
      }
      out.push(flat);
    }
  }
  return out;
})();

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
  const regionTest = async (regions: [number, number, number, number, number, number][]): Promise<boolean[]> => (await regionTestWithValues(regions)).live;
  async function regionTestWithValues(regions: [number, number, number, number, number, number][]): Promise<{ live: boolean[]; d: Float32Array }> {
    const pts = new Float32Array(regions.length * 3);
    regions.forEach((r, i) => {
      pts[i * 3] = origin[0] + ((r[0] + r[3]) / 2) * h;
      pts[i * 3 + 1] = origin[1] + ((r[1] + r[4]) / 2) * h;
      pts[i * 3 + 2] = origin[2] + ((r[2] + r[5]) / 2) * h;
    });
    const d = await evalPoints(pts, regions.length);
    const live = regions.map((r, i) => {
      const half = (Math.hypot(r[3] - r[0], r[4] - r[1], r[5] - r[2]) / 2) * h * 1.0001 + 1e-6;
      if (d[i]! > half) return false;
      // Deep inside: no surface, unless the box's own faces cut it (they close the mesh).
      if (d[i]! < -half) return touchesBoundary(r[0], r[1], r[2], r[3], r[4], r[5]);
      return true;
    });
    return { live, d };
  }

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
  // Inside each live brick, its eight sub-bricks of SUB cells are tested the same way: only the
  // samples of live sub-bricks are evaluated. A sample that only dead sub-bricks hold takes their
  // sign (a dead region holds no surface, so the field keeps one sign over it) and is never on an
  // edge that crosses the surface.
  const SUB = BRICK / 2;
  const subs: [number, number, number, number, number, number][] = [];
  for (const b of bricks) {
    for (let c = 0; c < 2; c++) for (let bj = 0; bj < 2; bj++) for (let a = 0; a < 2; a++) {
      const x0 = Math.min(b[0] + a * SUB, b[3]), y0 = Math.min(b[1] + bj * SUB, b[4]), z0 = Math.min(b[2] + c * SUB, b[5]);
      subs.push([x0, y0, z0, Math.min(x0 + SUB, b[3]), Math.min(y0 + SUB, b[4]), Math.min(z0 + SUB, b[5])]);
    }
  }
  const { live: liveSubs, d: subD } = await regionTestWithValues(subs);
  check();
  let sampled = 0;
  const BATCH = 64;
  const batches: Promise<void>[] = [];
  let done = 0;
  const runBatch = async (start: number): Promise<void> => {
    const batch = bricks.slice(start, start + BATCH);
    // Which of each brick's samples a live sub-brick holds, and each sample's sign otherwise.
    const needs = batch.map((b, bi) => {
      const need = new Uint8Array(perBrick);
      const sign = new Float32Array(perBrick);
      for (let sb = 0; sb < 8; sb++) {
        const r = subs[(start + bi) * 8 + sb]!;
        const live = liveSubs[(start + bi) * 8 + sb]!;
        const far = (subD[(start + bi) * 8 + sb]! < 0 ? -1 : 1) * h * BRICK;
        for (let k = r[2]; k <= r[5]; k++) for (let j = r[1]; j <= r[4]; j++) for (let i = r[0]; i <= r[3]; i++) {
          const at = (i - b[0]) + brickSide * ((j - b[1]) + brickSide * (k - b[2]));
          if (live) need[at] = 1;
          else if (sign[at] === 0) sign[at] = far;
        }
      }
      return { need, sign };
    });
    let n = 0;
    for (const { need } of needs) for (let x = 0; x < perBrick; x++) n += need[x]!;
    const pts = new Float32Array(n * 3);
    let m = 0;
    batch.forEach((b, bi) => {
      const need = needs[bi]!.need;
      for (let c = 0; c < brickSide; c++) for (let bj = 0; bj < brickSide; bj++) for (let a = 0; a < brickSide; a++) {
        if (!need[a + brickSide * (bj + brickSide * c)]) continue;
        pts[m * 3] = origin[0] + Math.min(b[0] + a, nx) * h;
        pts[m * 3 + 1] = origin[1] + Math.min(b[1] + bj, ny) * h;
        pts[m * 3 + 2] = origin[2] + Math.min(b[2] + c, nz) * h;
        m++;
      }
    });
    const d = await evalPoints(pts, n);
    sampled += n;
    let read = 0;
    batch.forEach((b, bi) => {
      const { need, sign } = needs[bi]!;
      const v = new Float32Array(perBrick);
      for (let c = 0; c < brickSide; c++) for (let bj = 0; bj < brickSide; bj++) for (let a = 0; a < brickSide; a++) {
        const at = a + brickSide * (bj + brickSide * c);
        let x = need[at] ? d[read++]! : sign[at]!;
        // Samples on the box's faces are outside: the mesh closes where the box cuts the shape.
        const i = b[0] + a, j = b[1] + bj, k = b[2] + c;
        if (i <= 0 || j <= 0 || k <= 0 || i >= nx || j >= ny || k >= nz) x = Math.max(h, Math.abs(x));
        v[at] = x;
      }
      values.set(brickKey(b[0], b[1], b[2]), v);
    });
    done += batch.length;
    o.onProgress?.(0.8 * Math.min(1, done / Math.max(1, bricks.length)));
  };
  // A few batches in flight, so the workers compute while this thread prepares the next.
  const IN_FLIGHT = 3;
  let next = 0;
  const lane = async (): Promise<void> => {
    while (next < bricks.length) {
      const start = next;
      next += BATCH;
      await runBatch(start);
      check();
    }
  };
  for (let l = 0; l < IN_FLIGHT; l++) batches.push(lane());
  await Promise.all(batches);

  // --- march the tetrahedra of every cell of every live brick
  const vertexOf = new Map<number, number>();
  const edgeA: number[] = []; // global sample index of each vertex's inside end
  const edgeB: number[] = [];
  const edgeVa: number[] = [];
  const edgeVb: number[] = [];
  const tris: number[] = [];
  const cellValues = new Float64Array(8);
  // Each corner's offset as a global sample index step, and the edge between two corners by its lower corner.
  const step = [0, 1, sx, 1 + sx, sx * sy, 1 + sx * sy, sx + sx * sy, 1 + sx + sx * sy];
  for (const [bi, b] of bricks.entries()) {
    const v = values.get(brickKey(b[0], b[1], b[2]))!;
    for (let k = b[2]; k < b[5]; k++) for (let j = b[1]; j < b[4]; j++) for (let i = b[0]; i < b[3]; i++) {
      let inside = 0;
      const base = (i - b[0]) + brickSide * ((j - b[1]) + brickSide * (k - b[2]));
      for (let q = 0; q < 8; q++) {
        const x = v[base + (q & 1) + brickSide * (((q >> 1) & 1) + brickSide * ((q >> 2) & 1))]!;
        cellValues[q] = x;
        if (x < 0) inside |= 1 << q;
      }
      if (inside === 0 || inside === 255) continue;
      const g0 = i + sx * (j + sy * k);
      for (let t = 0; t < 6; t++) {
        const tet = TETS[t]!;
        const mask = (inside >> tet[0] & 1) | ((inside >> tet[1] & 1) << 1) | ((inside >> tet[2] & 1) << 2) | ((inside >> tet[3] & 1) << 3);
        const cases = TET_CASES[t * 16 + mask]!;
        for (let e = 0; e < cases.length; e += 2) {
          const p = cases[e]!, q = cases[e + 1]!;
          // The edge, by its lower sample and its direction (Kuhn's edges join corners p and q with p's bits in q's, or the reverse).
          const lo = p < q ? p : q, hi = p < q ? q : p;
          const key = (g0 + step[lo]!) * 8 + (lo ^ hi);
          let id = vertexOf.get(key);
          if (id === undefined) {
            id = edgeA.length;
            vertexOf.set(key, id);
            edgeA.push(g0 + step[p]!); edgeB.push(g0 + step[q]!); edgeVa.push(cellValues[p]!); edgeVb.push(cellValues[q]!);
          }
          tris.push(id);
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
  // Only the vertices not yet on the surface (|f| above a ten-thousandth of a cell) are evaluated again.
  const tolerance = 1e-4 * h;
  let active = Uint32Array.from({ length: count }, (_, e) => e).filter((e) => refine[e]);
  for (let step = 0; step < REFINE_STEPS && active.length > 0; step++) {
    const pts = new Float32Array(active.length * 3);
    active.forEach((e, n) => {
      const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
      for (let a = 0; a < 3; a++) pts[n * 3 + a] = pa[e * 3 + a]! + (pb[e * 3 + a]! - pa[e * 3 + a]!) * t;
    });
    const d = await evalPoints(pts, active.length);
    const still: number[] = [];
    active.forEach((e, n) => {
      const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
      const f = d[n]!;
      if (Math.abs(f) <= tolerance) { tv[e] = t; return; }
      // Illinois: an end kept twice in a row has its value halved, so the steps close in from both sides.
      if (f < 0) { ta[e] = t; fa[e] = f; if (kept[e] === 1) fb[e] = fb[e]! / 2; kept[e] = 1; }
      else { tb[e] = t; fb[e] = f; if (kept[e] === 2) fa[e] = fa[e]! / 2; kept[e] = 2; }
      const den = fa[e]! - fb[e]!;
      tv[e] = den !== 0 ? ta[e]! + (tb[e]! - ta[e]!) * (fa[e]! / den) : (ta[e]! + tb[e]!) / 2;
      still.push(e);
    });
    active = Uint32Array.from(still);
    check();
  }
  const positions = new Float32Array(count * 3);
  for (let e = 0; e < count; e++) {
    const t = Math.min(1 - EDGE_MARGIN, Math.max(EDGE_MARGIN, tv[e]!));
    for (let a = 0; a < 3; a++) positions[e * 3 + a] = pa[e * 3 + a]! + (pb[e * 3 + a]! - pa[e * 3 + a]!) * t;
  }
  o.onProgress?.(1);
  const total = sx * sy * sz;
  return {
    mesh: { positions, indices: Uint32Array.from(tris) },
    figures: { cells, cellSize: h, samplesEvaluated: evaluated, samplesSkipped: Math.max(0, total - sampled) },
  };
}

