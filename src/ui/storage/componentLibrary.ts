/**
 * The component library: components kept across scenes, in IndexedDB (a
 * database of their own, `isoform-components`), each as its component file
 * (scene/components/componentFile.ts), so what is stored is what a file would hold and
 * reads back through the same validator. The Add palette lists them under
 * "Components"; choosing one copies it into the open document.
 */
import { openDB, type IDBPDatabase } from 'idb';
import { parseComponentFile, type ParsedComponent } from '../../scene/index.ts';

const DB_NAME = 'isoform-components';
const STORE = 'components';

export interface LibraryComponent {
  readonly key: string;
  readonly name: string;
  readonly savedAt: number;
  /** The component file's text. */
  readonly json: string;
}

export class ComponentLibrary {
  private entries: LibraryComponent[] = [];

  private constructor(private readonly db: IDBPDatabase | null) {}

  /** Opens the library; without IndexedDB it keeps components for this session only. */
  static async open(): Promise<ComponentLibrary> {
    if (typeof indexedDB === 'undefined') return new ComponentLibrary(null);
    try {
      const db = await openDB(DB_NAME, 1, { upgrade(d) { d.createObjectStore(STORE, { keyPath: 'key' }); } });
      const library = new ComponentLibrary(db);
      library.entries = ((await db.getAll(STORE)) as LibraryComponent[]).sort((a, b) => a.name.localeCompare(b.name));
      return library;
    } catch {
      return new ComponentLibrary(null);
    }
  }

  /** Every kept component, by name. */
  get list(): readonly LibraryComponent[] {
    return this.entries;
  }

  /** Keeps a component (its file text); one of the same name is replaced. Returns its key. */
  async keep(name: string, json: string): Promise<string> {
    const old = this.entries.find((e) => e.name === name);
    const entry: LibraryComponent = { key: old?.key ?? `component-${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 8)}`, name, savedAt: Date.now(), json };
    this.entries = [...this.entries.filter((e) => e.key !== entry.key), entry].sort((a, b) => a.name.localeCompare(b.name));
    await this.db?.put(STORE, entry);
    return entry.key;
  }

  async remove(key: string): Promise<void> {
    this.entries = this.entries.filter((e) => e.key !== key);
    await this.db?.delete(STORE, key);
  }

  /** A kept component, read back and checked. */
  read(key: string): ParsedComponent {
    const e = this.entries.find((x) => x.key === key);
    return e ? parseComponentFile(e.json) : { ok: false, error: 'that component is no longer in the library' };
  }
}
