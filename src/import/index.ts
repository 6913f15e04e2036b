/**
 * Mesh import (docs/import.md): a mesh file to a `mesh` node's grid. Parsing
 * (parse.ts), welding (weld.ts), then the signed distance grid (field.ts:
 * exact distances through three-mesh-bvh, signs from winding numbers,
 * winding.ts). No DOM: the CLI and the editor's import worker share it.
 */
import { parseMeshFile, type ParsedMesh } from './parse.ts';
import { weld } from './weld.ts';
import { meshField, type FieldOptions, type FieldReport } from './field.ts';

export { parseMeshFile, meshFormatOf, MeshFileError, MAX_FILE_BYTES, MESH_EXTENSIONS, type ParsedMesh } from './parse.ts';
export { weld } from './weld.ts';
export { meshField, gridPlan, gridCost, isClosed, planFor, blocksOf, finishGrid, isSheet, FieldSlabs, BAND_CELLS, DEFAULT_RESOLUTION, MARGIN_CELLS, SHELL_CELLS, type FieldOptions, type FieldReport, type TriangleMesh } from './field.ts';
export { WindingTree, solidAngle } from './winding.ts';

export interface ImportReport extends FieldReport {
  readonly format: ParsedMesh['format'];
  /** Triangles in the file, and those dropped for having a repeated vertex after welding. */
  readonly fileTriangles: number;
  readonly dropped: number;
  readonly parseMilliseconds: number;
}

/** A mesh file's bytes to a grid. Throws MeshFileError (the file) or RangeError (the options, a mesh of no extent). */
export async function importMeshFile(name: string, bytes: Uint8Array, options: FieldOptions = {}): Promise<ImportReport> {
  const t0 = performance.now();
  const parsed = await parseMeshFile(name, bytes);
  const mesh = weld(parsed.soup);
  const parseMilliseconds = performance.now() - t0;
  const fileTriangles = parsed.soup.length / 9;
  if (mesh.indices.length === 0) throw new RangeError(`${name}: all its ${fileTriangles} triangles are degenerate (two corners at one point)`);
  const field = meshField(mesh, { ...options, file: options.file ?? name.split(/[\\/]/).pop() });
  return { ...field, format: parsed.format, fileTriangles, dropped: mesh.dropped, parseMilliseconds };
}
