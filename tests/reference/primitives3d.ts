/**
 * CPU references for the 3D primitives, written from the geometry where that
 * is short (profiles of solids of revolution, arcs, unions of boxes) and
 * from the cited formula otherwise. Parameters as the document stores them
 * (degrees, scene units).
 */
import type { ParamValues } from '../../src/ops/index.ts';
import { curveRef } from './curve.ts';
import { arcDist, angleFromUp, pieSd, polygonSd, segmentDist } from './geometry2d.ts';
import { boxDist, clamp, cross, DEG, dot, dot2, len, scale, sign, sub, vabs, type V2, type V3 } from './vec.ts';

type Ref = (p: V3, q: ParamValues) => number;
const n = (q: ParamValues, k: string) => q[k] as number;

/**
 * The lattices, from their level-set functions with central-difference gradients and Hessians
 * (not the shader's analytic ones): φ = (|g| - t w |∇g| / 2) / (w (G + t w H / 2)).
 */
const surfaces: Record<string, { g: (x: number, y: number, z: number) => number; G: number; H: number; C: number }> = {
  gyroid: { g: (x, y, z) => Math.sin(x) * Math.cos(y) + Math.sin(y) * Math.cos(z) + Math.sin(z) * Math.cos(x), G: Math.sqrt(3), H: 2, C: 0.34 },
  schwarzP: { g: (x, y, z) => Math.cos(x) + Math.cos(y) + Math.cos(z), G: Math.sqrt(3), H: 1, C: 0.09 },
  schwarzD: {
    g: (x, y, z) => Math.sin(x) * Math.sin(y) * Math.sin(z) + Math.sin(x) * Math.cos(y) * Math.cos(z)
      + Math.cos(x) * Math.sin(y) * Math.cos(z) + Math.cos(x) * Math.cos(y) * Math.sin(z),
    G: Math.sqrt(3), H: 2, C: 0.46,
  },
  neovius: { g: (x, y, z) => 3 * (Math.cos(x) + Math.cos(y) + Math.cos(z)) + 4 * Math.cos(x) * Math.cos(y) * Math.cos(z), G: 7, H: 7, C: -0.3 },
  lidinoid: {
    g: (x, y, z) => 0.5 * (Math.sin(2 * x) * Math.cos(y) * Math.sin(z) + Math.sin(2 * y) * Math.cos(z) * Math.sin(x) + Math.sin(2 * z) * Math.cos(x) * Math.sin(y))
      - 0.5 * (Math.cos(2 * x) * Math.cos(2 * y) + Math.cos(2 * y) * Math.cos(2 * z) + Math.cos(2 * z) * Math.cos(2 * x)) + 0.15,
    G: 1.5 * Math.sqrt(3), H: 6, C: 0.8,
  },
};
export const lattices: Record<string, (p: V3, q: ParamValues) => number> = Object.fromEntries(Object.entries(surfaces).map(([kind, s]) => [kind, (p: V3, q: ParamValues) => {
  const w = (2 * Math.PI) / n(q, 'cell');
  const [x, y, z] = scale(p, w);
  const h = 1e-5;
  const grad = Math.hypot(
    (s.g(x + h, y, z) - s.g(x - h, y, z)) / (2 * h), (s.g(x, y + h, z) - s.g(x, y - h, z)) / (2 * h), (s.g(x, y, z + h) - s.g(x, y, z - h)) / (2 * h));
  const g = s.g(x, y, z);
  const d = Math.min(0.5 * n(q, 'thickness') * w, 1);
  const half = 0.5 * n(q, 'thickness') * w * (1 + s.C * d * d);
  return ((q.variant === 'solid' ? g : Math.abs(g)) - half * grad) / (w * (s.G + half * s.H));
}]));

const v = (q: ParamValues, k: string) => q[k] as unknown as V3;
const rq = (p: V3): V2 => [Math.hypot(p[0], p[2]), p[1]];

function segment3(p: V3, a: V3, b: V3): number {
  const ba = sub(b, a), pa = sub(p, a);
  const h = clamp(dot(pa, ba) / Math.max(dot2(ba), 1e-300), 0, 1);
  return len(sub(pa, scale(ba, h)));
}

export const primitives3d: Record<string, Ref> = {
  sphere: (p, q) => len(p) - n(q, 'radius'),
  box: (p, q) => boxDist(p, v(q, 'halfExtents')),
  roundBox: (p, q) => {
    const r = Math.min(n(q, 'radius'), ...v(q, 'halfExtents'));
    return boxDist(p, v(q, 'halfExtents').map((x) => x - r)) - r;
  },
  boxFrame: (p0, q) => {
    const b = v(q, 'halfExtents'), e = Math.min(n(q, 'thickness'), 0.5 * Math.min(...b));
    const p = sub(vabs(p0), b);
    const w = p.map((x) => Math.abs(x + e) - e) as V3;
    const part = (a: V3) => len(a.map((x) => Math.max(x, 0))) + Math.min(Math.max(...a), 0);
    return Math.min(part([p[0], w[1], w[2]]), part([w[0], p[1], w[2]]), part([w[0], w[1], p[2]]));
  },
  torus: (p, q) => Math.hypot(Math.hypot(p[0], p[2]) - n(q, 'majorRadius'), p[1]) - n(q, 'minorRadius'),
  cappedTorus: (p, q) => {
    // Distance to an arc of the circle of radius ra in the XY plane, within the aperture of +Y.
    const a = n(q, 'aperture') * DEG, ra = n(q, 'majorRadius');
    const ends: V3[] = [[ra * Math.sin(a), ra * Math.cos(a), 0], [-ra * Math.sin(a), ra * Math.cos(a), 0]];
    const l = Math.hypot(p[0], p[1]);
    const onArc = l > 0 && angleFromUp([p[0], p[1]]) <= a;
    const d = Math.min(onArc ? Math.hypot(l - ra, p[2]) : Infinity, ...ends.map((e) => len(sub(p, e))));
    return d - n(q, 'minorRadius');
  },
  link: (p, q) => {
    // Distance to a stadium curve in the XY plane: two straight sides and two half circles.
    const le = n(q, 'halfLength'), r1 = n(q, 'majorRadius');
    const sides = Math.min(segment3(p, [r1, -le, 0], [r1, le, 0]), segment3(p, [-r1, -le, 0], [-r1, le, 0]));
    const half = (c: number, up: boolean) => {
      const d = [p[0], p[1] - c] as V2;
      const l = Math.hypot(...d);
      const on = up ? d[1] >= 0 : d[1] <= 0;
      return on && l > 0 ? Math.hypot(l - r1, p[2]) : Infinity;
    };
    return Math.min(sides, half(le, true), half(-le, false)) - n(q, 'minorRadius');
  },
  infiniteCylinder: (p, q) => Math.hypot(p[0], p[2]) - n(q, 'radius'),
  cone: (p, q) => {
    const h = n(q, 'height'), r = h * Math.tan(n(q, 'angle') * DEG);
    return polygonSd(rq(p), [[0, 0], [-r, -h], [r, -h]]);
  },
  infiniteCone: (p, q) => {
    const a = n(q, 'angle') * DEG;
    const c: V2 = [Math.sin(a), Math.cos(a)];
    const w: V2 = [Math.hypot(p[0], p[2]), -p[1]];
    // Distance to the ray from the tip along the side, signed by the side of the cone line.
    const t = Math.max(dot(w, c), 0);
    const d = Math.hypot(w[0] - c[0] * t, w[1] - c[1] * t);
    return w[0] * c[1] - w[1] * c[0] < 0 ? -d : d;
  },
  plane: (p, q) => dot(p, scale(v(q, 'normal'), 1 / len(v(q, 'normal')))) - n(q, 'height'),
  hexPrism: (p, q) => {
    const r = n(q, 'radius') / Math.cos(Math.PI / 6);
    const hex: V2[] = [0, 1, 2, 3, 4, 5].map((i) => [r * Math.cos((i * Math.PI) / 3), r * Math.sin((i * Math.PI) / 3)]);
    const d2 = polygonSd([p[0], p[1]], hex);
    const w: V2 = [d2, Math.abs(p[2]) - n(q, 'halfLength')];
    return Math.min(Math.max(...w), 0) + Math.hypot(Math.max(w[0], 0), Math.max(w[1], 0));
  },
  triPrism: (p, q) => {
    const h = n(q, 'size'), z = n(q, 'halfLength');
    const a = vabs(p);
    return Math.max(a[2] - z, Math.max(a[0] * 0.8660254038 + p[1] * 0.5, -p[1]) - h * 0.5);
  },
  curve: curveRef,
  capsule: (p, q) => segment3(p, v(q, 'a'), v(q, 'b')) - n(q, 'radius'),
  verticalCapsule: (p, q) => segment3(p, [0, -n(q, 'halfHeight'), 0], [0, n(q, 'halfHeight'), 0]) - n(q, 'radius'),
  cylinder: (p, q) => boxDist(rq(p), [n(q, 'radius'), n(q, 'halfHeight')]),
  cappedCylinder: (p, q) => {
    // In the frame of the axis: (distance from the axis, position along it) against a rectangle.
    const a = v(q, 'a'), b = v(q, 'b');
    const ax = sub(b, a), L = len(ax), u = scale(ax, 1 / L), c = scale([a[0] + b[0], a[1] + b[1], a[2] + b[2]], 0.5) as V3;
    const pc = sub(p, c), y = dot(pc, u);
    return boxDist([len(sub(pc, scale(u, y))), y], [n(q, 'radius'), L / 2]);
  },
  roundedCylinder: (p, q) => {
    const ra = n(q, 'radius'), h = n(q, 'halfHeight'), rb = Math.min(n(q, 'rounding'), ra, h);
    return boxDist(rq(p), [ra - rb, h - rb]) - rb;
  },
  cappedCone: (p, q) => {
    const h = n(q, 'halfHeight'), r1 = n(q, 'bottomRadius'), r2 = n(q, 'topRadius');
    return polygonSd(rq(p), [[-r1, -h], [r1, -h], [r2, h], [-r2, h]]);
  },
  cappedConeSegment: (p, q) => {
    const a = v(q, 'a'), b = v(q, 'b'), ra = n(q, 'radiusA'), rb = n(q, 'radiusB');
    const ax = sub(b, a), L = len(ax), u = scale(ax, 1 / L);
    const pa = sub(p, a), y = dot(pa, u);
    return polygonSd([len(sub(pa, scale(u, y))), y], [[-ra, 0], [ra, 0], [rb, L], [-rb, L]]);
  },
  solidAngle: (p, q) => pieSd(rq(p), n(q, 'angle') * DEG, n(q, 'radius')),
  cutSphere: (p, q) => {
    const r = n(q, 'radius'), h = clamp(n(q, 'cutHeight'), -r, r), w = Math.sqrt(r * r - h * h);
    const m = rq(p);
    // The cap above the cut: the arc above y = h and the chord across it.
    const d = Math.min(
      arcDist(m, [0, 0], r, (x) => x[1] >= h, [[w, h], [-w, h]]),
      segmentDist(m, [-w, h], [w, h]),
    );
    return len(m) < r && m[1] > h ? -d : d;
  },
  cutHollowSphere: (p, q) => {
    const r = n(q, 'radius'), h = clamp(n(q, 'cutHeight'), -r, r), w = Math.sqrt(r * r - h * h);
    return arcDist(rq(p), [0, 0], r, (x) => x[1] <= h, [[w, h], [-w, h]]) - n(q, 'thickness');
  },
  deathStar: (p, q) => {
    // In the meridian plane of the X axis: the part of circle A outside B, and of B inside A.
    const ra = n(q, 'radius'), rb = n(q, 'biteRadius'), d = n(q, 'biteDistance');
    const m: V2 = [p[0], Math.hypot(p[1], p[2])];
    const a = (ra * ra - rb * rb + d * d) / (2 * d);
    const meet = ra * ra - a * a;
    if (meet <= 0) {
      // The spheres do not cross: either the bite misses or it swallows A.
      return Math.max(len(m) - ra, -(Math.hypot(m[0] - d, m[1]) - rb));
    }
    const b = Math.sqrt(meet);
    const ends: V2[] = [[a, b], [a, -b]];
    const dist = Math.min(
      arcDist(m, [0, 0], ra, (x) => x[0] <= a, ends),
      arcDist(m, [d, 0], rb, (x) => x[0] <= a, ends),
    );
    const inside = len(m) < ra && Math.hypot(m[0] - d, m[1]) > rb;
    return inside ? -dist : dist;
  },
  roundCone: (p, q) => {
    const r1 = n(q, 'bottomRadius'), r2 = n(q, 'topRadius'), h = n(q, 'height');
    const b = clamp((r1 - r2) / h, -0.9999, 0.9999), a = Math.sqrt(1 - b * b);
    const m = rq(p), k = dot(m, [-b, a]);
    if (k < 0) return len(m) - r1;
    if (k > a * h) return Math.hypot(m[0], m[1] - h) - r2;
    return dot(m, [a, b]) - r1;
  },
  roundConeSegment: (p, q) => {
    // The tangent cone between two spheres, in the meridian plane of the axis.
    const a = v(q, 'a'), b = v(q, 'b'), r1 = n(q, 'radiusA'), r2 = n(q, 'radiusB');
    const ax = sub(b, a), L = len(ax), u = scale(ax, 1 / L);
    const pa = sub(p, a), y = dot(pa, u);
    const m: V2 = [len(sub(pa, scale(u, y))), y];
    const s = (r1 - r2) / L;
    if (Math.abs(s) >= 1) return Math.min(len(m) - r1, Math.hypot(m[0], m[1] - L) - r2);
    const c = Math.sqrt(1 - s * s);
    // The side touches sphere 1 at r1 (c, s) and sphere 2 at (0, L) + r2 (c, s); (c, s) is its outward normal.
    const t1: V2 = [r1 * c, r1 * s], t2: V2 = [r2 * c, L + r2 * s];
    const along = (m[0] - t1[0]) * (t2[0] - t1[0]) + (m[1] - t1[1]) * (t2[1] - t1[1]);
    const l2 = (t2[0] - t1[0]) ** 2 + (t2[1] - t1[1]) ** 2;
    if (along < 0) return len(m) - r1;
    if (along > l2) return Math.hypot(m[0], m[1] - L) - r2;
    return dot(sub(m, t1), [c, s]);
  },
  ellipsoid: (p, q) => {
    const r = v(q, 'radii');
    const k0 = len(p.map((x, i) => x / r[i]!)), k1 = len(p.map((x, i) => x / (r[i]! * r[i]!)));
    return k1 < 1e-12 ? -Math.min(...r) : (k0 * (k0 - 1)) / k1;
  },
  vesicaSegment: (p, q) => {
    const a = v(q, 'a'), b = v(q, 'b');
    const L = len(sub(b, a)), u = scale(sub(b, a), 1 / L), c = scale([a[0] + b[0], a[1] + b[1], a[2] + b[2]], 0.5) as V3;
    const pc = sub(p, c), y = dot(pc, u);
    const m: V2 = [len(sub(pc, scale(u, y))), Math.abs(y)];
    const r = L / 2, w = clamp(n(q, 'width'), 1e-6, r * 0.999);
    // The profile's arcs: circles through the tips and (w, 0), centred on the axis' normal at (-d, 0).
    const d = (r * r - w * w) / (2 * w), R = d + w;
    const dist = arcDist(m, [-d, 0], R, (x) => x[0] >= 0, [[0, r], [0, -r]]);
    const inside = Math.hypot(m[0] + d, m[1]) < R && m[1] < r;
    return inside ? -dist : dist;
  },
  rhombus: (p0, q) => {
    const p = vabs(p0), la = n(q, 'halfWidth'), lb = n(q, 'halfDepth');
    const d2 = polygonSd([p[0], p[2]], [[la, 0], [0, lb], [-la, 0], [0, -lb]]) - n(q, 'rounding');
    const w: V2 = [d2, p[1] - n(q, 'halfHeight')];
    return Math.min(Math.max(...w), 0) + Math.hypot(Math.max(w[0], 0), Math.max(w[1], 0));
  },
  octahedron: (p0, q) => {
    const p = vabs(p0), s = n(q, 'size');
    const m = p[0] + p[1] + p[2] - s;
    let r: V3;
    if (3 * p[0] < m) r = p;
    else if (3 * p[1] < m) r = [p[1], p[2], p[0]];
    else if (3 * p[2] < m) r = [p[2], p[0], p[1]];
    else return m * 0.57735027;
    const k = clamp(0.5 * (r[2] - r[1] + s), 0, s);
    return len([r[0], r[1] - s + k, r[2] - k]);
  },
  pyramid: (p, q) => {
    // Four side triangles and the base square (two triangles); inside is above the base and under every side.
    const w = n(q, 'base') / 2, h = n(q, 'height');
    const apex: V3 = [0, h, 0];
    const c: V3[] = [[w, 0, w], [-w, 0, w], [-w, 0, -w], [w, 0, -w]];
    const d = Math.min(
      ...c.map((x, i) => triangleDist(p, x, c[(i + 1) % 4]!, apex)),
      triangleDist(p, c[0]!, c[1]!, c[2]!), triangleDist(p, c[0]!, c[2]!, c[3]!),
    );
    const inside = p[1] > 0 && Math.max(Math.abs(p[0]), Math.abs(p[2])) < w * (1 - p[1] / h);
    return inside ? -d : d;
  },
  triangle: (p, q) => triangleDist(p, v(q, 'a'), v(q, 'b'), v(q, 'c')) - n(q, 'thickness'),
  quad: (p, q) => Math.min(
    triangleDist(p, v(q, 'a'), v(q, 'b'), v(q, 'c')), triangleDist(p, v(q, 'a'), v(q, 'c'), v(q, 'd')),
  ) - n(q, 'thickness'),
  tetrahedron: (p, q) => {
    const k = 1 / Math.sqrt(3);
    const ns: V3[] = [[k, k, k], [-k, -k, k], [k, -k, -k], [-k, k, -k]];
    return Math.max(...ns.map((x) => dot(p, x))) - n(q, 'radius');
  },
  dodecahedron: (p, q) => {
    const g = (1 + Math.sqrt(5)) / 2;
    const ns: V3[] = [[0, 1, g], [0, -1, g], [1, g, 0], [-1, g, 0], [g, 0, 1], [-g, 0, 1]];
    return Math.max(...ns.map((x) => Math.abs(dot(p, x)) / len(x))) - n(q, 'radius');
  },
  icosahedron: (p, q) => {
    const g = (1 + Math.sqrt(5)) / 2;
    const ns: V3[] = [[1, 1, 1], [-1, 1, 1], [1, -1, 1], [1, 1, -1],
      [0, 1 / g, g], [0, -1 / g, g], [g, 0, 1 / g], [-g, 0, 1 / g], [1 / g, g, 0], [-1 / g, g, 0]];
    return Math.max(...ns.map((x) => Math.abs(dot(p, x)) / len(x))) - n(q, 'radius');
  },
  ...lattices,
};

/** Unsigned distance to a triangle: to its plane inside the prism over it, else to the nearest edge. */
function triangleDist(p: V3, a: V3, b: V3, c: V3): number {
  const nrm = cross(sub(b, a), sub(c, a));
  const inside = [[a, b], [b, c], [c, a]].every(([u, w]) => dot(cross(sub(w!, u!), nrm), sub(p, u!)) <= 0);
  if (inside) return Math.abs(dot(sub(p, a), nrm)) / len(nrm);
  return Math.min(segment3(p, a, b), segment3(p, b, c), segment3(p, c, a));
}
