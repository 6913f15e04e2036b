/**
 * The mesh dialog's worker: the whole export off the editor's thread. It
 * takes the scene's JavaScript module and the settings, reports progress,
 * and answers with the file's bytes, the preview's triangles and the
 * figures; the dialog cancels by terminating it.
 */
import type { MeshAtlasData } from '../../codegen/index.ts';
import {
  batchOf, checkMesh, gpuField, importSceneModule, simplifyMesh, sliverArea, surfaceOf, vertexColors, write3mf, writeGlb, writeMesh,
  type Box, type ColoredMesh, type ExtractFigures, type MeshFormat, type SharpFigures,
} from '../../mesh/index.ts';

export interface MeshPartJob {
  readonly name: string;
  /** The part's JavaScript module (colours, and the field where WebGPU is missing). */
  readonly source: string;
  /** The part's WGSL module with its values inlined: the field on this worker's own GPU device. */
  readonly wgsl: string;
  /** The imported meshes' grids the WGSL samples. */
  readonly atlas: MeshAtlasData;
}

export interface MeshJob {
  /** One part, or (GLB) one per top-level child; each is meshed in the same box. */
  readonly parts: readonly MeshPartJob[];
  readonly bounds: Box;
  readonly resolution: number;
  readonly format: MeshFormat;
  readonly colors: boolean;
  readonly sharp: boolean;
  /** Simplify each part (meshoptimizer): at most this many triangles, within this error. */
  readonly simplify?: { readonly maxTriangles?: number; readonly maxError?: number };
  /** Evaluate with the JavaScript module even where WebGPU is there (the dialog's quick estimate). */
  readonly cpu?: boolean;
}

export type MeshWorkerMessage =
  | { readonly kind: 'progress'; readonly done: number }
  | { readonly kind: 'done'; readonly bytes: Uint8Array; readonly parts: number; readonly positions: Float32Array; readonly indices: Uint32Array;
      readonly triangles: number; readonly vertices: number; readonly watertight: boolean; readonly manifold: boolean;
      readonly samplesEvaluated: number; readonly samplesSkipped: number; readonly sharp: SharpFigures | null;
      /** When simplified: the triangles before, and the largest distance from the full mesh. */
      readonly simplified: { readonly before: number; readonly error: number } | null;
      /** Where the field was evaluated, in words. */
      readonly evaluator: string }
  | { readonly kind: 'failed'; readonly message: string };

const post = (m: MeshWorkerMessage, transfer: Transferable[] = []) => (self as unknown as Worker).postMessage(m, transfer);

self.onmessage = async (e: MessageEvent<MeshJob>) => {
  try {
    const job = e.data;
    // The GPU where this worker can have a device; the JavaScript module where it cannot, or fails.
    let evaluator = 'JavaScript (no WebGPU in this worker)';
    let device: GPUDevice | null = null;
    const gpu = (self as unknown as { navigator?: Navigator }).navigator?.gpu;
    if (gpu && !job.cpu) {
      try {
        const adapter = await gpu.requestAdapter();
        if (!adapter) throw new Error('no adapter');
        device = await adapter.requestDevice();
        evaluator = `GPU compute (${[adapter.info?.vendor, adapter.info?.architecture, adapter.info?.description].filter(Boolean).join(' ') || 'WebGPU'})`;
      } catch (err) {
        evaluator = `JavaScript (no GPU device: ${(err as Error).message ?? String(err)})`;
      }
    }
    const made: { part: MeshPartJob; mesh: ColoredMesh; figures: ExtractFigures; sharp: SharpFigures | null; simplified: { before: number; error: number } | null }[] = [];
    for (const [k, part] of job.parts.entries()) {
      const m = await importSceneModule(part.source);
      const settings = {
        bounds: job.bounds, resolution: job.resolution, sharp: job.sharp,
        onProgress: (done: number) => post({ kind: 'progress', done: (k + done) / job.parts.length }),
      };
      let surface: Awaited<ReturnType<typeof surfaceOf>> | null = null;
      if (device) {
        try {
          surface = await surfaceOf((await gpuField(device, part.wgsl, part.atlas)).field, settings);
        } catch (err) {
          evaluator = `JavaScript (the GPU failed: ${(err as Error).message ?? String(err)})`;
          device = null;
        }
      }
      surface ??= await surfaceOf(batchOf(m), settings);
      let mesh = surface.mesh;
      let simplified: { before: number; error: number } | null = null;
      if (job.simplify) {
        const s = await simplifyMesh(mesh, { ...job.simplify, features: surface.features, minArea: sliverArea(surface.figures.cellSize) });
        mesh = s.mesh;
        simplified = { before: s.trianglesBefore, error: s.error };
      }
      const colors = job.colors ? vertexColors(m, mesh.positions) : undefined;
      made.push({ part, mesh: { ...mesh, ...(colors ? { colors } : {}) }, figures: surface.figures, sharp: surface.sharp, simplified });
    }
    device?.destroy();
    const named = made.map((x) => ({ name: x.part.name, mesh: x.mesh }));
    const bytes = made.length > 1 ? (job.format === '3mf' ? write3mf(named) : writeGlb(named)) : writeMesh(made[0]!.mesh, job.format);
    // The figures over all parts; one mesh for the preview.
    const mesh = made.length > 1 ? joined(made.map((x) => x.mesh)) : made[0]!.mesh;
    const reports = made.map((x) => checkMesh(x.mesh));
    const sum = (f: (x: (typeof made)[number]) => number) => made.reduce((n, x) => n + f(x), 0);
    const sharp = made.some((x) => x.sharp)
      ? { edges: sum((x) => x.sharp?.edges ?? 0), corners: sum((x) => x.sharp?.corners ?? 0), flips: sum((x) => x.sharp?.flips ?? 0) } : null;
    post({
      kind: 'done', bytes, positions: mesh.positions, indices: mesh.indices, parts: made.length,
      triangles: reports.reduce((n, r) => n + r.triangles, 0), vertices: reports.reduce((n, r) => n + r.vertices, 0),
      watertight: reports.every((r) => r.watertight), manifold: reports.every((r) => r.manifold),
      samplesEvaluated: sum((x) => x.figures.samplesEvaluated), samplesSkipped: sum((x) => x.figures.samplesSkipped), sharp, evaluator,
      simplified: made.some((x) => x.simplified)
        ? { before: sum((x) => x.simplified?.before ?? 0), error: Math.max(...made.map((x) => x.simplified?.error ?? 0)) } : null,
    }, [bytes.buffer as ArrayBuffer]);
  } catch (err) {
    post({ kind: 'failed', message: (err as Error).message ?? String(err) });
  }
};

/** Several meshes as one (for the preview). */
function joined(meshes: readonly ColoredMesh[]): ColoredMesh {
  const positions = new Float32Array(meshes.reduce((n, m) => n + m.positions.length, 0));
  const indices = new Uint32Array(meshes.reduce((n, m) => n + m.indices.length, 0));
  let p = 0, i = 0;
  for (const m of meshes) {
    positions.set(m.positions, p);
    for (let k = 0; k < m.indices.length; k++) indices[i + k] = m.indices[k]! + p / 3;
    p += m.positions.length;
    i += m.indices.length;
  }
  return { positions, indices };
}
