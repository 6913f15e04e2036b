import { describe, expect, it } from 'vitest';
import {
  copyNodes, createDefaultScene, duplicateNodes, findNode, insertNodes, parseClipboard, parseDocument, pasteParsed, serializeDocument, walk, withFreshIds,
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

describe('copy and paste with parameters and components', () => {
  const t = { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 };
  const node = (id: string, kind: string, params: Record<string, unknown>, extra: Record<string, unknown> = {}) => ({
    id, kind, name: id, transform: t, material: { color: [0.5, 0.5, 0.5] }, params, modifiers: [], children: [], ...extra,
  });
  const r = parseDocument(JSON.stringify({
    format: 'isoform-scene', version: 6,
    parameters: { width: { value: 0.8 }, half: { value: { expr: 'width / 2' } }, unused: { value: 3 } },
    components: [{ id: 'c1', name: 'Peg', parameters: { h: { value: 0.5 } }, root: node('n10', 'sphere', { radius: { expr: 'h' } }) }],
    root: node('n1', 'union', {}, { children: [node('n2', 'sphere', { radius: { expr: 'half' } }), node('n3', 'instance', { h: 0.3 }, { component: 'c1' })] }),
  }));
  const source = r.ok ? r.doc : (() => { throw new Error('bad source'); })();

  it('carries the parameters its expressions name and the components its instances use; pasting elsewhere adds them', () => {
    const text = copyNodes(source, ['n2', 'n3'])!;
    const json = JSON.parse(text);
    expect(Object.keys(json.parameters)).toEqual(['width', 'half']);
    expect(json.components.map((c: { name: string }) => c.name)).toEqual(['Peg']);
    const parsed = parseClipboard(text);
    if (!parsed.ok) throw new Error(parsed.error);
    const target = createDefaultScene();
    const pasted = pasteParsed(target, parsed, 'n1');
    if (!pasted.ok) throw new Error(pasted.error);
    expect(Object.keys(pasted.doc.parameters!)).toEqual(['width', 'half']);
    expect(pasted.doc.components!.map((c) => c.name)).toEqual(['Peg']);
    const instance = pasted.doc.root.children.find((c) => c.kind === 'instance')!;
    expect(instance.component).toBe(pasted.doc.components![0]!.id);
    expect(parseDocument(serializeDocument(pasted.doc)).ok).toBe(true);
    // Into a document that has a parameter of that name already, the document's value stays.
    const own = parseDocument(serializeDocument({ ...target, parameters: { width: { value: 2 } } }));
    if (!own.ok) throw new Error('own');
    const again = pasteParsed(own.doc, parsed, 'n1');
    if (!again.ok) throw new Error(again.error);
    expect(again.doc.parameters!.width!.value).toBe(2);
    expect(again.doc.root.children.find((c) => c.kind === 'sphere' && c.exprs)!.params.radius).toBe(1);
  });
});
