/**
 * Fewer triangles, through meshoptimizer's simplifier (its WASM build): to a
 * triangle count, to an error in scene units, or both (whichever stops it
 * first). The error is measured after, as the Hausdorff distance between the
 * two meshes' vertices and surfaces, and holds. Nothing is locked but the vertices sharpening moved onto edges and
 * corners, so creases stay where they were found. The result must still be
 * closed and 2-manifold with no sliver; a simplification that is not is
 * refused with the reason, and the caller keeps the full mesh.
 */
import { MeshoptSimplifier } from 'meshoptimizer';
import { BufferAttribute, BufferGeometry, Vector3 } from 'three';
import { MeshBVH } from 'three-mesh-bvh';
import { checkMesh } from './check.ts';
import { removeSlivers } from './clean.ts';
import type { Mesh } from './extract.ts';
import { vertexRings } from './walls.ts';

export interface SimplifyOptions {
  /** At most this many triangles. */
  readonly maxTriangles?: number;
  /** At most this far (scene units) from the full mesh, as the simplifier measures it. */
  readonly maxError?: number;
  /** Per vertex: non-zero where sharpening put a vertex on an edge or a corner (locked). */
  readonly features?: Uint8Array | null;
  /** The sliver threshold the full mesh was cleaned with (scene units squared). */
  readonly minArea?: number;
}

export interface SimplifyResult {
  readonly mesh: Mesh;
  readonly features: Uint8Array | null;
  readonly trianglesBefore: number;
  /** How far the result is from the input, in scene units: the Hausdorff distance between their vertices and surfaces, measured. */
  readonly error: number;
  /** Runs it took (more than one where a first result was not manifold and vertices were locked there). */
  readonly attempts: number;
}

export class SimplifyRefused extends Error {}

/** Drops the vertices no triangle uses, keeping their order. */
function compact(positions: Float32Array, indices: Uint32Array, features: Uint8Array | null): { mesh: Mesh; features: Uint8Array | null } {
  const map = new Int32Array(positions.length / 3).fill(-1);
  let n = 0;
  const out = new Uint32Array(indices.length);
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i]!;
    if (map[v] === -1) map[v] = n++;
    out[i] = map[v]!;
  }
  const p = new Float32Array(n * 3);
  const f = features ? new Uint8Array(n) : null;
  for (let v = 0; v < map.length; v++) {
    const u = map[v]!;
    if (u < 0) continue;
    p[u * 3] = positions[v * 3]!; p[u * 3 + 1] = positions[v * 3 + 1]!; p[u * 3 + 2] = positions[v * 3 + 2]!;
    if (f) f[u] = features![v]!;
  }
  return { mesh: { positions: p, indices: out }, features: f };
}

/**
 * Drops pairs of back-to-back triangles (the same three vertices, one each way round), which
 * the simplifier can leave where a thin part collapses: a flap of no volume, four triangles to
 * an edge. Without them the edges are shared by two again.
 */
function withoutFlaps(ix: Uint32Array): Uint32Array {
  const seen = new Map<string, number>();
  const drop = new Uint8Array(ix.length / 3);
  for (let t = 0; t < ix.length / 3; t++) {
    const v = [ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!];
    const key = [...v].sort((a, b) => a - b).join(',');
    const other = seen.get(key);
    if (other === undefined) { seen.set(key, t); continue; }
    drop[t] = 1;
    drop[other] = 1;
    seen.delete(key);
  }
  const kept: number[] = [];
  for (let t = 0; t < drop.length; t++) if (!drop[t]) kept.push(ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!);
  return Uint32Array.from(kept);
}

export async function simplifyMesh(m: Mesh, o: SimplifyOptions): Promise<SimplifyResult> {
  const before = m.indices.length / 3;
  if (o.maxTriangles === undefined && o.maxError === undefined) throw new SimplifyRefused('give a triangle count or an error to simplify to');
  if (o.maxTriangles !== undefined && !(o.maxTriangles >= 4)) throw new SimplifyRefused(`a closed mesh needs at least 4 triangles, not ${o.maxTriangles}`);
  if (o.maxError !== undefined && !(o.maxError >= 0)) throw new SimplifyRefused(`the error must be a distance of 0 or more, not ${o.maxError}`);
  await MeshoptSimplifier.ready;
  const target = Math.min(before, o.maxTriangles ?? 0) * 3;
  const lock = o.features ? Uint8Array.from(o.features, (x) => (x ? 1 : 0)) : new Uint8Array(m.positions.length / 3);
  const ring = vertexRings(m.indices, m.positions.length / 3);
  // The simplifier does not check every collapse against the link condition: where one made two sheets
  // share an edge, the vertices there and their neighbours are locked and it runs again.
  let last = '';
  // meshoptimizer's own error is not a distance bound (its quadric measure runs under the Hausdorff distance by
  // up to 1.5 times on the examples): it is asked for two thirds of the error, and the result is measured.
  let ask = o.maxError === undefined ? 1e30 : (2 / 3) * o.maxError;
  for (let attempt = 0; attempt < 6; attempt++) {
    const [indices] = MeshoptSimplifier.simplifyWithAttributes(
      m.indices, m.positions, 3, new Float32Array(0), 0, [], lock, target, ask, ['ErrorAbsolute'],
    );
    const { mesh, features } = compact(m.positions, withoutFlaps(indices), o.features ?? null);
    const clean = removeSlivers(mesh, o.minArea ?? 0, features);
    const report = checkMesh(clean.mesh);
    if (report.watertight && report.manifold && clean.left === 0) {
      const error = hausdorff(m, clean.mesh);
      if (o.maxError === undefined || error <= o.maxError) {
        return { mesh: clean.mesh, features: clean.features, trianglesBefore: before, error, attempts: attempt + 1 };
      }
      last = `${error.toPrecision(3)} from it, more than ${o.maxError}`;
      ask /= 2;
      continue;
    }
    last = !report.watertight ? 'open' : !report.manifold ? 'not manifold' : 'with slivers';
    const bad = badVertices(indices);
    if (bad.length === 0) break;
    for (const v of bad) { lock[v] = 1; for (const w of ring(v)) lock[w] = 1; }
  }
  throw new SimplifyRefused(/ from it/.test(last) ? `simplifying stays ${last}: allow a larger error`
    : `simplifying would leave the mesh ${last}; keep more triangles or a smaller error`);
}

/** The largest distance from a vertex of `a` to the surface of `b`. */
export function farthestVertex(a: Mesh, b: Mesh): number {
  const g = new BufferGeometry();
  g.setAttribute('position', new BufferAttribute(b.positions, 3));
  g.setIndex(new BufferAttribute(b.indices, 1));
  const bvh = new MeshBVH(g);
  const p = new Vector3();
  let worst = 0;
  for (let v = 0; v < a.positions.length / 3; v++) {
    p.set(a.positions[v * 3]!, a.positions[v * 3 + 1]!, a.positions[v * 3 + 2]!);
    worst = Math.max(worst, bvh.closestPointToPoint(p)!.distance);
  }
  return worst;
}

/** The Hausdorff distance of two meshes, as far as their vertices tell: each one's farthest vertex from the other's surface. */
export const hausdorff = (a: Mesh, b: Mesh): number => Math.max(farthestVertex(a, b), farthestVertex(b, a));

/** Vertices of directed edges used more than once or not matched (the places the result is not a closed manifold). */
function badVertices(ix: Uint32Array): number[] {
  const count = new Map<number, number>();
  const key = (a: number, b: number) => a * 4294967296 + b;
  for (let t = 0; t < ix.length; t += 3) for (let k = 0; k < 3; k++) {
    const e = key(ix[t + k]!, ix[t + (k + 1) % 3]!);
    count.set(e, (count.get(e) ?? 0) + 1);
  }
  const bad = new Set<number>();
  for (const [e, n] of count) {
    const a = Math.floor(e / 4294967296), b = e % 4294967296;
    if (n > 1 || !count.has(key(b, a))) { bad.add(a); bad.add(b); }
  }
  return [...bad];
}
