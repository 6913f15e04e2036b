import { describe, expect, it } from 'vitest';
import {
  addNode, changeKind, createDefaultScene, deleteNode, emptyHistory, findNode, groupNodes, makeNode, moveNode, record, redo, seal,
  setColor, setFinish, setParam, setTransform, undo, validateDocument, walk, type SceneDocument,
} from '../../src/scene/index.ts';

const deepFreezeCheck = (v: unknown) => JSON.stringify(v);

describe('edits are pure', () => {
  const doc = createDefaultScene();
  const snapshot = deepFreezeCheck(doc);

  it('setParam returns a new document, shares unchanged subtrees, and leaves the old one alone', () => {
    const r = setParam(doc, 'n4', 'radius', 0.9);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(findNode(r.doc.root, 'n4')!.params.radius).toBe(0.9);
    expect(findNode(doc.root, 'n4')!.params.radius).toBe(0.55);
    expect(r.doc.root.children[0]).toBe(doc.root.children[0]);
    expect(r.doc.root.children[2]).toBe(doc.root.children[2]);
    expect(deepFreezeCheck(doc)).toBe(snapshot);
  });

  it('refuses invalid values with a message and no new document', () => {
    expect(setParam(doc, 'n4', 'radius', Number.NaN)).toEqual({ ok: false, error: 'Radius: must be a finite number, got NaN' });
    expect(setParam(doc, 'n4', 'radius', -2)).toEqual({ ok: false, error: 'Radius: -2 is below the minimum 0' });
    expect(setParam(doc, 'n4', 'size', 1).ok).toBe(false);
    expect(setTransform(doc, 'n4', { scale: 0 }).ok).toBe(false);
    expect(setTransform(doc, 'n4', { position: [Number.NaN, 0, 0] }).ok).toBe(false);
    expect(setColor(doc, 'n4', [1, 2, 0]).ok).toBe(false);
    expect(deleteNode(doc, 'n1')).toEqual({ ok: false, error: 'the scene root cannot be deleted' });
    expect(addNode(doc, 'n4', makeNode(doc, 'sphere')).ok).toBe(false);
    expect(changeKind(doc, 'n4', 'union').ok).toBe(false);
    expect(deepFreezeCheck(doc)).toBe(snapshot);
  });

  it('sets a primitive\'s roughness and metalness, which survive a save and load; a combiner has none of its own', () => {
    const r = setFinish(doc, 'n4', { roughness: 0.1, metalness: 1 });
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(findNode(r.doc.root, 'n4')!.material).toEqual({ color: findNode(doc.root, 'n4')!.material.color, roughness: 0.1, metalness: 1 });
    const loaded = validateDocument(JSON.parse(JSON.stringify(r.doc)));
    expect(loaded.ok && findNode(loaded.doc.root, 'n4')!.material).toEqual(findNode(r.doc.root, 'n4')!.material);
    expect(setFinish(doc, 'n4', { roughness: 1.5 })).toEqual({ ok: false, error: 'Roughness must be between 0 and 1, got 1.5' });
    expect(setFinish(doc, 'n4', { metalness: Number.NaN })).toEqual({ ok: false, error: 'Metalness must be a number, got NaN' });
    expect(setFinish(doc, 'n1', { roughness: 0.2 }).ok).toBe(false);
    const bad = validateDocument({ ...JSON.parse(JSON.stringify(doc)), root: { ...JSON.parse(JSON.stringify(doc.root)), material: { color: [1, 1, 1], roughness: 2 } } });
    expect(!bad.ok && bad.errors).toEqual([{ path: 'root.material.roughness', message: expect.stringMatching(/at most 1|above the maximum 1/) }]);
    expect(deepFreezeCheck(doc)).toBe(snapshot);
  });

  it('adds with a fresh id, deletes a subtree, and changes kind keeping shared parameters', () => {
    const node = makeNode(doc, 'capsule');
    expect(node.id).toBe('n7');
    const added = addNode(doc, 'n3', node, 0);
    expect(added.ok && added.doc.root.children[1]!.children[0]!.id).toBe('n7');
    const deleted = deleteNode(doc, 'n3');
    expect(deleted.ok && findNode(deleted.doc.root, 'n4')).toBe(null);
    const changed = changeKind(doc, 'n4', 'cylinder');
    expect(changed.ok && findNode(changed.doc.root, 'n4')!.params).toEqual({ radius: 0.55, halfHeight: 0.5 });
    expect(deepFreezeCheck(doc)).toBe(snapshot);
  });
});

describe('history', () => {
  it('coalesces a drag into one step and undoes and redoes it', () => {
    const d0 = createDefaultScene();
    const step = (d: typeof d0, v: number) => {
      const r = setParam(d, 'n4', 'radius', v);
      if (!r.ok) throw new Error(r.error);
      return r.doc;
    };
    let h = emptyHistory;
    const d1 = step(d0, 0.6);
    h = record(h, d0, 'radius', 'n4:radius');
    const d2 = step(d1, 0.7);
    h = record(h, d1, 'radius', 'n4:radius');
    expect(h.undo).toHaveLength(1);
    h = seal(h);
    const d3 = step(d2, 0.8);
    h = record(h, d2, 'radius', 'n4:radius');
    expect(h.undo).toHaveLength(2);
    const u1 = undo(h, d3)!;
    expect(u1.doc).toBe(d2);
    const u2 = undo(u1.history, u1.doc)!;
    expect(u2.doc).toBe(d0);
    const r1 = redo(u2.history, u2.doc)!;
    expect(r1.doc).toBe(d2);
  });
});

describe('moveNode', () => {
  const doc = createDefaultScene();
  const order = (d: SceneDocument) => {
    const out: string[] = [];
    walk(d.root, (n, depth) => out.push(`${'-'.repeat(depth)}${n.id}`));
    return out.join(' ');
  };

  it('reparents and reorders, keeping the subtree', () => {
    const into = moveNode(doc, 'n6', 'n3', 0);
    expect(into.ok && order(into.doc)).toBe('n1 -n2 -n3 --n6 --n4 --n5');
    const later = moveNode(doc, 'n2', 'n1', 3);
    expect(later.ok && order(later.doc)).toBe('n1 -n3 --n4 --n5 -n6 -n2');
    const earlier = moveNode(doc, 'n6', 'n1', 0);
    expect(earlier.ok && order(earlier.doc)).toBe('n1 -n6 -n2 -n3 --n4 --n5');
    const same = moveNode(doc, 'n3', 'n1', 1);
    expect(same.ok && same.doc).toBe(doc);
  });

  it('refuses the root, cycles and primitives as parents', () => {
    expect(moveNode(doc, 'n1', 'n3')).toEqual({ ok: false, error: 'the scene root cannot be moved' });
    expect(moveNode(doc, 'n3', 'n3')).toEqual({ ok: false, error: 'Blob cannot go inside itself' });
    expect(moveNode(doc, 'n6', 'n4')).toEqual({ ok: false, error: 'Ball is a primitive and cannot hold children' });
  });
});

describe('groupNodes', () => {
  const doc = createDefaultScene();
  const group = makeNode(doc, 'union', 'Group');

  it('puts siblings into a new combiner where the first was, in their order', () => {
    const r = groupNodes(doc, ['n6', 'n2'], group);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc.root.children.map((c) => c.name)).toEqual(['Group', 'Blob']);
    expect(r.doc.root.children[0]!.children.map((c) => c.id)).toEqual(['n2', 'n6']);
  });

  it('refuses the root and nodes of different parents', () => {
    expect(groupNodes(doc, ['n1'], group)).toEqual({ ok: false, error: 'the scene root cannot be grouped' });
    expect(groupNodes(doc, ['n4', 'n6'], group)).toEqual({ ok: false, error: 'only nodes with the same parent can be grouped' });
  });
});
