/**
 * Hiding and solo: what is drawn, picked and exported leaves hidden nodes out;
 * a solo view keeps only the soloed nodes and what places them.
 */
import { describe, expect, it } from 'vitest';
import { compileScene, exportShader, packValues, structureKey } from '../../src/codegen/index.ts';
import {
  createDefaultScene, findNode, serializeDocument, setHidden, shownScene, soloScene, validateDocument, walk, type SceneDocument,
} from '../../src/scene/index.ts';

const ids = (doc: SceneDocument) => {
  const out: string[] = [];
  walk(doc.root, (n) => out.push(`${n.id}:${n.kind}`));
  return out;
};
// The starter scene: n1 union [n2 Ground plane, n3 Blob smoothUnion [n4 Ball, n5 Block], n6 Ring].
const start = createDefaultScene();

describe('hidden nodes', () => {
  it('leave the compiled scene with their subtree, and hiding changes the structure key', () => {
    const r = setHidden(start, ['n3'], true);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(findNode(r.doc.root, 'n3')!.hidden).toBe(true);
    const c = compileScene(r.doc);
    expect(c.pickIds).toEqual(['n1', 'n2', 'n6']);
    expect(c.structureKey).not.toBe(structureKey(start));
    // Values pack against the shown tree.
    expect(() => packValues(r.doc, c.layout)).not.toThrow();
    // Exports leave them out too.
    expect(exportShader(r.doc, 'wgsl').text).not.toContain('Ball');
    expect(exportShader(start, 'wgsl').text).toContain('Ball');
  });

  it('showing again gives back the document as it was, and shownScene is the same object when nothing is hidden', () => {
    expect(shownScene(start)).toBe(start);
    const hidden = setHidden(start, ['n4', 'n6'], true);
    if (!hidden.ok) throw new Error(hidden.error);
    const shown = setHidden(hidden.doc, ['n4', 'n6'], false);
    if (!shown.ok) throw new Error(shown.error);
    expect(serializeDocument(shown.doc)).toBe(serializeDocument(start));
  });

  it('refuses to hide the root or an unknown node', () => {
    expect(setHidden(start, ['n1'], true)).toMatchObject({ ok: false, error: expect.stringMatching(/root is always shown/) });
    expect(setHidden(start, ['n99'], true)).toMatchObject({ ok: false, error: expect.stringMatching(/no node with id "n99"/) });
  });

  it('survive a save and load; the file writes hidden only where true, and refuses a non-boolean', () => {
    const r = setHidden(start, ['n5'], true);
    if (!r.ok) throw new Error(r.error);
    const text = serializeDocument(r.doc);
    expect(text.match(/"hidden"/g)).toHaveLength(1);
    const back = validateDocument(JSON.parse(text));
    expect(back.ok && findNode(back.doc.root, 'n5')!.hidden).toBe(true);
    const json = JSON.parse(text);
    json.root.children[1].children[0].hidden = 'yes';
    const bad = validateDocument(json);
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.errors[0]).toEqual({ path: 'root.children[1].children[0].hidden', message: 'must be true or false, got a string' });
  });
});

describe('solo', () => {
  it('keeps the soloed node whole and the nodes above it, turning a combiner that lost children into a union', () => {
    const solo = soloScene(start, ['n4']);
    expect(ids(solo)).toEqual(['n1:union', 'n3:union', 'n4:sphere']);
    // The ball keeps its frame: the Blob's transform, the Ball's own.
    expect(findNode(solo.root, 'n4')).toBe(findNode(start.root, 'n4'));
    expect(compileScene(solo).pickIds).toEqual(['n1', 'n3', 'n4']);
  });

  it('keeps a combiner whose children all stay as it is, and ignores ids that are gone', () => {
    expect(ids(soloScene(start, ['n3']))).toEqual(['n1:union', 'n3:smoothUnion', 'n4:sphere', 'n5:roundBox']);
    expect(ids(soloScene(start, ['n4', 'n5']))).toEqual(['n1:union', 'n3:smoothUnion', 'n4:sphere', 'n5:roundBox']);
    expect(soloScene(start, ['n99'])).toBe(start);
    expect(soloScene(start, [])).toBe(start);
  });
});
