import { describe, expect, it } from 'vitest';
import { createDefaultScene, emptyHistory, HISTORY_LIMIT, record, redo, seal, setParam, undo, type SceneDocument } from '../../src/scene/index.ts';

const radius = (doc: SceneDocument, r: number) => {
  const e = setParam(doc, 'n4', 'radius', r);
  if (!e.ok) throw new Error(e.error);
  return e.doc;
};

describe('history', () => {
  const start = createDefaultScene();

  it('coalesces edits with one key into one step until sealed', () => {
    let h = emptyHistory;
    let doc = start;
    for (const r of [0.5, 0.45, 0.4]) {
      h = record(h, doc, 'Radius', 'drag:n4');
      doc = radius(doc, r);
    }
    expect(h.undo).toHaveLength(1);
    h = seal(h);
    h = record(h, doc, 'Radius', 'drag:n4');
    doc = radius(doc, 0.3);
    expect(h.undo).toHaveLength(2);
    const back = undo(h, doc)!;
    expect((back.doc.root.children[1]!.children[0]!.params as { radius: number }).radius).toBe(0.4);
    const first = undo(back.history, back.doc)!;
    expect(first.doc).toBe(start);
    const forward = redo(first.history, first.doc)!;
    expect((forward.doc.root.children[1]!.children[0]!.params as { radius: number }).radius).toBe(0.4);
  });

  it('a new edit clears redo, and the history is capped', () => {
    let h = emptyHistory;
    let doc = start;
    for (let i = 0; i < HISTORY_LIMIT + 20; i++) {
      h = record(h, doc, 'Radius');
      doc = radius(doc, 0.1 + i / 10000);
    }
    expect(h.undo).toHaveLength(HISTORY_LIMIT);
    const u = undo(h, doc)!;
    expect(u.history.redo).toHaveLength(1);
    expect(record(u.history, u.doc, 'Other').redo).toHaveLength(0);
  });
});
