/**
 * Paths through control points, for the `curve` primitive and the `sweep`
 * modifier (docs/curves.md): the points become a chain of line and
 * quadratic Bézier segments on the CPU, with a frame and an arc length at
 * each segment's ends, laid out as a block of words that the shader reads
 * from the values buffer (an export: its data table). So moving, adding or
 * deleting a point is a values edit.
 *
 * Modes:
 *  - `smooth`: a quadratic B-spline: through the first and last points (open)
 *    and tangent to the control polygon at the middle of every side between,
 *    so the chain is as smooth as a person drawing expects (C1);
 *  - `polyline`: straight lines between the points;
 *  - `quadratic`: P0 C1 P2 C3 P4 …, each segment an end, a control point and
 *    an end (a spare last point is reached by a line);
 *  - `cubic`: P0 C1 C2 P3 …; each cubic is followed by quadratics within
 *    CUBIC_TOLERANCE (their error is stored and subtracted: a bound).
 */

export type V3 = readonly [number, number, number];
export type PathMode = 'smooth' | 'polyline' | 'quadratic' | 'cubic';
export const PATH_MODES: readonly PathMode[] = ['smooth', 'polyline', 'quadratic', 'cubic'];

/** Most control points of one path. */
export const MAX_PATH_POINTS = 256;

/** How closely the quadratics follow a cubic (scene units, in the node's frame). */
export const CUBIC_TOLERANCE = 1e-4;
/** Most quadratics one cubic becomes (its error is stored, so more would only tighten it). */
const CUBIC_MAX_SPLITS = 64;

/** One segment: a line a-c (b its middle) or a quadratic a-b-c; `err` the most it lies from what it stands for. */
export interface PathSegment {
  readonly a: V3;
  readonly b: V3;
  readonly c: V3;
  readonly line: boolean;
  readonly err: number;
}

const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len = (a: V3): number => Math.sqrt(dot(a, a));
const mid = (a: V3, b: V3): V3 => scale(add(a, b), 0.5);
const lerp = (a: V3, b: V3, t: number): V3 => add(a, scale(sub(b, a), t));
const unit = (a: V3, fallback: V3 = [1, 0, 0]): V3 => {
  const l = len(a);
  return l > 1e-12 ? scale(a, 1 / l) : fallback;
};

const lineSeg = (a: V3, c: V3): PathSegment => ({ a, b: mid(a, c), c, line: true, err: 0 });

/** A quadratic, or a line where its control point is (all but) on the chord's middle. */
function quadSeg(a: V3, b: V3, c: V3, err = 0): PathSegment {
  const bend = len(add(sub(a, scale(b, 2)), c));
  if (bend <= 1e-7 * Math.max(len(sub(c, a)), 1e-12)) return { ...lineSeg(a, c), err };
  return { a, b, c, line: false, err };
}

/**
 * A cubic as quadratics: each piece's quadratic has the control point
 * (3 (P1 + P2) - P0 - P3) / 4, and lies within (√3 / 36) |P3 - 3 P2 + 3 P1 - P0|
 * of the piece at every parameter (the difference is t (1 - t) (t - ½) times
 * that vector), so pieces are halved until that is within the tolerance.
 */
export function cubicAsQuadratics(p0: V3, p1: V3, p2: V3, p3: V3, tolerance = CUBIC_TOLERANCE): PathSegment[] {
  const out: PathSegment[] = [];
  const errOf = (a: V3, b: V3, c: V3, d: V3) => (Math.sqrt(3) / 36) * len(sub(add(sub(d, scale(c, 3)), scale(b, 3)), a));
  const visit = (a: V3, b: V3, c: V3, d: V3, depth: number) => {
    const err = errOf(a, b, c, d);
    if (err <= tolerance || 2 ** depth >= CUBIC_MAX_SPLITS) {
      out.push(quadSeg(a, scale(sub(scale(add(b, c), 3), add(a, d)), 0.25), d, err));
      return;
    }
    // de Casteljau at the middle.
    const ab = mid(a, b), bc = mid(b, c), cd = mid(c, d), abc = mid(ab, bc), bcd = mid(bc, cd), m = mid(abc, bcd);
    visit(a, ab, abc, m, depth + 1);
    visit(m, bcd, cd, d, depth + 1);
  };
  visit(p0, p1, p2, p3, 0);
  return out;
}

/** The chain of segments a path's points make (see the top of this file). Fewer than two points: none. */
export function pathSegments(points: readonly V3[], mode: PathMode, closed: boolean): PathSegment[] {
  const n = points.length;
  if (n < 2) return [];
  const P = (i: number): V3 => points[((i % n) + n) % n]!;
  const out: PathSegment[] = [];
  if (mode === 'polyline' || n === 2) {
    for (let i = 0; i + 1 < n; i++) out.push(lineSeg(P(i), P(i + 1)));
    if (closed && n > 2) out.push(lineSeg(P(n - 1), P(0)));
    return out;
  }
  if (mode === 'smooth') {
    if (closed) {
      for (let i = 0; i < n; i++) out.push(quadSeg(mid(P(i - 1), P(i)), P(i), mid(P(i), P(i + 1))));
      return out;
    }
    for (let i = 1; i + 1 < n; i++) out.push(quadSeg(i === 1 ? P(0) : mid(P(i - 1), P(i)), P(i), i === n - 2 ? P(n - 1) : mid(P(i), P(i + 1))));
    return out;
  }
  const list = closed ? [...points, points[0]!] : [...points];
  const step = mode === 'quadratic' ? 2 : 3;
  let i = 0;
  for (; i + step < list.length; i += step) {
    if (mode === 'quadratic') out.push(quadSeg(list[i]!, list[i + 1]!, list[i + 2]!));
    else out.push(...cubicAsQuadratics(list[i]!, list[i + 1]!, list[i + 2]!, list[i + 3]!));
  }
  // What is left after the last whole segment: a quadratic through two points more, else a line.
  const rest = list.length - 1 - i;
  if (rest === 2) out.push(quadSeg(list[i]!, list[i + 1]!, list[i + 2]!));
  else if (rest === 1) out.push(lineSeg(list[i]!, list[i + 1]!));
  return out;
}

/** A point of a segment at parameter t. */
export function segmentAt(s: PathSegment, t: number): V3 {
  const u = 1 - t;
  return add(add(scale(s.a, u * u), scale(s.b, 2 * u * t)), scale(s.c, t * t));
}

/** The segment's unit tangent at t. */
export function segmentTangent(s: PathSegment, t: number): V3 {
  const d = add(scale(sub(s.b, s.a), 2 * (1 - t)), scale(sub(s.c, s.b), 2 * t));
  return unit(d, unit(sub(s.c, s.a)));
}

/** The length of a segment (16-point Gauss–Legendre would be more; 32 chords are within 1e-4 of it for the bends people draw). */
export function segmentLength(s: PathSegment): number {
  if (s.line) return len(sub(s.c, s.a));
  let total = 0;
  let prev = s.a;
  for (let k = 1; k <= 32; k++) {
    const q = segmentAt(s, k / 32);
    total += len(sub(q, prev));
    prev = q;
  }
  return total;
}

/** A unit vector at right angles to t, as near `up` as can be (another axis where up is along t). */
function normalFrom(up: V3, t: V3): V3 {
  const tryUp = (u: V3): V3 | null => {
    const n = sub(u, scale(t, dot(u, t)));
    return len(n) > 1e-6 ? unit(n) : null;
  };
  return tryUp(unit(up, [0, 1, 0])) ?? tryUp([0, 0, 1]) ?? tryUp([1, 0, 0])!;
}

/** The rotation-minimising frame carried from tangent t0 (normal r0) over a step to x1 with tangent t1 (Wang et al. 2008, double reflection). */
function reflectFrame(x0: V3, r0: V3, t0: V3, x1: V3, t1: V3): V3 {
  const v1 = sub(x1, x0);
  const c1 = dot(v1, v1);
  let rL = r0, tL = t0;
  if (c1 > 1e-24) {
    rL = sub(r0, scale(v1, (2 / c1) * dot(v1, r0)));
    tL = sub(t0, scale(v1, (2 / c1) * dot(v1, t0)));
  }
  const v2 = sub(t1, tL);
  const c2 = dot(v2, v2);
  const r1 = c2 > 1e-24 ? sub(rL, scale(v2, (2 / c2) * dot(v2, rL))) : rL;
  // Keep it at right angles to t1 and of unit length against rounding.
  return normalFrom(r1, t1);
}

/** A path with its frames: each segment's normal at both ends, the arc length where it starts and its length. */
export interface FramedPath {
  readonly segments: readonly PathSegment[];
  readonly normals: readonly (readonly [V3, V3])[];
  readonly starts: readonly number[];
  readonly lengths: readonly number[];
  readonly length: number;
  /** For a closed path: the angle (radians) by which the carried frame misses its start after one round, about the tangent. */
  readonly holonomy: number;
}

/** Carries a rotation-minimising frame along the chain from the normal nearest `up` at its start. */
export function framePath(segments: readonly PathSegment[], up: V3, closed: boolean): FramedPath {
  const normals: [V3, V3][] = [];
  const starts: number[] = [];
  const lengths: number[] = [];
  let total = 0;
  let r: V3 | null = null;
  let x: V3 = segments[0]?.a ?? [0, 0, 0];
  let t: V3 = segments[0] ? segmentTangent(segments[0], 0) : [1, 0, 0];
  const STEPS = 8;
  for (const s of segments) {
    const t0 = segmentTangent(s, 0);
    // Across a corner: turn the frame with the tangent, at the one point.
    r = r === null ? normalFrom(up, t0) : reflectFrame(x, r, t, s.a, t0);
    const n0 = r;
    x = s.a; t = t0;
    for (let k = 1; k <= (s.line ? 1 : STEPS); k++) {
      const tt = s.line ? 1 : k / STEPS;
      const x1 = segmentAt(s, tt), t1 = segmentTangent(s, tt);
      r = reflectFrame(x, r, t, x1, t1);
      x = x1; t = t1;
    }
    normals.push([n0, r]);
    const l = segmentLength(s);
    starts.push(total);
    lengths.push(l);
    total += l;
  }
  let holonomy = 0;
  if (closed && segments.length > 0 && r) {
    const first = segments[0]!;
    const t0 = segmentTangent(first, 0);
    const back = reflectFrame(x, r, t, first.a, t0);
    const n0 = normals[0]![0];
    holonomy = Math.atan2(dot(cross(n0, back), t0), dot(n0, back));
  }
  return { segments, normals, starts, lengths, length: total, holonomy };
}

/** Quads (four words) a path's block starts with, and per segment. */
export const PATH_HEADER_QUADS = 2;
export const PATH_SEGMENT_QUADS = 6;

/**
 * The block of words a path's field reads:
 *  - header: (segment count, a word the op chooses, twist rate in radians per unit length, 1 if open else 0),
 *    (the up direction, 1 where the profile keeps to it rather than to the carried frame);
 *  - per segment: (a, 1 for a quadratic else 0), (b, err), (c, 0), (the centre of a ball holding it, its radius with err),
 *    (normal at a, arc length at a), (normal at c, its length).
 */
export function pathBlock(path: FramedPath, word: number, twist: number, closed: boolean, keepUp: V3 | null = null): Float32Array {
  const { segments } = path;
  const out = new Float32Array(4 * (PATH_HEADER_QUADS + PATH_SEGMENT_QUADS * segments.length));
  // Closed and carried: the twist also takes back the frame's miss after a round, so the profile meets itself.
  const rate = path.length > 0 ? (twist - (closed && !keepUp ? path.holonomy : 0)) / path.length : 0;
  out.set([segments.length, word, rate, closed ? 0 : 1, ...(keepUp ? unit(keepUp, [0, 1, 0]) : [0, 0, 0]), keepUp ? 1 : 0], 0);
  segments.forEach((s, i) => {
    const o = 4 * (PATH_HEADER_QUADS + PATH_SEGMENT_QUADS * i);
    const centre = scale(add(add(s.a, s.b), s.c), 1 / 3);
    // The segment lies in its control points' hull; its error is subtracted from its distance, so the ball takes it too.
    const radius = Math.max(len(sub(s.a, centre)), len(sub(s.b, centre)), len(sub(s.c, centre))) + s.err;
    const [n0, n1] = path.normals[i]!;
    out.set([...s.a, s.line ? 0 : 1, ...s.b, s.err, ...s.c, 0, ...centre, radius, ...n0, path.starts[i]!, ...n1, path.lengths[i]!], o);
  });
  return out;
}

/** The box of a path's segments (each quadratic lies in its control points' hull), grown by `r`. */
export function pathBox(segments: readonly PathSegment[], r: number): { min: V3; max: V3 } | null {
  if (segments.length === 0) return null;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const s of segments) {
    for (const q of [s.a, s.b, s.c]) for (let k = 0; k < 3; k++) { lo[k] = Math.min(lo[k]!, q[k]! - r - s.err); hi[k] = Math.max(hi[k]!, q[k]! + r + s.err); }
  }
  return { min: lo as unknown as V3, max: hi as unknown as V3 };
}

/** The points of a path's parameter value, as numbers (a document holds them as arrays of three). */
export function pointsOf(v: unknown): V3[] {
  return Array.isArray(v) ? v.filter((q): q is V3 => Array.isArray(q) && q.length === 3).map((q) => [Number(q[0]), Number(q[1]), Number(q[2])] as V3) : [];
}

/** Where a new point goes to add it at the path's point nearest `q` (local frame): the index to insert at, and the point. */
export function insertionAt(points: readonly V3[], mode: PathMode, closed: boolean, q: V3): { index: number; point: V3 } {
  const segs = pathSegments(points, mode, closed);
  if (points.length < 2 || segs.length === 0) return { index: points.length, point: q };
  // The nearest point of the chain, by dense samples (a click needs no closed form).
  let best = { d: Infinity, s: 0, t: 0 };
  segs.forEach((s, i) => {
    for (let k = 0; k <= 64; k++) {
      const d = len(sub(segmentAt(s, k / 64), q));
      if (d < best.d) best = { d, s: i, t: k / 64 };
    }
  });
  const on = segmentAt(segs[best.s]!, best.t);
  // Between the two control points the click lies between, counted along the control polygon.
  let bestIndex = points.length, bestD = Infinity;
  const sides = closed ? points.length : points.length - 1;
  for (let i = 0; i < sides; i++) {
    const a = points[i]!, b = points[(i + 1) % points.length]!;
    const ab = sub(b, a);
    const h = Math.max(0, Math.min(1, dot(sub(on, a), ab) / Math.max(dot(ab, ab), 1e-24)));
    const d = len(sub(on, lerp(a, b, h)));
    if (d < bestD) { bestD = d; bestIndex = i + 1; }
  }
  return { index: bestIndex, point: on };
}
