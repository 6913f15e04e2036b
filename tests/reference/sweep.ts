/**
 * A reference for the sweep modifier, from its description (docs/curves.md):
 * the nearest point of the path found by dense sampling and refinement (not
 * the shader's closed form), the frame there (the carried normals of
 * src/ops/curvePath.ts, as the block stores them, at right angles to the
 * tangent), turned by the twist at that arc length, the profile there,
 * capped at open ends, divided by the twist's stretch, and boxed.
 */
import { framePath, pathBox, pathSegments, pointsOf, segmentAt, type PathMode, type PathSegment, type V3 } from '../../src/ops/curvePath.ts';
import type { ParamValues } from '../../src/ops/index.ts';
import { DEG, type Vn } from './vec.ts';

const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const len = (a: V3) => Math.sqrt(dot(a, a));
const unit = (a: V3): V3 => { const l = Math.max(len(a), 1e-20); return [a[0] / l, a[1] / l, a[2] / l]; };

/** The parameter of the segment's point nearest p: the best of 256 samples, refined by ternary search around it. */
function nearestT(s: PathSegment, p: V3): number {
  const N = 256;
  let best = 0, bd = Infinity;
  for (let k = 0; k <= N; k++) {
    const d = len(sub(segmentAt(s, k / N), p));
    if (d < bd) { bd = d; best = k / N; }
  }
  let lo = Math.max(0, best - 1 / N), hi = Math.min(1, best + 1 / N);
  for (let i = 0; i < 60; i++) {
    const a = lo + (hi - lo) / 3, b = hi - (hi - lo) / 3;
    if (len(sub(segmentAt(s, a), p)) < len(sub(segmentAt(s, b), p))) hi = b; else lo = a;
  }
  const t = (lo + hi) / 2;
  // An end wins a tie, as the closed form's clamp gives it (what says whether p is past an open end).
  const at = len(sub(segmentAt(s, t), p));
  if (len(sub(s.c, p)) <= at + 1e-9) return 1;
  if (len(sub(s.a, p)) <= at + 1e-9) return 0;
  return t;
}

export function sweepRef(f: (p: Vn) => number, p3: Vn, q: ParamValues): number {
  const closed = q.closed === true;
  const up = (q.up ?? [0, 1, 0]) as unknown as V3;
  const segs = pathSegments(pointsOf(q.points), (q.mode ?? 'smooth') as PathMode, closed);
  const path = framePath(segs, up, closed);
  const p: V3 = [p3[0]!, p3[1]!, p3[2]!];
  let bi = 0, bt = 0, bd = Infinity;
  segs.forEach((s, i) => {
    const t = nearestT(s, p);
    const d = len(sub(segmentAt(s, t), p));
    if (d < bd) { bd = d; bi = i; bt = t; }
  });
  const s = segs[bi]!, t = bt;
  const d1: V3 = [0, 1, 2].map((k) => 2 * (1 - t) * (s.b[k]! - s.a[k]!) + 2 * t * (s.c[k]! - s.b[k]!)) as unknown as V3;
  const tangent = unit(dot(d1, d1) > 1e-20 ? d1 : sub(s.c, s.a));
  const [n0, n1] = path.normals[bi]!;
  const carried: V3 = [0, 1, 2].map((k) => n0[k]! + (n1[k]! - n0[k]!) * t) as unknown as V3;
  // Keep up: the profile's Y toward Up wherever the path does not run along it.
  const keep = q.frame === 'carried' ? null : unit(up);
  const kept = keep ? sub(keep, tangent.map((x) => x * dot(keep, tangent)) as unknown as V3) : null;
  const toward: V3 = keep && kept && dot(kept, kept) > 1e-6 ? keep : carried;
  const upN = unit(sub(toward, tangent.map((x) => x * dot(toward, tangent)) as unknown as V3));
  const across = cross(tangent, upN);
  const d = sub(p, segmentAt(s, t));
  const rate = path.length > 0 ? (Number(q.twist ?? 0) * DEG - (closed && q.frame === 'carried' ? path.holonomy : 0)) / path.length : 0;
  const angle = rate * (path.starts[bi]! + t * path.lengths[bi]!);
  const x0 = dot(d, across), y0 = dot(d, upN);
  const c = Math.cos(angle), sn = Math.sin(angle);
  const along = dot(d, tangent);
  let beyond = -1e20;
  if (!closed && bi === 0 && t <= 0) beyond = -along;
  if (!closed && bi === segs.length - 1 && t >= 1) beyond = along;
  const inner = f([c * x0 + sn * y0, -sn * x0 + c * y0]);
  const capped = Math.min(Math.max(inner, beyond), 0) + Math.hypot(Math.max(inner, 0), Math.max(beyond, 0));
  const d2: V3 = [0, 1, 2].map((k) => 2 * (s.a[k]! - 2 * s.b[k]! + s.c[k]!)) as unknown as V3;
  const speed = Math.max(len(d1), 1e-20);
  const curvature = s.line ? 0 : len(cross(d1, d2)) / speed ** 3;
  const r = Math.hypot(x0, y0);
  const stretch = Math.abs(rate) / Math.max(1 - curvature * r, 0.1);
  const lo = q.extentMin as unknown as V3 | undefined, hi = q.extentMax as unknown as V3 | undefined;
  const reach = hi ? Math.max(hi[0]! - (pathBox(segs, 0)?.max[0] ?? 0), 0) : Infinity;
  const g = stretch * Math.min(r + Math.abs(capped), Math.max(r, reach));
  const out = (capped * 2) / (g + Math.sqrt(g * g + 4));
  if (!lo || !hi) return out;
  const far = Math.hypot(...[0, 1, 2].map((k) => Math.max(lo[k]! - p[k]!, p[k]! - hi[k]!, 0)));
  return far > 0 ? Math.max(out, far) : out;
}
