/**
 * The editor's command table: every action a person can take, once. The
 * toolbar, the node menu, the add palette, the command palette, the `?`
 * overlay and the keyboard are drawn from it (commands.ts has the machinery).
 */
import type { ExportTarget } from '../../codegen/index.ts';
import { categoryLabels, getModifier, getOp, modifierKinds, opKinds, opsInCategory, type OpKind } from '../../ops/index.ts';
import { DEBUG_VIEWS } from '../../renderer/index.ts';
import { findNode } from '../../scene/index.ts';
import type { Command } from './commands.ts';
import type { BooleanKind } from './nodeActions.ts';
import type { Store } from '../pipeline/store.ts';

/** What the commands act on: the editor (App) provides it. */
export interface CommandHost {
  readonly store: Store;
  readonly hasGizmo: boolean;
  showScenes(): void;
  openFile(): void;
  save(as: boolean): void;
  shareLink(): void;
  embed(): void;
  /** Share → Invite: a room on a sync server, with edit and view links. */
  invite(): void;
  exportShader(target: ExportTarget): void;
  exportMesh(): void;
  deleteSelection(): void;
  duplicateAndMove(): void;
  copy(): void;
  paste(): void;
  toggleHistory(): void;
  openAdd(inside?: boolean): void;
  add(kind: OpKind): void;
  /** Import mesh…: a file chooser, then the import dialog. */
  importMesh(): void;
  addModifier(kind: string): void;
  rename(): void;
  group(kind: OpKind): void;
  startBoolean(kind: BooleanKind): void;
  toggleHidden(): void;
  showAll(): void;
  toggleSolo(): void;
  selectAll(): void;
  escape(): void;
  frameSelection(): void;
  toggleProjection(): void;
  toggleGrid(): void;
  resetView(): void;
  toggleCode(): void;
  toggleRenderPanel(): void;
  setDebugView(view: number): void;
  gizmoMode(mode: 'translate' | 'rotate' | 'scale'): void;
  gizmoSpace(): void;
  showShortcuts(): void;
  showCommands(): void;
  makeComponent(): void;
  openComponent(): void;
  closeComponent(): void;
  unlinkInstance(): void;
  exportComponent(): void;
  importComponent(): void;
  keepComponent(): void;
  editSource(): void;
}

/** Words that find an op in the palettes besides its label ("ball" finds Sphere). */
export const OP_ALIASES: Readonly<Record<string, readonly string[]>> = {
  sphere: ['ball', 'orb', 'globe'],
  box: ['cube', 'block', 'brick'],
  roundBox: ['rounded cube', 'rounded box', 'bevel'],
  boxFrame: ['wireframe', 'cage'],
  cylinder: ['rod', 'pipe', 'tube', 'pillar'],
  cappedCylinder: ['rod', 'disc', 'puck', 'tube'],
  torus: ['donut', 'doughnut', 'ring'],
  capsule: ['pill', 'sausage'],
  plane: ['ground', 'floor', 'half space'],
  cone: ['spike'],
  ellipsoid: ['egg', 'oval'],
  deathStar: ['moon', 'dent'],
  union: ['group', 'combine', 'merge', 'or'],
  subtraction: ['difference', 'cut', 'hole', 'minus', 'carve'],
  intersection: ['common', 'overlap', 'and', 'clip'],
  smoothUnion: ['blend', 'melt', 'metaball', 'fillet'],
  smoothSubtraction: ['carve', 'groove', 'dent'],
  smoothIntersection: ['soft clip'],
  circle: ['disc', 'disk'],
  rectangle: ['square'],
};

export const MODIFIER_ALIASES: Readonly<Record<string, readonly string[]>> = {
  round: ['bevel', 'fillet', 'inflate'],
  onion: ['shell', 'hollow'],
  twist: ['spiral', 'screw'],
  bend: ['curve', 'arc'],
  mirror: ['symmetry', 'flip'],
  repeat: ['array', 'tile', 'grid', 'copies'],
  extrude: ['thicken', 'depth'],
  revolve: ['lathe', 'spin'],
  elongate: ['stretch'],
};

const DEFAULT_NAME: Record<BooleanKind, string> = {
  subtraction: 'Subtract from…', intersection: 'Intersect with…', smoothSubtraction: 'Smooth subtract from…', smoothIntersection: 'Smooth intersect with…',
};

/** The id of the command that adds an op or a modifier. */
export const addCommandId = (kind: string) => `add.${kind}`;
export const modifierCommandId = (kind: string) => `modifier.${kind}`;

export function editorCommands(host: CommandHost): Command[] {
  const store = host.store;
  const nodeSelected = () => (store.selected.some((id) => id !== store.doc.root.id) ? null : 'select a node first');
  const anySelected = () => (store.selection ? null : 'select a node first');
  const gizmo = () => (host.hasGizmo ? null : 'the gizmo needs WebGL, which this browser lacks');
  const one = (c: Command): Command => c;

  const file: Command[] = [
    one({ id: 'file.scenes', label: 'Scenes…', category: 'File', description: 'Your scenes, a new scene and the examples', run: () => host.showScenes() }),
    one({ id: 'file.open', label: 'Open file…', category: 'File', keys: ['Ctrl+O'], scope: 'anywhere', description: 'Open a scene file; you can also drop one on the window', run: () => host.openFile() }),
    one({ id: 'file.save', label: 'Save', category: 'File', keys: ['Ctrl+S'], scope: 'anywhere', description: 'Save to the file (the first time: choose where)', run: () => host.save(false) }),
    one({ id: 'file.saveAs', label: 'Save as…', category: 'File', keys: ['Ctrl+Shift+S'], scope: 'anywhere', description: 'Save to a new file', run: () => host.save(true) }),
    one({ id: 'file.share', label: 'Share link', category: 'File', description: 'Copy a link that opens this scene and its view (no server involved)', aliases: ['url', 'copy link'], run: () => host.shareLink() }),
    one({ id: 'file.invite', label: 'Invite…', category: 'File', description: 'Edit this scene live with others: a room on a sync server, with a link that can edit and one that can view', aliases: ['share', 'collaborate', 'room', 'together', 'multiplayer'], run: () => host.invite() }),
    one({ id: 'file.embed', label: 'Embed…', category: 'File', description: 'HTML that plays this scene on any page (<isoform-viewer>)', aliases: ['html', 'viewer', 'iframe'], run: () => host.embed() }),
  ];

  const exports: Command[] = ([
    ['shadertoy', 'Shadertoy', 'a Shadertoy image shader, ready to paste'],
    ['glsl', 'GLSL', 'a GLSL module'],
    ['hlsl', 'HLSL', 'an HLSL module'],
    ['unity', 'Unity', 'a Unity Shader Graph Custom Function'],
    ['wgsl', 'WGSL', 'a WGSL module'],
  ] as const).map(([target, label, what]) => ({
    id: `export.${target}`, label: `Export ${label}`, category: 'Export' as const, description: `Download the scene as ${what}`, aliases: ['shader', 'code', 'download'],
    run: () => host.exportShader(target),
  }));
  exports.push({ id: 'export.mesh', label: 'Export mesh…', category: 'Export', description: 'A watertight mesh: STL, OBJ, PLY, GLB or 3MF', aliases: ['stl', 'obj', 'glb', 'ply', '3mf', '3d print', 'triangles', 'simplify'], run: () => host.exportMesh() });

  const edit: Command[] = [
    {
      id: 'edit.undo', label: 'Undo', category: 'Edit', keys: ['Ctrl+Z'], description: 'Undo the last step',
      title: () => (store.undoLabel ? `Undo: ${store.undoLabel}` : 'Undo'),
      unavailable: () => (store.canUndo ? null : 'nothing to undo'), run: () => store.undo(),
    },
    {
      id: 'edit.redo', label: 'Redo', category: 'Edit', keys: ['Ctrl+Shift+Z', 'Ctrl+Y'], description: 'Redo the step last undone',
      title: () => (store.redoLabel ? `Redo: ${store.redoLabel}` : 'Redo'),
      unavailable: () => (store.canRedo ? null : 'nothing to redo'), run: () => store.redo(),
    },
    { id: 'edit.history', label: 'History', category: 'Edit', description: 'Every step, to jump back or forward to any', aliases: ['undo list', 'steps'], run: () => host.toggleHistory() },
    { id: 'edit.delete', label: 'Delete', category: 'Edit', keys: ['Delete', 'Backspace'], description: 'Delete the selection', aliases: ['remove'], unavailable: nodeSelected, run: () => host.deleteSelection() },
    {
      id: 'edit.duplicate', label: 'Duplicate', category: 'Edit', keys: ['Shift+D'], aliases: ['copy', 'clone'],
      description: 'Duplicate the selection; the copy follows the pointer until a click (Esc: leave it where it was)', unavailable: nodeSelected, run: () => host.duplicateAndMove(),
    },
    { id: 'edit.copy', label: 'Copy', category: 'Edit', keys: ['Ctrl+C'], scope: 'native', description: 'Copy the selection as JSON (pastes into other tabs too)', unavailable: anySelected, run: () => host.copy() },
    { id: 'edit.paste', label: 'Paste', category: 'Edit', keys: ['Ctrl+V'], scope: 'native', description: 'Paste copied nodes beside the selection', run: () => host.paste() },
  ];

  const select: Command[] = [
    { id: 'select.all', label: 'Select all', category: 'Select', keys: ['Ctrl+A'], description: 'Select every top-level node', run: () => host.selectAll() },
    { id: 'select.none', label: 'Cancel / select nothing', category: 'Select', keys: ['Escape'], description: 'Cancel a move or a pick in progress, close the History panel, else clear the selection', aliases: ['deselect', 'escape'], run: () => host.escape() },
  ];

  const add: Command[] = [
    { id: 'add.palette', label: 'Add…', category: 'Add', keys: ['Shift+A'], description: 'Add a primitive, combiner or modifier: type to find it', aliases: ['new', 'insert', 'create'], run: () => host.openAdd() },
    // An instance is added from the palette's Components group, one entry per component.
    ...opKinds.filter((kind) => kind !== 'instance').map((kind) => {
      const op = getOp(kind);
      // An imported mesh comes from a file: its add command chooses one.
      if (op.category === 'primitive' && op.fromFile) {
        return {
          id: addCommandId(kind), label: 'Import mesh…', category: 'Add' as const,
          description: 'A mesh file (STL, OBJ, PLY, glTF) as a shape to blend, carve and round; or drop the file on the viewport',
          aliases: [categoryLabels[op.category], 'mesh', 'stl', 'obj', 'ply', 'gltf', 'glb', 'scan', 'load'], run: () => host.importMesh(),
        };
      }
      return {
        id: addCommandId(kind), label: `Add ${op.label}`, category: 'Add' as const, description: op.description,
        aliases: [categoryLabels[op.category], ...(OP_ALIASES[kind] ?? [])], run: () => host.add(kind),
      };
    }),
    ...modifierKinds.map((kind) => {
      const m = getModifier(kind);
      return {
        id: modifierCommandId(kind), label: `Add modifier: ${m.label}`, category: 'Modifier' as const, description: m.description,
        aliases: MODIFIER_ALIASES[kind] ?? [], unavailable: anySelected, run: () => host.addModifier(kind),
      };
    }),
  ];

  const node: Command[] = [
    { id: 'node.rename', label: 'Rename', category: 'Node', keys: ['F2'], description: 'Rename the selected node in the tree', unavailable: anySelected, run: () => host.rename() },
    { id: 'node.group', label: 'Group in a union', category: 'Node', keys: ['Ctrl+G'], description: 'Put the selected siblings into a new union', unavailable: nodeSelected, run: () => host.group('union') },
    {
      id: 'node.addInside', label: 'Add inside…', category: 'Node', description: 'Add a node into the selected combiner',
      unavailable: () => {
        const n = store.selection ? findNode(store.doc.root, store.selection) : null;
        return n && getOp(n.kind).category === 'combiner' ? null : 'select a combiner first';
      },
      run: () => host.openAdd(true),
    },
    ...(Object.keys(DEFAULT_NAME) as BooleanKind[]).map((kind) => ({
      id: `node.${kind}`, label: DEFAULT_NAME[kind], category: 'Node' as const,
      description: kind.endsWith('ubtraction')
        ? `Then click the node to cut the selection out of: a new ${getOp(kind).label} of the two`
        : `Then click the node to keep only the overlap with: a new ${getOp(kind).label} of the two`,
      aliases: kind.endsWith('ubtraction') ? ['cut', 'hole', 'boolean', 'difference'] : ['overlap', 'boolean', 'common'],
      unavailable: nodeSelected, run: () => host.startBoolean(kind),
    })),
    ...opsInCategory('combiner').map((op) => ({
      id: `node.wrap.${op.kind}`, label: `Wrap in ${op.label}`, category: 'Node' as const, description: `Put the selection into a new ${op.label}`,
      unavailable: nodeSelected, run: () => host.group(op.kind as OpKind),
    })),
    { id: 'node.hide', label: 'Hide or show', category: 'Node', keys: ['H'], description: 'Hide the selection, or show it when it is all hidden', unavailable: nodeSelected, run: () => host.toggleHidden() },
    { id: 'node.showAll', label: 'Show all hidden', category: 'Node', keys: ['Alt+H'], description: 'Show every hidden node', run: () => host.showAll() },
    { id: 'node.solo', label: 'Solo', category: 'Node', keys: ['Shift+H'], description: 'Show only the selection (again: show everything)', aliases: ['isolate'], run: () => host.toggleSolo() },
  ];

  const selectedNode = () => (store.selection ? findNode(store.doc.root, store.selection) : null);
  const instanceSelected = () => (selectedNode()?.kind === 'instance' ? null : 'select an instance first');
  const componentAtHand = () => (selectedNode()?.kind === 'instance' || store.focus !== null ? null : 'select an instance, or open a component');
  const component: Command[] = [
    {
      id: 'component.make', label: 'Make component…', category: 'Component', description: 'The selection becomes a component: an instance takes its place, and its numbers can become parameters',
      aliases: ['prefab', 'reuse', 'symbol', 'block'],
      unavailable: () => (store.selection && store.selection !== store.doc.root.id ? null : 'select the node to make a component of'),
      run: () => host.makeComponent(),
    },
    { id: 'component.open', label: 'Open component', category: 'Component', description: 'Edit the selected instance\'s component; every instance follows', aliases: ['edit definition'], unavailable: instanceSelected, run: () => host.openComponent() },
    {
      id: 'component.close', label: 'Close component', category: 'Component', description: 'Back to the scene from a component\'s definition',
      unavailable: () => (store.focus ? null : 'no component is open'), run: () => host.closeComponent(),
    },
    { id: 'component.unlink', label: 'Unlink instance', category: 'Component', description: 'Replace the selected instance with a plain copy of its component', aliases: ['break link', 'explode'], unavailable: instanceSelected, run: () => host.unlinkInstance() },
    {
      id: 'component.export', label: 'Export component…', category: 'Component', description: 'Download the component as an .isoform-component.json file',
      unavailable: componentAtHand, run: () => host.exportComponent(),
    },
    { id: 'component.import', label: 'Import component…', category: 'Component', description: 'Bring a component from an .isoform-component.json file into this scene and the library', run: () => host.importComponent() },
    {
      id: 'component.keep', label: 'Keep component in the library', category: 'Component', description: 'Keep the component across scenes: the Add palette lists it under Components',
      aliases: ['save component', 'library'], unavailable: componentAtHand, run: () => host.keepComponent(),
    },
    {
      id: 'node.editSource', label: 'Edit source', category: 'Node', description: 'Edit the selected code node\'s source in the Code panel',
      unavailable: () => (selectedNode()?.kind === 'code' ? null : 'select a code node first'), run: () => host.editSource(),
    },
  ];

  const view: Command[] = [
    { id: 'view.frame', label: 'Frame selection', category: 'View', keys: ['F'], description: 'Point the camera at the selection (nothing selected: the scene)', aliases: ['focus', 'zoom to'], run: () => host.frameSelection() },
    { id: 'view.reset', label: 'Reset view', category: 'View', keys: ['Home'], description: 'The camera back to the starting view', aliases: ['home', 'camera'], run: () => host.resetView() },
    { id: 'view.projection', label: 'Perspective / orthographic', category: 'View', keys: ['O'], description: 'Switch the camera projection', aliases: ['ortho', 'camera'], run: () => host.toggleProjection() },
    { id: 'view.grid', label: 'World grid', category: 'View', keys: ['G'], description: 'A grid over the picture, on the surfaces', run: () => host.toggleGrid() },
    { id: 'view.code', label: 'Code panel', category: 'View', description: 'The scene as WGSL, live', aliases: ['shader', 'wgsl'], run: () => host.toggleCode() },
    { id: 'view.render', label: 'Render settings', category: 'View', description: 'Light, shadows, occlusion, environment', aliases: ['light', 'sun', 'shadows'], run: () => host.toggleRenderPanel() },
    ...DEBUG_VIEWS.map((v) => ({
      id: `view.debug.${v.value}`, label: `View: ${v.label}`, category: 'View' as const, description: `Show the ${v.label.toLowerCase()} view`, aliases: ['debug'],
      run: () => host.setDebugView(v.value),
    })),
  ];

  const gizmoCommands: Command[] = [
    { id: 'gizmo.move', label: 'Gizmo: move', category: 'Gizmo', keys: ['W'], aliases: ['translate'], unavailable: gizmo, run: () => host.gizmoMode('translate') },
    { id: 'gizmo.rotate', label: 'Gizmo: rotate', category: 'Gizmo', keys: ['E'], aliases: ['turn'], unavailable: gizmo, run: () => host.gizmoMode('rotate') },
    { id: 'gizmo.scale', label: 'Gizmo: scale', category: 'Gizmo', keys: ['R'], aliases: ['size'], unavailable: gizmo, run: () => host.gizmoMode('scale') },
    { id: 'gizmo.space', label: 'Gizmo: local or world axes', category: 'Gizmo', keys: ['Q'], unavailable: gizmo, run: () => host.gizmoSpace() },
  ];

  const help: Command[] = [
    { id: 'help.shortcuts', label: 'Keyboard shortcuts and mouse', category: 'Help', keys: ['?'], description: 'Every key and gesture', aliases: ['help', 'keys'], run: () => host.showShortcuts() },
    { id: 'help.commands', label: 'Command palette', category: 'Help', keys: ['F3', 'Ctrl+K'], description: 'Find any command by name', aliases: ['search', 'find'], run: () => host.showCommands() },
  ];

  return [...file, ...edit, ...select, ...add, ...node, ...component, ...view, ...gizmoCommands, ...exports, ...help];
}
