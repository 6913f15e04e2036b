/**
 * The editor's state: the document, its history and the selection. Every
 * change to the document goes through `apply`, which runs a pure edit and
 * records it; a refused edit changes nothing and reports why.
 */
import {
  componentView, emptyHistory, findComponent, findNode, fromComponentView, record, redo, seal, settledMessage, settleDocument, undo,
  type CameraState, type EditResult, type History, type SceneDocument,
} from '../../scene/index.ts';

/**
 * `opened`: another document replaced this one (its camera applies), sent
 * before that change's `document`; `document`: any change; `name`: the
 * document was renamed; `solo`: the solo view changed; `focus`: a
 * component's definition was opened or closed (sent before its `document`).
 */
export type StoreEvent = 'document' | 'opened' | 'selection' | 'message' | 'name' | 'solo' | 'camera' | 'focus';

/** How long an info message stays (errors stay until the next edit). */
export const INFO_MESSAGE_MS = 8000;

/** Where an opened document came from; the document library keeps one entry per opened document. */
export type OpenSource = 'library' | 'file' | 'link' | 'example' | 'new' | 'script' | 'room';

/**
 * The history of a shared scene (a room): this person's steps, kept by the
 * sync binding (Yjs's UndoManager), so that undo takes back only their own
 * edits. Its undo and redo come back as `receive`d documents.
 */
export interface SharedHistory {
  push(doc: SceneDocument, label: string, key: string | null): void;
  seal(): void;
  undo(): void;
  redo(): void;
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  readonly steps: { readonly labels: readonly string[]; readonly done: number };
}

export interface StoreMessage {
  readonly kind: 'error' | 'info';
  readonly text: string;
}

export class Store {
  private listeners = new Set<(e: StoreEvent) => void>();
  private history: History = emptyHistory;
  private _doc: SceneDocument;
  /** Selected node ids; the last is the primary one the inspector shows. */
  private _selected: readonly string[] = [];
  private _message: StoreMessage | null = null;
  private _name: string;
  private _source: OpenSource;
  private _solo: readonly string[] = [];
  private _readOnly: string | null = null;
  private shared: SharedHistory | null = null;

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

  /**
   * Why the document cannot be changed here (it is open for editing in
   * another tab), or null. Set by the document library; cleared when another
   * document is opened.
   */
  get readOnly(): string | null {
    return this._readOnly;
  }

  setReadOnly(reason: string | null): void {
    this._readOnly = reason;
    this.emit('name');
  }

  private refused(): boolean {
    if (this._readOnly === null) return false;
    this.say({ kind: 'error', text: this._readOnly });
    return true;
  }

  rename(name: string): void {
    const trimmed = name.trim();
    if (!trimmed || trimmed === this._name || this.refused()) return;
    this._name = trimmed;
    this.emit('name');
  }

  /**
   * The document being edited: the whole scene, or while a component is open
   * (`openComponent`), a view of its definition (its root as the root, its
   * parameters as the parameters). Every panel, the viewport and every edit
   * work on this; an edit of the view is written back into the component.
   */
  get doc(): SceneDocument {
    if (this._focus === null) return this._doc;
    let view = this.views.get(this._doc);
    if (!view) {
      view = componentView(this._doc, this._focus) ?? this._doc;
      this.views.set(this._doc, view);
    }
    return view;
  }

  /** The whole document, whatever is open: what is saved, shared, exported and kept in the library. */
  get fullDoc(): SceneDocument {
    return this._doc;
  }

  private _focus: string | null = null;
  private readonly views = new WeakMap<SceneDocument, SceneDocument>();

  /** The component whose definition is open, or null (the scene). */
  get focus(): string | null {
    return this._focus;
  }

  /** Opens a component's definition for editing in place of the scene (null: back to the scene). */
  openComponent(id: string | null): void {
    if (id !== null && !findComponent(this._doc, id)) return;
    if (id === this._focus) return;
    this._focus = id;
    this._selected = [];
    this._solo = [];
    this.emit('focus');
    this.emit('selection');
    this.emit('document');
  }

  /**
   * The whole document with an edited view written back (the view itself when
   * nothing is open), checked again: the component's instances must still fit it.
   */
  private written(view: SceneDocument): EditResult {
    if (this._focus === null) return { ok: true, doc: view };
    const r = settleDocument(fromComponentView(this._doc, this._focus, view));
    return r.ok ? r : { ok: false, error: `an instance of this component would not fit it: ${settledMessage(r.errors)}` };
  }

  /** The primary selected node (the last one selected). */
  get selection(): string | null {
    return this._selected.at(-1) ?? null;
  }

  /** Every selected node, the primary one last. */
  get selected(): readonly string[] {
    return this._selected;
  }

  get message(): StoreMessage | null {
    return this._message;
  }

  get canUndo(): boolean {
    return this.shared ? this.shared.canUndo : this.history.undo.length > 0;
  }

  get canRedo(): boolean {
    return this.shared ? this.shared.canRedo : this.history.redo.length > 0;
  }

  /** What Undo would undo ("Move Ball"), or null. */
  get undoLabel(): string | null {
    if (this.shared) { const s = this.shared.steps; return s.labels[s.done - 1] ?? null; }
    return this.history.undo.at(-1)?.label ?? null;
  }

  /** What Redo would redo, or null. */
  get redoLabel(): string | null {
    if (this.shared) { const s = this.shared.steps; return s.labels[s.done] ?? null; }
    return this.history.redo.at(-1)?.label ?? null;
  }

  /** Every step, oldest first, and how many of them are done (the rest can be redone). */
  get steps(): { readonly labels: readonly string[]; readonly done: number } {
    if (this.shared) return this.shared.steps;
    const h = this.history;
    return { labels: [...h.undo.map((e) => e.label), ...[...h.redo].reverse().map((e) => e.label)], done: h.undo.length };
  }

  /** Undoes or redoes until `done` steps are done (the history panel's jump). */
  goTo(done: number): void {
    if (this.refused()) return;
    if (this.shared) {
      const shared = this.shared;
      let guard = shared.steps.labels.length;
      while (shared.steps.done > done && shared.canUndo && guard-- > 0) shared.undo();
      while (shared.steps.done < done && shared.canRedo && guard-- > 0) shared.redo();
      return;
    }
    let guard = this.history.undo.length + this.history.redo.length;
    while (this.history.undo.length > done && guard-- > 0) this.step(undo(this.history, this._doc));
    while (this.history.undo.length < done && this.history.redo.length > 0 && guard-- > 0) this.step(redo(this.history, this._doc));
    this.emit('document');
  }

  private step(r: { history: History; doc: SceneDocument } | null): void {
    if (!r) return;
    this.history = r.history;
    // The view is not part of the history: stepping keeps the camera where it is.
    this._doc = r.doc.camera === this._doc.camera ? r.doc : Object.freeze({ ...r.doc, camera: this._doc.camera });
    // Undo can take away the component that is open.
    if (this._focus !== null && !findComponent(this._doc, this._focus)) { this._focus = null; this.emit('focus'); }
    this.dropMissingSelection();
  }

  /**
   * Keeps the view in the document without an undo step (and without a
   * 'document' event: nothing is recompiled). Save, Share, Export and
   * autosave then carry it.
   */
  setCamera(camera: CameraState): void {
    const c = this._doc.camera;
    const near = (a: readonly number[], b: readonly number[]) => a.every((v, i) => Math.abs(v - b[i]!) < 1e-6);
    if (c.projection === camera.projection && Math.abs(c.fov - camera.fov) < 1e-6 && near(c.position, camera.position) && near(c.target, camera.target)) return;
    this._doc = Object.freeze({ ...this._doc, camera: Object.freeze({ ...camera }) });
    this.emit('camera');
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
    if (this.refused()) return this._readOnly;
    const view = this.doc;
    const result = edit(view);
    if (!result.ok) {
      this.say({ kind: 'error', text: `${label}: ${result.error}` });
      return result.error;
    }
    if (result.doc === view) return null;
    const written = this.written(result.doc);
    if (!written.ok) {
      this.say({ kind: 'error', text: `${label}: ${written.error}` });
      return written.error;
    }
    if (this.shared) this.shared.push(written.doc, label, key);
    else this.history = record(this.history, this._doc, label, key);
    this._doc = written.doc;
    this.dropMissingSelection();
    if (this._message?.kind === 'error') this.say(null);
    this.emit('document');
    return null;
  }

  /** Ends the current coalesced step (on pointer up, blur, change). */
  commit(): void {
    if (this.shared) this.shared.seal();
    else this.history = seal(this.history);
  }

  undo(): void {
    if (this.refused()) return;
    if (this.shared) { this.shared.undo(); return; }
    const r = undo(this.history, this._doc);
    if (!r) return;
    this.step(r);
    this.emit('document');
  }

  redo(): void {
    if (this.refused()) return;
    if (this.shared) { this.shared.redo(); return; }
    const r = redo(this.history, this._doc);
    if (!r) return;
    this.step(r);
    this.emit('document');
  }

  private dropMissingSelection(): void {
    const root = this.doc.root;
    const kept = this._selected.filter((id) => findNode(root, id));
    if (kept.length !== this._selected.length) this._selected = kept;
    // A soloed node that an edit removed leaves the solo view (the 'document' event that follows redraws).
    const solo = this._solo.filter((id) => findNode(root, id));
    if (solo.length !== this._solo.length) this._solo = solo;
  }

  private _origin: string | null = null;

  /** Where the open document came from ("file:ring.json", "link:…"), when it was a file or a link. */
  get origin(): string | null {
    return this._origin;
  }

  /**
   * Takes a document that changed elsewhere (another person in the room, or
   * this person's shared undo): no step is recorded, the view stays, and a
   * selected node that is gone leaves the selection. Returns the names of
   * the selected nodes that went.
   */
  receive(doc: SceneDocument): string[] {
    const before = this._selected.map((id) => findNode(this.doc.root, id)).filter((n) => n !== null);
    this._doc = Object.freeze({ ...doc, camera: this._doc.camera });
    if (this._focus !== null && !findComponent(this._doc, this._focus)) { this._focus = null; this.emit('focus'); }
    const had = this._selected.length;
    this.dropMissingSelection();
    this.emit('document');
    if (this._selected.length !== had) this.emit('selection');
    return before.filter((n) => !findNode(this.doc.root, n.id)).map((n) => n.name);
  }

  /** Shares the history with a room (null: the document's own history again, from empty). */
  share(history: SharedHistory | null): void {
    this.shared = history;
    this.history = emptyHistory;
    this.emit('document');
  }

  /** True while the open document is a room's. */
  get isShared(): boolean {
    return this.shared !== null;
  }

  /** Opens another document: history and selection start afresh. */
  load(doc: SceneDocument, name: string, source: OpenSource, origin: string | null = null): void {
    this._origin = origin;
    this.shared = null;
    this.history = emptyHistory;
    this._selected = [];
    this._solo = [];
    this._focus = null;
    this._doc = doc;
    this._name = name.trim() || 'Untitled scene';
    this._source = source;
    this._readOnly = null;
    this.emit('opened');
    this.emit('document');
    // The selection is empty now: what showed it (the highlight, the inspector) follows.
    this.emit('selection');
    this.emit('name');
  }

  /** Selects one node (null: none). */
  select(id: string | null): void {
    const next = id !== null && findNode(this.doc.root, id) ? [id] : [];
    if (next.length === this._selected.length && next[0] === this._selected[0]) return;
    this._selected = next;
    this.emit('selection');
  }

  /** Selects these nodes (the last is the primary one), in one selection event. */
  selectMany(ids: readonly string[]): void {
    this._selected = ids.filter((id, i) => ids.indexOf(id) === i && findNode(this.doc.root, id));
    this.emit('selection');
  }

  /** Adds a node to the selection (as the primary one), or takes it out if it is already in (Shift-click). */
  toggleSelected(id: string): void {
    if (!findNode(this.doc.root, id)) return;
    this._selected = this._selected.includes(id) ? this._selected.filter((x) => x !== id) : [...this._selected, id];
    this.emit('selection');
  }

  /**
   * The nodes shown alone (Shift+H), or none. A view of the document, not a
   * change to it: not saved, not undone, and it ends when the document is replaced.
   */
  get solo(): readonly string[] {
    return this._solo;
  }

  setSolo(ids: readonly string[]): void {
    const root = this.doc.root;
    const next = ids.filter((id, i) => ids.indexOf(id) === i && id !== root.id && findNode(root, id));
    if (next.length === this._solo.length && next.every((id, i) => id === this._solo[i])) return;
    this._solo = next;
    this.emit('solo');
  }

  private messageTimer: ReturnType<typeof setTimeout> | undefined;

  /** Shows a message in the status list; an info message goes after a few seconds, an error stays until the next edit. */
  say(message: StoreMessage | null): void {
    clearTimeout(this.messageTimer);
    this._message = message;
    if (message?.kind === 'info') {
      this.messageTimer = setTimeout(() => { if (this._message === message) this.say(null); }, INFO_MESSAGE_MS);
    }
    this.emit('message');
  }
}
