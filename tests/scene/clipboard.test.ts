import { describe, expect, it } from 'vitest';
import {
  copyNodes, createDefaultScene, duplicateNodes, findNode, insertNodes, parseClipboard, parseDocument, serializeDocument, walk, withFreshIds,
} from '../../src/scene/index.ts';

const ids = (n: { id: string; children: readonly unknown[] }) => {
  const out: string[] = [];
  walk(n as never, (x) => out.push(x.id));
  return out;
};

describe('copy and paste of subtrees', () => {
  const doc = createDefaultScene();

  it('round-trips: a copied subtree pastes back equal but for fresh ids, and the document still validates', () => {
    const text = copyNodes(doc, ['n3', 'n6']);
    expect(text).not.toBeNull();
    const parsed = parseClipboard(text!);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    expect(parsed.nodes).toEqual([findNode(doc.root, 'n3'), findNode(doc.root, 'n6')]);
    const fresh = withFreshIds(doc, parsed.nodes);
    expect(fresh.flatMap(ids)).toEqual(['n7', 'n8', 'n9', 'n10']);
    const r = insertNodes(doc, 'n1', fresh, 1);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.doc.root.children.map((c) => c.name)).toEqual(['Ground', 'Blob', 'Ring', 'Blob', 'Ring']);
    const { id: _a, ...blobCopy } = r.doc.root.children[1]!;
    const { id: _b, ...blob } = findNode(doc.root, 'n3')!;
    expect({ ...blobCopy, children: blobCopy.children.map(({ id: _c, ...rest }) => rest) }).toEqual({ ...blob, children: blob.children.map(({ id: _c, ...rest }) => rest) });
    const again = parseDocument(serializeDocument(r.doc));
    expect(again.ok).toBe(true);
  });

  it('copies a node inside another copied one only once', () => {
    const parsed = parseClipboard(copyNodes(doc, ['n3', 'n4'])!);
    expect(parsed.ok && parsed.nodes.map((n) => n.id)).toEqual(['n3']);
  });

  it('refuses clipboard text that is not nodes, or nodes that do not validate, with the JSON path', () => {
    expect(parseClipboard('hello')).toEqual({ ok: false, error: 'the clipboard does not hold Isoform nodes' });
    expect(parseClipboard('{"format":"isoform-scene"}')).toEqual({ ok: false, error: 'the clipboard does not hold Isoform nodes' });
    const bad = JSON.parse(copyNodes(doc, ['n6'])!);
    bad.nodes[0].params.majorRadius = 'big';
    const r = parseClipboard(JSON.stringify(bad));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toContain('nodes[0].params.majorRadius: must be a finite number, got a string');
  });

  it('duplicates next to the original, with fresh ids and "copy" names', () => {
    const r = duplicateNodes(doc, ['n4', 'n6']);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.ids).toEqual(['n7', 'n8']);
    expect(r.doc.root.children.map((c) => c.name)).toEqual(['Ground', 'Blob', 'Ring', 'Ring copy']);
    expect(r.doc.root.children[1]!.children.map((c) => c.name)).toEqual(['Ball', 'Ball copy', 'Block']);
    expect(duplicateNodes(doc, ['n1'])).toEqual({ ok: false, error: 'the scene root cannot be duplicated' });
  });
});
