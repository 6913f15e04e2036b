/**
 * The document library: every document a person works on is kept in
 * IndexedDB (through `idb`), each with its name, the time of its last change
 * and a thumbnail, so that several can be kept and reopened from the scene
 * list. The open document autosaves into its entry half a second after each
 * change, and at once when the page is hidden or closed, so a crash, a closed
 * tab or a reload brings the work back. Opening anything else (a file, a
 * link, an example, a new scene) starts a new entry, so nothing already kept
 * is overwritten; an entry that no longer validates stays as it is and is
 * reported, never replaced.
 *
 * One entry, one editing tab: a tab holds a Web Lock on the entry it saves
 * into, and a second tab that opens the same entry is told so (`elsewhere`)
 * and saves nothing until the person takes a copy. Where Web Locks are
 * missing, every write first checks that the entry is still what this tab
 * last read or wrote; if another tab wrote it since, this tab's work goes to a
 * new entry ("… (copy)") and `onConflict` says so. A write that fails (the
 * storage quota) is reported through `onError`; the document stays in memory.
 */
import { openDB, type IDBPDatabase, type IDBPTransaction } from 'idb';
import { parseDocument, formatErrors, serializeDocument, type SceneDocument } from '../../scene/index.ts';

const DB_NAME = 'isoform';
const DB_VERSION = 2;
const STORE = 'documents';
/** Where version 1 of the database kept its single autosaved document. */
const V1_CURRENT = 'current';
/** The entry this browser had open last (per tab in sessionStorage, per browser in localStorage). */
const OPEN_KEY = 'isoform:open-document';

interface StoredDocument {
  readonly key: string;
  readonly json: string;
  readonly savedAt: number;
  /** Absent on entries kept by version 1 ("unreadable-…", "before-link-…"): the key is the name. */
  readonly name?: string;
  readonly thumbnail?: string | null;
  /** Where it was opened from ("file:ring.json", "link:…"), so opening the same again reuses the entry. */
  readonly origin?: string | null;
}

/** One entry of the scene list (without its document). */
export interface LibraryEntry {
  readonly key: string;
  readonly name: string;
  readonly savedAt: number;
  readonly thumbnail: string | null;
  readonly origin: string | null;
}

export type Restored =
  | { readonly kind: 'none' }
  /** `elsewhere`: another tab has this entry open for editing; this one must not save into it. */
  | { readonly kind: 'restored'; readonly doc: SceneDocument; readonly name: string; readonly savedAt: number; readonly elsewhere: boolean }
  | { readonly kind: 'unreadable'; readonly message: string; readonly name: string };

export type Opened =
  | { readonly ok: true; readonly doc: SceneDocument; readonly name: string; readonly elsewhere: boolean }
  | { readonly ok: false; readonly error: string };

const storage = {
  get(): string | null {
    try { return sessionStorage.getItem(OPEN_KEY) ?? localStorage.getItem(OPEN_KEY); } catch { return null; }
  },
  set(key: string | null): void {
    try {
      for (const s of [sessionStorage, localStorage]) {
        if (key) s.setItem(OPEN_KEY, key);
        else s.removeItem(OPEN_KEY);
      }
    } catch {
      // Storage refused (a sandboxed embed): the library still works for this page.
    }
  },
};

interface LockManagerLike {
  request(name: string, options: { ifAvailable?: boolean; signal?: AbortSignal }, callback: (lock: unknown) => Promise<void> | undefined): Promise<unknown>;
}
const locks = (): LockManagerLike | null => (navigator as unknown as { locks?: LockManagerLike }).locks ?? null;
const lockName = (key: string) => `isoform:document:${key}`;
const CHANNEL = 'isoform:library';

function newKey(): string {
  const random = typeof crypto.randomUUID === 'function' ? crypto.randomUUID() : `${Math.random()}`.slice(2);
  return `doc-${random}`;
}

/** Database version 1 kept one document under "current": it becomes an entry of its own, and the open one. */
async function upgradeFromV1(tx: IDBPTransaction<unknown, string[], 'versionchange'>): Promise<void> {
  const store = tx.objectStore(STORE);
  const current = (await store.get(V1_CURRENT)) as StoredDocument | undefined;
  if (!current) return;
  const key = newKey();
  await store.put({ ...current, key, name: 'Autosaved scene' });
  await store.delete(V1_CURRENT);
  storage.set(key);
}

/** A stored document's text without its camera: what a thumbnail depends on, besides the view. */
function contentOf(json: string): string {
  try {
    const { camera: _camera, ...rest } = JSON.parse(json) as Record<string, unknown>;
    return JSON.stringify(rest);
  } catch {
    return json;
  }
}

export class DocumentLibrary {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: { key: string; doc: SceneDocument; name: string; origin?: string | null } | null = null;
  /** Each origin's entry and the document it holds now (read at start, kept up to date by writes). */
  private readonly origins = new Map<string, { key: string; json: string }>();
  private lastWritten: { key: string; json: string; name: string } | null = null;
  private lastThumbnailAt = 0;
  /** The document's content (without its camera) when the open entry's thumbnail was taken: a view change alone takes none. */
  private thumbnailContent: string | null = null;
  private _openKey: string | null;
  /** The savedAt of the open entry as this tab last read or wrote it (a later one means another tab wrote it). */
  private knownSavedAt: number | null = null;
  private releaseLock: (() => void) | null = null;
  /** True while another tab edits the open entry: nothing is saved. */
  private _readOnly = false;
  /** Resolves when the last requested write is done (tests wait on it). */
  settled: Promise<void> = Promise.resolve();
  /** Draws the scene list's picture of the open document (a data URL), or null when there is none to take. */
  thumbnailer: (() => string | null) | null = null;
  /** Called after an entry is written, renamed or removed. */
  onChange: (() => void) | null = null;
  /** Called when another tab had written the open entry, with the name of the copy this tab's work went to. */
  onConflict: ((copyName: string) => void) | null = null;
  /** Called when a write fails (storage full or refused), with the browser's reason. */
  onError: ((reason: string) => void) | null = null;

  private constructor(private readonly db: IDBPDatabase, private readonly delayMs: number) {
    this._openKey = storage.get();
    const flush = () => void this.flush(false);
    window.addEventListener('pagehide', flush);
    document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
    // Tabs tell each other what they wrote, so a read-only view follows the tab that edits.
    this.channel = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    this.channel?.addEventListener('message', (e: MessageEvent<{ key?: string }>) => {
      if (this._readOnly && e.data?.key === this._openKey) void this.readBack(e.data.key, (doc, name) => this.onChangedElsewhere?.(doc, name));
    });
  }

  private readonly channel: BroadcastChannel | null;
  private stopWaiting: (() => void) | null = null;
  /** Read-only view: the editing tab saved the entry; here is what it holds now. */
  onChangedElsewhere: ((doc: SceneDocument, name: string) => void) | null = null;
  /** Read-only view: the editing tab let go of the entry (closed, or opened another); this tab edits it now. */
  onFreed: ((doc: SceneDocument, name: string) => void) | null = null;

  private async readBack(key: string, then: (doc: SceneDocument, name: string) => void): Promise<void> {
    const stored = (await this.db.get(STORE, key)) as StoredDocument | undefined;
    if (!stored) return;
    const r = parseDocument(stored.json);
    if (!r.ok || key !== this._openKey) return;
    this.lastWritten = { key, json: stored.json, name: stored.name ?? key };
    this.knownSavedAt = stored.savedAt;
    then(r.doc, stored.name ?? key);
  }

  /** While read-only, waits for the editing tab to let go of the entry, then takes it over. */
  private waitForRelease(key: string): void {
    const manager = locks();
    if (!manager) return;
    this.stopWaiting?.();
    const abort = new AbortController();
    this.stopWaiting = () => abort.abort();
    manager.request(lockName(key), { signal: abort.signal }, (lock) => {
      if (!lock || !this._readOnly || this._openKey !== key) return undefined;
      this._readOnly = false;
      this.stopWaiting = null;
      void this.readBack(key, (doc, name) => {
        this.setOpen(key);
        this.onFreed?.(doc, name);
      });
      return new Promise<void>((release) => { this.releaseLock = release; });
    }).catch(() => undefined);
  }

  /** Opens the database; null when the browser offers no IndexedDB (private modes, some embeds). */
  static async open(delayMs = 500): Promise<DocumentLibrary | null> {
    if (typeof indexedDB === 'undefined') return null;
    try {
      const db = await openDB(DB_NAME, DB_VERSION, {
        async upgrade(d, oldVersion, _newVersion, tx) {
          if (oldVersion < 1) d.createObjectStore(STORE, { keyPath: 'key' });
          if (oldVersion === 1) await upgradeFromV1(tx as unknown as IDBPTransaction<unknown, string[], 'versionchange'>);
        },
      });
      const library = new DocumentLibrary(db, delayMs);
      for (const s of (await db.getAll(STORE)) as StoredDocument[]) if (s.origin) library.origins.set(s.origin, { key: s.key, json: s.json });
      return library;
    } catch {
      return null;
    }
  }

  /** Whether this tab only shows the open entry (another tab edits it). */
  get readOnly(): boolean {
    return this._readOnly;
  }

  /**
   * Holds the entry's lock while this tab edits it; false when another tab
   * holds it. Browsers without Web Locks always get true (the write check
   * in `flush` still keeps both tabs' work).
   */
  private claim(key: string, waitMs = 0): Promise<boolean> {
    this.releaseLock?.();
    this.releaseLock = null;
    const manager = locks();
    if (!manager) return Promise.resolve(true);
    // `waitMs`: a tab that was just closed or reloaded lets go of its lock a moment after the new page asks.
    const options = waitMs > 0 ? { signal: AbortSignal.timeout(waitMs) } : { ifAvailable: true };
    return new Promise((resolve) => {
      manager.request(lockName(key), options, (lock) => {
        if (!lock) {
          resolve(false);
          return undefined;
        }
        resolve(true);
        return new Promise<void>((release) => { this.releaseLock = release; });
      }).catch((e: Error) => resolve(e.name !== 'TimeoutError' && e.name !== 'AbortError'));
    });
  }

  /**
   * The open entry becomes this tab's to edit, as a copy of what it shows
   * (the read-only view's "Edit a copy"): a new entry under `name`.
   */
  copyOpen(doc: SceneDocument, name: string): Promise<void> {
    this._readOnly = false;
    return this.begin(doc, name);
  }

  /** The entry the open document saves into; null until its first save. */
  get openKey(): string | null {
    return this._openKey;
  }

  /** The entries, most recently changed first. */
  async list(): Promise<LibraryEntry[]> {
    const all = (await this.db.getAll(STORE)) as StoredDocument[];
    return all
      .map((s) => ({ key: s.key, name: s.name ?? s.key, savedAt: s.savedAt, thumbnail: s.thumbnail ?? null, origin: s.origin ?? null }))
      .sort((a, b) => b.savedAt - a.savedAt);
  }

  /** The document that was open last, if it is still there and still validates. */
  async restore(): Promise<Restored> {
    if (!this._openKey) return { kind: 'none' };
    const stored = (await this.db.get(STORE, this._openKey)) as StoredDocument | undefined;
    if (!stored) {
      this.setOpen(null);
      return { kind: 'none' };
    }
    const name = stored.name ?? stored.key;
    const r = parseDocument(stored.json);
    if (!r.ok) {
      // The entry stays as it is; the next save starts a new one.
      this.setOpen(null);
      return { kind: 'unreadable', message: formatErrors(r.errors), name };
    }
    this.lastWritten = { key: stored.key, json: stored.json, name };
    this.knownSavedAt = stored.savedAt;
    const mine = await this.claim(stored.key, 1500);
    this._readOnly = !mine;
    if (!mine) this.waitForRelease(stored.key);
    return { kind: 'restored', doc: r.doc, name, savedAt: stored.savedAt, elsewhere: !mine };
  }

  /** Reads an entry to open it; it becomes the one the open document saves into. */
  async load(key: string): Promise<Opened> {
    await this.flush();
    this.stopWaiting?.();
    this.stopWaiting = null;
    const stored = (await this.db.get(STORE, key)) as StoredDocument | undefined;
    if (!stored) return { ok: false, error: 'That scene is no longer stored here (deleted in another tab?)' };
    const name = stored.name ?? stored.key;
    const r = parseDocument(stored.json);
    if (!r.ok) return { ok: false, error: `"${name}" cannot be read: ${formatErrors(r.errors)}` };
    const mine = await this.claim(key, 300);
    this._readOnly = !mine;
    if (!mine) this.waitForRelease(key);
    // A read-only view leaves the entry this browser reopens as it was.
    if (mine) this.setOpen(key);
    else this._openKey = key;
    this.lastWritten = { key, json: stored.json, name };
    this.knownSavedAt = stored.savedAt;
    this.lastThumbnailAt = stored.thumbnail ? Date.now() : 0;
    this.thumbnailContent = stored.thumbnail ? contentOf(stored.json) : null;
    return { ok: true, doc: r.doc, name, elsewhere: !mine };
  }

  /**
   * A document opened from elsewhere (a file, a link, an example, a new
   * scene): the pending save of the previous one goes to its own entry, and
   * this one gets a new entry, written now (without a thumbnail: the new
   * scene is not drawn yet; see `updateThumbnail`). The state changes happen
   * before this returns, so a `schedule` right after it saves into the new entry.
   */
  begin(doc: SceneDocument, name: string, origin: string | null = null): Promise<void> {
    void this.flush();
    this._readOnly = false;
    this.stopWaiting?.();
    this.stopWaiting = null;
    // The same file or link, unchanged since: its entry again, not a look-alike.
    const same = origin ? this.origins.get(origin) : undefined;
    if (same && same.json === serializeDocument(doc)) {
      this.setOpen(same.key);
      this.settled = this.settled.then(async () => {
        const stored = (await this.db.get(STORE, same.key)) as StoredDocument | undefined;
        this.knownSavedAt = stored?.savedAt ?? null;
        this.lastWritten = stored ? { key: same.key, json: stored.json, name: stored.name ?? name } : null;
      });
      void this.claim(same.key);
      this.lastThumbnailAt = 0;
      this.thumbnailContent = null;
      this.schedule(doc, name, origin);
      return this.flush(false);
    }
    const key = newKey();
    this.setOpen(key);
    this.knownSavedAt = null;
    void this.claim(key);
    this.lastThumbnailAt = 0;
    this.thumbnailContent = null;
    this.schedule(doc, name, origin);
    return this.flush(false);
  }

  /** Draws a new thumbnail for the open entry (after the scene it shows is on screen). */
  updateThumbnail(): Promise<void> {
    const key = this._openKey;
    if (!key || !this.thumbnailer || this._readOnly) return this.settled;
    void this.flush(false);
    const thumbnail = this.thumbnailer();
    if (!thumbnail) return this.settled;
    this.lastThumbnailAt = Date.now();
    this.thumbnailContent = this.lastWritten?.key === key ? contentOf(this.lastWritten.json) : null;
    this.settled = this.settled.then(async () => {
      const old = (await this.db.get(STORE, key)) as StoredDocument | undefined;
      if (!old) return;
      await this.db.put(STORE, { ...old, thumbnail });
      this.onChange?.();
    }).then(() => undefined, () => undefined);
    return this.settled;
  }

  /** Schedules a save of the open document (debounced). */
  schedule(doc: SceneDocument, name: string, origin?: string | null): void {
    if (this._readOnly) return;
    if (!this._openKey) {
      const key = newKey();
      this.setOpen(key);
      this.knownSavedAt = null;
      void this.claim(key);
    }
    const carried = this.pending?.key === this._openKey ? this.pending.origin : undefined;
    this.pending = { key: this._openKey!, doc, name, origin: origin ?? carried };
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => void this.flush(), this.delayMs);
  }

  /**
   * Writes the pending save now. `withThumbnail: false` (the page is going
   * away) skips drawing a new thumbnail, since that waits for the GPU.
   */
  flush(withThumbnail = true): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    const p = this.pending;
    this.pending = null;
    if (!p) return this.settled;
    const json = serializeDocument(p.doc);
    const last = this.lastWritten;
    if (last && last.key === p.key && last.json === json && last.name === p.name) return this.settled;
    this.lastWritten = { key: p.key, json, name: p.name };
    // A new thumbnail at most every few seconds: taking one draws a frame and waits for it.
    const now = Date.now();
    // And only when what the scene holds changed: a camera move alone keeps the thumbnail it has.
    const content = contentOf(json);
    const changed = content !== this.thumbnailContent || p.key !== this._openKey;
    const thumbnail = withThumbnail && changed && now - this.lastThumbnailAt > 3000 ? this.thumbnailer?.() ?? null : null;
    if (thumbnail) {
      this.lastThumbnailAt = now;
      this.thumbnailContent = content;
    }
    this.settled = this.settled.then(async () => {
      let key = p.key;
      let name = p.name;
      let old = (await this.db.get(STORE, key)) as StoredDocument | undefined;
      if (old && old.savedAt !== this.knownSavedAt && key === this._openKey) {
        // Another tab wrote this entry since this tab read it: keep both, this tab's as a copy.
        key = newKey();
        name = `${p.name} (copy)`;
        old = undefined;
        this.setOpen(key);
        void this.claim(key);
        this.onConflict?.(name);
      }
      const origin = p.origin ?? old?.origin ?? null;
      const record: StoredDocument = { key, name, json, savedAt: now, thumbnail: thumbnail ?? old?.thumbnail ?? null, origin };
      try {
        await this.db.put(STORE, record);
      } catch (e) {
        this.lastWritten = null;
        const error = e as DOMException;
        this.onError?.(error.name === 'QuotaExceededError' ? 'the browser\'s storage for this site is full' : `${error.name ?? 'Error'}: ${error.message}`);
        return;
      }
      if (key === this._openKey) this.knownSavedAt = now;
      if (origin) this.origins.set(origin, { key, json });
      this.channel?.postMessage({ key });
      this.onChange?.();
    }).then(() => undefined, () => undefined);
    return this.settled;
  }

  async rename(key: string, name: string): Promise<void> {
    const trimmed = name.trim();
    if (!trimmed) return;
    await this.flush();
    const stored = (await this.db.get(STORE, key)) as StoredDocument | undefined;
    if (!stored) return;
    await this.db.put(STORE, { ...stored, name: trimmed });
    if (this.lastWritten?.key === key) this.lastWritten = { ...this.lastWritten, name: trimmed };
    if (key === this._openKey) this.knownSavedAt = stored.savedAt;
    this.onChange?.();
  }

  /** Deletes an entry; deleting the open one means its next change starts a new entry. */
  async remove(key: string): Promise<void> {
    await this.flush();
    await this.db.delete(STORE, key);
    for (const [origin, e] of this.origins) if (e.key === key) this.origins.delete(origin);
    if (key === this._openKey) this.setOpen(null);
    this.onChange?.();
  }

  private setOpen(key: string | null): void {
    this._openKey = key;
    storage.set(key);
  }
}
