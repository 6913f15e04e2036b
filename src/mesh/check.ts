/**
 * What a mesh is, measured: watertight (every edge in exactly two
 * triangles, once each way), 2-manifold (every vertex's triangles form one
 * disc), free of degenerate triangles; its Euler characteristic, volume and
 * area. The tests, the CLI and the editor's figures all use these.
 */
import type { Mesh } from './extract.ts';

export interface MeshReport {
  readonly vertices: number;
  readonly triangles: number;
  /** Every edge is used by exactly two triangles, in opposite directions. */
  readonly watertight: boolean;
  /** Watertight, and the triangles round each vertex form a single fan (one disc). */
  readonly manifold: boolean;
  /** Triangles with (near) zero area or a repeated vertex. */
  readonly degenerate: number;
  /** V - E + F. */
  readonly euler: number;
  readonly volume: number;
  readonly area: number;
}

/** Measures a mesh. */
export function checkMesh(m: Mesh): MeshReport {
  const p = m.positions, ix = m.indices;
  const triangles = ix.length / 3;
  const vertices = p.length / 3;
  // Directed edges: each must appear once, and its reverse once.
  const directed = new Map<number, number>();
  const key = (a: number, b: number) => a * vertices + b;
  let degenerate = 0;
  let volume = 0;
  let area = 0;
  for (let t = 0; t < triangles; t++) {
    const a = ix[t * 3]!, b = ix[t * 3 + 1]!, c = ix[t * 3 + 2]!;
    for (const [u, v] of [[a, b], [b, c], [c, a]] as const) directed.set(key(u, v), (directed.get(key(u, v)) ?? 0) + 1);
    const ax = p[a * 3]!, ay = p[a * 3 + 1]!, az = p[a * 3 + 2]!;
    const ux = p[b * 3]! - ax, uy = p[b * 3 + 1]! - ay, uz = p[b * 3 + 2]! - az;
    const vx = p[c * 3]! - ax, vy = p[c * 3 + 1]! - ay, vz = p[c * 3 + 2]! - az;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    const twice = Math.hypot(nx, ny, nz);
    const longest = Math.max(Math.hypot(ux, uy, uz), Math.hypot(vx, vy, vz));
    if (a === b || b === c || a === c || twice <= 1e-12 * Math.max(1e-12, longest * longest)) degenerate++;
    area += twice / 2;
    // Signed volume of the tetrahedron to the origin.
    volume += (ax * (p[b * 3 + 1]! * p[c * 3 + 2]! - p[b * 3 + 2]! * p[c * 3 + 1]!)
      - ay * (p[b * 3]! * p[c * 3 + 2]! - p[b * 3 + 2]! * p[c * 3]!)
      + az * (p[b * 3]! * p[c * 3 + 1]! - p[b * 3 + 1]! * p[c * 3]!)) / 6;
  }
  let watertight = true;
  let undirected = 0;
  for (const [k, n] of directed) {
    const a = Math.floor(k / vertices), b = k % vertices;
    if (n !== 1 || directed.get(key(b, a)) !== 1) { watertight = false; }
    if (a < b) undirected++;
    else if (!directed.has(key(b, a))) undirected++;
  }
  // One fan per vertex: walk round each vertex by its triangles' edges.
  let manifold = watertight;
  if (manifold) {
    const next = new Map<number, number>(); // (vertex, from) -> to: in triangle (v, from, to) order
    const around: number[][] = Array.from({ length: vertices }, () => []);
    for (let t = 0; t < triangles; t++) {
      const tri = [ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!];
      for (let s = 0; s < 3; s++) {
        const v = tri[s]!, from = tri[(s + 1) % 3]!, to = tri[(s + 2) % 3]!;
        next.set(key(v, from), to);
        around[v]!.push(from);
      }
    }
    for (let v = 0; v < vertices && manifold; v++) {
      const fans = around[v]!;
      if (fans.length === 0) continue;
      let at = fans[0]!;
      let steps = 0;
      do {
        const to = next.get(key(v, at));
        if (to === undefined) { manifold = false; break; }
        at = to;
        steps++;
      } while (at !== fans[0] && steps <= fans.length);
      if (steps !== fans.length) manifold = false;
    }
  }
  const used = new Set(ix);
  return {
    vertices, triangles, watertight, manifold, degenerate,
    euler: used.size - undirected + triangles, volume, area,
  };
}
