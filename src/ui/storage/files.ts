/**
 * Opening and saving scene files. Where the browser has the File System
 * Access API, Save writes back to the file that was opened (or last saved),
 * Save As asks; elsewhere Save downloads and Open uses a file input. A .json
 * dropped on the window opens too. A file that does not load leaves the open
 * document as it was and says why. The document is "dirty" from its first
 * edit after opening or saving until the next save; leaving then asks first.
 */
import { meshFormatOf } from '../../import/parse.ts';
import { formatErrors, noticeText, parseDocument, serializeDocument, type SceneDocument } from '../../scene/index.ts';
import type { Store } from '../pipeline/store.ts';
import { downloadText, pickFile } from '../dom.ts';

interface FileHandle {
  readonly name: string;
  getFile(): Promise<File>;
  createWritable(): Promise<{ write(data: string): Promise<void>; close(): Promise<void> }>;
}
interface PickerWindow {
  showOpenFilePicker?(o: unknown): Promise<FileHandle[]>;
  showSaveFilePicker?(o: unknown): Promise<FileHandle>;
}
const picker = window as unknown as PickerWindow;
/** The file name Save suggests for a document name. */
export function fileNameFor(name: string): string {
  const base = name.trim().replace(/[\\/:*?"<>|]+/g, '-').slice(0, 80) || 'scene';
  return `${base}.isoform.json`;
}

const types = [{ description: 'Isoform scene', accept: { 'application/json': ['.json'] } }];

export class SceneFiles {
  private handle: FileHandle | null = null;
  /** The document as last opened or saved. Documents are immutable, so identity says whether it changed
   * (undoing back to it gives the same object), and no edit pays for serialising the scene. */
  private savedDoc: SceneDocument;
  private fileName: string;
  private shownDirty = false;
  /** Called when the dirty state or file name changes. */
  onChange: (() => void) | null = null;

  /** A mesh file dropped on the page (the editor imports it). */
  onMeshFile: ((file: File) => void) | null = null;

  constructor(private readonly store: Store) {
    this.savedDoc = store.fullDoc;
    this.fileName = fileNameFor(store.name);
    store.subscribe((e) => {
      if (e === 'opened') {
        // Whatever was opened is its own saved state; only a file keeps a handle to save back to.
        this.savedDoc = store.fullDoc;
        if (store.source !== 'file') {
          this.handle = null;
          this.fileName = fileNameFor(store.name);
        }
        this.changed();
      } else if (e === 'name' && !this.handle) {
        this.fileName = fileNameFor(store.name);
        this.changed();
      } else if (e === 'document' && this.dirty !== this.shownDirty) {
        this.changed();
      }
    });
    window.addEventListener('beforeunload', (e) => {
      if (this.dirty) e.preventDefault();
    });
    window.addEventListener('dragover', (e) => e.preventDefault());
    window.addEventListener('drop', (e) => {
      const file = e.dataTransfer?.files[0];
      if (!file) return;
      e.preventDefault();
      // A mesh file is imported into the scene; anything else is opened as one.
      if (meshFormatOf(file.name) && this.onMeshFile) this.onMeshFile(file);
      else void this.openFile(file, null);
    });
  }

  /** Unsaved changes since the document was opened or saved. */
  get dirty(): boolean {
    // A new view alone is not an unsaved change (as in other editors), though Save and autosave keep it.
    const doc = this.store.fullDoc;
    return doc !== this.savedDoc && (doc.root !== this.savedDoc.root || doc.render !== this.savedDoc.render);
  }

  private changed(): void {
    this.shownDirty = this.dirty;
    this.onChange?.();
  }

  get name(): string {
    return this.fileName;
  }

  async open(): Promise<void> {
    if (picker.showOpenFilePicker) {
      let handles: FileHandle[];
      try {
        handles = await picker.showOpenFilePicker({ types, multiple: false });
      } catch {
        return; // cancelled
      }
      const h = handles[0];
      if (h) await this.openFile(await h.getFile(), h);
      return;
    }
    pickFile('.json,application/json', (f) => void this.openFile(f, null));
  }

  /** Loads a file's text as the document, or reports why it cannot and keeps the open one. */
  async openFile(file: File, handle: FileHandle | null): Promise<boolean> {
    const r = parseDocument(await file.text());
    if (!r.ok) {
      this.store.say({ kind: 'error', text: `${file.name} was not opened: ${formatErrors(r.errors)}` });
      return false;
    }
    this.handle = handle;
    this.fileName = file.name;
    this.store.load(r.doc, file.name.replace(/(\.isoform)?\.json$/i, ''), 'file', `file:${file.name}`);
    this.store.say({ kind: 'info', text: `Opened ${file.name}${noticeText(r.notices)}` });
    return true;
  }

  async save(): Promise<void> {
    if (this.handle) await this.writeTo(this.handle);
    else await this.saveAs();
  }

  async saveAs(): Promise<void> {
    if (picker.showSaveFilePicker) {
      let h: FileHandle;
      try {
        h = await picker.showSaveFilePicker({ types, suggestedName: this.fileName });
      } catch {
        return; // cancelled
      }
      await this.writeTo(h);
      return;
    }
    this.download(this.store.fullDoc);
  }

  private async writeTo(h: FileHandle): Promise<void> {
    const doc = this.store.fullDoc;
    const json = serializeDocument(doc);
    try {
      const w = await h.createWritable();
      await w.write(json);
      await w.close();
    } catch (e) {
      this.store.say({ kind: 'error', text: `${h.name} could not be written: ${(e as Error).message}. Your work is still autosaved here.` });
      return;
    }
    this.handle = h;
    this.fileName = h.name;
    this.savedDoc = doc;
    this.changed();
    this.store.say({ kind: 'info', text: `Saved ${h.name}` });
  }

  private download(doc: SceneDocument): void {
    downloadText(this.fileName, serializeDocument(doc), 'application/json');
    this.savedDoc = doc;
    this.changed();
    this.store.say({ kind: 'info', text: `Saved ${this.fileName} to your downloads` });
  }
}
