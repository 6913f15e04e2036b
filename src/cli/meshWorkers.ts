/**
 * The field in worker threads (Node): each worker imports the scene's
 * JavaScript module and evaluates a share of every batch. A FieldBatch for
 * src/mesh, so meshing uses every core the machine lends.
 */
import { Worker } from 'node:worker_threads';
import type { FieldBatch } from '../mesh/index.ts';

const workerSource = `
const { parentPort, workerData } = require('node:worker_threads');
import('data:text/javascript;base64,' + workerData.source).then((m) => {
  parentPort.on('message', ({ id, points, count }) => {
    const out = new Float32Array(count);
    const p = [0, 0, 0];
    for (let i = 0; i < count; i++) {
      p[0] = points[i * 3]; p[1] = points[i * 3 + 1]; p[2] = points[i * 3 + 2];
      out[i] = m.sceneDistance(p);
    }
    parentPort.postMessage({ id, out }, [out.buffer]);
  });
  parentPort.postMessage({ ready: true });
}, (e) => parentPort.postMessage({ failed: String(e && e.message || e) }));
`;

export interface WorkerField {
  readonly field: FieldBatch;
  close(): Promise<void>;
}

/** Starts `count` workers on the module text; resolves once all have loaded it. */
export async function workerField(moduleSource: string, count: number): Promise<WorkerField> {
  const source = Buffer.from(moduleSource, 'utf8').toString('base64');
  const workers = Array.from({ length: count }, () => new Worker(workerSource, { eval: true, workerData: { source } }));
  await Promise.all(workers.map((w) => new Promise<void>((resolve, reject) => {
    const first = (m: { ready?: boolean; failed?: string }) => {
      w.off('message', first);
      if (m.ready) resolve();
      else reject(new Error(`a worker could not load the scene module: ${m.failed}`));
    };
    w.on('message', first);
    w.once('error', reject);
  })));
  let serial = 0;
  const field: FieldBatch = async (points, out, n) => {
    const share = Math.ceil(n / workers.length);
    await Promise.all(workers.map((w, k) => {
      const from = k * share, to = Math.min(n, from + share);
      if (to <= from) return Promise.resolve();
      const id = serial++;
      return new Promise<void>((resolve) => {
        const on = (m: { id: number; out: Float32Array }) => {
          if (m.id !== id) return;
          w.off('message', on);
          out.set(m.out, from);
          resolve();
        };
        w.on('message', on);
        w.postMessage({ id, points: points.slice(from * 3, to * 3), count: to - from });
      });
    }));
  };
  return { field, close: async () => { await Promise.all(workers.map((w) => w.terminate())); } };
}
