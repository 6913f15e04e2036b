/**
 * The mesh dialog's worker: the whole export off the editor's thread. It
 * takes the scene's JavaScript module and the settings, reports progress,
 * and answers with the file's bytes, the preview's triangles and the
 * figures; the dialog cancels by terminating it.
 */
import { checkMesh, surfaceOf, writeMesh, type Box, type MeshFormat, type SharpFigures } from '../mesh/index.ts';
import { batchOf, importSceneModule, vertexColors } from '../mesh/jsField.ts';

export interface MeshJob {
  readonly source: string;
  readonly bounds: Box;
  readonly resolution: number;
  readonly format: MeshFormat;
  readonly colors: boolean;
  readonly sharp: boolean;
}

export type MeshWorkerMessage =
  | { readonly kind: 'progress'; readonly done: number }
  | { readonly kind: 'done'; readonly bytes: Uint8Array; readonly positions: Float32Array; readonly indices: Uint32Array;
      readonly triangles: number; readonly vertices: number; readonly watertight: boolean; readonly manifold: boolean;
      readonly samplesEvaluated: number; readonly samplesSkipped: number; readonly sharp: SharpFigures | null }
  | { readonly kind: 'failed'; readonly message: string };

const post = (m: MeshWorkerMessage, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (e: MessageEvent<MeshJob>) => {
  try {
    const job = e.data;
    const m = await importSceneModule(job.source);
    const { mesh, figures, sharp } = await surfaceOf(batchOf(m), {
      bounds: job.bounds, resolution: job.resolution, sharp: job.sharp, onProgress: (done) => post({ kind: 'progress', done }),
    });
    const report = checkMesh(mesh);
    const colors = job.colors ? vertexColors(m, mesh.positions) : undefined;
    const bytes = writeMesh({ ...mesh, ...(colors ? { colors } : {}) }, job.format);
    post({
      kind: 'done', bytes, positions: mesh.positions, indices: mesh.indices,
      triangles: report.triangles, vertices: report.vertices, watertight: report.watertight, manifold: report.manifold,
      samplesEvaluated: figures.samplesEvaluated, samplesSkipped: figures.samplesSkipped, sharp,
    }, [bytes.buffer as ArrayBuffer]);
  } catch (err) {
    post({ kind: 'failed', message: (err as Error).message ?? String(err) });
  }
};
