/**
 * A CPU reference for text: the glyph outlines the layout gives (the font's
 * own lines and quadratics, positioned), with the distance found by dense
 * sampling of each segment and a refinement in f64, and the inside by the
 * nonzero winding of a densely sampled polygon, glyph by glyph; the text is
 * the least of its glyphs' signed distances.
 */
import { layoutText, type TextLayout } from '../../src/text/layout.ts';
import { textGridOf } from '../../src/text/block.ts';
import { textSpecOf } from '../../src/ops/shapes2d/text.ts';
import type { ParamValues } from '../../src/ops/index.ts';
import type { V2 } from './vec.ts';

const SAMPLES = 16;
const POLYGON = 64;

const at = (s: Float64Array, i: number, t: number): V2 => {
  const u = 1 - t;
  return [u * u * s[i]! + 2 * u * t * s[i + 2]! + t * t * s[i + 4]!, u * u * s[i + 1]! + 2 * u * t * s[i + 3]! + t * t * s[i + 5]!];
};

function segmentDistance(s: Float64Array, i: number, p: V2): number {
  const d2 = (t: number) => { const q = at(s, i, t); return (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2; };
  let bt = 0, bd = d2(0);
  for (let k = 1; k <= SAMPLES; k++) { const d = d2(k / SAMPLES); if (d < bd) { bd = d; bt = k / SAMPLES; } }
  // Golden-section search in the bracket around the best sample (the squared distance is unimodal there at this sampling).
  let lo = Math.max(0, bt - 1 / SAMPLES), hi = Math.min(1, bt + 1 / SAMPLES);
  const g = (Math.sqrt(5) - 1) / 2;
  let x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = d2(x1), f2 = d2(x2);
  for (let k = 0; k < 60; k++) {
    if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = d2(x1); } else { lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = d2(x2); }
  }
  return Math.sqrt(Math.min(bd, f1, f2));
}

function winding(s: Float64Array, i: number, p: V2): number {
  let w = 0;
  let prev = at(s, i, 0);
  for (let k = 1; k <= POLYGON; k++) {
    const q = at(s, i, k / POLYGON);
    if ((prev[1] <= p[1]) !== (q[1] <= p[1])) {
      const x = prev[0] + ((p[1] - prev[1]) / (q[1] - prev[1])) * (q[0] - prev[0]);
      if (x > p[0]) w += q[1] > prev[1] ? 1 : -1;
    }
    prev = q;
  }
  return w;
}

/** The signed distance from p to a laid-out text. */
export function textDistance(layout: TextLayout, p: V2): number {
  // Nearest boxes first; a glyph whose box is farther than the best so far changes nothing (p is outside it, so it is not inside the glyph).
  const order = layout.glyphs.map((g) => ({ g, d: boxDistance(g.box, p) })).sort((a, b) => a.d - b.d);
  let best = Infinity;
  for (const { g, d: boxD } of order) {
    if (boxD > Math.abs(best)) break;
    let d = Infinity, w = 0;
    const s = g.segments;
    for (let i = 0; i < s.length; i += 6) {
      // The segment lies in the box of its control points.
      const bx = Math.max(Math.min(s[i]!, s[i + 2]!, s[i + 4]!) - p[0], p[0] - Math.max(s[i]!, s[i + 2]!, s[i + 4]!), 0);
      const by = Math.max(Math.min(s[i + 1]!, s[i + 3]!, s[i + 5]!) - p[1], p[1] - Math.max(s[i + 1]!, s[i + 3]!, s[i + 5]!), 0);
      if (Math.hypot(bx, by) < d) d = Math.min(d, segmentDistance(s, i, p));
      if (boxD === 0) w += winding(s, i, p);
    }
    best = Math.min(best, w !== 0 ? -d : d);
  }
  return best;
}

function boxDistance(b: readonly number[], p: V2): number {
  return Math.hypot(Math.max(b[0]! - p[0], p[0] - b[2]!, 0), Math.max(b[1]! - p[1], p[1] - b[3]!, 0));
}

/**
 * The text node's field: the distance within its grid (text/block.ts), and
 * beyond it the declared bound √(e² + d²), with e the distance to the grid
 * and d the distance at the grid's nearest point.
 */
export function textRef(p: V2, q: ParamValues): number {
  const spec = textSpecOf(q);
  const layout = layoutText(spec);
  if (layout.glyphs.length === 0) return 1e10;
  const g = textGridOf(layout, spec.size);
  const hi = [g.lo[0] + g.cell * g.dims[0], g.lo[1] + g.cell * g.dims[1]];
  const c: V2 = [Math.min(Math.max(p[0], g.lo[0]), hi[0]!), Math.min(Math.max(p[1], g.lo[1]), hi[1]!)];
  const e = Math.hypot(p[0] - c[0], p[1] - c[1]);
  const d = textDistance(layout, c);
  return e > 0 ? Math.sqrt(e * e + d * d) : d;
}
