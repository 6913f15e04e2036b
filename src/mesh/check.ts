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
  // Half-edges a -> b: each must appear once, and its reverse once. Typed arrays, no hashing, so
  // millions of triangles take a moment.
  const halfEdges = triangles * 3;
  let degenerate = 0;
  let volume = 0;
  let area = 0;
  for (let t = 0; t < triangles; t++) {
    const a = ix[t * 3]!, b = ix[t * 3 + 1]!, c = ix[t * 3 + 2]!;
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
  // Each vertex's outgoing half-edges (compressed rows): where each goes, and which half-edge it is.
  const first = new Uint32Array(vertices + 1);
  for (let h = 0; h < halfEdges; h++) first[ix[h]! + 1]!++;
  for (let v = 0; v < vertices; v++) first[v + 1]! += first[v]!;
  const fill = first.slice(0, vertices);
  const to = new Uint32Array(halfEdges), which = new Uint32Array(halfEdges);
  for (let h = 0; h < halfEdges; h++) {
    const a = ix[h]!, b = ix[h - (h % 3) + ((h % 3) + 1) % 3]!;
    const at = fill[a]!++;
    to[at] = b;
    which[at] = h;
  }
  /** The half-edge a -> b, or -1; -2 when there are several. */
  const find = (a: number, b: number): number => {
    let found = -1;
    for (let i = first[a]!; i < first[a + 1]!; i++) if (to[i] === b) found = found === -1 ? which[i]! : -2;
    return found;
  };
  let watertight = true;
  let undirected = 0;
  for (let h = 0; h < halfEdges; h++) {
    const a = ix[h]!, b = ix[h - (h % 3) + ((h % 3) + 1) % 3]!;
    const here = find(a, b), reverse = find(b, a);
    if (here < 0 || reverse < 0) watertight = false;
    if (a < b || reverse === -1) undirected++;
  }
  // One fan per vertex: a walk round it through its triangles' shared edges must reach all of them.
  let manifold = watertight;
  if (manifold) {
    const seen = new Uint8Array(halfEdges);
    for (let start = 0; start < halfEdges && manifold; start++) {
      if (seen[start]) continue;
      const v = ix[start]!;
      // Triangle t = (v, b, c) ends its edge c -> v at v; the triangle across that edge holds its
      // twin v -> c, which starts the next triangle round v.
      let h = start;
      let steps = 0;
      do {
        seen[h] = 1;
        steps++;
        const c = ix[h - (h % 3) + ((h % 3) + 2) % 3]!;
        const twin = find(v, c);
        if (twin < 0) { manifold = false; break; }
        h = twin;
      } while (h !== start && steps <= halfEdges);
      if (steps !== first[v + 1]! - first[v]!) manifold = false;
    }
  }
  const used = new Set(ix);
  return {
    vertices, triangles, watertight, manifold, degenerate,
    euler: used.size - undirected + triangles, volume, area,
  };
}
