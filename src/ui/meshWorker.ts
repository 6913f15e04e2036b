/**
 * The mesh dialog's worker: the whole export off the editor's thread. It
 * takes the scene's JavaScript module and the settings, reports progress,
 * and answers with the file's bytes, the preview's triangles and the
 * figures; the dialog cancels by terminating it.
 */
import {
  batchOf, checkMesh, gpuField, importSceneModule, surfaceOf, vertexColors, writeMesh, type Box, type MeshFormat, type SharpFigures,
} from '../mesh/index.ts';

export interface MeshJob {
  /** The scene's JavaScript module (colours, and the field where WebGPU is missing). */
  readonly source: string;
  /** The scene's WGSL module with its values inlined: the field on this worker's own GPU device. */
  readonly wgsl: string;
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
      readonly samplesEvaluated: number; readonly samplesSkipped: number; readonly sharp: SharpFigures | null;
      /** Where the field was evaluated, in words. */
      readonly evaluator: string }
  | { readonly kind: 'failed'; readonly message: string };

const post = (m: MeshWorkerMessage, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (e: MessageEvent<MeshJob>) => {
  try {
    const job = e.data;
    const m = await importSceneModule(job.source);
    const settings = {
      bounds: job.bounds, resolution: job.resolution, sharp: job.sharp, onProgress: (done: number) => post({ kind: 'progress', done }),
    };
    // The GPU where this worker can have a device; the JavaScript module where it cannot, or fails.
    let evaluator = 'JavaScript (no WebGPU in this worker)';
    let surface: Awaited<ReturnType<typeof surfaceOf>> | null = null;
    const gpu = (self as unknown as { navigator?: Navigator }).navigator?.gpu;
    if (gpu) {
      try {
        const adapter = await gpu.requestAdapter();
        if (!adapter) throw new Error('no adapter');
        const device = await adapter.requestDevice();
        const g = await gpuField(device, job.wgsl);
        surface = await surfaceOf(g.field, settings);
        evaluator = `GPU compute (${[adapter.info?.vendor, adapter.info?.architecture, adapter.info?.description].filter(Boolean).join(' ') || 'WebGPU'})`;
        device.destroy();
      } catch (err) {
        evaluator = `JavaScript (the GPU failed: ${(err as Error).message ?? String(err)})`;
      }
    }
    surface ??= await surfaceOf(batchOf(m), settings);
    const { mesh, figures, sharp } = surface;
    const report = checkMesh(mesh);
    const colors = job.colors ? vertexColors(m, mesh.positions) : undefined;
    const bytes = writeMesh({ ...mesh, ...(colors ? { colors } : {}) }, job.format);
    post({
      kind: 'done', bytes, positions: mesh.positions, indices: mesh.indices,
      triangles: report.triangles, vertices: report.vertices, watertight: report.watertight, manifold: report.manifold,
      samplesEvaluated: figures.samplesEvaluated, samplesSkipped: figures.samplesSkipped, sharp, evaluator,
    }, [bytes.buffer as ArrayBuffer]);
  } catch (err) {
    post({ kind: 'failed', message: (err as Error).message ?? String(err) });
  }
};
