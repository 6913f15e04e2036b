/**
 * `isoform import <mesh> --out <scene.json> [--resolution N] [--into <scene.json>]`:
 * a mesh file as an imported-mesh node (docs/import.md), in a new scene
 * framed on it, or added to the root of an existing one. Prints the
 * triangles, the grid, the time and whether the mesh was closed; the
 * written scene validates.
 */
import { readFileSync, statSync, writeFileSync } from 'node:fs';
import { basename } from 'node:path';
import {
  addNode, createEmptyScene, documentJson, gridBytes, gridCell, makeMeshNode, validateDocument, type SceneDocument,
} from '../scene/index.ts';
import { getOp } from '../ops/index.ts';
import { DEFAULT_RESOLUTION, importMeshFile, MAX_FILE_BYTES, MeshFileError, meshFormatOf, MESH_EXTENSIONS, type ImportReport } from '../import/index.ts';
import { availableParallelism } from 'node:os';
import { meshFieldInWorkers } from './importWorkers.ts';

interface Io {
  out(text: string): void;
  err(text: string): void;
}

/** The camera of a new scene, turned as the default one and far enough to see the box. */
function framed(doc: SceneDocument, min: readonly number[], max: readonly number[]): SceneDocument {
  const centre = min.map((m, i) => (m + max[i]!) / 2) as [number, number, number];
  const radius = Math.hypot(...max.map((m, i) => m - min[i]!)) / 2;
  const c = doc.camera;
  const dir = c.position.map((p, i) => p - c.target[i]!);
  const len = Math.hypot(...dir) || 1;
  const distance = (radius / Math.sin((c.fov * Math.PI) / 360)) * 1.05;
  const position = centre.map((x, i) => x + (dir[i]! / len) * distance) as [number, number, number];
  return { ...doc, camera: { ...c, target: centre, position }, render: { ...doc.render, maxDistance: Math.max(doc.render.maxDistance, distance * 4) } };
}

export async function runImport(rest: readonly string[], io: Io, load: (path: string) => SceneDocument | null, usage: string): Promise<number> {
  const valued = new Set(['--out', '--resolution', '--into', '--workers']);
  const option = (name: string) => { const i = rest.indexOf(name); return i >= 0 ? rest[i + 1] : undefined; };
  const unknown = rest.filter((a, i) => a.startsWith('--') && !valued.has(a) && !valued.has(rest[i - 1]!));
  if (unknown.length > 0) { io.err(`unknown option ${unknown.join(', ')}\n${usage}`); return 2; }
  const positional = rest.filter((a, i) => !a.startsWith('--') && !valued.has(rest[i - 1]!));
  const file = positional[0];
  if (!file) { io.err(`missing <mesh file> (${MESH_EXTENSIONS.join(', ')})\n${usage}`); return 2; }
  if (!meshFormatOf(file)) { io.err(`${file}: not a mesh file Isoform reads; name it ${MESH_EXTENSIONS.join(', ')}`); return 2; }
  const out = option('--out');
  if (!out) { io.err(`missing --out <scene.json>\n${usage}`); return 2; }
  const resText = option('--resolution');
  const resolution = resText === undefined ? DEFAULT_RESOLUTION : Number(resText);
  if (!Number.isInteger(resolution) || resolution < 18 || resolution > 512) {
    io.err(`--resolution ${JSON.stringify(resText)}: give a whole number of samples from 18 to 512 along the longest axis`);
    return 2;
  }
  const workersText = option('--workers');
  const workers = workersText === undefined ? availableParallelism() : Number(workersText);
  if (!Number.isInteger(workers) || workers < 1 || workers > 64) {
    io.err(`--workers ${JSON.stringify(workersText)}: give a whole number of threads from 1 to 64`);
    return 2;
  }
  const into = option('--into');
  let base: SceneDocument;
  if (into !== undefined) {
    const doc = load(into);
    if (!doc) return 1;
    if (getOp(doc.root.kind).category !== 'combiner') { io.err(`${into}: its root is a ${doc.root.kind}, not a combiner: the mesh has nowhere to go`); return 1; }
    base = doc;
  } else base = createEmptyScene();

  let bytes: Uint8Array;
  try {
    const size = statSync(file).size;
    if (size > MAX_FILE_BYTES) { io.err(`${file} is ${(size / 2 ** 20).toFixed(0)} MB; the importer reads files up to ${MAX_FILE_BYTES / 2 ** 20} MB`); return 1; }
    bytes = new Uint8Array(readFileSync(file));
  } catch (e) {
    io.err(`${file}: cannot read the file: ${(e as Error).message}`);
    return 1;
  }
  let report: ImportReport;
  try {
    // The grid's slabs on every core (the same grid as on one, sample for sample).
    report = await importMeshFile(basename(file), bytes, { resolution }, workers > 1 ? (mesh, o) => meshFieldInWorkers(mesh, { resolution, workers, ...(o.file ? { file: o.file } : {}) }) : undefined);
  } catch (e) {
    if (e instanceof MeshFileError || e instanceof RangeError) { io.err(e.message.startsWith(basename(file)) ? `${dirnameOf(file)}${e.message}` : `${file}: ${e.message}`); return 1; }
    throw e;
  }
  const grid = report.grid;
  const node = makeMeshNode(base, grid);
  const added = addNode(base, base.root.id, node);
  if (!added.ok) { io.err(`${into ?? out}: ${added.error}`); return 1; }
  const doc = into === undefined ? framed(added.doc, grid.min, grid.max) : added.doc;
  const json = `${JSON.stringify(documentJson(doc), null, 2)}\n`;
  // What is written must load: the same check `isoform validate` makes.
  const check = validateDocument(JSON.parse(json));
  if (!check.ok) throw new Error(`the imported scene does not validate: ${check.errors.map((e) => `${e.path}: ${e.message}`).join('; ')}`);
  try {
    writeFileSync(out, json);
  } catch (e) {
    io.err(`${out}: cannot write the file: ${(e as Error).message}`);
    return 1;
  }
  const cell = gridCell(grid)[0];
  io.out([
    `${out}: ${report.format.toUpperCase()} ${file} as the node "${node.name}" (${node.id})${into ? ` in ${into}` : ''}`,
    `  triangles: ${report.fileTriangles.toLocaleString('en')}${report.dropped > 0 ? ` (${report.dropped.toLocaleString('en')} degenerate dropped)` : ''}; closed: ${report.closed ? 'yes' : 'no'}${report.shell ? `; no inside: imported as a shell ${grid.shell!.toPrecision(3)} thick` : ''}`,
    `  grid: ${grid.size.join(' x ')} samples of ${cell.toPrecision(3)}, band ±${grid.band.toPrecision(3)}, box [${grid.min.map((v) => v.toFixed(3)).join(', ')}] to [${grid.max.map((v) => v.toFixed(3)).join(', ')}]`,
    `  ${(gridBytes(grid) / 2 ** 20).toFixed(2)} MB on the GPU, ${(grid.data.length / 1024).toFixed(0)} KB in the file (scene ${(json.length / 1024).toFixed(0)} KB)`,
    `  time: ${((report.parseMilliseconds + report.milliseconds) / 1000).toFixed(2)} s (read ${(report.parseMilliseconds / 1000).toFixed(2)} s, field ${(report.milliseconds / 1000).toFixed(2)} s; ${report.exactSamples.toLocaleString('en')} exact samples, ${report.windingQueries.toLocaleString('en')} winding numbers)`,
  ].join('\n'));
  return 0;
}

const dirnameOf = (file: string) => file.slice(0, file.length - basename(file).length);
