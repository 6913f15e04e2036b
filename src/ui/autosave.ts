/**
 * Autosave: the open document goes to IndexedDB (through `idb`) half a second
 * after each change, and at once when the page is hidden or closed, so a
 * crash, a closed tab or a reload brings the work back. A stored document that
 * no longer validates is kept aside, never overwritten, and reported.
 */
import { openDB, type IDBPDatabase } from 'idb';
import { parseDocument, formatErrors, serializeDocument, type SceneDocument } from '../scene/index.ts';

const DB_NAME = 'isoform';
const STORE = 'documents';
/** The slot the open document autosaves into. */
export const CURRENT = 'current';

interface StoredDocument {
  readonly key: string;
  readonly json: string;
  readonly savedAt: number;
}

export type Restored =
  | { readonly kind: 'none' }
  | { readonly kind: 'restored'; readonly doc: SceneDocument; readonly savedAt: number }
  | { readonly kind: 'unreadable'; readonly message: string; readonly keptAs: string };

export class Autosave {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private pending: SceneDocument | null = null;
  private lastWritten: string | null = null;
  /** Resolves when the last requested write is done (tests wait on it). */
  settled: Promise<void> = Promise.resolve();

  private constructor(private readonly db: IDBPDatabase, private readonly delayMs: number) {
    const flush = () => this.flush();
    window.addEventListener('pagehide', flush);
    document.addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') flush(); });
  }

  /** Opens the database; null when the browser offers no IndexedDB (private modes, some embeds). */
  static async open(delayMs = 500): Promise<Autosave | null> {
    if (typeof indexedDB === 'undefined') return null;
    try {
      const db = await openDB(DB_NAME, 1, {
        upgrade(d) { d.createObjectStore(STORE, { keyPath: 'key' }); },
      });
      return new Autosave(db, delayMs);
    } catch {
      return null;
    }
  }

  /** The autosaved document, if there is one and it still validates. */
  async restore(): Promise<Restored> {
    const stored = (await this.db.get(STORE, CURRENT)) as StoredDocument | undefined;
    if (!stored) return { kind: 'none' };
    const r = parseDocument(stored.json);
    if (r.ok) {
      this.lastWritten = stored.json;
      return { kind: 'restored', doc: r.doc, savedAt: stored.savedAt };
    }
    // Keep what could not be read under another key, so nothing is lost by the next autosave.
    const keptAs = `unreadable-${new Date(stored.savedAt).toISOString()}`;
    await this.db.put(STORE, { ...stored, key: keptAs });
    await this.db.delete(STORE, CURRENT);
    return { kind: 'unreadable', message: formatErrors(r.errors), keptAs };
  }

  /**
   * Copies the autosaved document to another key before something else
   * replaces it (opening a shared link); returns that key, or null when there
   * was nothing to keep.
   */
  async keepAside(prefix: string): Promise<string | null> {
    const stored = (await this.db.get(STORE, CURRENT)) as StoredDocument | undefined;
    if (!stored) return null;
    const key = `${prefix}-${new Date(stored.savedAt).toISOString()}`;
    await this.db.put(STORE, { ...stored, key });
    return key;
  }

  /** Schedules a save of `doc` (debounced). */
  schedule(doc: SceneDocument): void {
    this.pending = doc;
    if (this.timer) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delayMs);
  }

  /** Writes the pending document now. */
  flush(): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    const doc = this.pending;
    this.pending = null;
    if (!doc) return this.settled;
    const json = serializeDocument(doc);
    if (json === this.lastWritten) return this.settled;
    this.lastWritten = json;
    const record: StoredDocument = { key: CURRENT, json, savedAt: Date.now() };
    this.settled = this.settled.then(() => this.db.put(STORE, record)).then(() => undefined, () => undefined);
    return this.settled;
  }
}
