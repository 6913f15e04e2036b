/**
 * The toolbar: the Add menu (generated from the op registry, by category),
 * undo/redo, delete and the debug view.
 */
import type { ExportTarget } from '../codegen/index.ts';
import { categoryLabels, opsInCategory, type OpCategory, type OpKind } from '../ops/index.ts';
import { DEBUG_VIEWS } from '../renderer/index.ts';
import { h } from './dom.ts';
import type { Store } from './store.ts';

export interface ToolbarActions {
  add(kind: OpKind): void;
  scenes(): void;
  exportShader(target: ExportTarget): void;
  /** Export → Mesh…: the mesh dialog. */
  exportMesh(): void;
  shareLink(): void;
  embed(): void;
  open(): void;
  save(as: boolean): void;
  deleteSelection(): void;
  setDebugView(view: number): void;
}


const exportChoices: readonly { value: ExportTarget; label: string }[] = [
  { value: 'shadertoy', label: 'Shadertoy' },
  { value: 'glsl', label: 'GLSL' },
  { value: 'hlsl', label: 'HLSL' },
  { value: 'unity', label: 'Unity' },
  { value: 'wgsl', label: 'WGSL' },
];

export class Toolbar {
  private readonly undoButton: HTMLButtonElement;
  private readonly redoButton: HTMLButtonElement;
  private readonly deleteButton: HTMLButtonElement;
  private readonly menu: HTMLElement;
  private readonly addButton: HTMLButtonElement;
  private readonly saveButton: HTMLButtonElement;
  private readonly brand: HTMLElement;
  /** The debug-view picker; the app places it over the viewport. */
  readonly viewControl: HTMLElement;
  readonly viewSelect: HTMLSelectElement;

  constructor(root: HTMLElement, private readonly store: Store, actions: ToolbarActions) {
    this.brand = h('span', { class: 'brand' }, 'Isoform');
    this.addButton = h('button', { class: 'button primary', 'aria-haspopup': 'menu', 'aria-expanded': 'false' }, 'Add ▾');
    this.menu = h('div', { class: 'menu', role: 'menu', hidden: true });
    for (const category of ['primitive', 'primitive2d', 'combiner'] as OpCategory[]) {
      const column = h('div', { class: 'menu-column', role: 'group', 'aria-label': categoryLabels[category] },
        h('div', { class: 'menu-heading', role: 'presentation' }, categoryLabels[category]));
      this.menu.append(column);
      for (const op of opsInCategory(category)) {
        const item = h('button', { class: 'menu-item', role: 'menuitem', title: op.description }, op.label);
        item.addEventListener('click', () => {
          this.closeMenu();
          actions.add(op.kind as OpKind);
        });
        column.append(item);
      }
    }
    this.addButton.addEventListener('click', (e) => {
      e.stopPropagation();
      if (this.menu.hidden) this.openMenu();
      else this.closeMenu();
    });
    document.addEventListener('click', (e) => {
      if (!this.menu.contains(e.target as Node)) this.closeMenu();
    });
    document.addEventListener('keydown', (e) => {
      if (e.key === 'Escape') this.closeMenu();
    });

    this.undoButton = h('button', { class: 'button', title: 'Undo (Ctrl+Z)' }, 'Undo');
    this.redoButton = h('button', { class: 'button', title: 'Redo (Ctrl+Shift+Z)' }, 'Redo');
    this.deleteButton = h('button', { class: 'button', title: 'Delete the selected node (Del)' }, 'Delete');
    this.undoButton.addEventListener('click', () => store.undo());
    this.redoButton.addEventListener('click', () => store.redo());
    this.deleteButton.addEventListener('click', () => actions.deleteSelection());

    const exportTo = h('select', {
      'aria-label': 'Export shader', class: 'select',
      title: 'Download the scene as shader code: a Shadertoy image shader, a GLSL or HLSL module, a Unity Shader Graph Custom Function, WGSL',
    },
      h('option', { value: '' }, 'Export…'),
      ...exportChoices.map((c) => h('option', { value: c.value }, c.label)),
      h('option', { value: 'mesh' }, 'Mesh…'));
    exportTo.addEventListener('change', () => {
      if (exportTo.value === 'mesh') actions.exportMesh();
      else if (exportTo.value) actions.exportShader(exportTo.value as ExportTarget);
      exportTo.value = '';
    });

    const scenesButton = h('button', { class: 'button', title: 'Your scenes, a new scene and the examples' }, 'Scenes');
    scenesButton.addEventListener('click', () => actions.scenes());
    const openButton = h('button', { class: 'button', title: 'Open a scene file (Ctrl+O); you can also drop one on the window' }, 'Open');
    openButton.addEventListener('click', () => actions.open());
    this.saveButton = h('button', { class: 'button', title: 'Save to the file (Ctrl+S); Shift-click or Ctrl+Shift+S: save as' }, 'Save');
    this.saveButton.addEventListener('click', (e) => actions.save(e.shiftKey));
    const shareButton = h('button', { class: 'button', title: 'Copy a link that opens this scene (no server involved)' }, 'Share link');
    shareButton.addEventListener('click', () => actions.shareLink());
    const embedButton = h('button', { class: 'button', title: 'HTML that plays this scene on any page (<isoform-viewer>)' }, 'Embed');
    embedButton.addEventListener('click', () => actions.embed());

    const view = h('select', { 'aria-label': 'Debug view', class: 'select' },
      ...DEBUG_VIEWS.map((v) => h('option', { value: v.value }, v.label)));
    this.viewSelect = view;
    view.addEventListener('change', () => actions.setDebugView(Number(view.value)));

    root.replaceChildren(
      this.brand,
      h('div', { class: 'menu-anchor' }, this.addButton, this.menu),
      this.deleteButton, this.undoButton, this.redoButton,
      h('span', { class: 'spacer' }),
      scenesButton, openButton, this.saveButton, shareButton, embedButton,
      exportTo,
    );
    this.viewControl = h('label', { class: 'inline-label viewport-view' }, 'View ', view);
    store.subscribe(() => this.sync());
    this.sync();
  }

  private openMenu(): void {
    this.menu.hidden = false;
    this.addButton.setAttribute('aria-expanded', 'true');
    (this.menu.querySelector('.menu-item') as HTMLElement | null)?.focus();
  }

  private closeMenu(): void {
    this.menu.hidden = true;
    this.addButton.setAttribute('aria-expanded', 'false');
  }

  /** Shows the document's name, with a dot while there are changes not saved to a file. */
  showFile(name: string, fileName: string, dirty: boolean): void {
    this.brand.textContent = 'Isoform';
    const title = `${dirty ? 'Changes not saved to a file' : 'Saved'} (${fileName}); autosaved in this browser`;
    this.brand.append(h('span', { class: `file-name${dirty ? ' dirty' : ''}`, title }, ` ${name}${dirty ? ' •' : ''}`));
    this.saveButton.classList.toggle('primary', dirty);
    document.title = `${dirty ? '• ' : ''}${name} — Isoform`;
  }

  private sync(): void {
    this.undoButton.disabled = !this.store.canUndo;
    this.redoButton.disabled = !this.store.canRedo;
    this.deleteButton.disabled = this.store.selection === null || this.store.selection === this.store.doc.root.id;
  }
}
