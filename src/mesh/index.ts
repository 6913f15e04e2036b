/**
 * Mesh export: a scene's surface as a closed, welded, 2-manifold triangle
 * mesh (extract.ts), measured (check.ts), coloured from sceneSample, and
 * written as STL, OBJ, PLY or GLB (writers.ts). No DOM; the field comes in
 * as a FieldBatch, from the JavaScript target (jsField.ts) or a GPU pass.
 */
import { removeSlivers } from './clean.ts';
import { simplifyMesh } from './simplify.ts';
import { compileJs, contentBounds, nodeBounds } from '../codegen/index.ts';
import type { SceneDocument, SceneNode } from '../scene/index.ts';
import { checkMesh, type MeshReport } from './check.ts';
import { extractSurface, type Box, type ExtractFigures, type FieldBatch, type Mesh } from './extract.ts';
import { sharpenFeatures } from './sharpen.ts';
import { batchOf, importSceneModule, vertexColors, type SceneModule } from './jsField.ts';
import type { ColoredMesh } from './writers.ts';

export { extractSurface, gridFor, MeshCancelled, BRICK, BLOCK, type Box, type ExtractFigures, type FieldBatch, type Mesh } from './extract.ts';
export { checkMesh, type MeshReport } from './check.ts';
export { formatOf, meshFormats, writeMesh, writeGlb, writePly, type ColoredMesh, type MeshFormat, type MeshPart } from './writers.ts';
export { batchOf, importSceneModule, vertexColors, type SceneModule } from './jsField.ts';
export { sharpenFeatures, type SharpenResult } from './sharpen.ts';
export { removeSlivers, type CleanResult } from './clean.ts';
export { hausdorff, simplifyMesh, SimplifyRefused, type SimplifyOptions, type SimplifyResult } from './simplify.ts';
export { write3mf, threeMfUnits, type ThreeMfUnit } from './threemf.ts';
export { wallSamples, type WallSample } from './walls.ts';
export { gpuField, gpuFieldWgsl, type GpuField } from './gpuField.ts';

export interface SurfaceOptions {
  readonly bounds: Box;
  readonly resolution: number;
  /** Move vertices onto creases and flip edges along them (default true). */
  readonly sharp?: boolean;
  readonly onProgress?: (done: number) => void;
  readonly signal?: AbortSignal;
}

export interface SharpFigures {
  /** Vertices moved onto edges and onto corners, and edges flipped to run along them. */
  readonly edges: number;
  readonly corners: number;
  readonly flips: number;
}

/** Slivers below a millionth of a cell's face (2e-10 for a 2-unit part at 128 cells) are collapsed away. */
export const sliverArea = (cellSize: number): number => 1e-6 * cellSize ** 2;

/** The surface of a field: extraction, then (unless smooth) sharp features. Both the CLI and the editor's worker use this. */
export async function surfaceOf(field: FieldBatch, o: SurfaceOptions): Promise<{ mesh: Mesh; figures: ExtractFigures; sharp: SharpFigures | null; features: Uint8Array | null }> {
  const sharp = o.sharp ?? true;
  const share = sharp ? 0.75 : 1;
  const extracted = await extractSurface(field, {
    bounds: o.bounds, resolution: o.resolution, signal: o.signal, onProgress: (d) => o.onProgress?.(d * share),
  });
  const minArea = sliverArea(extracted.figures.cellSize);
  if (!sharp) return { ...extracted, mesh: removeSlivers(extracted.mesh, minArea).mesh, sharp: null, features: null };
  const s = await sharpenFeatures(field, extracted.mesh, {
    cellSize: extracted.figures.cellSize, signal: o.signal, onProgress: (d) => o.onProgress?.(share + d * (1 - share)),
  });
  const clean = removeSlivers(s.mesh, minArea, s.features);
  return {
    mesh: clean.mesh,
    figures: { ...extracted.figures, samplesEvaluated: extracted.figures.samplesEvaluated + s.samples },
    sharp: { edges: s.edges, corners: s.corners, flips: s.flips }, features: clean.features,
  };
}

/** The box meshed by default: the scene's bounded content, grown by 4 % and one cell at 128 on each side. */
export function defaultMeshBounds(doc: SceneDocument): Box | null {
  const b = contentBounds(doc);
  if (!b) return null;
  const size = Math.max(...[0, 1, 2].map((a) => b.max[a]! - b.min[a]!));
  const g = size * 0.04 + size / 128;
  return { min: b.min.map((x) => x - g) as [number, number, number], max: b.max.map((x) => x + g) as [number, number, number] };
}

export interface MeshSceneOptions {
  readonly bounds?: Box;
  /** Mesh the infinite parts too (a ground plane, an endless repetition), cut by the box; default: leave them out. */
  readonly includeInfinite?: boolean;
  /** Cells along the longest side (default 128), or `cell`: the cell size in scene units. */
  readonly resolution?: number;
  readonly cell?: number;
  readonly colors?: boolean;
  /** Sharp features (default) or smooth. */
  readonly sharp?: boolean;
  /** Evaluates the field; default: the scene's JavaScript module on this thread. */
  readonly field?: FieldBatch;
  readonly onProgress?: (done: number) => void;
  readonly signal?: AbortSignal;
  /** Simplify to at most this many triangles and/or this error (scene units); refused (SimplifyRefused) where the result would not be closed and manifold. */
  readonly simplify?: { readonly maxTriangles?: number; readonly maxError?: number };
}

/** The resolution every mesh export takes, in cells along the longest side: the CLI and the dialog share it. */
export const MESH_RESOLUTION = { min: 8, max: 1024 } as const;

export interface MeshResult {
  readonly mesh: ColoredMesh;
  readonly figures: ExtractFigures;
  /** What sharpening did; null for a smooth mesh. */
  readonly sharp: SharpFigures | null;
  /** Per vertex, for a sharp mesh: 2 where it was moved onto an edge, 3 onto a corner, else 0. */
  readonly features: Uint8Array | null;
  readonly report: MeshReport;
  readonly bounds: Box;
  readonly ms: number;
  /** The box cuts something infinite (the mesh is closed where it does). */
  readonly clipped: boolean;
  /** The names of the infinite parts left out (empty when they were included, or there were none). */
  readonly leftOut: readonly string[];
  /** When simplified: the triangles before, and the Hausdorff distance to the full mesh (scene units, measured). */
  readonly simplified: { readonly before: number; readonly error: number } | null;
}

/** Meshes a validated document. Throws with a message when no box is given and nothing is bounded. */
export async function meshScene(whole: SceneDocument, o: MeshSceneOptions = {}): Promise<MeshResult> {
  const t0 = performance.now();
  const { doc, left } = o.includeInfinite ? { doc: whole, left: [] } : withoutInfinite(whole);
  // Nothing bounded (endless repetition): the box the camera looks at, as far out as the camera is.
  const bounds = o.bounds ?? defaultMeshBounds(doc) ?? aroundTarget(doc);
  const longest = Math.max(...[0, 1, 2].map((a) => bounds.max[a]! - bounds.min[a]!));
  const resolution = o.cell ? Math.max(1, Math.round(longest / o.cell)) : o.resolution ?? 128;
  let module: SceneModule | null = null;
  const js = async () => (module ??= await importSceneModule(compileJs(doc)));
  const field = o.field ?? batchOf(await js());
  const surface = await surfaceOf(field, { bounds, resolution, sharp: o.sharp, onProgress: o.onProgress, signal: o.signal });
  const { figures, sharp } = surface;
  let { mesh, features } = surface;
  let simplified: MeshResult['simplified'] = null;
  if (o.simplify && (o.simplify.maxTriangles !== undefined || o.simplify.maxError !== undefined)) {
    const s = await simplifyMesh(mesh, { ...o.simplify, features, minArea: sliverArea(figures.cellSize) });
    simplified = { before: s.trianglesBefore, error: s.error };
    mesh = s.mesh;
    features = s.features;
  }
  const colors = o.colors ? vertexColors(await js(), mesh.positions) : undefined;
  return {
    mesh: { ...mesh, ...(colors ? { colors } : {}) }, figures, sharp, features, report: checkMesh(mesh), bounds,
    ms: performance.now() - t0, clipped: cuts(doc, bounds), leftOut: left, simplified,
  };
}

/**
 * The scene without its infinite parts: each shown child of a union (down through unions
 * without modifiers) whose field has no bounds is hidden, a ground plane, an endless
 * repetition, a lattice not cut to a shape. A code node's bounds are unknown, not infinite:
 * it stays. When nothing bounded would be left, the scene is returned whole.
 */
export function withoutInfinite(doc: SceneDocument): { doc: SceneDocument; left: string[] } {
  const bounds = nodeBounds(doc);
  const left: string[] = [];
  const unknown = (n: SceneNode): boolean => n.kind === 'code' || n.kind === 'instance' || n.children.some(unknown);
  const plainUnion = (n: SceneNode) => n.kind === 'union' && n.modifiers.length === 0;
  const visit = (n: SceneNode): SceneNode => {
    if (!plainUnion(n)) return n;
    let changed = false;
    const children = n.children.map((c): SceneNode => {
      if (c.hidden || bounds.get(c.id) !== null || unknown(c)) return c;
      if (plainUnion(c)) {
        const inner = visit(c);
        if (inner !== c) { changed = true; return inner; }
      }
      left.push(c.name);
      changed = true;
      return { ...c, hidden: true as const };
    });
    return changed ? { ...n, children } : n;
  };
  const root = visit(doc.root);
  const allGone = (n: SceneNode): boolean => n.hidden === true || (plainUnion(n) && n.children.every(allGone));
  if (left.length === 0 || allGone(root)) return { doc, left: [] };
  return { doc: { ...doc, root }, left };
}


function aroundTarget(doc: SceneDocument): Box {
  const { position, target } = doc.camera;
  const r = Math.max(1, Math.hypot(...position.map((c, i) => c - target[i]!)) / 2);
  return { min: target.map((c) => c - r) as [number, number, number], max: target.map((c) => c + r) as [number, number, number] };
}

/** Whether the box cuts the shape: the scene has infinite parts, or its bounds reach past the box. */
function cuts(doc: SceneDocument, box: Box): boolean {
  const own = nodeBounds(doc).get(doc.root.id);
  if (!own) return true;
  const world = contentBounds(doc);
  return !world || [0, 1, 2].some((a) => world.min[a]! < box.min[a]! || world.max[a]! > box.max[a]!);
}

/**
 * The scene as parts, one per visible top-level child of a union root (each alone, the others
 * hidden), for files that hold several meshes (GLB). Any other root is one part.
 */
export function partsOf(doc: SceneDocument): { name: string; doc: SceneDocument }[] {
  const root = doc.root;
  const children = root.kind === 'union' ? (root.children ?? []).filter((c) => !c.hidden) : [];
  if (children.length < 2) return [{ name: root.name, doc }];
  return children.map((child) => ({
    name: child.name,
    doc: { ...doc, root: { ...root, children: root.children!.map((c): SceneNode => (c === child || c.hidden ? c : { ...c, hidden: true })) } },
  }));
}
