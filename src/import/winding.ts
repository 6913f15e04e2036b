/**
 * Generalized winding numbers (Jacobson, Kavan and Sorkine-Hornung 2013) in
 * the fast hierarchical form of Barill et al. (2018): the sum of the solid
 * angles the triangles subtend at a point, over 4π. It is 1 inside a closed
 * mesh, 0 outside, and degrades gracefully where the mesh has holes,
 * flipped or duplicate triangles: the sign of a point is w > 1/2.
 *
 * The hierarchy is three-mesh-bvh's (its node buffer, read as its layout
 * documents: six bounds floats, then a leaf's triangle offset and count or an
 * inner node's right-child offset). Each node gets its triangles' dipole: the
 * area-weighted normal sum and centroid, and the radius around the centroid
 * that holds them. A node far from the point (distance over BETA times its
 * radius) adds its dipole's solid angle; a near one opens, down to exact
 * triangles at the leaves.
 */
import type { MeshBVH } from 'three-mesh-bvh';

/** How far (in node radii) a node must be for its dipole to stand in for its triangles. Barill et al. use 2. */
export const BETA = 2;

const FLOATS_PER_NODE = 8;
const IS_LEAF = 0xffff;

export class WindingTree {
  private readonly u32: Uint32Array;
  private readonly u16: Uint16Array;
  /** Per node (by index = word offset / 8): normal sum (3), centroid (3), radius. */
  private readonly dipoles: Float64Array;
  private readonly stack = new Int32Array(256);

  constructor(bvh: MeshBVH, private readonly positions: Float32Array, private readonly index: Uint32Array) {
    const roots = (bvh as unknown as { _roots: ArrayBuffer[] })._roots;
    if (!roots || roots.length !== 1) throw new Error('the mesh must form one BVH root (no geometry groups)');
    this.u32 = new Uint32Array(roots[0]!);
    this.u16 = new Uint16Array(roots[0]!);
    const nodes = this.u32.length / FLOATS_PER_NODE;
    this.dipoles = new Float64Array(nodes * 7);
    this.build(0);
  }

  private isLeaf(n32: number): boolean {
    return this.u16[n32 * 2 + 15] === IS_LEAF;
  }

  /** Fills the node's dipole from its triangles (leaf) or children; returns [area, points...] for the radius. */
  private build(n32: number): void {
    const d = this.dipoles;
    const at = (n32 / FLOATS_PER_NODE) * 7;
    if (this.isLeaf(n32)) {
      const offset = this.u32[n32 + 6]!, count = this.u16[n32 * 2 + 14]!;
      let nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0, area = 0;
      const P = this.positions, I = this.index;
      for (let t = offset; t < offset + count; t++) {
        const a = I[t * 3]! * 3, b = I[t * 3 + 1]! * 3, c = I[t * 3 + 2]! * 3;
        const e1x = P[b]! - P[a]!, e1y = P[b + 1]! - P[a + 1]!, e1z = P[b + 2]! - P[a + 2]!;
        const e2x = P[c]! - P[a]!, e2y = P[c + 1]! - P[a + 1]!, e2z = P[c + 2]! - P[a + 2]!;
        const tx = (e1y * e2z - e1z * e2y) / 2, ty = (e1z * e2x - e1x * e2z) / 2, tz = (e1x * e2y - e1y * e2x) / 2;
        const ar = Math.hypot(tx, ty, tz);
        nx += tx; ny += ty; nz += tz;
        cx += ar * (P[a]! + P[b]! + P[c]!) / 3; cy += ar * (P[a + 1]! + P[b + 1]! + P[c + 1]!) / 3; cz += ar * (P[a + 2]! + P[b + 2]! + P[c + 2]!) / 3;
        area += ar;
      }
      d[at] = nx; d[at + 1] = ny; d[at + 2] = nz;
      if (area > 0) { cx /= area; cy /= area; cz /= area; } else {
        const a = I[offset * 3]! * 3;
        cx = P[a]!; cy = P[a + 1]!; cz = P[a + 2]!;
      }
      d[at + 3] = cx; d[at + 4] = cy; d[at + 5] = cz;
      let r = 0;
      for (let t = offset; t < offset + count; t++) {
        for (let k = 0; k < 3; k++) {
          const v = I[t * 3 + k]! * 3;
          r = Math.max(r, Math.hypot(P[v]! - cx, P[v + 1]! - cy, P[v + 2]! - cz));
        }
      }
      d[at + 6] = r;
      this.areas.set(n32, area);
      return;
    }
    const left = n32 + FLOATS_PER_NODE, right = n32 + this.u32[n32 + 6]! * FLOATS_PER_NODE;
    this.build(left);
    this.build(right);
    const l = (left / FLOATS_PER_NODE) * 7, r = (right / FLOATS_PER_NODE) * 7;
    const al = this.areas.get(left)!, ar = this.areas.get(right)!;
    const area = al + ar;
    for (let k = 0; k < 3; k++) d[at + k] = d[l + k]! + d[r + k]!;
    for (let k = 3; k < 6; k++) d[at + k] = area > 0 ? (d[l + k]! * al + d[r + k]! * ar) / area : (d[l + k]! + d[r + k]!) / 2;
    const reach = (c: number) => Math.hypot(d[c + 3]! - d[at + 3]!, d[c + 4]! - d[at + 4]!, d[c + 5]! - d[at + 5]!) + d[c + 6]!;
    d[at + 6] = Math.max(reach(l), reach(r));
    this.areas.set(n32, area);
  }

  private readonly areas = new Map<number, number>();

  /** The winding number at (x, y, z). */
  at(x: number, y: number, z: number): number {
    const d = this.dipoles, u32 = this.u32, P = this.positions, I = this.index;
    const stack = this.stack;
    let top = 0;
    stack[top++] = 0;
    let sum = 0;
    while (top > 0) {
      const n32 = stack[--top]!;
      const at = (n32 / FLOATS_PER_NODE) * 7;
      const rx = d[at + 3]! - x, ry = d[at + 4]! - y, rz = d[at + 5]! - z;
      const dist = Math.sqrt(rx * rx + ry * ry + rz * rz);
      if (dist > BETA * d[at + 6]!) {
        // The dipole: N . (c - q) / |c - q|^3 is the solid angle of a small patch.
        sum += (d[at]! * rx + d[at + 1]! * ry + d[at + 2]! * rz) / (dist * dist * dist);
        continue;
      }
      if (this.isLeaf(n32)) {
        const offset = u32[n32 + 6]!, count = this.u16[n32 * 2 + 14]!;
        for (let t = offset; t < offset + count; t++) {
          const a = I[t * 3]! * 3, b = I[t * 3 + 1]! * 3, c = I[t * 3 + 2]! * 3;
          sum += solidAngle(P[a]! - x, P[a + 1]! - y, P[a + 2]! - z, P[b]! - x, P[b + 1]! - y, P[b + 2]! - z, P[c]! - x, P[c + 1]! - y, P[c + 2]! - z);
        }
        continue;
      }
      if (top + 2 > stack.length) throw new Error('the BVH is deeper than the winding number walk allows');
      stack[top++] = n32 + FLOATS_PER_NODE;
      stack[top++] = n32 + u32[n32 + 6]! * FLOATS_PER_NODE;
    }
    return sum / (4 * Math.PI);
  }
}

/**
 * The signed solid angle of the triangle (a, b, c), given relative to the
 * point (Van Oosterom and Strackee 1983): positive seen from behind a
 * counter-clockwise triangle, that is from inside a mesh whose triangles
 * wind outward.
 */
export function solidAngle(ax: number, ay: number, az: number, bx: number, by: number, bz: number, cx: number, cy: number, cz: number): number {
  const la = Math.sqrt(ax * ax + ay * ay + az * az), lb = Math.sqrt(bx * bx + by * by + bz * bz), lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
  const det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
  const den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (bx * cx + by * cy + bz * cz) * la + (cx * ax + cy * ay + cz * az) * lb;
  return 2 * Math.atan2(det, den);
}
