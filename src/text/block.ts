/**
 * A text's data block: what its field reads from the values buffer (or, in
 * an export, from a constant table), as f32 words in quads of four; every
 * index is relative to the block's first quad.
 *
 *   quad 0       grid corner x, y; cell size; cells along x
 *   quad 1       cells along y; segments; 0; 0
 *   quads 2..    per cell (x fastest): the word of its first list entry, its entry count,
 *                the winding number at its reference point, that point's y
 *   then         per column of cells, the x of its right edge (one word each)
 *   then         lists: per entry, the quad where a segment starts
 *   then         segments, two quads each: ax ay bx by; cx cy 0 0 (layout.ts: monotonic in x and y)
 *
 * The grid covers the text's box and a margin of half an em. A cell lists the
 * segments that can be the nearest to some point in it (a segment whose box
 * is farther from the cell than U, the distance from the cell's centre to
 * the nearest sampled outline point plus half the cell's diagonal, never is:
 * every point of the cell is within U of that outline point), which include
 * every segment that touches the cell.
 *
 * The sign: the nonzero winding number of all the glyphs' outlines, W(p), is
 * the count of a ray from p towards +x. Each cell stores W at a reference
 * point on its right edge (x_R, y_ref), so the field needs only the cell's
 * segments: W(p) = W(x_R, y_ref) + (crossings of the right edge between
 * y_ref and p.y) + (crossings of the ray from p up to x_R). y_ref, one per
 * row of cells, is chosen away from every vertex height of the row's
 * segments and every crossing of a right edge in it, so the count stored
 * (computed here in f64) is the one the shader's f32 would make.
 */
import type { TextLayout } from './layout.ts';

export const TEXT_HEADER_QUADS = 2;
/** A segment is two quads: a.x a.y b.x b.y, c.x c.y 0 0. */
export const SEGMENT_QUADS = 2;
/** Most cells a text's grid has; bigger texts get bigger cells. */
export const MAX_TEXT_CELLS = 16384;
/** Cells are a tenth of the em, or bigger where the text would need more than MAX_TEXT_CELLS. */
const CELL_EMS = 0.1;
/** How far beyond the glyphs' box the grid reaches (where the field is exact), in ems. */
export const MARGIN_EMS = 0.5;

export interface TextGrid {
  readonly lo: readonly [number, number];
  readonly cell: number;
  readonly dims: readonly [number, number];
}

const blocks = new WeakMap<TextLayout, Float32Array>();

/** The grid a layout's block uses. */
export function textGridOf(layout: TextLayout, size: number): TextGrid {
  const b = layout.box;
  if (!b || layout.glyphs.length === 0) return { lo: [0, 0], cell: 1, dims: [1, 1] };
  const m = MARGIN_EMS * size;
  const w = b[2] - b[0] + 2 * m, h = b[3] - b[1] + 2 * m;
  const cell = Math.fround(Math.max(CELL_EMS * size, Math.sqrt((w * h) / MAX_TEXT_CELLS)));
  const lo: [number, number] = [Math.fround(b[0] - m), Math.fround(b[1] - m)];
  return { lo, cell, dims: [Math.max(1, Math.ceil(w / cell)), Math.max(1, Math.ceil(h / cell))] };
}

/** Where a y-monotone segment s (six numbers at i) crosses height y, as its x; NaN where it does not (half-open in y). */
function crossAtY(s: ArrayLike<number>, i: number, y: number): number {
  const ay = s[i + 1]!, cy = s[i + 5]!;
  if (!((ay <= y && y < cy) || (cy <= y && y < ay))) return NaN;
  const t = rootOf(ay, s[i + 3]!, cy, y);
  const u = 1 - t;
  return u * u * s[i]! + 2 * u * t * s[i + 2]! + t * t * s[i + 4]!;
}

/** Where an x-monotone segment crosses x = x0, as its y; NaN where it does not (half-open in x). */
function crossAtX(s: ArrayLike<number>, i: number, x: number): number {
  const ax = s[i]!, cx = s[i + 4]!;
  if (!((ax <= x && x < cx) || (cx <= x && x < ax))) return NaN;
  const t = rootOf(ax, s[i + 2]!, cx, x);
  const u = 1 - t;
  return u * u * s[i + 1]! + 2 * u * t * s[i + 3]! + t * t * s[i + 5]!;
}

/** The parameter in [0, 1] where the monotonic quadratic a-b-c (one coordinate) takes the value v. */
function rootOf(a: number, b: number, c: number, v: number): number {
  const qa = a - 2 * b + c, qb = 2 * (b - a), qc = a - v;
  if (Math.abs(qa) < 1e-12) return qb === 0 ? 0 : Math.min(1, Math.max(0, -qc / qb));
  const root = Math.sqrt(Math.max(qb * qb - 4 * qa * qc, 0));
  const qq = -0.5 * (qb + (qb >= 0 ? root : -root));
  const t1 = qq / qa, t2 = qq !== 0 ? qc / qq : -1;
  return Math.min(1, Math.max(0, t1 >= -1e-9 && t1 <= 1 + 1e-9 ? t1 : t2));
}

/** The data block of a layout at em size `size` (cached per layout). */
export function textBlock(layout: TextLayout, size: number): Float32Array {
  const hit = blocks.get(layout);
  if (hit) return hit;
  const grid = textGridOf(layout, size);
  const [nx, ny] = grid.dims;
  const cells = nx * ny;
  const { cell: hc, lo } = grid;
  // Every segment in f32, as the shader sees it.
  const segs = new Float32Array(layout.segmentCount * 6);
  let at = 0;
  for (const g of layout.glyphs) { segs.set(g.segments, at); at += g.segments.length; }
  const count = layout.segmentCount;
  const col = (x: number) => Math.min(nx - 1, Math.max(0, Math.floor((x - lo[0]) / hc)));
  const row = (y: number) => Math.min(ny - 1, Math.max(0, Math.floor((y - lo[1]) / hc)));

  // Outline samples (at most half a cell apart along each segment) by cell; segments by the cells their boxes cover, and by row.
  const samples: number[][] = Array.from({ length: cells }, () => []);
  const byCell: number[][] = Array.from({ length: cells }, () => []);
  const byRow: number[][] = Array.from({ length: ny }, () => []);
  for (let s = 0; s < count; s++) {
    const i = 6 * s;
    const ax = segs[i]!, ay = segs[i + 1]!, bx = segs[i + 2]!, by = segs[i + 3]!, cx = segs[i + 4]!, cy = segs[i + 5]!;
    const steps = Math.max(1, Math.ceil((Math.hypot(bx - ax, by - ay) + Math.hypot(cx - bx, cy - by)) / (0.5 * hc)));
    for (let k = 0; k < steps; k++) {
      const t = k / steps, u = 1 - t;
      const x = u * u * ax + 2 * u * t * bx + t * t * cx, y = u * u * ay + 2 * u * t * by + t * t * cy;
      samples[col(x) + nx * row(y)]!.push(x, y);
    }
    const x0 = col(Math.min(ax, cx)), x1 = col(Math.max(ax, cx)), y0 = row(Math.min(ay, cy)), y1 = row(Math.max(ay, cy));
    for (let j = y0; j <= y1; j++) {
      byRow[j]!.push(s);
      for (let k = x0; k <= x1; k++) byCell[k + nx * j]!.push(s);
    }
  }

  const halfDiagonal = hc * Math.SQRT1_2;
  // How far each cell's centre is from the nearest sample, at most: exact from the samples in and around a
  // cell that has some, then a chamfer pass (steps of a cell and a diagonal) to the rest, which can only
  // make it longer than the true distance, as an upper bound may be.
  const nearest = new Float64Array(cells).fill(Infinity);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const cx = lo[0] + (i + 0.5) * hc, cy = lo[1] + (j + 0.5) * hc;
      let best2 = Infinity;
      for (let jj = Math.max(0, j - 1); jj <= Math.min(ny - 1, j + 1); jj++) {
        for (let ii = Math.max(0, i - 1); ii <= Math.min(nx - 1, i + 1); ii++) {
          const sm = samples[ii + nx * jj]!;
          for (let k = 0; k < sm.length; k += 2) {
            const dx = sm[k]! - cx, dy = sm[k + 1]! - cy;
            const d2 = dx * dx + dy * dy;
            if (d2 < best2) best2 = d2;
          }
        }
      }
      nearest[i + nx * j] = Math.sqrt(best2);
    }
  }
  const diagonal = hc * Math.SQRT2;
  const relax = (ci: number, ii: number, jj: number, step: number) => {
    if (ii < 0 || jj < 0 || ii >= nx || jj >= ny) return;
    const v = nearest[ii + nx * jj]! + step;
    if (v < nearest[ci]!) nearest[ci] = v;
  };
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const ci = i + nx * j;
      relax(ci, i - 1, j, hc); relax(ci, i - 1, j - 1, diagonal); relax(ci, i, j - 1, hc); relax(ci, i + 1, j - 1, diagonal);
    }
  }
  for (let j = ny - 1; j >= 0; j--) {
    for (let i = nx - 1; i >= 0; i--) {
      const ci = i + nx * j;
      relax(ci, i + 1, j, hc); relax(ci, i + 1, j + 1, diagonal); relax(ci, i, j + 1, hc); relax(ci, i - 1, j + 1, diagonal);
    }
  }
  const lists: number[][] = [];
  const edges = Array.from({ length: nx }, (_, i) => Math.fround(lo[0] + (i + 1) * hc));
  const stamp = new Int32Array(count).fill(-1);
  const winds = new Float32Array(cells);
  const refs = new Float32Array(cells);
  for (let j = 0; j < ny; j++) {
    const y0 = lo[1] + j * hc;
    const rowSegs = byRow[j]!;
    // One reference height for the row, as far as can be from every vertex height of its segments and every
    // crossing of a cell's right edge; then the winding at each right edge there, by one sweep from the right.
    const avoid: number[] = [y0, y0 + hc];
    for (const s of rowSegs) {
      const k = 6 * s;
      avoid.push(segs[k + 1]!, segs[k + 5]!);
      const e0 = col(Math.min(segs[k]!, segs[k + 4]!)), e1 = col(Math.max(segs[k]!, segs[k + 4]!));
      for (let e = Math.max(0, e0 - 1); e <= e1; e++) {
        const yc = crossAtX(segs, k, edges[e]!);
        if (!Number.isNaN(yc)) avoid.push(yc);
      }
    }
    avoid.sort((a, b) => a - b);
    let yRef = y0 + hc / 2, gap = -1;
    for (let k = 0; k + 1 < avoid.length; k++) {
      const a = Math.max(avoid[k]!, y0), b = Math.min(avoid[k + 1]!, y0 + hc);
      if (b - a > gap) { gap = b - a; yRef = (a + b) / 2; }
    }
    yRef = Math.fround(yRef);
    const crossings: { x: number; dir: number }[] = [];
    for (const s of rowSegs) {
      const k = 6 * s;
      const xc = crossAtY(segs, k, yRef);
      if (!Number.isNaN(xc)) crossings.push({ x: xc, dir: segs[k + 5]! > segs[k + 1]! ? 1 : -1 });
    }
    crossings.sort((a, b) => b.x - a.x);
    let wind = 0, next = 0;
    for (let i = nx - 1; i >= 0; i--) {
      while (next < crossings.length && crossings[next]!.x > edges[i]!) wind += crossings[next++]!.dir;
      winds[i + nx * j] = wind;
      refs[i + nx * j] = yRef;
    }

    for (let i = 0; i < nx; i++) {
      const ci = i + nx * j;
      const list: number[] = [];
      lists.push(list);
      if (count === 0) continue;
      const x0 = lo[0] + i * hc;
      const reach = nearest[ci]! + halfDiagonal;
      const span = Math.ceil(reach / hc);
      for (let jj = Math.max(0, j - span); jj <= Math.min(ny - 1, j + span); jj++) {
        for (let ii = Math.max(0, i - span); ii <= Math.min(nx - 1, i + span); ii++) {
          for (const s of byCell[ii + nx * jj]!) {
            if (stamp[s] === ci) continue;
            stamp[s] = ci;
            const k = 6 * s;
            const sx0 = Math.min(segs[k]!, segs[k + 4]!), sx1 = Math.max(segs[k]!, segs[k + 4]!);
            const sy0 = Math.min(segs[k + 1]!, segs[k + 5]!), sy1 = Math.max(segs[k + 1]!, segs[k + 5]!);
            const dx = Math.max(sx0 - (x0 + hc), x0 - sx1, 0), dy = Math.max(sy0 - (y0 + hc), y0 - sy1, 0);
            if (dx * dx + dy * dy <= reach * reach) list.push(s);
          }
        }
      }
      list.sort((a, b) => a - b);
    }
  }

  const listWords = lists.reduce((n, l) => n + l.length, 0);
  const cellQuad = TEXT_HEADER_QUADS;
  const edgeWord = 4 * (cellQuad + cells);
  const listWord = edgeWord + nx;
  const segmentQuad = Math.ceil((listWord + listWords) / 4);
  const total = 4 * (segmentQuad + SEGMENT_QUADS * count);
  if (total >= 2 ** 24) throw new Error(`the text needs ${total} words; its field can address 2^24`);
  const out = new Float32Array(total);
  out.set([lo[0], lo[1], hc, nx, ny, count, 0, 0]);
  out.set(edges, edgeWord);
  let entry = listWord;
  lists.forEach((l, ci) => {
    const q = 4 * (cellQuad + ci);
    out[q] = entry;
    out[q + 1] = l.length;
    out[q + 2] = winds[ci]!;
    out[q + 3] = refs[ci]!;
    for (const s of l) out[entry++] = segmentQuad + SEGMENT_QUADS * s;
  });
  for (let s = 0; s < count; s++) {
    const q = 4 * (segmentQuad + SEGMENT_QUADS * s);
    out.set(segs.subarray(6 * s, 6 * s + 6), q);
  }
  blocks.set(layout, out);
  return out;
}
