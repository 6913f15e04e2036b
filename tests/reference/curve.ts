/**
 * A reference for the curve primitive, written apart from src/ops/curvePath.ts:
 * the path's own Bézier or B-spline pieces sampled densely (1,024 chords a
 * piece), and the distance to that polyline less the radius.
 */
import type { ParamValues } from '../../src/ops/index.ts';
import { type V3 } from './vec.ts';

const CHORDS = 1024;
type Piece = (t: number) => V3;

const lerp3 = (a: V3, b: V3, t: number): V3 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
const quad = (a: V3, b: V3, c: V3): Piece => (t) => lerp3(lerp3(a, b, t), lerp3(b, c, t), t);
const cubic = (a: V3, b: V3, c: V3, d: V3): Piece => (t) => {
  const ab = lerp3(a, b, t), bc = lerp3(b, c, t), cd = lerp3(c, d, t);
  return lerp3(lerp3(ab, bc, t), lerp3(bc, cd, t), t);
};
const line = (a: V3, b: V3): Piece => (t) => lerp3(a, b, t);
const mid = (a: V3, b: V3): V3 => lerp3(a, b, 0.5);

/** The pieces of a path as the curve's docs describe them. */
export function referencePieces(points: readonly V3[], mode: string, closed: boolean): Piece[] {
  const n = points.length;
  const P = (i: number) => points[((i % n) + n) % n]!;
  if (n < 2) return [];
  if (mode === 'polyline' || n === 2) {
    const out = points.slice(0, -1).map((a, i) => line(a, points[i + 1]!));
    if (closed && n > 2) out.push(line(P(n - 1), P(0)));
    return out;
  }
  if (mode === 'smooth') {
    if (closed) return points.map((_, i) => quad(mid(P(i - 1), P(i)), P(i), mid(P(i), P(i + 1))));
    const out: Piece[] = [];
    for (let i = 1; i < n - 1; i++) out.push(quad(i === 1 ? P(0) : mid(P(i - 1), P(i)), P(i), i === n - 2 ? P(n - 1) : mid(P(i), P(i + 1))));
    return out;
  }
  const list = closed ? [...points, points[0]!] : [...points];
  const step = mode === 'quadratic' ? 2 : 3;
  const out: Piece[] = [];
  let i = 0;
  for (; i + step < list.length; i += step) {
    out.push(step === 2 ? quad(list[i]!, list[i + 1]!, list[i + 2]!) : cubic(list[i]!, list[i + 1]!, list[i + 2]!, list[i + 3]!));
  }
  const rest = list.length - 1 - i;
  if (rest === 2) out.push(quad(list[i]!, list[i + 1]!, list[i + 2]!));
  else if (rest === 1) out.push(line(list[i]!, list[i + 1]!));
  return out;
}

const cache = new WeakMap<object, Float64Array>();

/** The path as a dense polyline: x, y, z of every vertex, pieces one after another. */
export function referencePolyline(params: ParamValues): Float64Array {
  const hit = cache.get(params);
  if (hit) return hit;
  const pieces = referencePieces((params.points ?? []) as V3[], String(params.mode ?? 'smooth'), params.closed === true);
  const out = new Float64Array(pieces.length * (CHORDS + 1) * 3);
  let o = 0;
  for (const f of pieces) for (let k = 0; k <= CHORDS; k++) { const q = f(k / CHORDS); out[o++] = q[0]; out[o++] = q[1]; out[o++] = q[2]; }
  cache.set(params, out);
  return out;
}

/** The distance from p to the dense polyline (vertices k and k + 1 joined unless a piece ends at k). */
export function polylineDistance(p: V3, poly: Float64Array): number {
  let best = Infinity;
  const verts = poly.length / 3;
  for (let k = 0; k + 1 < verts; k++) {
    if ((k + 1) % (CHORDS + 1) === 0) continue;
    const ax = poly[3 * k]!, ay = poly[3 * k + 1]!, az = poly[3 * k + 2]!;
    const bx = poly[3 * k + 3]! - ax, by = poly[3 * k + 4]! - ay, bz = poly[3 * k + 5]! - az;
    const px = p[0] - ax, py = p[1] - ay, pz = p[2] - az;
    const bb = bx * bx + by * by + bz * bz;
    const h = bb > 0 ? Math.max(0, Math.min(1, (px * bx + py * by + pz * bz) / bb)) : 0;
    const dx = px - bx * h, dy = py - by * h, dz = pz - bz * h;
    const d = dx * dx + dy * dy + dz * dz;
    if (d < best) best = d;
  }
  return Math.sqrt(best);
}

export const curveRef = (p: V3, q: ParamValues): number => polylineDistance(p, referencePolyline(q)) - Number(q.radius ?? 0);
