/**
 * One of `isoform import`'s worker threads (importWorkers.ts): the mesh's
 * distance and winding queries for its share of the grid's slabs, first the
 * blocks, then (told whether the mesh is a sheet) the samples.
 */
import { parentPort, workerData } from 'node:worker_threads';
import { FieldSlabs } from '../import/field.ts';

interface Data {
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
  readonly resolution: number;
  readonly slabs: readonly number[];
}

const data = workerData as Data;
const port = parentPort!;
const f = new FieldSlabs({ positions: data.positions, indices: data.indices }, data.resolution);
for (const kb of data.slabs) { f.blocks(kb, kb + 1); port.postMessage({ progress: 1 }); }
port.postMessage({ blocks: true, kind: f.kind, blockWinding: f.blockWinding });
port.once('message', (m: { asShell: boolean; halfShell: number; kind: Uint8Array; blockWinding: Float32Array }) => {
  // Every block as the main thread merged them (this worker's own are the ones its samples read).
  f.kind.set(m.kind);
  f.blockWinding.set(m.blockWinding);
  for (const kb of data.slabs) { f.samples(kb, kb + 1, m.asShell, m.halfShell); port.postMessage({ progress: 1 }); }
  port.postMessage({ samples: true, unsigned: f.unsigned, inside: f.inside, exactSamples: f.exactSamples, windingQueries: f.windingQueries }, [f.unsigned.buffer as ArrayBuffer, f.inside.buffer as ArrayBuffer]);
  f.dispose();
});
