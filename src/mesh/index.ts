/**
 * Mesh export: a scene's surface as a closed, welded, 2-manifold triangle
 * mesh (extract.ts), measured (check.ts), coloured from sceneSample, and
 * written as STL, OBJ, PLY or GLB (writers.ts). No DOM; the field comes in
 * as a FieldBatch, from the JavaScript target (jsField.ts) or a GPU pass.
 */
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

/** The surface of a field: extraction, then (unless smooth) sharp features. Both the CLI and the editor's worker use this. */
export async function surfaceOf(field: FieldBatch, o: SurfaceOptions): Promise<{ mesh: Mesh; figures: ExtractFigures; sharp: SharpFigures | null; features: Uint8Array | null }> {
  const sharp = o.sharp ?? true;
  const share = sharp ? 0.75 : 1;
  const extracted = await extractSurface(field, {
    bounds: o.bounds, resolution: o.resolution, signal: o.signal, onProgress: (d) => o.onProgress?.(d * share),
  });
  if (!sharp) return { ...extracted, sharp: null, features: null };
  const s = await sharpenFeatures(field, extracted.mesh, {
    cellSize: extracted.figures.cellSize, signal: o.signal, onProgress: (d) => o.onProgress?.(share + d * (1 - share)),
  });
  return {
    mesh: s.mesh,
    figures: { ...extracted.figures, samplesEvaluated: extracted.figures.samplesEvaluated + s.samples },
    sharp: { edges: s.edges, corners: s.corners, flips: s.flips }, features: s.features,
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
}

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
}

/** Meshes a validated document. Throws with a message when no box is given and nothing is bounded. */
export async function meshScene(doc: SceneDocument, o: MeshSceneOptions = {}): Promise<MeshResult> {
  const t0 = performance.now();
  // Nothing bounded (endless repetition): the box the camera looks at, as far out as the camera is.
  const bounds = o.bounds ?? defaultMeshBounds(doc) ?? aroundTarget(doc);
  const longest = Math.max(...[0, 1, 2].map((a) => bounds.max[a]! - bounds.min[a]!));
  const resolution = o.cell ? Math.max(1, Math.round(longest / o.cell)) : o.resolution ?? 128;
  let module: SceneModule | null = null;
  const js = async () => (module ??= await importSceneModule(compileJs(doc)));
  const field = o.field ?? batchOf(await js());
  const { mesh, figures, sharp, features } = await surfaceOf(field, { bounds, resolution, sharp: o.sharp, onProgress: o.onProgress, signal: o.signal });
  const colors = o.colors ? vertexColors(await js(), mesh.positions) : undefined;
  return {
    mesh: { ...mesh, ...(colors ? { colors } : {}) }, figures, sharp, features, report: checkMesh(mesh), bounds,
    ms: performance.now() - t0, clipped: cuts(doc, bounds),
  };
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
