/**
 * The import dialog's worker: reading a mesh file and building its grid
 * off the editor's thread (src/import). `read` answers with what the file
 * holds; `build` with the grid, reporting progress on the way. The dialog
 * cancels by terminating it.
 */
import { gridCost, isClosed, meshField, readMeshFile, type TriangleMesh } from '../../import/index.ts';
import type { MeshGrid } from '../../scene/index.ts';

export type ImportRequest =
  | { readonly kind: 'read'; readonly name: string; readonly bytes: Uint8Array }
  | { readonly kind: 'build'; readonly resolution: number };

export type ImportMessage =
  | { readonly kind: 'read'; readonly triangles: number; readonly dropped: number; readonly closed: boolean; readonly min: number[]; readonly max: number[]; readonly ms: number }
  | { readonly kind: 'progress'; readonly done: number }
  | { readonly kind: 'done'; readonly grid: MeshGrid; readonly shell: boolean; readonly ms: number; readonly exactSamples: number }
  | { readonly kind: 'failed'; readonly message: string };

const post = (m: ImportMessage) => (self as unknown as Worker).postMessage(m);
let mesh: TriangleMesh | null = null;
let file = '';

self.onmessage = async (e: MessageEvent<ImportRequest>) => {
  const job = e.data;
  try {
    if (job.kind === 'read') {
      const read = await readMeshFile(job.name, job.bytes);
      const welded = read.mesh;
      mesh = welded;
      file = job.name;
      const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < welded.positions.length; i += 3) for (let k = 0; k < 3; k++) {
        min[k] = Math.min(min[k]!, welded.positions[i + k]!); max[k] = Math.max(max[k]!, welded.positions[i + k]!);
      }
      // A size check before the dialog offers resolutions.
      gridCost(min, max, 32);
      post({ kind: 'read', triangles: read.fileTriangles, dropped: read.dropped, closed: isClosed(welded), min, max, ms: read.parseMilliseconds });
      return;
    }
    if (!mesh) throw new Error('no file was read');
    const r = meshField(mesh, { resolution: job.resolution, file, onProgress: (done) => post({ kind: 'progress', done }) });
    post({ kind: 'done', grid: r.grid, shell: r.shell, ms: r.milliseconds, exactSamples: r.exactSamples });
  } catch (err) {
    post({ kind: 'failed', message: (err as Error).message ?? String(err) });
  }
};
