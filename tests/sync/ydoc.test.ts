/**
 * The scene tree in a Yjs document: files round trip exactly, edits write
 * only what they change, and concurrent edits merge the same way on every
 * peer (values, deletes against edits, reorders, and moves that make a cycle).
 */
import { describe, expect, it } from 'vitest';
import * as Y from 'yjs';
import { examples } from '../../scripts/examples.ts';
import { rng } from '../../scripts/random.ts';
import {
  addNode, createDefaultScene, deleteNode, findNode, makeNode, moveNode, renameNode, serializeDocument, setParam, setTransform,
  validateDocument, type EditResult, type SceneDocument,
} from '../../src/scene/index.ts';
import { SceneBinding } from '../../src/sync/binding.ts';
import { orderKeys, readScene, sceneToYDoc } from '../../src/sync/ydoc.ts';

const ok = (r: EditResult): SceneDocument => {
  if (!r.ok) throw new Error(r.error);
  return r.doc;
};

/** Two peers on one document: each edit goes through its binding; `sync` exchanges what each lacks. */
function peers(doc: SceneDocument) {
  const a = new Y.Doc(), b = new Y.Doc();
  const A = new SceneBinding(a, doc);
  Y.applyUpdate(b, Y.encodeStateAsUpdate(a));
  const B = new SceneBinding(b);
  const sync = () => {
    const ua = Y.encodeStateAsUpdate(a, Y.encodeStateVector(b));
    const ub = Y.encodeStateAsUpdate(b, Y.encodeStateVector(a));
    Y.applyUpdate(b, ua, 'remote');
    Y.applyUpdate(a, ub, 'remote');
  };
  const edit = (p: SceneBinding, label: string, f: (d: SceneDocument) => EditResult) => p.push(ok(f(p.doc!)), label);
  return { a, b, A, B, sync, edit };
}

const text = (d: SceneDocument | null) => serializeDocument(d!);
const ids = (d: SceneDocument) => {
  const out: string[] = [];
  const walk = (n: SceneDocument['root'], depth: number) => { out.push(`${'.'.repeat(depth)}${n.id}`); n.children.forEach((c) => walk(c, depth + 1)); };
  walk(d.root, 0);
  return out.join(' ');
};

describe('a scene in a Yjs document', () => {
  it('every example round trips exactly, through the Yjs update format too', () => {
    for (const e of examples()) {
      const v = validateDocument(e.doc);
      if (!v.ok) throw new Error(e.id);
      const ydoc = sceneToYDoc(v.doc);
      const copy = new Y.Doc();
      Y.applyUpdate(copy, Y.encodeStateAsUpdate(ydoc));
      const back = readScene(copy);
      expect(back.ok, e.id).toBe(true);
      if (back.ok) expect(serializeDocument(back.doc), e.id).toBe(serializeDocument(v.doc));
    }
  });

  it('an edit writes only what it changes: a number is a small update', () => {
    const doc = createDefaultScene();
    const ydoc = new Y.Doc();
    const binding = new SceneBinding(ydoc, doc);
    const updates: number[] = [];
    ydoc.on('update', (u: Uint8Array) => updates.push(u.length));
    const ball = doc.root.children[1]!.children[0]!;
    binding.push(ok(setParam(doc, ball.id, 'radius', 0.4)), 'Radius');
    expect(updates).toHaveLength(1);
    expect(updates[0]).toBeLessThan(60);
    // Nothing changed: nothing written.
    binding.push(binding.doc!, 'Nothing');
    expect(updates).toHaveLength(1);
  });

  it('order keys keep the longest increasing run and fill between', () => {
    expect(orderKeys([null, null])).toEqual(['a0', 'a1']);
    const moved = orderKeys(['a2', 'a0', 'a1']);
    expect(moved.slice(1)).toEqual(['a0', 'a1']);
    expect(moved[0]! < 'a0').toBe(true);
    const inserted = orderKeys(['a0', null, 'a1']);
    expect(inserted[0]).toBe('a0');
    expect(inserted[2]).toBe('a1');
    expect(inserted[1]! > 'a0' && inserted[1]! < 'a1').toBe(true);
  });
});

describe('concurrent edits', () => {
  const start = () => {
    let d = createDefaultScene();
    return d;
  };

  it('different fields of one node both stay; the same field converges to one value on both peers', () => {
    const { A, B, sync, edit } = peers(start());
    const ball = start().root.children[1]!.children[0]!.id;
    edit(A, 'Radius', (d) => setParam(d, ball, 'radius', 0.45));
    edit(B, 'Move', (d) => setTransform(d, ball, { position: [0.1, 0.2, 0.3] }));
    sync();
    for (const p of [A, B]) {
      const n = findNode(p.doc!.root, ball)!;
      expect(n.params.radius).toBe(0.45);
      expect(n.transform.position).toEqual([0.1, 0.2, 0.3]);
    }
    edit(A, 'Radius', (d) => setParam(d, ball, 'radius', 0.2));
    edit(B, 'Radius', (d) => setParam(d, ball, 'radius', 0.3));
    sync();
    expect(text(A.doc)).toBe(text(B.doc));
    expect([0.2, 0.3]).toContain(findNode(A.doc!.root, ball)!.params.radius);
  });

  it('a delete wins over an edit and an add under the deleted node; the other peer is told what went', () => {
    const { A, B, sync, edit } = peers(start());
    const blob = start().root.children[1]!;
    const ball = blob.children[0]!.id;
    edit(A, 'Delete', (d) => deleteNode(d, blob.id));
    edit(B, 'Radius', (d) => setParam(d, ball, 'radius', 0.5));
    let added = '';
    edit(B, 'Add', (d) => { const n = makeNode(d, 'sphere'); added = n.id; return addNode(d, ball === d.root.id ? d.root.id : blob.id, n); });
    const told: string[][] = [];
    B.onRemote = (c) => told.push([...c.dropped]);
    sync();
    expect(text(A.doc)).toBe(text(B.doc));
    expect(findNode(A.doc!.root, blob.id)).toBeNull();
    expect(findNode(A.doc!.root, added)).toBeNull();
    expect(told.flat()).toContain(added);
  });

  it('moves that make a cycle resolve the same way on both peers: the smaller id goes under the root', () => {
    let d = start();
    const x = makeNode(d, 'union', 'X');
    d = ok(addNode(d, d.root.id, x));
    const y = makeNode(d, 'union', 'Y');
    d = ok(addNode(d, d.root.id, y));
    const { A, B, sync, edit } = peers(d);
    edit(A, 'Move', (doc) => moveNode(doc, x.id, y.id));
    edit(B, 'Move', (doc) => moveNode(doc, y.id, x.id));
    sync();
    expect(text(A.doc)).toBe(text(B.doc));
    const [small, big] = [x.id, y.id].sort();
    const top = A.doc!.root.children.map((c) => c.id);
    expect(top).toContain(small);
    expect(findNode(findNode(A.doc!.root, small!)!, big!)).not.toBeNull();
  });

  it('a reorder and an add among the same children merge, with no child lost or doubled', () => {
    const { A, B, sync, edit } = peers(start());
    const root = start().root;
    const first = root.children[0]!.id;
    edit(A, 'Reorder', (d) => moveNode(d, first, d.root.id, d.root.children.length));
    let added = '';
    edit(B, 'Add', (d) => { const n = makeNode(d, 'box'); added = n.id; return addNode(d, d.root.id, n, 1); });
    sync();
    expect(text(A.doc)).toBe(text(B.doc));
    const kids = A.doc!.root.children.map((c) => c.id);
    expect(new Set(kids).size).toBe(kids.length);
    expect(kids).toContain(added);
    expect(kids.at(-1) === first || kids.at(-2) === first).toBe(true);
  });

  it('undo is per person: my undo takes back my edit, not yours', () => {
    const { A, B, sync, edit } = peers(start());
    const ball = start().root.children[1]!.children[0]!.id;
    const before = findNode(A.doc!.root, ball)!;
    edit(A, 'Radius', (d) => setParam(d, ball, 'radius', 0.45));
    sync();
    edit(B, 'Move', (d) => setTransform(d, ball, { position: [0.5, 0.5, 0.5] }));
    sync();
    expect(A.steps).toEqual({ labels: ['Radius'], done: 1 });
    A.undo();
    sync();
    for (const p of [A, B]) {
      const n = findNode(p.doc!.root, ball)!;
      expect(n.params.radius).toBe(before.params.radius);
      expect(n.transform.position).toEqual([0.5, 0.5, 0.5]);
    }
    expect(A.steps).toEqual({ labels: ['Radius'], done: 0 });
    A.redo();
    sync();
    expect(findNode(B.doc!.root, ball)!.params.radius).toBe(0.45);
    expect(A.steps).toEqual({ labels: ['Radius'], done: 1 });
  });

  it('edits with one key are one undo step; another key starts another', () => {
    const { A, edit } = peers(start());
    const ball = start().root.children[1]!.children[0]!.id;
    for (const r of [0.31, 0.32, 0.33]) A.push(ok(setParam(A.doc!, ball, 'radius', r)), 'Radius', 'drag:radius');
    edit(A, 'Rename', (d) => renameNode(d, ball, 'Pebble'));
    expect(A.steps.labels).toEqual(['Radius', 'Rename']);
    A.undo();
    A.undo();
    expect(findNode(A.doc!.root, ball)!.params.radius).toBe(findNode(start().root, ball)!.params.radius);
  });

  it('random edits on three peers, exchanged in random order, converge to one valid document', () => {
    const r = rng(7);
    const docs = [new Y.Doc(), new Y.Doc(), new Y.Doc()];
    const first = new SceneBinding(docs[0]!, start());
    for (const d of docs.slice(1)) Y.applyUpdate(d, Y.encodeStateAsUpdate(docs[0]!));
    const bindings = [first, new SceneBinding(docs[1]!), new SceneBinding(docs[2]!)];
    const kinds = ['sphere', 'box', 'torus'] as const;
    for (let round = 0; round < 30; round++) {
      for (const p of bindings) {
        const d = p.doc!;
        const all: string[] = [];
        const walk = (n: SceneDocument['root']) => { all.push(n.id); n.children.forEach(walk); };
        walk(d.root);
        const pick = all[Math.floor(r() * all.length)]!;
        const choice = r();
        let res: EditResult;
        if (choice < 0.3) res = setTransform(d, pick, { position: [r(), r(), r()] });
        else if (choice < 0.5 && pick !== d.root.id) res = deleteNode(d, pick);
        else if (choice < 0.75) {
          const target = findNode(d.root, pick)!;
          res = target.kind === 'union' ? addNode(d, pick, makeNode(d, kinds[Math.floor(r() * 3)]!)) : addNode(d, d.root.id, makeNode(d, 'sphere'));
        } else {
          const unions = all.filter((id) => findNode(d.root, id)!.kind === 'union');
          res = pick === d.root.id ? renameNode(d, pick, `S${round}`) : moveNode(d, pick, unions[Math.floor(r() * unions.length)]!);
        }
        if (res.ok) p.push(res.doc, 'Edit');
      }
      // Exchange between a random pair.
      const i = Math.floor(r() * 3), j = (i + 1 + Math.floor(r() * 2)) % 3;
      Y.applyUpdate(docs[j]!, Y.encodeStateAsUpdate(docs[i]!, Y.encodeStateVector(docs[j]!)), 'remote');
    }
    for (const a of docs) for (const b of docs) Y.applyUpdate(b, Y.encodeStateAsUpdate(a, Y.encodeStateVector(b)), 'remote');
    const texts = bindings.map((b) => text(b.doc));
    // Each binding read only what changed, each time: the same as reading everything now.
    docs.forEach((d, i) => {
      const whole = readScene(d);
      expect(whole.ok && serializeDocument(whole.doc)).toBe(texts[i]);
    });
    expect(texts[1]).toBe(texts[0]);
    expect(texts[2]).toBe(texts[0]);
    expect(validateDocument(JSON.parse(texts[0]!)).ok).toBe(true);
    expect(ids(bindings[0]!.doc!).split(' ').length).toBeGreaterThan(3);
  });
});
