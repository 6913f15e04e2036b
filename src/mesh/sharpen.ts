/**
 * Sharp features, after extraction: marching tetrahedra puts every vertex on
 * a grid edge, so a crease (a chamfer's edge, a bore's rim) is cut across
 * and looks bevelled. Here the vertices near a crease move onto it, and the
 * edges across it are flipped to run along it. Only vertices move and only
 * edges flip, so the mesh stays closed, welded and 2-manifold; each step is
 * checked and refused where it would spoil a triangle, so it cannot spike.
 *
 * 1. **Normals** from the field's gradient at every vertex (a tetrahedral
 *    stencil a hundredth of a cell wide: four samples).
 * 2. **Where**: a mesh edge whose ends' normals are more than `angle` apart
 *    marks a crease; the vertices two steps round such an edge are candidates.
 * 3. **Where to**: each candidate's quadric error function over the tangent
 *    planes of its two-ring, solved about the vertex itself with small
 *    eigenvalues dropped (Lindstrom's truncated pseudo-inverse), so a vertex
 *    by an edge goes to the nearest point of the edge, one by a corner to the
 *    corner, and one on a smooth part stays. A move longer than a cell, or
 *    to a point the field says is off the surface (by 0.5 % of a cell, for
 *    approximate fields measured by the field's own slope there), is refused.
 * 4. **Moves**, nearest first: each is kept only if none of the vertex's
 *    triangles turns over or becomes a sliver it was not already.
 * 5. **Flips**: an edge between two vertices on different sides of a crease,
 *    whose opposite vertices both moved onto it, is swapped for the edge
 *    between those two where the two new triangles lie flatter on their
 *    sides than the old ones (and are neither slivers nor turned over).
 */
import { MeshCancelled, type FieldBatch, type Mesh } from './extract.ts';
import { cross, eigenSymmetric3, normalize, solve3 } from './linalg.ts';

export interface SharpenOptions {
  /** The grid's cell size. */
  readonly cellSize: number;
  /** Normals further apart than this (degrees) meet at a crease (default 30). */
  readonly angle?: number;
  readonly signal?: AbortSignal;
  /** Called as work proceeds, with the share done (0..1). */
  readonly onProgress?: (done: number) => void;
}

export interface SharpenResult {
  readonly mesh: Mesh;
  /** Per vertex: 0 where it stayed, 2 where it moved onto an edge, 3 onto a corner. */
  readonly features: Uint8Array;
  readonly edges: number;
  readonly corners: number;
  readonly flips: number;
  /** Field samples taken (normals and checks). */
  readonly samples: number;
}

/** Points per field call, so workers and progress keep up. */
const CHUNK = 1 << 16;
/** A triangle at most this thin (twice its area over its longest side squared) is a sliver. */
const SLIVER = 0.02;
/** Eigenvalues below this share of the largest are dropped. */
const TRUNCATE = 0.08;
/** The planes' root-mean-square distance from the point found, in cells, at most. */
const RESIDUAL = 0.008;
/** Steps on the field for each edge vertex. */
const EDGE_STEPS = 4;
/** Steps from where the triangles' normals turn within which the field's normals are measured. */
const REACH = 2;

/** Moves vertices onto the field's creases and flips edges along them. The input is not changed. */
export async function sharpenFeatures(field: FieldBatch, input: Mesh, o: SharpenOptions): Promise<SharpenResult> {
  const h = o.cellSize;
  const cosAngle = Math.cos(((o.angle ?? 30) * Math.PI) / 180);
  const p = Float32Array.from(input.positions);
  const ix = Uint32Array.from(input.indices);
  const V = p.length / 3, T = ix.length / 3;
  let samples = 0;
  const evaluate = async (pts: Float32Array, count: number): Promise<Float32Array> => {
    const out = new Float32Array(count);
    // A few chunks in flight, so workers compute while the next is sent.
    const chunk = async (from: number) => {
      const n = Math.min(CHUNK, count - from);
      const part = new Float32Array(n);
      await field(pts.subarray(from * 3, (from + n) * 3), part, n);
      out.set(part, from);
    };
    for (let from = 0; from < count; from += CHUNK * 3) {
      await Promise.all([0, 1, 2].map((k) => from + k * CHUNK).filter((f) => f < count).map(chunk));
      if (o.signal?.aborted) throw new MeshCancelled();
    }
    samples += count;
    return out;
  };

  // Each vertex's neighbours (the ends of its outgoing half-edges: each once on a closed manifold)
  // and triangles, as compressed rows.
  const nbStart = new Uint32Array(V + 1), triStart = new Uint32Array(V + 1);
  for (let e = 0; e < T * 3; e++) { nbStart[ix[e]! + 1]!++; triStart[ix[e]! + 1]!++; }
  for (let v = 0; v < V; v++) { nbStart[v + 1]! += nbStart[v]!; triStart[v + 1]! += triStart[v]!; }
  const nb = new Uint32Array(T * 3), triOf = new Uint32Array(T * 3);
  {
    const fillN = nbStart.slice(0, V), fillT = triStart.slice(0, V);
    for (let e = 0; e < T * 3; e++) {
      const a = ix[e]!, b = ix[e - (e % 3) + ((e % 3) + 1) % 3]!;
      nb[fillN[a]!++] = b;
      triOf[fillT[a]!++] = (e / 3) | 0;
    }
  }

  // 1. Normals. First from the triangles (area-weighted, no field samples): only round an edge whose
  // ends' such normals are half the angle apart can there be a crease, and the field's gradient is
  // taken (a tetrahedral stencil a hundredth of a cell wide: four samples) at the vertices within
  // REACH steps of those; the others keep the triangles' normal.
  const n = new Float64Array(V * 3), slope = new Float64Array(V).fill(1);
  for (let t = 0; t < T; t++) {
    const a = ix[t * 3]!, b = ix[t * 3 + 1]!, c = ix[t * 3 + 2]!;
    const ux = p[b * 3]! - p[a * 3]!, uy = p[b * 3 + 1]! - p[a * 3 + 1]!, uz = p[b * 3 + 2]! - p[a * 3 + 2]!;
    const vx = p[c * 3]! - p[a * 3]!, vy = p[c * 3 + 1]! - p[a * 3 + 1]!, vz = p[c * 3 + 2]! - p[a * 3 + 2]!;
    const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    for (const v of [a, b, c]) { n[v * 3]! += nx; n[v * 3 + 1]! += ny; n[v * 3 + 2]! += nz; }
  }
  for (let v = 0; v < V; v++) {
    const l = Math.hypot(n[v * 3]!, n[v * 3 + 1]!, n[v * 3 + 2]!);
    if (l > 0) { n[v * 3]! /= l; n[v * 3 + 1]! /= l; n[v * 3 + 2]! /= l; }
  }
  const dotN = (a: number, b: number) => n[a * 3]! * n[b * 3]! + n[a * 3 + 1]! * n[b * 3 + 1]! + n[a * 3 + 2]! * n[b * 3 + 2]!;
  const detN = (a: number, b: number, c: number) => {
    const x = cross([n[b * 3]!, n[b * 3 + 1]!, n[b * 3 + 2]!], [n[c * 3]!, n[c * 3 + 1]!, n[c * 3 + 2]!]);
    return n[a * 3]! * x[0]! + n[a * 3 + 1]! * x[1]! + n[a * 3 + 2]! * x[2]!;
  };
  const cosHalf = Math.cos(Math.acos(cosAngle) / 2), sinAngle = Math.sqrt(1 - cosAngle * cosAngle);
  let reach: Uint8Array = new Uint8Array(V);
  for (let a = 0; a < V; a++) for (let i = nbStart[a]!; i < nbStart[a + 1]!; i++) if (dotN(a, nb[i]!) < cosHalf) reach[a] = 1;
  const grow = (set: Uint8Array): Uint8Array => {
    const out = Uint8Array.from(set);
    for (let a = 0; a < V; a++) if (set[a]) for (let i = nbStart[a]!; i < nbStart[a + 1]!; i++) out[nb[i]!] = 1;
    return out;
  };
  const rough = reach;
  for (let k = 0; k < REACH; k++) reach = grow(reach);
  const measured: number[] = [];
  for (let v = 0; v < V; v++) if (reach[v]) measured.push(v);
  const K = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]] as const;
  const delta = 0.01 * h;
  const stencil = new Float32Array(measured.length * 12);
  measured.forEach((v, i) => {
    for (let k = 0; k < 4; k++) for (let a = 0; a < 3; a++) stencil[(i * 4 + k) * 3 + a] = p[v * 3 + a]! + delta * K[k]![a]!;
  });
  const fs = await evaluate(stencil, measured.length * 4);
  o.onProgress?.(0.7);
  measured.forEach((v, i) => {
    let gx = 0, gy = 0, gz = 0;
    for (let k = 0; k < 4; k++) { const f = fs[i * 4 + k]!; gx += K[k]![0] * f; gy += K[k]![1] * f; gz += K[k]![2] * f; }
    const g = Math.hypot(gx, gy, gz);
    slope[v] = g / (4 * delta);
    if (g > 0) { n[v * 3] = gx / g; n[v * 3 + 1] = gy / g; n[v * 3 + 2] = gz / g; }
  });

  // 2. Candidates: within two steps of an edge across a crease (by the field's normals, near where
  // the triangles' normals turn).
  const near = new Uint8Array(V);
  const inner = grow(rough);
  for (let a = 0; a < V; a++) {
    if (!inner[a]) continue;
    for (let i = nbStart[a]!; i < nbStart[a + 1]!; i++) {
      if (dotN(a, nb[i]!) < cosAngle) { near[a] = 1; near[nb[i]!] = 1; }
    }
  }
  const candidate = new Uint8Array(V);
  for (let a = 0; a < V; a++) {
    if (!near[a]) continue;
    candidate[a] = 1;
    for (let i = nbStart[a]!; i < nbStart[a + 1]!; i++) {
      const b = nb[i]!;
      candidate[b] = 1;
      for (let j = nbStart[b]!; j < nbStart[b + 1]!; j++) candidate[nb[j]!] = 1;
    }
  }

  // 3. Each candidate's target. Its two-ring's normals fall in two groups across a crease (three at
  // a corner). A start from the QEF of the ring's tangent planes about the vertex, then, for an
  // edge, a few steps on the field itself: sample each face a quarter cell from the estimate, take
  // its tangent plane there, and meet the two planes on the plane through the vertex across the
  // edge. That finds curved edges (a bore's rim) as exactly as straight ones; a corner keeps the
  // QEF's point where the planes meet within RESIDUAL.
  const stamp = new Uint32Array(V);
  let mark = 0;
  const ring: number[] = [];
  const targets: { v: number; x: [number, number, number]; rank: number; move: number }[] = [];
  interface Edge { v: number; x: number[]; a: number[]; b: number[]; ca: number[]; cb: number[]; moved: number }
  const edgesToRefine: Edge[] = [];
  for (let v = 0; v < V; v++) {
    if (!candidate[v]) continue;
    mark++;
    ring.length = 0;
    const add = (u: number) => { if (stamp[u] !== mark) { stamp[u] = mark; ring.push(u); } };
    add(v);
    for (let i = nbStart[v]!; i < nbStart[v + 1]!; i++) add(nb[i]!);
    for (let r = 1, end = ring.length; r < end; r++) { const u = ring[r]!; for (let j = nbStart[u]!; j < nbStart[u + 1]!; j++) add(nb[j]!); }
    // The two normals furthest apart seed the groups; a normal far from both makes a corner.
    // (The normal furthest from the vertex's, then the one furthest from that: the pair apart, in two passes.)
    let least = 2, sa = v, sb = v;
    for (const u of ring) { const d = dotN(v, u); if (d < least) { least = d; sa = u; } }
    least = 2;
    for (const u of ring) { const d = dotN(sa, u); if (d < least) { least = d; sb = u; } }
    if (least >= cosAngle) continue;
    // A corner: three groups of like normals (each within half the angle of its first), of two or
    // more each, facing three ways. Normals blended across an edge make groups of their own.
    const groups: { rep: number; members: number[] }[] = [];
    for (const u of ring) {
      const g = groups.find((x) => dotN(u, x.rep) > cosHalf);
      if (g) g.members.push(u); else groups.push({ rep: u, members: [u] });
    }
    groups.sort((x, y) => y.members.length - x.members.length);
    const [g1, g2, g3] = groups;
    const corner = !!g1 && !!g2 && !!g3 && g3.members.length >= 2
      && Math.abs(detN(g1.rep, g2.rep, g3.rep)) > 0.3;
    const ca: [number, number, number, number] = [0, 0, 0, 0], cb: [number, number, number, number] = [0, 0, 0, 0]; // centroids of each group's points (and counts)
    for (const u of ring) {
      const da = dotN(u, sa), db = dotN(u, sb);
      const c = da >= db ? ca : cb;
      c[0] += p[u * 3]!; c[1] += p[u * 3 + 1]!; c[2] += p[u * 3 + 2]!; c[3]++;
    }
    const A: [number, number, number, number, number, number] = [0, 0, 0, 0, 0, 0]; // xx xy xz yy yz zz
    const b: [number, number, number] = [0, 0, 0];
    const mx = p[v * 3]!, my = p[v * 3 + 1]!, mz = p[v * 3 + 2]!;
    // At a corner only the normals near one of the three faces' count: those blended across an edge
    // would pull the point off it.
    const planes = corner ? [...g1!.members, ...g2!.members, ...g3!.members] : ring;
    for (const u of planes) {
      const nx = n[u * 3]!, ny = n[u * 3 + 1]!, nz = n[u * 3 + 2]!;
      const off = nx * (p[u * 3]! - mx) + ny * (p[u * 3 + 1]! - my) + nz * (p[u * 3 + 2]! - mz);
      A[0] += nx * nx; A[1] += nx * ny; A[2] += nx * nz; A[3] += ny * ny; A[4] += ny * nz; A[5] += nz * nz;
      b[0] += nx * off; b[1] += ny * off; b[2] += nz * off;
    }
    const { values, vectors } = eigenSymmetric3(A);
    const top = Math.max(values[0]!, values[1]!, values[2]!);
    let rank = 0;
    const y: [number, number, number] = [0, 0, 0];
    for (let k = 0; k < 3; k++) {
      // An edge is solved in two dimensions whatever the spread along it.
      if (values[k]! < TRUNCATE * top || (!corner && rank === 2)) continue;
      rank++;
      const e = vectors[k]!;
      const c = (e[0]! * b[0]! + e[1]! * b[1]! + e[2]! * b[2]!) / values[k]!;
      y[0] += c * e[0]!; y[1] += c * e[1]!; y[2] += c * e[2]!;
    }
    // A corner may be further off than an edge: the grid's edges need not pass near it.
    if (rank < 2 || Math.hypot(...y) > (corner ? 2 * h : h)) continue;
    if (!corner) {
      if (ca[3] === 0 || cb[3] === 0) continue;
      edgesToRefine.push({
        v, x: [mx + y[0], my + y[1], mz + y[2]], moved: Infinity,
        a: [n[sa * 3]!, n[sa * 3 + 1]!, n[sa * 3 + 2]!], b: [n[sb * 3]!, n[sb * 3 + 1]!, n[sb * 3 + 2]!],
        ca: ca.slice(0, 3).map((x) => x / ca[3]!), cb: cb.slice(0, 3).map((x) => x / cb[3]!),
      });
      continue;
    }
    if (rank < 3) continue;
    let E = 0;
    for (const u of planes) {
      const nx = n[u * 3]!, ny = n[u * 3 + 1]!, nz = n[u * 3 + 2]!;
      const off = nx * (p[u * 3]! - mx - y[0]) + ny * (p[u * 3 + 1]! - my - y[1]) + nz * (p[u * 3 + 2]! - mz - y[2]);
      E += off * off;
    }
    // The planes must meet there: round a curved corner they do not, and the point is refused.
    if (Math.sqrt(E / planes.length) > RESIDUAL * h) continue;
    const move = Math.hypot(y[0], y[1], y[2]);
    if (move < 1e-6 * h) continue;
    targets.push({ v, x: [mx + y[0], my + y[1], mz + y[2]], rank: 3, move });
  }
  const S = 0.25 * h;
  for (let step = 0; step < EDGE_STEPS && edgesToRefine.length > 0; step++) {
    // Per edge: two points, a quarter cell onto each face, and a gradient stencil round each.
    const pts = new Float32Array(edgesToRefine.length * 8 * 3);
    const side = (e: Edge, nrm: number[], centre: number[], out: number[]) => {
      const t = cross(e.a, e.b);
      normalize(t);
      const u = cross(t, nrm);
      normalize(u);
      // Towards the group's own points, in its face's plane.
      const toward = (centre[0]! - e.x[0]!) * u[0]! + (centre[1]! - e.x[1]!) * u[1]! + (centre[2]! - e.x[2]!) * u[2]!;
      const s = toward >= 0 ? S : -S;
      for (let a = 0; a < 3; a++) out[a] = e.x[a]! + s * u[a]!;
    };
    const sides = edgesToRefine.map((e) => { const qa = [0, 0, 0], qb = [0, 0, 0]; side(e, e.a, e.ca, qa); side(e, e.b, e.cb, qb); return [qa, qb]; });
    sides.forEach(([qa, qb], i) => {
      [qa!, qb!].forEach((q, s) => {
        for (let k = 0; k < 4; k++) for (let a = 0; a < 3; a++) pts[((i * 2 + s) * 4 + k) * 3 + a] = q[a]! + delta * K[k]![a]!;
      });
    });
    const f = await evaluate(pts, edgesToRefine.length * 8);
    const still: Edge[] = [];
    edgesToRefine.forEach((e, i) => {
      const planes: { n: number[]; d: number }[] = [];
      for (let s = 0; s < 2; s++) {
        const g = [0, 0, 0];
        let mean = 0;
        for (let k = 0; k < 4; k++) { const x = f[(i * 2 + s) * 4 + k]!; mean += x / 4; for (let a = 0; a < 3; a++) g[a]! += K[k]![a]! * x; }
        const len = Math.hypot(g[0]!, g[1]!, g[2]!);
        if (len === 0) return;
        const nrm = g.map((x) => x / len), q = sides[i]![s]!;
        // The face's tangent plane, through the point moved onto the surface.
        planes.push({ n: nrm, d: nrm[0]! * q[0]! + nrm[1]! * q[1]! + nrm[2]! * q[2]! - mean / (len / (4 * delta)) });
      }
      const [pa, pb] = planes as [{ n: number[]; d: number }, { n: number[]; d: number }];
      // A crease only where the faces still meet at more than the angle.
      if (pa.n[0]! * pb.n[0]! + pa.n[1]! * pb.n[1]! + pa.n[2]! * pb.n[2]! >= cosAngle) return;
      const t = cross(pa.n, pb.n);
      normalize(t);
      const m = [p[e.v * 3]!, p[e.v * 3 + 1]!, p[e.v * 3 + 2]!];
      const x = solve3(pa.n, pa.d, pb.n, pb.d, t, t[0]! * m[0]! + t[1]! * m[1]! + t[2]! * m[2]!);
      if (!x || Math.hypot(x[0]! - m[0]!, x[1]! - m[1]!, x[2]! - m[2]!) > h) return;
      e.moved = Math.hypot(x[0]! - e.x[0]!, x[1]! - e.x[1]!, x[2]! - e.x[2]!);
      e.x = x; e.a = pa.n; e.b = pb.n;
      still.push(e);
    });
    edgesToRefine.length = 0;
    edgesToRefine.push(...still);
  }
  for (const e of edgesToRefine) {
    // Settled: the last step moved it less than a hundredth of a cell.
    if (e.moved > 0.01 * h) continue;
    const move = Math.hypot(e.x[0]! - p[e.v * 3]!, e.x[1]! - p[e.v * 3 + 1]!, e.x[2]! - p[e.v * 3 + 2]!);
    if (move >= 1e-6 * h) targets.push({ v: e.v, x: [e.x[0]!, e.x[1]!, e.x[2]!], rank: 2, move });
  }
  // On the surface there: the field at the target, against the field's slope at the vertex.
  const at = new Float32Array(targets.length * 3);
  targets.forEach((t, i) => at.set(t.x, i * 3));
  const fAt = await evaluate(at, targets.length);
  o.onProgress?.(0.85);

  // 4. Moves, nearest first, each kept only if its triangles stay sound.
  const features = new Uint8Array(V);
  const order = targets.map((_, i) => i).filter((i) => Math.abs(fAt[i]!) <= 0.005 * h * Math.max(slope[targets[i]!.v]!, 1e-3));
  order.sort((i, j) => targets[i]!.move - targets[j]!.move);

  /** Triangle (a, b, c)'s unit normal into `out`; returns twice its area over its longest side squared (0 for a sliver). */
  const triNormal = (a: number, b: number, c: number, out: number[]) => {
    const ux = p[b * 3]! - p[a * 3]!, uy = p[b * 3 + 1]! - p[a * 3 + 1]!, uz = p[b * 3 + 2]! - p[a * 3 + 2]!;
    const vx = p[c * 3]! - p[a * 3]!, vy = p[c * 3 + 1]! - p[a * 3 + 1]!, vz = p[c * 3 + 2]! - p[a * 3 + 2]!;
    out[0] = uy * vz - uz * vy; out[1] = uz * vx - ux * vz; out[2] = ux * vy - uy * vx;
    const w0 = p[c * 3]! - p[b * 3]!, w1 = p[c * 3 + 1]! - p[b * 3 + 1]!, w2 = p[c * 3 + 2]! - p[b * 3 + 2]!;
    const longest = Math.max(ux * ux + uy * uy + uz * uz, vx * vx + vy * vy + vz * vz, w0 * w0 + w1 * w1 + w2 * w2);
    const l = Math.hypot(out[0]!, out[1]!, out[2]!);
    if (l > 0) { out[0]! /= l; out[1]! /= l; out[2]! /= l; }
    return longest > 0 ? l / longest : 0;
  };  const normalOf = (t: number, out: number[]) => triNormal(ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!, out);
  const before: number[][] = [], quality: number[] = [];
  const tmp = [0, 0, 0];
  let edges = 0, corners = 0;
  // Where moved vertices are, binned by a tenth of a cell: no two may land on one point (vertices on
  // either side of an edge, or in one grid plane across it, would otherwise meet there).
  const spacing = 0.1 * h;
  const landed = new Map<string, number[]>();
  const bin = (x: readonly number[]) => x.map((c) => Math.floor(c / spacing));
  const crowded = (x: readonly number[]) => {
    const [bx, by, bz] = bin(x) as [number, number, number];
    for (let i = -1; i <= 1; i++) for (let j = -1; j <= 1; j++) for (let k = -1; k <= 1; k++) {
      for (const u of landed.get(`${bx + i},${by + j},${bz + k}`) ?? []) {
        if (Math.hypot(p[u * 3]! - x[0]!, p[u * 3 + 1]! - x[1]!, p[u * 3 + 2]! - x[2]!) < spacing) return true;
      }
    }
    return false;
  };
  for (const i of order) {
    const { v, x, rank } = targets[i]!;
    if (crowded(x)) continue;
    const t0 = triStart[v]!, t1 = triStart[v + 1]!;
    for (let k = t0; k < t1; k++) { before[k - t0] = [0, 0, 0]; quality[k - t0] = normalOf(triOf[k]!, before[k - t0]!); }
    const old = [p[v * 3]!, p[v * 3 + 1]!, p[v * 3 + 2]!];
    p[v * 3] = x[0]; p[v * 3 + 1] = x[1]; p[v * 3 + 2] = x[2];
    let sound = true;
    for (let k = t0; k < t1 && sound; k++) {
      const q = normalOf(triOf[k]!, tmp), was = before[k - t0]!;
      if (tmp[0]! * was[0]! + tmp[1]! * was[1]! + tmp[2]! * was[2]! <= 0 || q < Math.min(SLIVER, quality[k - t0]!)) sound = false;
    }
    if (!sound) { p[v * 3] = old[0]!; p[v * 3 + 1] = old[1]!; p[v * 3 + 2] = old[2]!; continue; }
    features[v] = rank;
    const key = bin(x).join(',');
    const here = landed.get(key);
    if (here) here.push(v); else landed.set(key, [v]);
    if (rank === 2) edges++; else corners++;
  }

  // 5. Flips across creases, where both opposite vertices moved onto it.
  let flips = 0;
  const edgeKey = (a: number, b: number) => (a < b ? a * V + b : b * V + a);
  const owners = new Map<number, number[]>(); // undirected edge -> the triangles that hold it
  const touched = new Set<number>();
  for (let v = 0; v < V; v++) if (features[v]) for (let k = triStart[v]!; k < triStart[v + 1]!; k++) touched.add(triOf[k]!);
  const own = (t: number) => {
    for (let e = 0; e < 3; e++) {
      const key = edgeKey(ix[t * 3 + e]!, ix[t * 3 + ((e + 1) % 3)]!);
      const list = owners.get(key);
      if (list) { if (!list.includes(t)) list.push(t); } else owners.set(key, [t]);
    }
  };
  // Edges of triangles round the moved vertices, and of their neighbours across each edge.
  for (const t of touched) own(t);
  for (let t = 0; t < T; t++) {
    if (touched.has(t)) continue;
    for (let e = 0; e < 3; e++) if (owners.has(edgeKey(ix[t * 3 + e]!, ix[t * 3 + ((e + 1) % 3)]!))) { own(t); break; }
  }

  /** How far a unit triangle normal is from a vertex's field normal. */
  const misfit = (t: number[], v: number) => 1 - (t[0]! * n[v * 3]! + t[1]! * n[v * 3 + 1]! + t[2]! * n[v * 3 + 2]!);
  const n1 = [0, 0, 0], n2 = [0, 0, 0], m1 = [0, 0, 0], m2 = [0, 0, 0];
  for (const [key, list] of [...owners]) {
    if (list.length !== 2) continue;
    const a = Math.floor(key / V), b = key % V;
    if (features[a] || features[b] || dotN(a, b) >= cosAngle) continue;
    const [t1, t2] = list as [number, number];
    const opposite = (t: number) => { for (let e = 0; e < 3; e++) { const x = ix[t * 3 + e]!; if (x !== a && x !== b) return x; } return -1; };
    // t1 = (a, b, c) and t2 = (b, a, d), in their own winding.
    let first = t1, second = t2;
    const startsAt = (t: number, x: number, y: number) => { for (let e = 0; e < 3; e++) if (ix[t * 3 + e] === x && ix[t * 3 + ((e + 1) % 3)] === y) return true; return false; };
    if (!startsAt(first, a, b)) { first = t2; second = t1; }
    if (!startsAt(first, a, b) || !startsAt(second, b, a)) continue;
    const c = opposite(first), d = opposite(second);
    if (c < 0 || d < 0 || c === d || !features[c] || !features[d] || owners.has(edgeKey(c, d))) continue;
    triNormal(a, b, c, n1); triNormal(b, a, d, n2);
    const oldFit = (misfit(n1, a) + misfit(n1, b) + misfit(n2, a) + misfit(n2, b)) / 4;
    // The new pair: (c, a, d) and (d, b, c).
    const q1 = triNormal(c, a, d, m1), q2 = triNormal(d, b, c, m2);
    if (q1 < SLIVER || q2 < SLIVER) continue;
    const avg = [n1[0]! + n2[0]!, n1[1]! + n2[1]!, n1[2]! + n2[2]!];
    if (m1[0]! * avg[0]! + m1[1]! * avg[1]! + m1[2]! * avg[2]! <= 0 || m2[0]! * avg[0]! + m2[1]! * avg[1]! + m2[2]! * avg[2]! <= 0) continue;
    const newFit = (misfit(m1, a) + misfit(m2, b)) / 2;
    if (newFit >= oldFit * 0.5) continue;
    ix[first * 3] = c; ix[first * 3 + 1] = a; ix[first * 3 + 2] = d;
    ix[second * 3] = d; ix[second * 3 + 1] = b; ix[second * 3 + 2] = c;
    owners.delete(key);
    owners.set(edgeKey(c, d), [first, second]);
    // The quad's outer edges now belong to the other triangle of the pair where they moved.
    const swap = (x: number, y: number, from: number, to: number) => {
      const l = owners.get(edgeKey(x, y));
      if (l) { const at = l.indexOf(from); if (at >= 0) l[at] = to; }
    };
    swap(b, c, first, second); // b-c was in (a, b, c), now in (d, b, c)
    swap(a, d, second, first); // a-d was in (b, a, d), now in (c, a, d)
    flips++;
  }
  o.onProgress?.(1);
  return { mesh: { positions: p, indices: ix }, features, edges, corners, flips, samples };
}
