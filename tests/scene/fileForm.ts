/** Builders of documents in the file form, and unwrapping of results, shared by the scene tests of format version 6. */
import { validateDocument, type EditResult, type SceneDocument } from '../../src/scene/index.ts';

type Json = Record<string, unknown>;

export const transform = (position: unknown[] = [0, 0, 0]) => ({ position, rotation: [0, 0, 0], scale: 1 });

/** A node with no children or modifiers; `extra` adds or replaces fields. */
export const fileNode = (id: string, kind: string, params: Json = {}, extra: Json = {}) => ({
  id, kind, name: id, transform: transform(), material: { color: [0.5, 0.5, 0.5] }, params, modifiers: [], children: [], ...extra,
});

/** The document of an edit or a validation, or a thrown error that lists what was wrong. */
export const ok = (r: EditResult | ReturnType<typeof validateDocument>): SceneDocument => {
  if (!r.ok) throw new Error('error' in r ? r.error : r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
};

/** What validation refused in `json` (throws where it was accepted). */
export const errors = (json: unknown) => {
  const r = validateDocument(json);
  if (r.ok) throw new Error('accepted');
  return r.errors;
};
