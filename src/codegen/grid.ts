/**
 * Region pruning for a union: a grid over its bounded children, and for each
 * cell the children that can be the nearest somewhere in it.
 *
 * In a cell C, a child's field is at least L = the distance from C to its box
 * (the true distance to a shape inside a box is never less), and for a child
 * whose field never overestimates the distance to a non-empty shape in its
 * box, at most U = the largest distance from C to its box. A plane's field is
 * linear: its range over C is its range over C's corners. A child with
 * L > min U cannot be the minimum anywhere in C, so the union there is the
 * minimum of the others: the field is the same, not an approximation, and so
 * are hits, normals, shadows, occlusion and picks. The lists are uniform over
 * a cell, so the shader's loops over them do not diverge inside it.
 *
 * Outside the grid only unbounded children are evaluated; the bounded ones
 * lie at least `margin` inside the grid's box, so `distance to the box +
 * margin` is a lower bound of them there, which is safe to march with.
 */
import type { Aabb } from '../ops/index.ts';
import type { Vec3 } from './frames.ts';

export interface GridMember {
  /** Group and index within the group (the shader's loop counter). */
  readonly group: number;
  readonly index: number;
  /** The child's box in the union's frame, or null when unbounded. */
  readonly box: Aabb | null;
  /** The field never exceeds the distance to a non-empty shape inside `box` (exact or bound ops). */
  readonly upper: boolean;
  /** For a linear unbounded field: its value at a point of the union's frame. */
  readonly linear: ((p: Vec3) => number) | null;
  /** Evaluated everywhere (a lone child at its fixed place): never listed, but it bounds the others. */
  readonly fixed: boolean;
}

export interface Grid {
  readonly origin: Vec3;
  readonly cell: number;
  readonly dims: readonly [number, number, number];
  readonly max: Vec3;
  /** How far inside the box every bounded child lies. */
  readonly margin: number;
  /**
   * For each cell, then the outside (index cellCount), for each group: the
   * first word of its list in `lists` and its length.
   */
  readonly table: Uint32Array;
  /** The lists: member indices within their group. */
  readonly lists: Uint32Array;
}

/** A growable list of u32. */
class Words {
  data = new Uint32Array(1024);
  length = 0;
  push(x: number): void {
    if (this.length === this.data.length) {
      const next = new Uint32Array(this.data.length * 2);
      next.set(this.data);
      this.data = next;
    }
    this.data[this.length++] = x;
  }
}

/** About this many cells per bounded child, within these limits. */
const CELLS_PER_CHILD = 2;
const MIN_CELLS = 8;
const MAX_CELLS = 16384;
/** Outside the grid (no bounded children at all), the bound that says "nothing here". */
const FAR = 1e9;

export function buildGrid(members: readonly GridMember[], groupCount: number): Grid {
  const G = groupCount;
  const lists = new Words();
  const perGroup = new Int32Array(G);
  /** Appends one cell's lists (members given by index into `members`), sorted by group, and its table entries. */
  const emit = (table: Uint32Array, cellIndex: number, kept: Int32Array, count: number): void => {
    perGroup.fill(0);
    for (let j = 0; j < count; j++) if (!members[kept[j]!]!.fixed) perGroup[members[kept[j]!]!.group]!++;
    let start = lists.length;
    for (let g = 0; g < G; g++) {
      table[(cellIndex * G + g) * 2] = start;
      table[(cellIndex * G + g) * 2 + 1] = perGroup[g]!;
      start += perGroup[g]!;
    }
    for (let g = 0; g < G; g++) {
      if (perGroup[g] === 0) continue;
      for (let j = 0; j < count; j++) { const m = members[kept[j]!]!; if (m.group === g && !m.fixed) lists.push(m.index); }
    }
  };
  const bounded = members.filter((m) => m.box);
  const unboundedIdx = Int32Array.from(members.map((m, i) => (m.box ? -1 : i)).filter((i) => i >= 0));
  if (bounded.length === 0) {
    const table = new Uint32Array(G * 2);
    emit(table, 0, unboundedIdx, unboundedIdx.length);
    return { origin: [0, 0, 0], cell: 1, dims: [0, 0, 0], max: [0, 0, 0], margin: FAR, table, lists: lists.data.slice(0, lists.length) };
  }
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const m of bounded) for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i]!, m.box!.min[i]!); hi[i] = Math.max(hi[i]!, m.box!.max[i]!); }
  const ext = [0, 1, 2].map((i) => Math.max(hi[i]! - lo[i]!, 1e-3));
  const target = Math.min(MAX_CELLS, Math.max(MIN_CELLS, CELLS_PER_CHILD * bounded.length));
  // Cells about cubic; one extra cell all round, so every bounded child lies a cell inside.
  let cell = Math.cbrt((ext[0]! * ext[1]! * ext[2]!) / target);
  cell = Math.max(cell, Math.max(...ext) / 256);
  const dims = ext.map((e) => Math.ceil(e / cell) + 2) as [number, number, number];
  while (dims[0] * dims[1] * dims[2] > MAX_CELLS) {
    cell *= 1.25;
    for (let i = 0; i < 3; i++) dims[i] = Math.ceil(ext[i]! / cell) + 2;
  }
  const origin: Vec3 = [lo[0]! - cell, lo[1]! - cell, lo[2]! - cell];
  const max: Vec3 = [origin[0] + dims[0] * cell, origin[1] + dims[1] * cell, origin[2] + dims[2] * cell];

  // Bounded members binned into the cells their boxes overlap (CSR); linear ones as planes n.p + c.
  const n = members.length;
  const bmin = new Float64Array(n * 3), bmax = new Float64Array(n * 3);
  const upperOk = new Uint8Array(n);
  const planes: { i: number; n: Vec3; c: number }[] = [];
  const always: number[] = [];
  const nx = dims[0], ny = dims[1], nz = dims[2];
  const cellCount = nx * ny * nz;
  const cellOf = (x: number, k: number) => Math.min(dims[k]! - 1, Math.max(0, Math.floor((x - origin[k]!) / cell)));
  const counts = new Int32Array(cellCount + 1);
  const spans: number[][] = [];
  members.forEach((m, i) => {
    upperOk[i] = m.upper ? 1 : 0;
    if (m.linear) {
      const c = m.linear([0, 0, 0]);
      planes.push({ i, n: [m.linear([1, 0, 0]) - c, m.linear([0, 1, 0]) - c, m.linear([0, 0, 1]) - c], c });
      return;
    }
    if (!m.box) { always.push(i); return; }
    for (let k = 0; k < 3; k++) { bmin[i * 3 + k] = m.box.min[k]!; bmax[i * 3 + k] = m.box.max[k]!; }
    const span = [cellOf(m.box.min[0], 0), cellOf(m.box.max[0], 0), cellOf(m.box.min[1], 1), cellOf(m.box.max[1], 1), cellOf(m.box.min[2], 2), cellOf(m.box.max[2], 2)];
    spans[i] = span;
    for (let z = span[4]!; z <= span[5]!; z++) for (let y = span[2]!; y <= span[3]!; y++) for (let x = span[0]!; x <= span[1]!; x++) counts[x + nx * (y + ny * z) + 1]!++;
  });
  for (let c = 0; c < cellCount; c++) counts[c + 1]! += counts[c]!;
  const bucket = new Int32Array(counts[cellCount]!);
  const fill = counts.slice(0, cellCount);
  spans.forEach((span, i) => {
    if (!span) return;
    for (let z = span[4]!; z <= span[5]!; z++) for (let y = span[2]!; y <= span[3]!; y++) for (let x = span[0]!; x <= span[1]!; x++) bucket[fill[x + nx * (y + ny * z)]!++] = i;
  });

  const stamp = new Int32Array(n).fill(-1);
  const lower = new Float64Array(n);
  const seen = new Int32Array(n);
  const kept = new Int32Array(n);
  const table = new Uint32Array((cellCount + 1) * G * 2);
  for (let iz = 0; iz < nz; iz++) {
    for (let iy = 0; iy < ny; iy++) {
      for (let ix = 0; ix < nx; ix++) {
        const id = ix + nx * (iy + ny * iz);
        const x0 = origin[0] + ix * cell, y0 = origin[1] + iy * cell, z0 = origin[2] + iz * cell;
        let best = Infinity;
        let seenCount = 0;
        for (const pl of planes) {
          // A linear field's extremes over the cell are at its corners.
          let a = Infinity, b = -Infinity;
          for (let k = 0; k < 8; k++) {
            const v = pl.n[0] * (x0 + (k & 1 ? cell : 0)) + pl.n[1] * (y0 + (k & 2 ? cell : 0)) + pl.n[2] * (z0 + (k & 4 ? cell : 0)) + pl.c;
            if (v < a) a = v;
            if (v > b) b = v;
          }
          lower[pl.i] = a;
          if (upperOk[pl.i] && b < best) best = b;
          seen[seenCount++] = pl.i;
        }
        // Rings of cells outwards until every member not yet seen must lie farther than `best`.
        for (let r = 0; ; r++) {
          if ((r - 1) * cell > best) break;
          if (ix - r < 0 && iy - r < 0 && iz - r < 0 && ix + r >= nx && iy + r >= ny && iz + r >= nz) break;
          for (let z = Math.max(0, iz - r); z <= Math.min(nz - 1, iz + r); z++) {
            for (let y = Math.max(0, iy - r); y <= Math.min(ny - 1, iy + r); y++) {
              const edge = Math.abs(z - iz) === r || Math.abs(y - iy) === r;
              for (let x = Math.max(0, ix - r); x <= Math.min(nx - 1, ix + r); x++) {
                if (!edge && Math.abs(x - ix) !== r) continue;
                const c = x + nx * (y + ny * z);
                for (let b = counts[c]!; b < counts[c + 1]!; b++) {
                  const i = bucket[b]!;
                  if (stamp[i] === id) continue;
                  stamp[i] = id;
                  let near = 0, far = 0;
                  for (let k = 0; k < 3; k++) {
                    const cmin = k === 0 ? x0 : k === 1 ? y0 : z0, cmax = cmin + cell;
                    const a = bmin[i * 3 + k]!, bb = bmax[i * 3 + k]!;
                    const gap = Math.max(0, a - cmax, cmin - bb);
                    const span = Math.max(Math.abs(bb - cmin), Math.abs(cmax - a));
                    near += gap * gap;
                    far += span * span;
                  }
                  lower[i] = Math.sqrt(near);
                  if (upperOk[i]) { const u = Math.sqrt(far); if (u < best) best = u; }
                  seen[seenCount++] = i;
                }
              }
            }
          }
        }
        let keptCount = 0;
        for (const i of always) kept[keptCount++] = i;
        for (let j = 0; j < seenCount; j++) if (lower[seen[j]!]! <= best) kept[keptCount++] = seen[j]!;
        emit(table, id, kept, keptCount);
      }
    }
  }
  emit(table, cellCount, unboundedIdx, unboundedIdx.length);
  return { origin, cell, dims, max, margin: cell, table, lists: lists.data.slice(0, lists.length) };
}
