/**
 * Exact 2D distances built from first principles (segments, arcs, polygons),
 * independent of the shader formulas they check.
 */
import { clamp, len, type V2 } from './vec.ts';

export function segmentDist(p: V2, a: V2, b: V2): number {
  const ba: V2 = [b[0] - a[0], b[1] - a[1]];
  const pa: V2 = [p[0] - a[0], p[1] - a[1]];
  const l2 = ba[0] ** 2 + ba[1] ** 2;
  const h = l2 === 0 ? 0 : clamp((pa[0] * ba[0] + pa[1] * ba[1]) / l2, 0, 1);
  return Math.hypot(pa[0] - ba[0] * h, pa[1] - ba[1] * h);
}

/** Whether p is inside a simple polygon (even-odd rule). */
export function insidePolygon(p: V2, v: readonly V2[]): boolean {
  let inside = false;
  for (let i = 0, j = v.length - 1; i < v.length; j = i++) {
    const a = v[i]!, b = v[j]!;
    if ((a[1] > p[1]) !== (b[1] > p[1]) && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) inside = !inside;
  }
  return inside;
}

/** Signed distance to a simple polygon. */
export function polygonSd(p: V2, v: readonly V2[]): number {
  let d = Infinity;
  for (let i = 0, j = v.length - 1; i < v.length; j = i++) d = Math.min(d, segmentDist(p, v[j]!, v[i]!));
  return insidePolygon(p, v) ? -d : d;
}

/**
 * Distance to the part of the circle (centre c, radius r) where `keep` holds;
 * `ends` are that arc's end points.
 */
export function arcDist(p: V2, c: V2, r: number, keep: (q: V2) => boolean, ends: readonly V2[]): number {
  const dx = p[0] - c[0], dy = p[1] - c[1];
  const l = Math.hypot(dx, dy);
  const onCircle: V2 = l === 0 ? [c[0] + r, c[1]] : [c[0] + (dx / l) * r, c[1] + (dy / l) * r];
  const endDist = Math.min(...ends.map((e) => Math.hypot(p[0] - e[0], p[1] - e[1])), Infinity);
  return keep(onCircle) ? Math.min(Math.abs(l - r), endDist) : endDist;
}

/** Angle of q from +Y, in [0, π]. */
export const angleFromUp = (q: V2): number => Math.atan2(Math.abs(q[0]), q[1]);

/** Signed distance to a circular sector around +Y with half aperture a (radians). */
export function pieSd(p: V2, a: number, r: number): number {
  const e1: V2 = [r * Math.sin(a), r * Math.cos(a)], e2: V2 = [-e1[0], e1[1]];
  const d = Math.min(
    arcDist(p, [0, 0], r, (q) => angleFromUp(q) <= a, [e1, e2]),
    segmentDist(p, [0, 0], e1), segmentDist(p, [0, 0], e2),
  );
  const inside = len(p) < r && angleFromUp(p) < a;
  return inside ? -d : d;
}

/** Vertices of a regular star (n points of radius r, inner radius ri), first point up. */
export function starVertices(n: number, r: number, ri: number): V2[] {
  const out: V2[] = [];
  for (let i = 0; i < 2 * n; i++) {
    const a = (i * Math.PI) / n;
    const rr = i % 2 === 0 ? r : ri;
    out.push([rr * Math.sin(a), rr * Math.cos(a)]);
  }
  return out;
}
