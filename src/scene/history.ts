/**
 * Undo history as an immutable value. Consecutive edits with the same
 * coalescing key (one drag of one slider) make a single undo step.
 */
import type { SceneDocument } from './types.ts';

export interface HistoryEntry {
  readonly doc: SceneDocument;
  readonly label: string;
  readonly key: string | null;
}

export interface History {
  readonly undo: readonly HistoryEntry[];
  readonly redo: readonly HistoryEntry[];
}

export const emptyHistory: History = { undo: [], redo: [] };
/** Undo steps kept; older ones are dropped. */
export const HISTORY_LIMIT = 500;

/** Records that `before` was replaced by an edit named `label`. */
export function record(h: History, before: SceneDocument, label: string, key: string | null = null): History {
  const last = h.undo[h.undo.length - 1];
  if (key !== null && last && last.key === key && h.redo.length === 0) return h;
  const undo = [...h.undo, { doc: before, label, key }].slice(-HISTORY_LIMIT);
  return { undo, redo: [] };
}

/** Ends coalescing: the next edit with the same key starts a new step. */
export function seal(h: History): History {
  const last = h.undo[h.undo.length - 1];
  if (!last || last.key === null) return h;
  return { ...h, undo: [...h.undo.slice(0, -1), { ...last, key: null }] };
}

export function undo(h: History, current: SceneDocument): { history: History; doc: SceneDocument } | null {
  const last = h.undo[h.undo.length - 1];
  if (!last) return null;
  return {
    doc: last.doc,
    history: { undo: h.undo.slice(0, -1), redo: [...h.redo, { doc: current, label: last.label, key: null }] },
  };
}

export function redo(h: History, current: SceneDocument): { history: History; doc: SceneDocument } | null {
  const next = h.redo[h.redo.length - 1];
  if (!next) return null;
  return {
    doc: next.doc,
    history: { undo: [...h.undo, { doc: current, label: next.label, key: null }], redo: h.redo.slice(0, -1) },
  };
}
