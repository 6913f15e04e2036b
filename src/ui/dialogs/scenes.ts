/**
 * The Scenes dialog: a new scene, the person's own scenes from the document
 * library (thumbnail, name, when last changed; open, rename, delete) and the
 * gallery of examples shipped in public/examples (thumbnail, title,
 * description). Opening an example makes a new scene of it, so the example
 * itself is never changed.
 */
import { h, renameInPlace } from '../dom.ts';
import type { DocumentLibrary, LibraryEntry } from '../storage/library.ts';

export interface ExampleInfo {
  readonly id: string;
  readonly title: string;
  readonly description: string;
  readonly file: string;
  readonly thumbnail: string;
}

export interface ScenesActions {
  newScene(): void;
  emptyScene(): void;
  openEntry(key: string): Promise<void>;
  openExample(example: ExampleInfo): Promise<void>;
  /** The entry of the open document was renamed. */
  renamedOpen(name: string): void;
}

const examplesBase = `${import.meta.env.BASE_URL}examples/`;

/** The gallery's list of examples (precached by the service worker, so it works offline). */
export async function fetchExamples(): Promise<ExampleInfo[]> {
  const r = await fetch(`${examplesBase}index.json`);
  if (!r.ok) throw new Error(`examples/index.json: HTTP ${r.status}`);
  return ((await r.json()) as { examples: ExampleInfo[] }).examples;
}

export async function fetchExample(e: ExampleInfo): Promise<string> {
  const r = await fetch(`${examplesBase}${e.file}`);
  if (!r.ok) throw new Error(`${e.file}: HTTP ${r.status}`);
  return r.text();
}

function when(savedAt: number): string {
  const s = (Date.now() - savedAt) / 1000;
  if (s < 60) return 'just now';
  if (s < 3600) return `${Math.floor(s / 60)} min ago`;
  if (s < 86400) return `${Math.floor(s / 3600)} h ago`;
  return new Date(savedAt).toLocaleDateString();
}

export class ScenesDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly mine: HTMLElement;
  private readonly examples: HTMLElement;
  private exampleList: ExampleInfo[] | null = null;

  constructor(private readonly library: DocumentLibrary | null, private readonly actions: ScenesActions) {
    this.mine = h('div', { class: 'scene-grid', role: 'list', 'aria-label': 'Your scenes' });
    this.examples = h('div', { class: 'scene-grid', role: 'list', 'aria-label': 'Examples' });
    const close = h('button', { class: 'button', title: 'Close (Esc)' }, 'Close');
    close.addEventListener('click', () => this.close());
    this.dialog = h('dialog', { class: 'scenes-dialog', 'aria-label': 'Scenes' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Scenes'), close),
      h('h3', {}, 'Your scenes'),
      library ? this.mine : h('p', { class: 'muted' }, 'This browser keeps no storage here, so scenes are not kept.'),
      h('h3', {}, 'Examples'),
      this.examples,
    ) as HTMLDialogElement;
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.close(); });
    document.body.append(this.dialog);
    if (library) library.onChange = () => { if (this.dialog.open) void this.renderMine(); };
  }

  get isOpen(): boolean {
    return this.dialog.open;
  }

  async open(): Promise<void> {
    if (!this.dialog.open) this.dialog.showModal();
    await Promise.all([this.renderMine(), this.renderExamples()]);
  }

  close(): void {
    this.dialog.close();
  }

  private card(label: string, image: string | null, meta: string, onOpen: () => void, extra: HTMLElement[] = []): HTMLElement {
    const open = h('button', { class: 'scene-open', 'aria-label': `Open ${label}`, title: meta },
      image ? h('img', { src: image, alt: '', width: 160, height: 100 }) : h('div', { class: 'scene-thumb-empty' }),
      h('span', { class: 'scene-name' }, label),
      h('span', { class: 'scene-meta' }, meta));
    open.addEventListener('click', onOpen);
    return h('div', { class: 'scene-card', role: 'listitem', 'aria-label': label }, open, ...(extra.length ? [h('div', { class: 'scene-actions' }, ...extra)] : []));
  }

  private async renderMine(): Promise<void> {
    if (!this.library) return;
    const entries = await this.library.list();
    const newCard = this.card('New scene', null, 'the starter scene', () => { this.close(); this.actions.newScene(); });
    newCard.classList.add('scene-new');
    const emptyCard = this.card('Empty scene', null, 'nothing but the root: build from scratch', () => { this.close(); this.actions.emptyScene(); });
    emptyCard.classList.add('scene-new');
    this.mine.replaceChildren(newCard, emptyCard, ...entries.map((e) => this.entryCard(e)));
  }

  private entryCard(e: LibraryEntry): HTMLElement {
    const isOpen = e.key === this.library!.openKey;
    const rename = h('button', { class: 'link-button', 'aria-label': `Rename ${e.name}` }, 'Rename');
    const remove = h('button', { class: 'link-button danger', 'aria-label': `Delete ${e.name}` }, 'Delete');
    const from = e.origin?.startsWith('file:') ? ` · ${e.origin.slice(5)}` : e.origin?.startsWith('link:') ? ' · from a link' : '';
    const card = this.card(e.name, e.thumbnail, `${isOpen ? 'open · ' : ''}${when(e.savedAt)}${from}`, () => {
      this.close();
      void this.actions.openEntry(e.key);
    }, [rename, remove]);
    if (isOpen) card.classList.add('scene-current');
    rename.addEventListener('click', () => {
      renameInPlace(card.querySelector('.scene-name')!, {
        value: e.name, label: `New name for ${e.name}`, className: 'scene-rename',
        commit: (name) => {
          if (isOpen) this.actions.renamedOpen(name);
          void this.library!.rename(e.key, name);
          return true;
        },
      });
    });
    remove.addEventListener('click', () => {
      if (!window.confirm(`Delete "${e.name}" from this browser? This cannot be undone.`)) return;
      void this.library!.remove(e.key);
    });
    return card;
  }

  private async renderExamples(): Promise<void> {
    if (this.exampleList) return;
    try {
      this.exampleList = await fetchExamples();
    } catch (err) {
      this.examples.replaceChildren(h('p', { class: 'muted' }, `The examples could not be loaded (${(err as Error).message}).`));
      return;
    }
    this.examples.replaceChildren(...this.exampleList.map((ex) => {
      const card = this.card(ex.title, `${examplesBase}${ex.thumbnail}`, ex.description, () => {
        this.close();
        void this.actions.openExample(ex);
      });
      card.title = ex.description;
      return card;
    }));
  }
}
