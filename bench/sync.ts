/**
 * BENCH=sync: what a shared scene costs per edit (Node; docs/collaboration.md), at 16 and 1,000 nodes
 * (the clay boulder), beside serializing the document to JSON (what an autosave does):
 *  - write: one drag step (one node moved) into the Yjs document, and its update's bytes;
 *  - read: the Yjs document back into a scene document, through the validator: all of it, and after one
 *    remote drag step (what a peer pays per remote edit: only the node that changed is read again);
 *  - server: one drag step checked as `isoform serve` does (tried on its copy of the room, read, validated);
 *  - the room made from the file (`writeScene` from nothing), and its Yjs state's bytes beside the JSON's.
 */
import * as Y from 'yjs';
import { examples } from '../scripts/examples.ts';
import { findNode, serializeDocument, setTransform, validateDocument, type SceneDocument, type SceneNode } from '../src/scene/index.ts';
import { SceneBinding } from '../src/sync/binding.ts';
import { readScene, SceneReader, sceneToYDoc } from '../src/sync/ydoc.ts';

const best = (f: () => void, runs: number): number => {
  let t = Infinity;
  for (let i = 0; i < runs; i++) {
    const t0 = performance.now();
    f();
    t = Math.min(t, performance.now() - t0);
  }
  return t;
};
const ms = (x: number) => `${x.toFixed(x < 1 ? 3 : 1)} ms`;

function leaves(n: SceneNode, out: SceneNode[] = []): SceneNode[] {
  if (n.children.length === 0) out.push(n);
  n.children.forEach((c) => leaves(c, out));
  return out;
}

export function benchSync(): void {
  console.log('sync (Node, the fastest of several runs)');
  for (const id of ['hello-sdf', 'clay-boulder']) {
    const v = validateDocument(examples().find((e) => e.id === id)!.doc);
    if (!v.ok) throw new Error(id);
    const doc: SceneDocument = v.doc;
    let nodes = 0;
    const count = (n: SceneNode) => { nodes++; n.children.forEach(count); };
    count(doc.root);
    const make = best(() => { sceneToYDoc(doc); }, 5);
    const ydoc = new Y.Doc();
    const binding = new SceneBinding(ydoc, doc);
    const target = leaves(doc.root).at(-1)!;
    let bytes = 0;
    ydoc.on('update', (u: Uint8Array) => { bytes = u.length; });
    let x = 0;
    const write = best(() => {
      const r = setTransform(binding.doc!, target.id, { position: [x += 0.01, 0, 0] });
      if (r.ok) binding.push(r.doc, 'Move', 'drag');
    }, 30);
    const read = best(() => { readScene(ydoc); }, 10);
    const json = best(() => { serializeDocument(binding.doc!); }, 10);
    // A peer, and the server's copy of the room with its reader, as isoform serve keeps one.
    const peer = new Y.Doc();
    Y.applyUpdate(peer, Y.encodeStateAsUpdate(ydoc));
    const peerBinding = new SceneBinding(peer);
    const probe = new Y.Doc();
    Y.applyUpdate(probe, Y.encodeStateAsUpdate(ydoc));
    const probeReader = new SceneReader(probe);
    probeReader.read();
    let update: Uint8Array | null = null;
    ydoc.on('update', (u: Uint8Array) => { update = u; });
    let remote = Infinity, check = Infinity;
    for (let i = 0; i < 10; i++) {
      const r = setTransform(binding.doc!, target.id, { position: [x += 0.01, 0, 0] });
      if (r.ok) binding.push(r.doc, 'Move');
      const t0 = performance.now();
      Y.applyUpdate(peer, update!, 'remote');
      const t1 = performance.now();
      Y.applyUpdate(probe, update!);
      if (!probeReader.read().ok) throw new Error('the server copy refused a drag step');
      const t2 = performance.now();
      remote = Math.min(remote, t1 - t0);
      check = Math.min(check, t2 - t1);
    }
    const state = Y.encodeStateAsUpdate(ydoc).length;
    const text = serializeDocument(doc).length;
    console.log(`  ${id} (${nodes} nodes): drag step written ${ms(write)}, ${bytes} bytes; a remote drag step taken in ${ms(remote)} (the whole read ${ms(read)}; JSON text of the document ${ms(json)}); server check ${ms(check)}; room made ${ms(make)}, Yjs state ${(state / 1024).toFixed(0)} KB beside ${(text / 1024).toFixed(0)} KB of JSON`);
    if (findNode(peerBinding.doc!.root, target.id)?.transform.position[0] !== x) throw new Error('the peer did not take the drag');
  }
}
