/**
 * Slivers out: triangles of (almost) no area, which marching tetrahedra makes
 * where a sample lies almost exactly on the surface, are removed by collapsing
 * one of their edges. A collapse is made only when it keeps the mesh closed and
 * 2-manifold (the link condition: the edge's two ends share exactly the two
 * vertices across it) and turns no other triangle over or to a sliver, so what
 * is written has no zero-area triangle and the same topology.
 */
import type { Mesh } from './extract.ts';

export interface CleanResult {
  readonly mesh: Mesh;
  /** Per vertex of the result, carried over from the input's (sharp feature flags). */
  readonly features: Uint8Array | null;
  /** Edges collapsed, and slivers that no collapse could remove (0 on every mesh tested). */
  readonly collapsed: number;
  readonly left: number;
}

/** Twice the area of triangle a, b, c (positions by index), and its normal into `n`. */
function twiceArea(p: Float32Array, a: number, b: number, c: number, n?: number[], at?: { v: number; x: number; y: number; z: number }): number {
  const get = (v: number, k: number) => (at && v === at.v ? (k === 0 ? at.x : k === 1 ? at.y : at.z) : p[v * 3 + k]!);
  const ux = get(b, 0) - get(a, 0), uy = get(b, 1) - get(a, 1), uz = get(b, 2) - get(a, 2);
  const vx = get(c, 0) - get(a, 0), vy = get(c, 1) - get(a, 1), vz = get(c, 2) - get(a, 2);
  const nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  if (n) { n[0] = nx; n[1] = ny; n[2] = nz; }
  return Math.hypot(nx, ny, nz);
}

/**
 * Removes triangles of area below `minArea` (in the mesh's units). `features`
 * (one flag a vertex) follows the vertices that stay.
 */
export function removeSlivers(input: Mesh, minArea: number, featuresIn: Uint8Array | null = null): CleanResult {
  const features = featuresIn && new Uint8Array(featuresIn);
  const p = new Float32Array(input.positions);
  const ix = new Uint32Array(input.indices);
  const triangles = ix.length / 3;
  const vertices = p.length / 3;
  const alive = new Uint8Array(triangles).fill(1);
  const twiceMin = 2 * minArea;
  const slivers: number[] = [];
  for (let t = 0; t < triangles; t++) if (twiceArea(p, ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!) < twiceMin) slivers.push(t);
  if (slivers.length === 0) return { mesh: input, features: featuresIn, collapsed: 0, left: 0 };

  // Each vertex's triangles: compressed rows, and a list of its own once a collapse has changed it.
  const start = new Uint32Array(vertices + 1);
  for (let i = 0; i < ix.length; i++) start[ix[i]! + 1]!++;
  for (let v = 0; v < vertices; v++) start[v + 1]! += start[v]!;
  const fill = start.slice(0, vertices);
  const rows = new Uint32Array(ix.length);
  for (let i = 0; i < ix.length; i++) rows[fill[ix[i]!]!++] = (i / 3) | 0;
  const changed = new Map<number, number[]>();
  const around = (v: number): number[] => {
    const own = changed.get(v);
    const list = own ?? Array.from(rows.subarray(start[v]!, start[v + 1]!));
    return list.filter((t) => alive[t]);
  };
  const ring = (v: number, tris: number[]): Set<number> => {
    const out = new Set<number>();
    for (const t of tris) for (let k = 0; k < 3; k++) { const w = ix[t * 3 + k]!; if (w !== v) out.add(w); }
    return out;
  };
  const has = (t: number, v: number) => ix[t * 3] === v || ix[t * 3 + 1] === v || ix[t * 3 + 2] === v;
  const before = [0, 0, 0], after = [0, 0, 0];

  /** Moves `gone` onto `keep` (both to `to`), if that keeps the mesh manifold and turns nothing over. */
  const collapse = (keep: number, gone: number, to: [number, number, number]): boolean => {
    const tk = around(keep), tg = around(gone);
    const shared = tg.filter((t) => has(t, keep));
    if (shared.length !== 2) return false;
    const across = new Set(shared.map((t) => [0, 1, 2].map((k) => ix[t * 3 + k]!).find((w) => w !== keep && w !== gone)!));
    const rk = ring(keep, tk), rg = ring(gone, tg);
    let common = 0;
    for (const w of rk) if (rg.has(w)) { common++; if (!across.has(w)) return false; }
    if (common !== 2) return false;
    // Every other triangle round either end has one corner moved to `to`: it must keep its facing and some area.
    for (const t of new Set([...tk, ...tg])) {
      if (shared.includes(t)) continue;
      const a = ix[t * 3]!, b = ix[t * 3 + 1]!, c = ix[t * 3 + 2]!;
      const was = twiceArea(p, a, b, c, before);
      const moved = has(t, gone) ? gone : keep;
      const area = twiceArea(p, a, b, c, after, { v: moved, x: to[0], y: to[1], z: to[2] });
      // No new sliver (one already there may shrink: its own turn comes), and no triangle turned over.
      if (area < twiceMin && area < was) return false;
      if (was >= twiceMin && before[0]! * after[0]! + before[1]! * after[1]! + before[2]! * after[2]! <= 0) return false;
    }
    for (const t of shared) alive[t] = 0;
    for (const t of tg) for (let k = 0; k < 3; k++) if (ix[t * 3 + k] === gone) ix[t * 3 + k] = keep;
    p[keep * 3] = to[0]; p[keep * 3 + 1] = to[1]; p[keep * 3 + 2] = to[2];
    changed.set(keep, [...new Set([...tk, ...tg])].filter((t) => alive[t]));
    changed.set(gone, []);
    if (features && features[gone]! > features[keep]!) features[keep] = features[gone]!;
    return true;
  };

  let collapsed = 0;
  for (let pass = 0; pass < 4 && slivers.length > 0; pass++) {
    const again: number[] = [];
    for (const t of slivers) {
      if (!alive[t]) continue;
      const v = [ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!];
      if (twiceArea(p, v[0]!, v[1]!, v[2]!) >= twiceMin) continue;
      // Its edges, shortest first; each way round, to the midpoint and to either end.
      const edges = [[v[0]!, v[1]!], [v[1]!, v[2]!], [v[2]!, v[0]!]]
        .map(([a, b]) => ({ a: a!, b: b!, len: Math.hypot(p[a! * 3]! - p[b! * 3]!, p[a! * 3 + 1]! - p[b! * 3 + 1]!, p[a! * 3 + 2]! - p[b! * 3 + 2]!) }))
        .sort((x, y) => x.len - y.len);
      let done = false;
      for (const { a, b } of edges) {
        const pa: [number, number, number] = [p[a * 3]!, p[a * 3 + 1]!, p[a * 3 + 2]!];
        const pb: [number, number, number] = [p[b * 3]!, p[b * 3 + 1]!, p[b * 3 + 2]!];
        const mid: [number, number, number] = [(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2];
        // A sharp feature vertex stays where sharpening put it.
        const fa = features?.[a] ?? 0, fb = features?.[b] ?? 0;
        const tries: [number, number, [number, number, number]][] = fa > fb ? [[a, b, pa]] : fb > fa ? [[b, a, pb]]
          : fa > 0 ? [[a, b, pa], [b, a, pb]] : [[a, b, mid], [a, b, pa], [b, a, pb]];
        if (tries.some(([keep, gone, to]) => collapse(keep, gone, to))) { done = true; break; }
      }
      if (done) collapsed++;
      else again.push(t);
    }
    slivers.length = 0;
    slivers.push(...again);
  }

  // Compact: live triangles, and the vertices they use.
  const used = new Int32Array(vertices).fill(-1);
  let count = 0;
  const out: number[] = [];
  for (let t = 0; t < triangles; t++) {
    if (!alive[t]) continue;
    for (let k = 0; k < 3; k++) {
      const v = ix[t * 3 + k]!;
      if (used[v] === -1) used[v] = count++;
      out.push(used[v]!);
    }
  }
  const positions = new Float32Array(count * 3);
  const kept = features ? new Uint8Array(count) : null;
  for (let v = 0; v < vertices; v++) {
    const u = used[v]!;
    if (u < 0) continue;
    positions[u * 3] = p[v * 3]!; positions[u * 3 + 1] = p[v * 3 + 1]!; positions[u * 3 + 2] = p[v * 3 + 2]!;
    if (kept) kept[u] = features![v]!;
  }
  // Vertices are numbered in order of first use: the same order as a fresh mesh would have.
  let left = 0;
  const indices = Uint32Array.from(out);
  for (let t = 0; t < indices.length / 3; t++) if (twiceArea(positions, indices[t * 3]!, indices[t * 3 + 1]!, indices[t * 3 + 2]!) < twiceMin) left++;
  return { mesh: { positions, indices }, features: kept, collapsed, left };
}
