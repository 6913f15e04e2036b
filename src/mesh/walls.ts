/**
 * Wall thickness on a mesh: from a vertex, a ray inward along its normal (the
 * area-weighted mean of its triangles') to the first triangle that faces the
 * other way, which is the wall's far side. A hit on a triangle facing the same
 * way (the next face round a concave corner) is not a wall and is skipped.
 * `isoform mesh --report` prints the thinnest; the lattice tests measure walls
 * with it.
 */
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import type { Mesh } from './extract.ts';

export interface WallSample {
  /** The vertex the ray left from. */
  readonly at: readonly [number, number, number];
  readonly thickness: number;
}

/** Each vertex's neighbours (with repeats), from compressed rows. */
export function vertexRings(ix: Uint32Array, vertices: number): (v: number) => number[] {
  const start = new Uint32Array(vertices + 1);
  for (let i = 0; i < ix.length; i++) start[ix[i]! + 1]! += 2;
  for (let v = 0; v < vertices; v++) start[v + 1]! += start[v]!;
  const fill = start.slice(0, vertices);
  const to = new Uint32Array(ix.length * 2);
  for (let t = 0; t < ix.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const v = ix[t + k]!;
      to[fill[v]!++] = ix[t + (k + 1) % 3]!;
      to[fill[v]!++] = ix[t + (k + 2) % 3]!;
    }
  }
  return (v) => Array.from(to.subarray(start[v]!, start[v + 1]!));
}

/**
 * Walls at every `stride`-th vertex (those `keep` accepts, when given), at most
 * `maxDistance` deep (farther walls are not walls a printer worries about).
 */
export function wallSamples(m: Mesh, o: { stride?: number; maxDistance?: number; keep?: (x: number, y: number, z: number) => boolean } = {}): WallSample[] {
  const p = m.positions, ix = m.indices;
  const normals = new Float32Array(p.length);
  for (let t = 0; t < ix.length; t += 3) {
    const a = ix[t]!, b = ix[t + 1]!, c = ix[t + 2]!;
    const ux = p[b * 3]! - p[a * 3]!, uy = p[b * 3 + 1]! - p[a * 3 + 1]!, uz = p[b * 3 + 2]! - p[a * 3 + 2]!;
    const vx = p[c * 3]! - p[a * 3]!, vy = p[c * 3 + 1]! - p[a * 3 + 1]!, vz = p[c * 3 + 2]! - p[a * 3 + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) { normals[v * 3]! += nx; normals[v * 3 + 1]! += ny; normals[v * 3 + 2]! += nz; }
  }
  const geometry = new BufferGeometry();
  geometry.setAttribute('position', new BufferAttribute(p, 3));
  geometry.setIndex(new BufferAttribute(ix, 1));
  const bvh = new MeshBVH(geometry);
  const neighbours = vertexRings(ix, p.length / 3);
  const out: WallSample[] = [];
  const ray = new Ray();
  const n = new Vector3();
  const far = o.maxDistance ?? Infinity;
  const stride = Math.max(1, Math.round(o.stride ?? 1));
  for (let v = 0; v < p.length / 3; v += stride) {
    const x = p[v * 3]!, y = p[v * 3 + 1]!, z = p[v * 3 + 2]!;
    if (o.keep && !o.keep(x, y, z)) continue;
    n.set(normals[v * 3]!, normals[v * 3 + 1]!, normals[v * 3 + 2]!);
    if (n.lengthSq() === 0) continue;
    n.normalize();
    // Start a hair inside, so the ray does not meet the vertex's own triangles.
    const eps = 1e-5 * (1 + Math.abs(x) + Math.abs(y) + Math.abs(z));
    ray.origin.set(x, y, z).addScaledVector(n, -eps);
    ray.direction.copy(n).negate();
    const hits = bvh.raycast(ray, DoubleSide, 0, far);
    hits.sort((a, b) => a.distance - b.distance);
    // Not the vertex's own fan, nor the triangles next to it (the far side of a crease it sits on).
    const ring = new Set(neighbours(v)).add(v);
    const near = (f: { a: number; b: number; c: number }) => ring.has(f.a) || ring.has(f.b) || ring.has(f.c);
    const wall = hits.find((h) => h.face && h.face.normal.dot(n) < -0.2 && !near(h.face));
    if (wall) out.push({ at: [x, y, z], thickness: wall.distance + eps });
  }
  return out;
}
