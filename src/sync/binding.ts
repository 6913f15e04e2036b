/**
 * One editor's side of a shared scene: local edits go into the Yjs document
 * as the fields they change; remote changes come back as a whole scene
 * document (read through the validator). Undo and redo are this person's
 * own (Yjs's UndoManager, tracking only this binding's writes): my undo
 * never takes back your edit.
 */
import * as Y from 'yjs';
import type { SceneDocument } from '../scene/index.ts';
import { nodesMap, sceneMap, SceneReader, writeScene, type ReadResult } from './ydoc.ts';

export interface RemoteChange {
  readonly doc: SceneDocument;
  /** Nodes that an ancestor's deletion took away, and cycle members that went under the root. */
  readonly dropped: readonly string[];
  readonly rehomed: readonly string[];
  /** True when the change is this person's own undo or redo. */
  readonly undo: boolean;
}

export class SceneBinding {
  /** The document as last written or read: what the next local edit is diffed against. */
  private synced: SceneDocument | null;
  readonly undoManager: Y.UndoManager;
  private readonly origin = { binding: this };
  private lastKey: string | null = null;
  private pendingLabel: string | null = null;
  /** Called for every change that did not come from this binding's own writes. */
  onRemote: ((change: RemoteChange) => void) | null = null;
  /** Called when the merged document does not validate (the last good one stays). */
  onInvalid: ((result: ReadResult) => void) | null = null;

  /** Reads only the nodes that changed since the last read. */
  private readonly reader: SceneReader;

  constructor(readonly ydoc: Y.Doc, initial: SceneDocument | null = null) {
    if (initial) writeScene(ydoc, initial, null, this.origin);
    this.reader = new SceneReader(ydoc);
    const read = nodesMap(ydoc).size > 0 ? this.reader.read() : null;
    this.synced = read?.ok ? read.doc : initial;
    this.undoManager = new Y.UndoManager([sceneMap(ydoc), nodesMap(ydoc)], {
      trackedOrigins: new Set([this.origin]),
      // Steps are cut by the editor (a new label or key, or a commit), not by time.
      captureTimeout: Number.POSITIVE_INFINITY,
    });
    type ItemEvent = { stackItem: { meta: Map<string, unknown> }; type: 'undo' | 'redo' };
    this.undoManager.on('stack-item-added', (e: ItemEvent) => {
      if (!e.stackItem.meta.has('label') && this.pendingLabel !== null && !this.stepping) e.stackItem.meta.set('label', this.pendingLabel);
    });
    // An undone step moves to the redo stack as a new item (and back): it keeps its label.
    this.undoManager.on('stack-item-popped', (e: ItemEvent) => {
      const other = e.type === 'undo' ? this.undoManager.redoStack : this.undoManager.undoStack;
      other.at(-1)?.meta.set('label', e.stackItem.meta.get('label'));
    });
    ydoc.on('afterTransaction', (tr: Y.Transaction) => {
      if (tr.origin === this.origin || !tr.changed.size) return;
      this.pull(tr.origin === this.undoManager);
    });
  }

  /** The document the Yjs document holds, as last read or written. */
  get doc(): SceneDocument | null {
    return this.synced;
  }

  /**
   * Writes a local edit. `key` coalesces consecutive edits into one undo step
   * as the editor's own history does (null: a step of its own).
   */
  push(next: SceneDocument, label: string, key: string | null = null): void {
    if (next === this.synced) return;
    if (key === null || key !== this.lastKey || label !== this.pendingLabel) this.undoManager.stopCapturing();
    this.lastKey = key;
    this.pendingLabel = label;
    writeScene(this.ydoc, next, this.synced, this.origin);
    this.synced = next;
  }

  /** Replaces the whole shared document (opening a file into the room). */
  replace(next: SceneDocument): void {
    this.undoManager.stopCapturing();
    writeScene(this.ydoc, next, null, this.origin);
    this.synced = next;
  }

  /** Ends the current coalesced step. */
  seal(): void {
    this.lastKey = null;
    this.undoManager.stopCapturing();
  }

  get canUndo(): boolean { return this.undoManager.canUndo(); }
  get canRedo(): boolean { return this.undoManager.canRedo(); }

  /** Labels of this person's steps, oldest first, and how many are done. */
  get steps(): { labels: string[]; done: number } {
    const label = (s: { meta: Map<string, unknown> }) => String(s.meta.get('label') ?? 'Edit');
    const undo = this.undoManager.undoStack.map(label);
    const redo = [...this.undoManager.redoStack].reverse().map(label);
    return { labels: [...undo, ...redo], done: undo.length };
  }

  /** True while an undo or redo runs (its stack item is labelled from the one it replaces). */
  private stepping = false;

  undo(): void {
    this.seal();
    this.stepping = true;
    try { this.undoManager.undo(); } finally { this.stepping = false; }
  }

  redo(): void {
    this.seal();
    this.stepping = true;
    try { this.undoManager.redo(); } finally { this.stepping = false; }
  }

  private pull(undo: boolean): void {
    const r = this.reader.read();
    if (!r.ok) {
      this.onInvalid?.(r);
      return;
    }
    this.synced = r.doc;
    this.onRemote?.({ doc: r.doc, dropped: r.dropped, rehomed: r.rehomed, undo });
  }

  destroy(): void {
    this.reader.destroy();
    this.undoManager.destroy();
    this.onRemote = null;
  }
}
