/**
 * Node frames on the CPU: every node's transform is a similarity (rotation,
 * uniform scale, translation), and a chain of them composes into one. Codegen
 * composes each node's chain once per value edit, so the shader applies one
 * translation, one quaternion rotation and (where it cannot be folded into the
 * parameters) one scale per node, whatever the depth of the tree.
 *
 * A frame maps a point of the node's local frame to its anchor's frame:
 * x_anchor = rotate(q, s * x_local) + t. 2D frames turn about Z only.
 */
import type { Aabb } from '../ops/index.ts';
import type { Transform } from '../scene/index.ts';

export type Vec3 = readonly [number, number, number];
/** A unit quaternion (x, y, z, w). */
export type Quat = readonly [number, number, number, number];

export interface Frame3 {
  readonly q: Quat;
  readonly s: number;
  readonly t: Vec3;
}

export interface Frame2 {
  /** Turn about Z, in radians. */
  readonly angle: number;
  readonly s: number;
  readonly t: readonly [number, number];
}

export const identity3: Frame3 = { q: [0, 0, 0, 1], s: 1, t: [0, 0, 0] };
export const identity2: Frame2 = { angle: 0, s: 1, t: [0, 0] };

const DEG = Math.PI / 180;

/** The rotation of Euler angles in degrees, order XYZ (three.js's default: R = Rx Ry Rz). */
export function quatFromEuler(rotation: Vec3): Quat {
  const [x, y, z] = rotation.map((a) => (a * DEG) / 2) as [number, number, number];
  const c1 = Math.cos(x), s1 = Math.sin(x), c2 = Math.cos(y), s2 = Math.sin(y), c3 = Math.cos(z), s3 = Math.sin(z);
  return [
    s1 * c2 * c3 + c1 * s2 * s3,
    c1 * s2 * c3 - s1 * c2 * s3,
    c1 * c2 * s3 + s1 * s2 * c3,
    c1 * c2 * c3 - s1 * s2 * s3,
  ];
}

export function quatMul(a: Quat, b: Quat): Quat {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

export const quatConjugate = (q: Quat): Quat => [-q[0], -q[1], -q[2], q[3]];

/** Rotates v by the unit quaternion q: the same formula the shader's `qrot` uses. */
export function quatRotate(q: Quat, v: Vec3): Vec3 {
  const tx = 2 * (q[1] * v[2] - q[2] * v[1]);
  const ty = 2 * (q[2] * v[0] - q[0] * v[2]);
  const tz = 2 * (q[0] * v[1] - q[1] * v[0]);
  return [
    v[0] + q[3] * tx + (q[1] * tz - q[2] * ty),
    v[1] + q[3] * ty + (q[2] * tx - q[0] * tz),
    v[2] + q[3] * tz + (q[0] * ty - q[1] * tx),
  ];
}

export function frame3Of(t: Transform): Frame3 {
  return { q: quatFromEuler(t.rotation), s: t.scale, t: t.position };
}

export function frame2Of(t: Transform): Frame2 {
  return { angle: t.rotation[2] * DEG, s: t.scale, t: [t.position[0], t.position[1]] };
}

/** a after b: first b's map, then a's. */
export function compose3(a: Frame3, b: Frame3): Frame3 {
  const bt = quatRotate(a.q, [b.t[0] * a.s, b.t[1] * a.s, b.t[2] * a.s]);
  return { q: quatMul(a.q, b.q), s: a.s * b.s, t: [bt[0] + a.t[0], bt[1] + a.t[1], bt[2] + a.t[2]] };
}

export function compose2(a: Frame2, b: Frame2): Frame2 {
  const c = Math.cos(a.angle), s = Math.sin(a.angle);
  const x = b.t[0] * a.s, y = b.t[1] * a.s;
  return { angle: a.angle + b.angle, s: a.s * b.s, t: [c * x - s * y + a.t[0], s * x + c * y + a.t[1]] };
}

/** A local point in the anchor frame. */
export function applyFrame3(f: Frame3, p: Vec3): Vec3 {
  const r = quatRotate(f.q, [p[0] * f.s, p[1] * f.s, p[2] * f.s]);
  return [r[0] + f.t[0], r[1] + f.t[1], r[2] + f.t[2]];
}

/** An anchor-frame point in the local frame (the shader's direction). */
export function unapplyFrame3(f: Frame3, p: Vec3): Vec3 {
  const r = quatRotate(quatConjugate(f.q), [p[0] - f.t[0], p[1] - f.t[1], p[2] - f.t[2]]);
  return [r[0] / f.s, r[1] / f.s, r[2] / f.s];
}

export function applyFrame2(f: Frame2, p: Vec3): Vec3 {
  const c = Math.cos(f.angle), s = Math.sin(f.angle);
  const x = p[0] * f.s, y = p[1] * f.s;
  return [c * x - s * y + f.t[0], s * x + c * y + f.t[1], 0];
}

/** The axis-aligned box around a local box once mapped into the anchor frame. */
export function boxToAnchor(b: Aabb, map: (p: Vec3) => Vec3): Aabb {
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  for (let k = 0; k < 8; k++) {
    const c = map([k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]]);
    for (let i = 0; i < 3; i++) {
      min[i] = Math.min(min[i]!, c[i]!);
      max[i] = Math.max(max[i]!, c[i]!);
    }
  }
  return { min: min as unknown as Vec3, max: max as unknown as Vec3 };
}
