/**
 * The grid atlas: every distinct imported grid of a document (mesh nodes,
 * docs/import.md) stacked along z in one 3D texture, which every program
 * binds at one place (ops/primitives/mesh.ts). Adding a second import adds
 * its grid to the atlas, not a binding; each node finds its grid through
 * values (`meshValues`), so moving the stack builds nothing either.
 *
 * Grids are told apart by their data: two nodes with one grid (a duplicate,
 * instances of a component) share its place. Grids are sorted by their data,
 * so every target (the live module, with instances expanded, and the
 * exports, with them kept) finds the same layout.
 */
import { MAX_ATLAS_DEPTH, decodeGridSamples, gridCell, walk, type MeshGrid, type SceneDocument, type SceneNode } from '../scene/index.ts';

export interface AtlasEntry {
  readonly grid: MeshGrid;
  /** First texel layer of the grid in the atlas. */
  readonly z: number;
}

export interface AtlasLayout {
  /** Texels along x, y and z (1 × 1 × 1 when there is no grid). */
  readonly size: readonly [number, number, number];
  readonly entries: readonly AtlasEntry[];
  /** Layer of each grid, by its data. */
  readonly layerOf: ReadonlyMap<string, number>;
}

export class AtlasError extends Error {
  override readonly name = 'AtlasError';
}

const layouts = new WeakMap<SceneDocument, AtlasLayout>();

/** The grids a document's nodes and components hold, in document order. */
function gridsOf(doc: SceneDocument): MeshGrid[] {
  const out: MeshGrid[] = [];
  const visit = (n: SceneNode) => { if (n.grid) out.push(n.grid); };
  walk(doc.root, visit);
  for (const c of doc.components ?? []) walk(c.root, visit);
  // By data, not by place: a document with its instances expanded (the live module's) and one with them
  // kept (the exports') then lay out the same grids the same way.
  return out.sort((a, b) => (a.data < b.data ? -1 : a.data > b.data ? 1 : 0));
}

/** The atlas of a document (cached per document value). Throws AtlasError when its grids do not fit. */
export function atlasLayout(doc: SceneDocument): AtlasLayout {
  const hit = layouts.get(doc);
  if (hit) return hit;
  const entries: AtlasEntry[] = [];
  const layerOf = new Map<string, number>();
  let x = 1, y = 1, z = 0;
  for (const g of gridsOf(doc)) {
    if (layerOf.has(g.data)) continue;
    layerOf.set(g.data, z);
    entries.push({ grid: g, z });
    x = Math.max(x, g.size[0]); y = Math.max(y, g.size[1]);
    z += g.size[2];
  }
  if (z > MAX_ATLAS_DEPTH) {
    throw new AtlasError(`the imported meshes' grids are ${z} samples deep together; the atlas holds ${MAX_ATLAS_DEPTH} (import at a lower resolution, or fewer meshes)`);
  }
  const out: AtlasLayout = { size: [x, y, Math.max(1, z)], entries, layerOf };
  layouts.set(doc, out);
  return out;
}

/** Atlases equal texel for texel (the renderer then keeps its texture). */
export const sameAtlas = (a: AtlasLayout, b: AtlasLayout): boolean =>
  a.size.every((n, i) => n === b.size[i]) && a.entries.length === b.entries.length && a.entries.every((e, i) => e.grid.data === b.entries[i]!.grid.data && e.z === b.entries[i]!.z);

/**
 * The values a mesh node's field reads (MESH_DERIVED): its grid's box, and
 * atlas coordinates as p * gridScale + gridOffset, which put sample i of the
 * grid at the centre of its texel.
 */
export function meshValues(grid: MeshGrid, layout: AtlasLayout): Record<string, number | readonly number[]> {
  const layer = layout.layerOf.get(grid.data);
  if (layer === undefined) throw new AtlasError('a mesh node\'s grid is not in the atlas of its document');
  const scale: number[] = [], offset: number[] = [];
  const cell = gridCell(grid);
  for (let i = 0; i < 3; i++) {
    const h = cell[i]!;
    const n = layout.size[i]!;
    const start = i === 2 ? layer : 0;
    scale.push(1 / (h * n));
    offset.push((0.5 + start - grid.min[i]! / h) / n);
  }
  return { gridLo: grid.min, gridHi: grid.max, gridScale: scale, gridOffset: offset, gridBand: grid.band };
}

/** The atlas's texels (one byte each, x fastest), as the renderer uploads and exports write them. */
export function atlasTexels(layout: AtlasLayout): Uint8Array {
  const [X, Y, Z] = layout.size;
  const out = new Uint8Array(X * Y * Z).fill(255);
  for (const e of layout.entries) {
    const [nx, ny, nz] = e.grid.size;
    const src = decodeGridSamples(e.grid);
    for (let k = 0; k < nz; k++) {
      for (let j = 0; j < ny; j++) {
        const from = nx * (j + ny * k);
        out.set(src.subarray(from, from + nx), X * (j + Y * (e.z + k)));
      }
    }
  }
  return out;
}

/** Whether a document holds an imported mesh. */
export const hasMeshes = (doc: SceneDocument): boolean => atlasLayout(doc).entries.length > 0;

/** What a renderer uploads: the atlas's texels, and a key that is equal for equal atlases. */
export interface MeshAtlasData {
  readonly key: string;
  readonly size: readonly [number, number, number];
  /** Null for a document without imported meshes (a renderer binds a one-texel atlas). */
  readonly texels: Uint8Array | null;
}

const dataIds = new Map<string, number>();
const texelCache = new Map<string, Uint8Array>();

/** The live module's atlas for a document (its shown scene: codegen/live.ts packs with this one). */
export function meshAtlasData(shown: SceneDocument): MeshAtlasData {
  const layout = atlasLayout(shown);
  if (layout.entries.length === 0) return { key: 'none', size: [1, 1, 1], texels: null };
  const id = (data: string) => {
    let n = dataIds.get(data);
    if (n === undefined) { n = dataIds.size; dataIds.set(data, n); }
    return n;
  };
  const key = `${layout.size.join('x')}|${layout.entries.map((e) => `${id(e.grid.data)}@${e.z}`).join(',')}`;
  let texels = texelCache.get(key);
  if (!texels) {
    texels = atlasTexels(layout);
    texelCache.clear();
    texelCache.set(key, texels);
  }
  return { key, size: layout.size, texels };
}
