/** CPU references for the 2D shapes, mostly from polygons, arcs and segments (geometry2d.ts). */
import type { ParamValues } from '../../src/ops/index.ts';
import { arcDist, angleFromUp, pieSd, polygonSd, segmentDist, starVertices } from './geometry2d.ts';
import { boxDist, clamp, DEG, len, type V2 } from './vec.ts';
import { textRef } from './text.ts';

type Ref = (p: V2, q: ParamValues) => number;
const n = (q: ParamValues, k: string) => q[k] as number;

function regularPolygon(r: number, sides: number): V2[] {
  return Array.from({ length: sides }, (_, i) => [r * Math.sin((2 * Math.PI * i) / sides), r * Math.cos((2 * Math.PI * i) / sides)] as V2);
}

export const shapes2d: Record<string, Ref> = {
  circle: (p, q) => len(p) - n(q, 'radius'),
  rectangle: (p, q) => boxDist(p, [n(q, 'halfWidth'), n(q, 'halfHeight')]),
  roundedRectangle: (p, q) => {
    const b: V2 = [n(q, 'halfWidth'), n(q, 'halfHeight')];
    const r = Math.min(n(q, 'radius'), ...b);
    return boxDist(p, [b[0] - r, b[1] - r]) - r;
  },
  equilateralTriangle: (p, q) => {
    const r = n(q, 'size'), k = Math.sqrt(3);
    return polygonSd(p, [[-r, -r / k], [r, -r / k], [0, (2 * r) / k]]);
  },
  isoscelesTriangle: (p, q) => {
    const w = n(q, 'halfWidth'), h = n(q, 'height');
    return polygonSd(p, [[-w, 0], [w, 0], [0, h]]);
  },
  hexagon: (p, q) => {
    const r = n(q, 'radius') / Math.cos(Math.PI / 6);
    return polygonSd(p, [0, 1, 2, 3, 4, 5].map((i) => [r * Math.cos((i * Math.PI) / 3), r * Math.sin((i * Math.PI) / 3)] as V2));
  },
  regularPolygon: (p, q) => polygonSd(p, regularPolygon(n(q, 'radius'), n(q, 'sides'))),
  star: (p, q) => {
    const sides = n(q, 'points'), m = Math.min(n(q, 'sharpness'), sides);
    const an = Math.PI / sides, en = Math.PI / m;
    const r = n(q, 'radius');
    return polygonSd(p, starVertices(sides, r, (r * Math.sin(en - an)) / Math.sin(en)));
  },
  pie: (p, q) => pieSd(p, n(q, 'aperture') * DEG, n(q, 'radius')),
  arc: (p, q) => {
    const a = n(q, 'aperture') * DEG, r = n(q, 'radius');
    const ends: V2[] = [[r * Math.sin(a), r * Math.cos(a)], [-r * Math.sin(a), r * Math.cos(a)]];
    return arcDist(p, [0, 0], r, (x) => angleFromUp(x) <= a, ends) - n(q, 'thickness');
  },
  ring: (p, q) => Math.abs(len(p) - n(q, 'radius')) - n(q, 'thickness'),
  vesica: (p, q) => {
    const r = n(q, 'radius'), d = clamp(n(q, 'offset'), 0, r * 0.999), b = Math.sqrt(r * r - d * d);
    const ends: V2[] = [[0, b], [0, -b]];
    const dist = Math.min(
      arcDist(p, [-d, 0], r, (x) => x[0] >= 0, ends),
      arcDist(p, [d, 0], r, (x) => x[0] <= 0, ends),
    );
    const inside = Math.hypot(p[0] + d, p[1]) < r && Math.hypot(p[0] - d, p[1]) < r;
    return inside ? -dist : dist;
  },
  roundedX: (p, q) => {
    const h = n(q, 'size') / 2;
    return Math.min(segmentDist(p, [-h, -h], [h, h]), segmentDist(p, [-h, h], [h, -h])) - n(q, 'thickness');
  },
  trapezoid: (p, q) => {
    const r1 = n(q, 'bottomHalfWidth'), r2 = n(q, 'topHalfWidth'), he = n(q, 'halfHeight');
    return polygonSd(p, [[-r1, -he], [r1, -he], [r2, he], [-r2, he]]);
  },
  parallelogram: (p, q) => {
    const w = n(q, 'halfWidth'), h = n(q, 'halfHeight'), s = n(q, 'skew');
    return polygonSd(p, [[-w - s, -h], [w - s, -h], [w + s, h], [-w + s, h]]);
  },
  heart: (p0, q) => {
    const s = n(q, 'size');
    const p: V2 = [Math.abs(p0[0] / s), p0[1] / s + 0.5];
    if (p[1] + p[0] > 1) return (Math.hypot(p[0] - 0.25, p[1] - 0.75) - Math.SQRT2 / 4) * s;
    const t = 0.5 * Math.max(p[0] + p[1], 0);
    return Math.sqrt(Math.min((p[0]) ** 2 + (p[1] - 1) ** 2, (p[0] - t) ** 2 + (p[1] - t) ** 2)) * Math.sign(p[0] - p[1]) * s;
  },
  cross: (p, q) => {
    const a = n(q, 'armLength'), w = Math.min(n(q, 'armWidth'), a);
    return polygonSd(p, [[w, w], [w, a], [-w, a], [-w, w], [-a, w], [-a, -w], [-w, -w], [-w, -a], [w, -a], [w, -w], [a, -w], [a, w]]);
  },
  text: textRef,
};
