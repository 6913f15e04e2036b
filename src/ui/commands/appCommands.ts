/**
 * The editor's side of the command table: what each command calls on the
 * editor (CommandHost), and the keyboard and clipboard events, which all go
 * through the table's dispatcher (only text fields keep their own keys).
 */
import type { ExportTarget } from '../../codegen/index.ts';
import type { OpKind } from '../../ops/index.ts';
import { copyNodes, defaultCamera } from '../../scene/index.ts';
import type { CommandRegistry } from './commands.ts';
import type { ComponentCommands } from './componentCommands.ts';
import type { CommandHost } from './editorCommands.ts';
import type { NodeActions } from './nodeActions.ts';
import type { AddPalette, CommandPalette } from './palettes.ts';
import type { ShortcutsOverlay } from './shortcuts.ts';
import { EmbedDialog } from '../dialogs/embed.ts';
import { InviteDialog } from '../dialogs/invite.ts';
import { MeshDialog } from '../dialogs/meshDialog.ts';
import type { CodePanel } from '../panels/codePanel.ts';
import type { HistoryPanel } from '../panels/historyPanel.ts';
import type { Outliner } from '../panels/outliner.ts';
import type { RenderPanel } from '../panels/renderPanel.ts';
import type { Store } from '../pipeline/store.ts';
import type { SceneFiles } from '../storage/files.ts';
import type { Gizmo } from '../viewport/gizmo.ts';
import type { ViewportModes } from '../viewport/modes.ts';
import type { ViewControls } from '../viewport/viewControls.ts';
import type { ViewportCamera } from '../viewport/viewport.ts';

/**
 * The parts of the editor its commands act on (App provides them; this
 * module does not import App, so the two are not a circle).
 */
export interface EditorParts {
  readonly store: Store;
  readonly gizmo: Gizmo | null;
  readonly files: SceneFiles;
  readonly camera: ViewportCamera;
  readonly view: ViewControls;
  readonly nodes: NodeActions;
  readonly modes: ViewportModes;
  readonly history: HistoryPanel;
  readonly addPalette: AddPalette;
  readonly commandPalette: CommandPalette;
  readonly shortcutsOverlay: ShortcutsOverlay;
  readonly outliner: Outliner;
  readonly code: CodePanel;
  readonly renderPanel: RenderPanel;
  readonly commands: CommandRegistry;
  embedDialog: EmbedDialog | null;
  inviteDialog: InviteDialog | null;
  /** Joins a room from its link (main.ts sets it). */
  readonly onJoinRoom: ((link: string) => void) | null;
  meshDialog: MeshDialog | null;
  readonly showScenes: (() => void) | null;
  readonly sayWhy: (why: string) => void;
  shareLink(): Promise<void> | void;
  exportShader(target: ExportTarget): void;
  addNode(kind: OpKind): Promise<void>;
  /** Opens the import dialog on a mesh file (none: a file chooser first). */
  importMesh(file?: File): void;
  frameSelection(): void;
  toggleProjection(): void;
  readonly components: ComponentCommands;
}

/** What the command table acts on; built before the panels exist, so everything is read when a command runs. */
export function commandHostFor(app: EditorParts): CommandHost {
  const store = app.store;
  const gizmo = () => app.gizmo;
  return {
    store,
    get hasGizmo() { const g = gizmo(); return g !== null && !g.unavailable; },
    showScenes: () => app.showScenes?.(),
    openFile: () => void app.files.open(),
    save: (as) => void (as ? app.files.saveAs() : app.files.save()),
    shareLink: () => void app.shareLink(),
    embed: () => (app.embedDialog ??= new EmbedDialog(store)).open(),
    invite: () => {
      const dialog = app.inviteDialog ??= new InviteDialog(store);
      dialog.onJoin = (link) => app.onJoinRoom?.(link);
      dialog.open();
    },
    exportShader: (target) => app.exportShader(target),
    exportMesh: () => {
      app.meshDialog ??= new MeshDialog({
        get doc() { return store.fullDoc; },
        get name() { return store.name; },
        showPreview: (meshes) => app.view.setMeshPreview(meshes),
      });
      app.meshDialog.open();
    },
    deleteSelection: () => app.nodes.deleteSelection(),
    duplicateAndMove: () => app.modes.duplicateAndMove(),
    copy: () => void copySelection(app),
    paste: () => void navigator.clipboard.readText().then((t) => app.nodes.pasteNodes(t), () => app.sayWhy('Paste: this page may not read the clipboard here; press Ctrl+V instead')),
    toggleHistory: () => app.history.toggle(),
    openAdd: (inside) => app.addPalette.open(inside),
    add: (kind) => void app.addNode(kind),
    importMesh: () => app.importMesh(),
    addModifier: (kind) => app.nodes.addModifierToSelection(kind),
    rename: () => { if (store.selection) app.outliner.startRename(store.selection); },
    group: (kind) => app.nodes.groupSelection(kind),
    startBoolean: (kind) => app.modes.startBoolean(kind),
    toggleHidden: () => app.nodes.toggleHidden(),
    showAll: () => app.nodes.showAll(),
    toggleSolo: () => app.nodes.toggleSolo(),
    selectAll: () => app.nodes.selectAll(),
    // Esc: a move or pick in progress first, then an open History panel, then the selection.
    escape: () => {
      if (app.modes.cancel() || app.gizmo?.cancelDrag()) return;
      if (app.history.open) { app.history.toggle(false); return; }
      store.select(null);
    },
    frameSelection: () => app.frameSelection(),
    toggleProjection: () => app.toggleProjection(),
    toggleGrid: () => app.view.setGrid(!app.view.grid),
    resetView: () => app.camera.setState({ ...defaultCamera, projection: app.camera.projection }),
    toggleCode: () => app.code.toggle(),
    toggleRenderPanel: () => app.renderPanel.toggle(),
    setDebugView: (v) => app.view.setDebugView(v),
    gizmoMode: (m) => app.gizmo?.setMode(m),
    gizmoSpace: () => app.gizmo?.toggleSpace(),
    showShortcuts: () => app.shortcutsOverlay.toggle(),
    showCommands: () => app.commandPalette.open(),
    ...app.components.host(),
  };
}


/** Copies the selection to the system clipboard (the palette's Copy; Ctrl+C goes through the copy event). */
async function copySelection(app: EditorParts): Promise<void> {
  const text = copyNodes(app.store.doc, app.store.selected);
  if (!text) return;
  try {
    await navigator.clipboard.writeText(text);
    sayCopied(app);
  } catch {
    app.sayWhy('Copy: this page may not write the clipboard here; press Ctrl+C instead');
  }
}

/** Keys and the clipboard: every key goes through the command table. */
export function installKeyboard(app: EditorParts): void {
  const typing = (t: EventTarget | null) => t instanceof HTMLElement && t.closest('input, select, textarea') !== null;
  // The system clipboard carries subtrees as JSON, so they paste into other tabs and documents too.
  document.addEventListener('copy', (e) => {
    if (typing(e.target) || document.getSelection()?.toString()) return;
    const text = copyNodes(app.store.doc, app.store.selected);
    if (!text || !e.clipboardData) return;
    e.clipboardData.setData('text/plain', text);
    e.preventDefault();
    sayCopied(app);
  });
  document.addEventListener('paste', (e) => {
    if (typing(e.target)) return;
    const text = e.clipboardData?.getData('text/plain') ?? '';
    e.preventDefault();
    app.nodes.pasteNodes(text);
  });
  // Every other key goes through the command table; in a field or a dialog only the `anywhere` ones act.
  window.addEventListener('keydown', (e) => {
    const target = e.target as HTMLElement;
    const inDialog = document.querySelector('dialog[open]') !== null || target.closest('.menu:not([hidden])') !== null;
    app.commands.handleKey(e, typing(target) || inDialog, app.sayWhy);
  });
}

function sayCopied(app: EditorParts): void {
  const n = app.store.selected.length;
  app.store.say({ kind: 'info', text: `Copied ${n === 1 ? 'the node' : `${n} nodes`}` });
}
