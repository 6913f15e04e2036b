/**
 * What the component commands do in the editor: Make component (its dialog),
 * Open and Close a definition, Unlink an instance, Export and Import
 * `.isoform-component.json` files, keep components in the library, and the
 * Add palette's Components group (the document's components, then the
 * library's), which adds an instance where the person is looking.
 */
import {
  COMPONENT_FILE_SUFFIX, componentFileText, componentsOf, findComponent, findNode, importComponents, parseComponentFile, unlinkInstance,
  type ParsedComponent,
} from '../../scene/index.ts';
import { ComponentDialog } from '../dialogs/componentDialog.ts';
import { downloadText, pickFile } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';
import type { ComponentLibrary } from '../storage/componentLibrary.ts';
import type { CommandHost } from './editorCommands.ts';
import type { PaletteItem } from './palette.ts';

/** What the component commands need of the editor. */
export interface ComponentParts {
  readonly store: Store;
  /** The library, once it is open (null without IndexedDB, or until then). */
  readonly componentLibrary: () => ComponentLibrary | null;
  /** Adds an instance of a component of the document where the person is looking. */
  readonly addInstance: (componentId: string) => Promise<void>;
  readonly editSource: (id: string) => void;
  readonly sayWhy: (why: string) => void;
}

const slug = (name: string) => name.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'component';

export class ComponentCommands {
  private dialog: ComponentDialog | null = null;

  constructor(private readonly parts: ComponentParts) {}

  private get store(): Store {
    return this.parts.store;
  }

  /** The component a command acts on: the open one, else the selected instance's. */
  private componentAtHand(): string | null {
    if (this.store.focus) return this.store.focus;
    const n = this.store.selection ? findNode(this.store.doc.root, this.store.selection) : null;
    return n?.kind === 'instance' ? n.component ?? null : null;
  }

  /** Keeps a component of the open document in the library (quietly: a library that fails only says so). */
  private async keep(componentId: string, say = true): Promise<void> {
    const library = this.parts.componentLibrary();
    const c = findComponent(this.store.fullDoc, componentId);
    const text = c ? componentFileText(this.store.fullDoc, componentId) : null;
    if (!library || !c || !text) return;
    try {
      await library.keep(c.name, text);
      if (say) this.store.say({ kind: 'info', text: `${c.name} is in the component library: the Add palette lists it under Components, in every scene` });
    } catch {
      this.store.say({ kind: 'error', text: `${c.name} could not be kept in the library (the browser refused the storage)` });
    }
  }

  /** Brings parsed components into the document and places an instance of the main one. */
  private async bring(parsed: ParsedComponent): Promise<void> {
    if (!parsed.ok) { this.store.say({ kind: 'error', text: `Import component: ${parsed.error}` }); return; }
    let newId: string | undefined;
    const error = this.store.apply(`Import component ${parsed.component.name}`, (d) => {
      const r = importComponents(d, [parsed.component, ...parsed.uses]);
      if (!r.ok) return r;
      newId = r.ids.get(parsed.component.id);
      return r;
    });
    if (error === null && newId) await this.parts.addInstance(newId);
  }

  host(): Pick<CommandHost, 'makeComponent' | 'openComponent' | 'closeComponent' | 'unlinkInstance' | 'exportComponent' | 'importComponent' | 'keepComponent' | 'editSource'> {
    return {
      makeComponent: () => {
        const id = this.store.selection;
        if (!id) return;
        this.dialog ??= new ComponentDialog(this.store, (cid) => void this.keep(cid, false).then(() => {
          const c = findComponent(this.store.fullDoc, cid);
          this.store.say({ kind: 'info', text: `Made the component ${c?.name ?? ''}: edit it with Open, add more from the Add palette (Components); it is kept in the library` });
        }));
        this.dialog.open(id);
      },
      openComponent: () => {
        const n = this.store.selection ? findNode(this.store.doc.root, this.store.selection) : null;
        if (n?.kind === 'instance' && n.component) this.store.openComponent(n.component);
      },
      closeComponent: () => this.store.openComponent(null),
      unlinkInstance: () => {
        const id = this.store.selection;
        if (id) this.store.apply(`Unlink ${findNode(this.store.doc.root, id)?.name ?? 'instance'}`, (d) => unlinkInstance(d, id));
      },
      exportComponent: () => {
        const cid = this.componentAtHand();
        const c = cid ? findComponent(this.store.fullDoc, cid) : null;
        const text = cid ? componentFileText(this.store.fullDoc, cid) : null;
        if (!c || !text) return;
        const file = `${slug(c.name)}${COMPONENT_FILE_SUFFIX}`;
        downloadText(file, text, 'application/json');
        this.store.say({ kind: 'info', text: `Exported ${file}` });
      },
      importComponent: () => {
        pickFile('.json,application/json', (file) => void file.text().then((text) => this.bring(parseComponentFile(text)).then(() => {
          const added = componentsOf(this.store.fullDoc).at(-1);
          if (added) void this.keep(added.id, false);
        })));
      },
      keepComponent: () => {
        const cid = this.componentAtHand();
        if (cid) void this.keep(cid);
      },
      editSource: () => { if (this.store.selection) this.parts.editSource(this.store.selection); },
    };
  }

  /** The Add palette's Components group: this scene's components, then the library's others. */
  paletteItems(): PaletteItem[] {
    const doc = this.store.doc;
    const here = componentsOf(doc).filter((c) => c.id !== this.store.focus);
    const items: PaletteItem[] = here.map((c) => ({
      id: `component:${c.id}`, label: c.name, group: 'Components', description: `An instance of ${c.name}, a component of this scene`,
      aliases: ['component', 'instance', ...Object.keys(c.parameters)], disabled: null,
    }));
    const names = new Set(here.map((c) => c.name));
    for (const e of this.parts.componentLibrary()?.list ?? []) {
      if (names.has(e.name)) continue;
      items.push({ id: `library:${e.key}`, label: e.name, group: 'Components', description: `From the component library: brings ${e.name} into this scene and adds an instance`, aliases: ['component', 'library'], disabled: null });
    }
    return items;
  }

  /** Runs a Components item of the Add palette; false when the id is not one. */
  choose(id: string): boolean {
    if (id.startsWith('component:')) {
      void this.parts.addInstance(id.slice('component:'.length));
      return true;
    }
    if (id.startsWith('library:')) {
      const library = this.parts.componentLibrary();
      if (library) void this.bring(library.read(id.slice('library:'.length)));
      return true;
    }
    return false;
  }
}
