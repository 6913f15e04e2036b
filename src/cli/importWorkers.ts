/**
 * `isoform import` on every core: the grid's slabs of blocks dealt out in
 * turn to worker threads (importWorker.ts), each with its own BVH of the
 * mesh; the main thread merges the blocks, decides whether the mesh is a
 * sheet, then merges the samples and finishes the grid (src/import/field.ts).
 * The result is the one `meshField` gives, sample for sample.
 */
import { Worker } from 'node:worker_threads';
import { blocksOf, finishGrid, isClosed, isSheet, planFor, SHELL_CELLS, type FieldReport, type TriangleMesh } from '../import/index.ts';

const BLOCK = 4;

/**
 * A worker on the worker's script: the built one beside the built CLI, else the TypeScript source,
 * through tsx registered in the worker itself (a worker does not inherit the main thread's hooks).
 */
function startWorker(workerData: unknown): Worker {
  const here = import.meta.url;
  if (!here.endsWith('.ts')) return new Worker(new URL('../cli/importWorker.mjs', here), { workerData });
  const script = new URL('./importWorker.ts', here).href;
  const tsx = import.meta.resolve('tsx/esm/api');
  return new Worker(`import(${JSON.stringify(tsx)}).then((t) => { t.register(); return import(${JSON.stringify(script)}); });`, { eval: true, workerData });
}

export async function meshFieldInWorkers(
  mesh: TriangleMesh, o: { resolution: number; workers: number; file?: string; onProgress?: (done: number) => void },
): Promise<FieldReport> {
  const start = performance.now();
  const plan = planFor(mesh, o.resolution);
  const [bx, by, bz] = blocksOf(plan.size);
  const count = Math.max(1, Math.min(o.workers, bz));
  // Shared, so that every worker reads the one copy.
  const share = <T extends Float32Array | Uint32Array>(a: T, make: (b: SharedArrayBuffer) => T): T => {
    const out = make(new SharedArrayBuffer(a.byteLength));
    out.set(a as never);
    return out;
  };
  const positions = share(mesh.positions, (b) => new Float32Array(b));
  const indices = share(mesh.indices, (b) => new Uint32Array(b));
  const slabsOf = (w: number) => Array.from({ length: bz }, (_, kb) => kb).filter((kb) => kb % count === w);
  let done = 0;
  const tick = () => o.onProgress?.(Math.min(1, ++done / (2 * bz)));
  const workers = Array.from({ length: count }, (_, w) => startWorker({ positions, indices, resolution: o.resolution, slabs: slabsOf(w) }));
  type Blocks = { kind: Uint8Array; blockWinding: Float32Array };
  type Samples = { unsigned: Float32Array; inside: Uint8Array; exactSamples: number; windingQueries: number };
  const next = <T>(w: Worker, key: string): Promise<T> => new Promise((resolve, reject) => {
    const on = (m: Record<string, unknown>) => {
      if (m.progress) { tick(); return; }
      if (!m[key]) return;
      w.off('message', on);
      resolve(m as T);
    };
    w.on('message', on);
    w.once('error', reject);
  });
  try {
    const blocks = await Promise.all(workers.map((w) => next<Blocks>(w, 'blocks')));
    const kind = new Uint8Array(bx * by * bz), blockWinding = new Float32Array(bx * by * bz);
    const plane = bx * by;
    blocks.forEach((b, w) => {
      for (const kb of slabsOf(w)) {
        kind.set(b.kind.subarray(kb * plane, (kb + 1) * plane), kb * plane);
        blockWinding.set(b.blockWinding.subarray(kb * plane, (kb + 1) * plane), kb * plane);
      }
    });
    const closed = isClosed(mesh);
    const asShell = isSheet(closed, blockWinding);
    const halfShell = asShell ? (SHELL_CELLS * plan.cell) / 2 : 0;
    const pending = workers.map((w) => next<Samples>(w, 'samples'));
    for (const w of workers) w.postMessage({ asShell, halfShell, kind, blockWinding });
    const results = await Promise.all(pending);
    const [nx, ny, nz] = plan.size;
    const unsigned = new Float32Array(nx * ny * nz), inside = new Uint8Array(nx * ny * nz);
    const layer = nx * ny;
    let exactSamples = 0, windingQueries = blocks.length === 0 ? 0 : 0;
    results.forEach((r, w) => {
      exactSamples += r.exactSamples;
      windingQueries += r.windingQueries;
      for (const kb of slabsOf(w)) {
        const z0 = kb * BLOCK, z1 = Math.min(nz, z0 + BLOCK);
        unsigned.set(r.unsigned.subarray(z0 * layer, z1 * layer), z0 * layer);
        inside.set(r.inside.subarray(z0 * layer, z1 * layer), z0 * layer);
      }
    });
    const grid = finishGrid(plan, unsigned, inside, asShell, halfShell, mesh.indices.length / 3, closed, o.file);
    return { grid, closed, shell: asShell, exactSamples, windingQueries, milliseconds: performance.now() - start };
  } finally {
    await Promise.all(workers.map((w) => w.terminate()));
  }
}
