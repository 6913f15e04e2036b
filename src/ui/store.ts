/**
 * The editor's state: the document, its history and the selection. Every
 * change to the document goes through `apply`, which runs a pure edit and
 * records it; a refused edit changes nothing and reports why.
 */
import {
  emptyHistory, findNode, record, redo, seal, undo,
  type EditResult, type History, type SceneDocument,
} from '../scene/index.ts';

/**
 * `opened`: another document replaced this one (its camera applies), sent
 * before that change's `document`; `document`: any change; `name`: the
 * document was renamed.
 */
export type StoreEvent = 'document' | 'opened' | 'selection' | 'message' | 'name';

/** Where an opened document came from; the document library keeps one entry per opened document. */
export type OpenSource = 'library' | 'file' | 'link' | 'example' | 'new' | 'script';

export interface StoreMessage {
  readonly kind: 'error' | 'info';
  readonly text: string;
}

export class Store {
  private listeners = new Set<(e: StoreEvent) => void>();
  private history: History = emptyHistory;
  private _doc: SceneDocument;
  private _selection: string | null = null;
  private _message: StoreMessage | null = null;
  private _name: string;
  private _source: OpenSource;

  constructor(doc: SceneDocument, name = 'Untitled scene') {
    this._doc = doc;
    this._name = name;
    this._source = 'new';
  }

  /** The document's name, shown in the toolbar and the scene list (not part of the file). */
  get name(): string {
    return this._name;
  }

  /** How the open document was opened. */
  get source(): OpenSource {
    return this._source;
  }

  rename(name: string): void {
    const trimmed = name.trim();
    if (!trimmed || trimmed === this._name) return;
    this._name = trimmed;
    this.emit('name');
  }

  get doc(): SceneDocument {
    return this._doc;
  }

  get selection(): string | null {
    return this._selection;
  }

  get message(): StoreMessage | null {
    return this._message;
  }

  get canUndo(): boolean {
    return this.history.undo.length > 0;
  }

  get canRedo(): boolean {
    return this.history.redo.length > 0;
  }

  subscribe(f: (e: StoreEvent) => void): () => void {
    this.listeners.add(f);
    return () => this.listeners.delete(f);
  }

  private emit(e: StoreEvent): void {
    for (const f of this.listeners) f(e);
  }

  /**
   * Applies an edit. `key` coalesces consecutive edits (one slider drag) into
   * one undo step. Returns the error message when the edit is refused.
   */
  apply(label: string, edit: (doc: SceneDocument) => EditResult, key: string | null = null): string | null {
    const result = edit(this._doc);
    if (!result.ok) {
      this.say({ kind: 'error', text: `${label}: ${result.error}` });
      return result.error;
    }
    if (result.doc === this._doc) return null;
    this.history = record(this.history, this._doc, label, key);
    this._doc = result.doc;
    if (this._selection && !findNode(this._doc.root, this._selection)) this._selection = null;
    if (this._message?.kind === 'error') this.say(null);
    this.emit('document');
    return null;
  }

  /** Ends the current coalesced step (on pointer up, blur, change). */
  commit(): void {
    this.history = seal(this.history);
  }

  undo(): void {
    const r = undo(this.history, this._doc);
    if (!r) return;
    this.history = r.history;
    this.replace(r.doc);
  }

  redo(): void {
    const r = redo(this.history, this._doc);
    if (!r) return;
    this.history = r.history;
    this.replace(r.doc);
  }

  private replace(doc: SceneDocument): void {
    this._doc = doc;
    if (this._selection && !findNode(doc.root, this._selection)) this._selection = null;
    this.emit('document');
  }

  /** Opens another document: history and selection start afresh. */
  load(doc: SceneDocument, name: string, source: OpenSource): void {
    this.history = emptyHistory;
    this._selection = null;
    this._doc = doc;
    this._name = name.trim() || 'Untitled scene';
    this._source = source;
    this.emit('opened');
    this.emit('document');
    this.emit('name');
  }

  select(id: string | null): void {
    if (id === this._selection) return;
    this._selection = id !== null && findNode(this._doc.root, id) ? id : null;
    this.emit('selection');
  }

  say(message: StoreMessage | null): void {
    this._message = message;
    this.emit('message');
  }
}
