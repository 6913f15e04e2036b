/**
 * A text's data block: what its field reads from the values buffer (or, in
 * an export, from a constant table), as f32 words whose indices are
 * relative to the block's start.
 *
 *   0..7   header: grid corner x, y; cell size; cells along x, y; glyphs; 0; 0
 *   8..    per cell (x fastest): first list entry, entry count
 *   then   lists: per entry, the word of a glyph record
 *   then   glyph records: first segment word, segment count
 *   then   segments: ax ay bx by cx cy (layout.ts)
 *
 * The grid covers the text's box and a margin of one em. A cell lists the
 * glyphs that can hold the nearest outline point of some point in it: a
 * glyph whose box is farther from the cell than U, the distance from the
 * cell's centre to the nearest sampled outline point plus half the cell's
 * diagonal, never does, because every point of the cell is within U of that
 * outline point. A point inside a glyph lies in its box, so its glyph is
 * listed too, and the winding count of a glyph not listed is 0 there.
 */
import type { TextLayout } from './layout.ts';

export const TEXT_HEADER_WORDS = 8;
export const SEGMENT_WORDS = 6;
/** Most cells a text's grid has; bigger texts get bigger cells. */
export const MAX_TEXT_CELLS = 4096;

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
  const m = size;
  const w = b[2] - b[0] + 2 * m, h = b[3] - b[1] + 2 * m;
  const cell = Math.max(0.5 * size, Math.sqrt((w * h) / MAX_TEXT_CELLS));
  return { lo: [b[0] - m, b[1] - m], cell, dims: [Math.max(1, Math.ceil(w / cell)), Math.max(1, Math.ceil(h / cell))] };
}

/** The data block of a layout at em size `size` (cached per layout). */
export function textBlock(layout: TextLayout, size: number): Float32Array {
  const hit = blocks.get(layout);
  if (hit) return hit;
  const grid = textGridOf(layout, size);
  const [nx, ny] = grid.dims;
  const cells = nx * ny;
  const { cell: hc, lo } = grid;
  const glyphs = layout.glyphs;
  const cellOf = (x: number, y: number): [number, number] => [
    Math.min(nx - 1, Math.max(0, Math.floor((x - lo[0]) / hc))), Math.min(ny - 1, Math.max(0, Math.floor((y - lo[1]) / hc))),
  ];

  // Outline samples (segment ends and middles) and glyph boxes, bucketed by cell.
  const samples: number[][] = Array.from({ length: cells }, () => []);
  const boxCells: number[][] = Array.from({ length: cells }, () => []);
  glyphs.forEach((g, gi) => {
    const s = g.segments;
    for (let i = 0; i < s.length; i += 6) {
      const ax = s[i]!, ay = s[i + 1]!, bx = s[i + 2]!, by = s[i + 3]!, cx = s[i + 4]!, cy = s[i + 5]!;
      const mx = 0.25 * ax + 0.5 * bx + 0.25 * cx, my = 0.25 * ay + 0.5 * by + 0.25 * cy;
      for (const [x, y] of [[ax, ay], [mx, my]] as const) {
        const [i0, j0] = cellOf(x, y);
        samples[i0 + nx * j0]!.push(x, y);
      }
    }
    const [x0, y0] = cellOf(g.box[0], g.box[1]);
    const [x1, y1] = cellOf(g.box[2], g.box[3]);
    for (let j = y0; j <= y1; j++) for (let i = x0; i <= x1; i++) boxCells[i + nx * j]!.push(gi);
  });

  const halfDiagonal = hc * Math.SQRT1_2;
  const lists: number[][] = [];
  const stamp = new Int32Array(glyphs.length).fill(-1);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const ci = i + nx * j;
      const list: number[] = [];
      lists.push(list);
      if (glyphs.length === 0) continue;
      const cx = lo[0] + (i + 0.5) * hc, cy = lo[1] + (j + 0.5) * hc;
      // The nearest sample to the centre, ring by ring: cells in ring r + 1 are at least (r + 0.5) cells away.
      let best = Infinity;
      for (let r = 0; ; r++) {
        for (let jj = j - r; jj <= j + r; jj++) {
          if (jj < 0 || jj >= ny) continue;
          for (let ii = i - r; ii <= i + r; ii++) {
            if (ii < 0 || ii >= nx || (Math.abs(ii - i) !== r && Math.abs(jj - j) !== r)) continue;
            const s = samples[ii + nx * jj]!;
            for (let k = 0; k < s.length; k += 2) {
              const d = Math.hypot(s[k]! - cx, s[k + 1]! - cy);
              if (d < best) best = d;
            }
          }
        }
        if (best <= (r + 0.5) * hc || r > nx + ny) break;
      }
      const reach = best + halfDiagonal;
      const span = Math.ceil(reach / hc);
      const x0 = lo[0] + i * hc, y0 = lo[1] + j * hc;
      for (let jj = Math.max(0, j - span); jj <= Math.min(ny - 1, j + span); jj++) {
        for (let ii = Math.max(0, i - span); ii <= Math.min(nx - 1, i + span); ii++) {
          for (const gi of boxCells[ii + nx * jj]!) {
            if (stamp[gi] === ci) continue;
            stamp[gi] = ci;
            const b = glyphs[gi]!.box;
            const dx = Math.max(b[0] - (x0 + hc), x0 - b[2], 0), dy = Math.max(b[1] - (y0 + hc), y0 - b[3], 0);
            if (Math.hypot(dx, dy) <= reach) list.push(gi);
          }
        }
      }
      list.sort((a, b) => a - b);
    }
  }

  const listWords = lists.reduce((n, l) => n + l.length, 0);
  const tableAt = TEXT_HEADER_WORDS;
  const listAt = tableAt + 2 * cells;
  const recordAt = listAt + listWords;
  const segmentAt = recordAt + 2 * glyphs.length;
  const total = segmentAt + SEGMENT_WORDS * layout.segmentCount;
  const out = new Float32Array(total);
  out.set([lo[0], lo[1], hc, nx, ny, glyphs.length, 0, 0]);
  let entry = listAt;
  lists.forEach((l, ci) => {
    out[tableAt + 2 * ci] = entry;
    out[tableAt + 2 * ci + 1] = l.length;
    for (const gi of l) out[entry++] = recordAt + 2 * gi;
  });
  let seg = segmentAt;
  glyphs.forEach((g, gi) => {
    out[recordAt + 2 * gi] = seg;
    out[recordAt + 2 * gi + 1] = g.segments.length / SEGMENT_WORDS;
    out.set(g.segments, seg);
    seg += g.segments.length;
  });
  if (total >= 2 ** 24) throw new Error(`the text needs ${total} words; its field can address 2^24`);
  blocks.set(layout, out);
  return out;
}
