/**
 * Mesh import (docs/import.md): a mesh file to a `mesh` node's grid. Parsing
 * (parse.ts), welding (weld.ts), then the signed distance grid (field.ts:
 * exact distances through three-mesh-bvh, signs from winding numbers,
 * winding.ts). No DOM: the CLI and the editor's import worker share it.
 */
import { parseMeshFile, type ParsedMesh } from './parse.ts';
import { weld } from './weld.ts';
import { meshField, type FieldOptions, type FieldReport, type TriangleMesh } from './field.ts';

export { parseMeshFile, readBinaryStl, meshFormatOf, MeshFileError, MAX_FILE_BYTES, MESH_EXTENSIONS, type ParsedMesh } from './parse.ts';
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

/** A mesh file read and welded, with what the import reports of it. */
export interface ReadMesh {
  readonly mesh: TriangleMesh;
  readonly format: ParsedMesh['format'];
  readonly fileTriangles: number;
  readonly dropped: number;
  readonly parseMilliseconds: number;
}

/** A mesh file's bytes to a welded mesh. Throws MeshFileError (the file) or RangeError (only degenerate triangles). */
export async function readMeshFile(name: string, bytes: Uint8Array): Promise<ReadMesh> {
  const t0 = performance.now();
  const parsed = await parseMeshFile(name, bytes);
  const mesh = weld(parsed.soup);
  const fileTriangles = parsed.soup.length / 9;
  if (mesh.indices.length === 0) throw new RangeError(`${name}: all its ${fileTriangles} triangles are degenerate (two corners at one point)`);
  return { mesh, format: parsed.format, fileTriangles, dropped: mesh.dropped, parseMilliseconds: performance.now() - t0 };
}

/**
 * A mesh file's bytes to a grid, by `build` (default: meshField on this thread; the CLI's runs on
 * every core). Throws MeshFileError (the file) or RangeError (the options, a mesh of no extent).
 */
export async function importMeshFile(
  name: string, bytes: Uint8Array, options: FieldOptions = {},
  build: (mesh: TriangleMesh, options: FieldOptions) => FieldReport | Promise<FieldReport> = meshField,
): Promise<ImportReport> {
  const read = await readMeshFile(name, bytes);
  const field = await build(read.mesh, { ...options, file: options.file ?? name.split(/[\\/]/).pop() });
  return { ...field, format: read.format, fileTriangles: read.fileTriangles, dropped: read.dropped, parseMilliseconds: read.parseMilliseconds };
}
