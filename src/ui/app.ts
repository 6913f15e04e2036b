/**
 * The editor: wires the store, panels, camera and renderer together and
 * carries out the flow of one edit (DESIGN.md): an edit changes the document;
 * codegen checks its structure key; unchanged structure only repacks values,
 * a new structure compiles and swaps the pipeline when ready.
 */
import { exportShader, nodeBounds, packValues, pickIdsOf, prepareScene, type CompiledScene, type ExportTarget } from '../codegen/index.ts';
import type { OpKind } from '../ops/index.ts';
import {
  copyNodes, defaultCamera, shownScene, soloScene, findNode, shareFragment, countNodes, setRender, valueDiagnostics, type Environment, type SceneDocument,
} from '../scene/index.ts';
import {
  AO_TAPS, COST_VIEW_PRIMITIVES, loadEnvironment, Renderer, requestGpu, PresentationError, SHADOW_STEPS, ShaderCompileError, WebGpuUnavailableError, type EnvironmentMap, type ReferenceMesh,
} from '../renderer/index.ts';
import { CodePanel } from './codePanel.ts';
import { DiagnosticsPanel } from './diagnosticsPanel.ts';
import { downloadText, h } from './dom.ts';
import { Vector3 } from 'three';
import { CommandRegistry } from './commands.ts';
import { editorCommands, type CommandHost } from './editorCommands.ts';
import { HistoryPanel } from './historyPanel.ts';
import { ViewportModes } from './modes.ts';
import { NodeActions } from './nodeActions.ts';
import { AddPalette, CommandPalette } from './palettes.ts';
import { Gizmo, worldMatrix } from './gizmo.ts';
import { EmbedDialog } from './embed.ts';
import { SceneFiles } from './files.ts';
import { ParamHandles } from './handles.ts';
import { Inspector } from './inspector.ts';
import { Outliner } from './outliner.ts';
import { RenderPanel } from './renderPanel.ts';
import { loadReferenceFile } from './referenceMesh.ts';
import { ShortcutsOverlay } from './shortcuts.ts';
import { Store } from './store.ts';
import { recoverFromLoss } from './deviceRecovery.ts';
import { MeshDialog } from './meshDialog.ts';
import { Toolbar } from './toolbar.ts';
import { ViewportCamera } from './viewport.ts';
import { lightHandle, sliceAxis, sliceHandles, ViewHandles, type SlicePlane, type ViewHandleHost } from './viewHandles.ts';

export interface AppElements {
  readonly toolbar: HTMLElement;
  readonly outliner: HTMLElement;
  readonly inspector: HTMLElement;
  readonly diagnostics: HTMLElement;
  readonly viewport: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly message: HTMLElement;
}

export class App {
  readonly store: Store;
  readonly camera: ViewportCamera;
  readonly diagnostics: DiagnosticsPanel;
  renderer: Renderer | null = null;
  gizmo: Gizmo | null = null;
  /** The selected node's parameter handles (null without WebGL, like the gizmo). */
  handles: ParamHandles | null = null;
  /** The light's and the slice plane's handles (null without WebGL). */
  viewHandles: ViewHandles | null = null;
  compiled: CompiledScene | null = null;
  /** The document as drawn: the solo view of it while one is on (hidden nodes drop out in codegen). */
  private rendered: SceneDocument;
  private debugView = 0;
  /** View state (not in the document): the grid overlay and the distance-slice plane. */
  private grid = false;
  private slice: SlicePlane = { normal: [0, 0, 1], offset: 0, spacing: 0.1 };
  /** Test hook: the next structural build gets this appended to its WGSL. */
  private diagnosticsKey = '';
  /** Node ids by pick id - 1, for the document drawn (a program draws every document of its shape). */
  private pickIds: readonly string[] = [];
  private breakNextBuild = false;
  readonly files: SceneFiles;
  private embedDialog: EmbedDialog | null = null;

  constructor(private readonly el: AppElements, doc: SceneDocument) {
    this.store = new Store(doc);
    this.rendered = doc;
    this.diagnostics = new DiagnosticsPanel(el.diagnostics, this.store);
    this.nodes = new NodeActions(this.store, this.flatOf);
    this.commands = new CommandRegistry(editorCommands(this.commandHost()));
    const say = this.sayWhy;
    this.outliner = new Outliner(el.outliner, this.store, {
      delete: (id) => this.nodes.deleteNode(id), toggleHidden: (ids) => this.nodes.toggleHidden(ids), registry: this.commands, say,
    });
    new Inspector(el.inspector, this.store);
    this.files = new SceneFiles(this.store);
    const toolbar = new Toolbar(el.toolbar, this.store, this.commands, { setDebugView: (v) => this.setDebugView(v), say });
    this.history = new HistoryPanel(el.viewport, this.store);
    this.history.onToggle = (open) => toolbar.setHistoryOpen(open);
    this.addPalette = new AddPalette(this.commands, {
      combiner: () => this.nodes.selectedCombiner()?.name ?? null,
      wantsChildren: () => this.nodes.selectionWantsChildren(),
      setInside: (on) => { this.addInside = on; },
    }, say);
    this.commandPalette = new CommandPalette(this.commands, say);
    this.shortcutsOverlay = new ShortcutsOverlay(this.commands, () => this.commandPalette.open());
    this.files.onChange = () => toolbar.showFile(this.store.name, this.files.name, this.files.dirty);
    this.files.onChange();
    this.camera = new ViewportCamera(el.canvas, doc.camera);
    this.modes = new ViewportModes(this.store, this.nodes, el.viewport, this.camera, this.flatOf);
    this.camera.controls.addEventListener('start', () => this.setInteracting(true));
    this.camera.controls.addEventListener('end', () => this.setInteracting(false));
    this.camera.onChange = () => {
      this.renderer?.setCamera(this.camera.uniforms());
      if (this.viewHandles) this.viewHandles.place();
      else this.gizmo?.render();
      // The view is kept in the document once it rests (no undo step: see Store.setCamera).
      clearTimeout(this.cameraTimer);
      this.cameraTimer = setTimeout(() => {
        // Rounded, so a saved file reads 3.2, not 3.200000000000001.
        const c = this.camera.state(), r = (v: number) => Math.round(v * 1e5) / 1e5 + 0;
        const r3 = (v: readonly [number, number, number]): [number, number, number] => [r(v[0]), r(v[1]), r(v[2])];
        this.store.setCamera({ ...c, position: r3(c.position), target: r3(c.target), fov: r(c.fov) });
      }, 250);
    };
    this.store.subscribe((e) => {
      if (e === 'document' || e === 'opened') this.viewHandles?.place();
      if (e === 'document') this.sync();
      if (e === 'selection') this.pushHighlight();
      if (e === 'solo') this.sync();
      if (e === 'opened') {
        this.freshDocument = true;
        this.camera.setState(this.store.doc.camera);
        clearTimeout(this.cameraTimer);
      }
      if (e === 'name') this.files.onChange?.();
    });
    // After the subscription above, so it draws the code of the compile that edit made.
    this.code = new CodePanel(el.viewport, this.store, () => this.compiled);
    this.renderPanel = new RenderPanel(el.viewport, this.store);
    this.renderPanel.onToggle = () => this.showViewHandles();
    this.projectionButton = h('button', { class: 'gizmo-button', title: 'Perspective or orthographic (O)', 'aria-label': 'Projection' }, 'Persp');
    this.projectionButton.addEventListener('click', () => this.toggleProjection());
    this.gridButton = h('button', { class: 'gizmo-button', title: 'World grid over the picture (G)', 'aria-pressed': 'false' }, 'Grid');
    this.gridButton.addEventListener('click', () => this.setGrid(!this.grid));
    this.viewSelect = toolbar.viewSelect;
    this.meshButton = h('button', { class: 'gizmo-button', title: 'Show a reference mesh (glTF or OBJ) with the scene, for scale or tracing' }, 'Mesh…');
    this.meshInput = h('input', { type: 'file', accept: '.glb,.gltf,.obj', hidden: '', 'aria-label': 'Reference mesh file' }) as HTMLInputElement;
    this.meshButton.addEventListener('click', () => {
      if (this.referenceMeshes.length > 0) this.setReferenceMeshes([]);
      else this.meshInput.click();
    });
    this.meshInput.addEventListener('change', () => {
      const file = this.meshInput.files?.[0];
      this.meshInput.value = '';
      if (file) void this.importReference(file);
    });
    this.overlayBar = h('div', { class: 'viewport-bar' }, h('div', { class: 'viewport-tools' },
      this.code.button, this.projectionButton, this.gridButton, this.meshButton, this.meshInput, this.renderPanel.button, toolbar.viewControl));
    el.viewport.append(this.overlayBar, this.buildSlicePanel(), this.legend);
    this.camera.onProjection = () => {
      this.projectionButton.textContent = this.camera.projection === 'orthographic' ? 'Ortho' : 'Persp';
      this.projectionButton.title = `${this.camera.projection === 'orthographic' ? 'Orthographic' : 'Perspective'}: switch with O`;
      this.gizmo?.followCamera();
    };
    this.camera.onProjection();
    this.installShortcuts();
  }

  readonly code: CodePanel;
  readonly renderPanel: RenderPanel;
  /** What commands do to the document. */
  readonly nodes: NodeActions;
  /** The command table and its dispatcher. */
  readonly commands: CommandRegistry;
  readonly outliner: Outliner;
  readonly history: HistoryPanel;
  readonly modes: ViewportModes;
  private readonly addPalette: AddPalette;
  private readonly commandPalette: CommandPalette;
  private readonly shortcutsOverlay: ShortcutsOverlay;
  /** The add palette's switch while it is open: new nodes go into the selected combiner (null: the default for the selection). */
  private addInside: boolean | null = null;
  private cameraTimer: ReturnType<typeof setTimeout> | undefined;
  /** The next sync draws another document (its predecessor's picture goes at once). */
  private freshDocument = false;
  /** The add in progress (it waits for the surface under the viewport centre); `idle` waits for it. */
  private adding: Promise<unknown> = Promise.resolve();
  private readonly sayWhy = (why: string) => this.store.say({ kind: 'info', text: why });
  private readonly projectionButton: HTMLButtonElement;
  private readonly meshButton: HTMLButtonElement;
  private readonly meshInput: HTMLInputElement;
  /** Reference meshes shown with the scene (this session only). */
  private referenceMeshes: readonly ReferenceMesh[] = [];
  /** The mesh dialog's finished mesh, drawn over the field while the dialog is open. */
  private meshPreview: readonly ReferenceMesh[] = [];
  private meshDialog: MeshDialog | null = null;

  /** Loads a glTF or OBJ file as the reference mesh; a bad file is reported and changes nothing. */
  async importReference(file: File): Promise<void> {
    try {
      const meshes = await loadReferenceFile(file);
      this.setReferenceMeshes(meshes);
      const triangles = meshes.reduce((n, m) => n + m.positions.length / 9, 0);
      this.store.say({ kind: 'info', text: `Showing ${file.name} (${triangles.toLocaleString('en')} triangles) as a reference; Mesh ✕ removes it` });
    } catch (e) {
      this.store.say({ kind: 'error', text: (e as Error).message });
    }
  }

  /** The renderer draws the reference meshes and the mesh dialog's result. */
  private pushMeshes(): void {
    this.renderer?.setMeshes([...this.referenceMeshes, ...this.meshPreview]);
  }

  setReferenceMeshes(meshes: readonly ReferenceMesh[]): void {
    this.referenceMeshes = meshes;
    this.pushMeshes();
    this.meshButton.textContent = meshes.length > 0 ? 'Mesh ✕' : 'Mesh…';
    this.meshButton.title = meshes.length > 0 ? 'Remove the reference mesh' : 'Show a reference mesh (glTF or OBJ) with the scene, for scale or tracing';
  }
  private readonly gridButton: HTMLButtonElement;
  private readonly viewSelect: HTMLSelectElement;
  /** The colour ramp's legend, for the step-count and cost views. */
  private readonly legend = h('div', { class: 'view-legend', hidden: '' });
  private slicePanel: HTMLElement | null = null;

  /** Switches between perspective and orthographic (O). */
  toggleProjection(): void {
    this.camera.setProjection(this.camera.projection === 'orthographic' ? 'perspective' : 'orthographic');
  }

  setGrid(on: boolean): void {
    this.grid = on;
    this.gridButton.setAttribute('aria-pressed', String(on));
    this.pushSettings();
  }

  /** Shows a debug view (a value of DEBUG_VIEWS): a uniform, never a rebuild. */
  setDebugView(view: number): void {
    this.debugView = view;
    this.viewSelect.value = String(view);
    const counts = view === 2 || view === 9;
    this.legend.hidden = !counts;
    if (counts) {
      const r = this.store.doc.render;
      // Steps on a linear scale; the cost in primitives evaluated on a log scale (as the shader draws it).
      const max = view === 2 ? r.maxSteps : (r.maxSteps + 4 + SHADOW_STEPS + AO_TAPS) * COST_VIEW_PRIMITIVES;
      const mid = view === 2 ? Math.round(max / 2) : Math.round(Math.sqrt(1 + max) - 1);
      this.legend.replaceChildren(
        h('span', { class: 'legend-title' }, view === 2 ? 'Steps' : 'Primitives evaluated (log)'),
        h('span', { class: 'legend-ramp', 'aria-hidden': 'true' }),
        h('span', { class: 'legend-scale' }, h('span', {}, '0'), h('span', {}, String(mid)), h('span', {}, String(max))),
      );
    }
    if (this.slicePanel) this.slicePanel.hidden = view !== 7;
    this.pushSettings();
    this.showViewHandles();
  }

  /** What the light and slice handles read and write. */
  private readonly viewHandleHost: ViewHandleHost = {
    target: () => this.camera.controls.target.clone(),
    distance: () => this.camera.camera.position.distanceTo(this.camera.controls.target),
    lightDirection: () => [...this.store.doc.render.lightDirection] as [number, number, number],
    setLightDirection: (d) => { this.store.apply('Render: light direction', (doc) => setRender(doc, { lightDirection: d }), 'render:lightDirection'); },
    commit: () => this.store.commit(),
    slice: () => this.slice,
    setSlice: (change) => this.setSlice(change),
  };

  /** The sun while the Render panel is open, the slice plane's dots in the slice view. */
  private showViewHandles(): void {
    this.viewHandles?.set([
      ...(this.renderPanel.open ? [lightHandle(this.viewHandleHost)] : []),
      ...(this.debugView === 7 ? sliceHandles(this.viewHandleHost) : []),
    ]);
  }

  /** The distance-slice controls: which axis the plane faces (or tilted, by its handle), where it is, the contour spacing. */
  private buildSlicePanel(): HTMLElement {
    const axis = h('select', { 'aria-label': 'Slice plane facing' },
      ...(['x', 'y', 'z'] as const).map((a) => h('option', { value: a }, `${a.toUpperCase()} axis`)),
      h('option', { value: 'tilted', disabled: '' }, 'Tilted'));
    const offset = h('input', { type: 'range', min: -3, max: 3, step: 0.01, 'aria-label': 'Slice plane offset' }) as HTMLInputElement;
    const offsetText = h('output', {}, '0');
    const spacing = h('select', { 'aria-label': 'Contour spacing' },
      ...[0.05, 0.1, 0.25, 0.5].map((s) => h('option', { value: s, selected: s === this.slice.spacing }, `contours ${s}`)));
    axis.addEventListener('change', () => {
      const a = axis.value as 'x' | 'y' | 'z';
      this.setSlice({ normal: [a === 'x' ? 1 : 0, a === 'y' ? 1 : 0, a === 'z' ? 1 : 0] });
    });
    offset.addEventListener('input', () => this.setSlice({ offset: Number(offset.value) }));
    spacing.addEventListener('change', () => this.setSlice({ spacing: Number(spacing.value) }));
    this.showSlice = () => {
      axis.value = sliceAxis(this.slice.normal);
      offset.value = String(this.slice.offset);
      offsetText.textContent = this.slice.offset.toFixed(2);
    };
    this.slicePanel = h('div', { class: 'slice-panel', role: 'group', 'aria-label': 'Distance slice', hidden: '' },
      h('span', {}, 'Slice'), axis, offset, offsetText, spacing);
    this.showSlice();
    return this.slicePanel;
  }

  private showSlice: () => void = () => {};

  /** The distance slice's plane now (view state, not in the document). */
  get slicePlane(): SlicePlane {
    return this.slice;
  }

  /**
   * Moves the slice plane: any of its unit normal (normalised here), its
   * offset along it and the contour spacing. The panel and the handles follow.
   */
  setSlice(change: Partial<SlicePlane>): void {
    const normal = change.normal ?? this.slice.normal;
    const len = Math.hypot(...normal);
    if (!(len > 1e-9) || ![...normal, change.offset ?? 0, change.spacing ?? 1].every(Number.isFinite)) return;
    this.slice = {
      normal: normal.map((c) => c / len) as [number, number, number],
      offset: change.offset ?? this.slice.offset,
      spacing: change.spacing ?? this.slice.spacing,
    };
    this.showSlice();
    this.pushSettings();
    this.viewHandles?.place();
  }

  /** The strip over the top of the viewport: gizmo modes on the left, code and debug view on the right. */
  private readonly overlayBar: HTMLElement;

  /** Acquires WebGPU and draws the first frame; without WebGPU the panels still work. */
  async start(): Promise<void> {
    try {
      await this.attachGpu();
    } catch (e) {
      const text = e instanceof WebGpuUnavailableError || e instanceof PresentationError ? e.message : `WebGPU failed to start: ${(e as Error).message}`;
      this.showViewportMessage(text);
      return;
    }
    // No drawing while the tab is hidden; a change of pixel ratio (another screen, zoom) resizes.
    document.addEventListener('visibilitychange', () => { if (this.renderer) this.renderer.paused = document.hidden; });
    const watchRatio = () => matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`).addEventListener('change', () => {
      this.resize();
      watchRatio();
    }, { once: true });
    watchRatio();
    // The gizmo's pointer handlers go first, so a press on a handle is not also a pick.
    this.gizmo = new Gizmo(this.el.viewport, this.overlayBar, this.el.canvas, this.camera, this.store, this.flatOf);
    if (this.gizmo.unavailable) this.store.say({ kind: 'info', text: this.gizmo.unavailable });
    else {
      const gizmo = this.gizmo;
      // Before the parameter handles: a press on the sun or the slice plane's dots is theirs.
      this.viewHandles = new ViewHandles(this.el.viewport, this.el.canvas, () => this.camera.camera, gizmo.scene, () => gizmo.render());
      this.viewHandles.onDragging = (on) => this.setInteracting(on);
      this.showViewHandles();
      this.handles = new ParamHandles(this.el.viewport, this.el.canvas, () => this.camera.camera, this.store, this.flatOf, gizmo.scene,
        () => gizmo.render(), () => gizmo.controls.dragging);
      this.handles.onDragging = (on) => this.setInteracting(on);
      gizmo.controls.addEventListener('dragging-changed', (e) => this.setInteracting(!!e.value));
    }
    new ResizeObserver(() => this.resize()).observe(this.el.viewport);
    this.installPicking();
    this.resize();
    this.pushSettings();
    this.renderer?.setCamera(this.camera.uniforms());
    this.sync();
    await this.renderer?.whenBuilt();
  }

  /** Devices lost so far. */
  deviceLosses = 0;
  /** When the current device was attached (performance.now()). */
  private attachedAt = 0;

  /** Gets a device and makes a renderer on it; a lost device is replaced the same way. */
  private async attachGpu(): Promise<void> {
    const gpu = await requestGpu();
    const old = this.renderer;
    const renderer = new Renderer(gpu.device, this.el.canvas, gpu.format);
    if (old) Object.assign(renderer.stats, old.stats);
    renderer.sourceTransform = (wgsl) => {
      if (!this.breakNextBuild) return wgsl;
      this.breakNextBuild = false;
      return `${wgsl}\nfn brokenOnPurpose( -> f32 { }\n`;
    };
    renderer.paused = document.hidden;
    this.renderer = renderer;
    this.attachedAt = performance.now();
    this.environmentShown = null;
    this.diagnostics.setStatus(gpu.adapterInfo);
    void gpu.device.lost.then((info) => this.recoverDevice(renderer, info));
  }

  /**
   * The GPU device went away (a driver reset, a GPU switch; tests destroy it):
   * a new device, the same scene, camera and settings. The document was never
   * on the GPU, so nothing is lost; the person sees a short notice.
   */
  private async recoverDevice(lost: Renderer, info: GPUDeviceLostInfo): Promise<void> {
    if (this.renderer !== lost) return;
    this.deviceLosses++;
    const why = (info.message || info.reason || 'no reason given').replace(/\.$/, '');
    const message = await recoverFromLoss({
      why, losses: this.deviceLosses,
      sinceAttached: performance.now() - this.attachedAt, attach: () => this.attachGpu(),
    });
    if (message) {
      this.showViewportMessage(message);
      return;
    }
    this.resize();
    this.pushSettings();
    this.renderer?.setCamera(this.camera.uniforms());
    this.pushMeshes();
    this.pushHighlight();
    const compiled = this.compiled;
    if (compiled && this.renderer) {
      await this.renderer.setScene(compiled, packValues(this.rendered, compiled.layout)).catch(() => undefined);
    }
    this.store.say({ kind: 'info', text: `The GPU device was lost (${why}); the view was restored on a new one. Nothing was lost.` });
  }

  /** Test hook: loses the GPU device as a driver reset would. */
  loseDevice(): void {
    this.renderer?.device.destroy();
  }

  private resize(): void {
    const rect = this.el.viewport.getBoundingClientRect();
    if (rect.width < 1 || rect.height < 1) return;
    this.camera.setAspect(rect.width / rect.height);
    const scale = this.interacting ? this.interactionScale : 1;
    this.renderer?.resize(rect.width, rect.height, (window.devicePixelRatio || 1) * scale);
    this.gizmo?.render();
  }

  /**
   * While the camera, the gizmo or a handle moves, the picture is drawn at
   * this fraction of the resolution (`?fullres` in the URL: never), and at
   * full resolution again once nothing has moved for a moment.
   */
  readonly interactionScale = new URLSearchParams(location.search).has('fullres') ? 1 : 0.5;
  private interacting = false;
  private refineTimer = 0;

  /** Starts or ends an interaction (a drag of the camera, the gizmo or a handle). */
  setInteracting(on: boolean): void {
    clearTimeout(this.refineTimer);
    if (on) {
      if (this.interacting) return;
      this.interacting = true;
      this.resize();
      return;
    }
    // Refine once the view has rested, not between two quick drags.
    this.refineTimer = window.setTimeout(() => {
      this.interacting = false;
      this.resize();
    }, 150);
  }

  private pushSettings(): void {
    const r = this.store.doc.render;
    this.renderer?.setSettings({ ...r, debugView: this.debugView, grid: this.grid, gridSpacing: 0.5, slice: this.slice });
    this.showEnvironment(r.environment);
  }

  /** The environment on the renderer now (null: none set yet, as after a new device). */
  private environmentShown: Environment | null = null;
  private readonly environmentMaps = new Map<Environment, Promise<EnvironmentMap>>();

  /**
   * Puts the document's environment on the renderer: the gradient at once,
   * an image once loaded (each loaded once). A missing image keeps the
   * gradient and says why.
   */
  private showEnvironment(name: Environment): void {
    const renderer = this.renderer;
    if (!renderer || name === this.environmentShown) return;
    this.environmentShown = name;
    if (name === 'sky') {
      renderer.setEnvironment(null);
      return;
    }
    let map = this.environmentMaps.get(name);
    if (!map) {
      map = loadEnvironment(`${import.meta.env.BASE_URL}environments/${name}.png`);
      this.environmentMaps.set(name, map);
      map.catch(() => this.environmentMaps.delete(name));
    }
    map.then((m) => {
      if (this.renderer === renderer && this.environmentShown === name) renderer.setEnvironment(m);
    }, (e: unknown) => {
      this.store.say({ kind: 'error', text: `The environment "${name}" could not be loaded (${(e as Error).message}); the sky gradient lights the scene instead.` });
    });
  }

  /** Compiles if the structure changed, then sends values; runs after every document change. */
  private sync(): void {
    const full = this.store.doc;
    const doc = this.store.solo.length > 0 ? soloScene(full, this.store.solo) : full;
    this.rendered = doc;
    this.showSolo();
    const { compiled, values, typing } = prepareScene(doc, this.compiled);
    const structural = compiled !== this.compiled;
    this.compiled = compiled;
    const pickIds = pickIdsOf(doc);
    const renumbered = pickIds.length !== this.pickIds.length || pickIds.some((id, i) => id !== this.pickIds[i]);
    this.pickIds = pickIds;
    // Type problems follow the document (an added node that does not fit keeps the program); value problems can appear on any edit.
    this.flatNodes = new Set([...typing.nodes].filter(([, t]) => t.output === 'sdf2').map(([id]) => id));
    const diagnostics = [...typing.diagnostics, ...valueDiagnostics(full)];
    const key = JSON.stringify(diagnostics);
    if (key !== this.diagnosticsKey) {
      this.diagnosticsKey = key;
      this.diagnostics.setSceneDiagnostics(diagnostics.map((d) => ({ ...d })));
    }
    this.pushSettings();
    if (!this.renderer) return;
    if (structural || renumbered) this.pushHighlight();
    const fresh = this.freshDocument;
    this.freshDocument = false;
    this.renderer.setScene(compiled, values, fresh).then(
      () => structural && this.diagnostics.setCompileErrors([]),
      (e: unknown) => {
        const message = e instanceof ShaderCompileError ? e.message : `Pipeline build failed: ${(e as Error).message}`;
        this.diagnostics.setCompileErrors([{
          severity: 'error', nodeId: null,
          message: `${message}. The last good picture is kept.`,
        }]);
      },
    );
  }

  /**
   * The selection's pick-id ranges for the shader's highlight. Layout order is
   * depth-first, so a node and its descendants have consecutive ids.
   */
  private pushHighlight(): void {
    if (!this.renderer || !this.compiled) return;
    const ids = this.pickIds;
    const ranges: [number, number][] = [];
    // Count in the tree as drawn: hidden descendants have no ids.
    const drawn = shownScene(this.rendered).root;
    for (const id of this.store.selected) {
      // The root is the whole scene: tinting everything would only hide it.
      if (id === drawn.id) continue;
      const at = ids.indexOf(id);
      const node = findNode(drawn, id);
      if (at < 0 || !node) continue;
      ranges.push([at + 1, at + countNodes(node)]);
    }
    this.renderer.setHighlight(ranges);
  }

  /** Milliseconds the last viewport pick took, from the click to the node id (benchmarks read it), and how many have finished. */
  lastPickMs = 0;
  picks = 0;

  /**
   * Selects what is drawn at a viewport point (client coordinates): the node
   * whose surface the pixel's ray hits, or nothing for the sky. `additive`
   * (Shift) adds it to the selection or takes it out. Returns the node id.
   */
  async pickAt(clientX: number, clientY: number, additive: boolean): Promise<string | null> {
    const r = this.renderer;
    if (!r) return null;
    const t0 = performance.now();
    await r.whenBuilt();
    const canvas = this.el.canvas;
    const rect = canvas.getBoundingClientRect();
    // The centre of the canvas pixel under the pointer, as the fragment shader sees it.
    const px = Math.floor(((clientX - rect.left) / rect.width) * canvas.width) + 0.5;
    const py = Math.floor(((clientY - rect.top) / rect.height) * canvas.height) + 0.5;
    const hit = await r.pick((px / canvas.width) * 2 - 1, 1 - (py / canvas.height) * 2);
    const compiled = this.compiled;
    // A build landed in between: the ids belong to another layout, so pick again on the new one.
    if (hit && compiled && hit.key !== compiled.structureKey) return this.pickAt(clientX, clientY, additive);
    this.lastPickMs = performance.now() - t0;
    this.picks++;
    if (!hit || !compiled) return null;
    const id = hit.id > 0 ? this.pickIds[hit.id - 1] ?? null : null;
    if (additive) {
      if (id) this.store.toggleSelected(id);
    } else {
      this.store.select(id);
    }
    return id;
  }

  /** A click on the viewport (a press and release without dragging the camera) picks. */
  private installPicking(): void {
    const canvas = this.el.canvas;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => {
      down = e.button === 0 && !this.gizmo?.active ? { x: e.clientX, y: e.clientY } : null;
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || e.button !== 0) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved <= 4) void this.pickAt(e.clientX, e.clientY, e.shiftKey);
    });
  }

  /**
   * Where a new node goes in the world: the surface point under the viewport
   * centre, or (the sky there, or no GPU) the camera's target, in front of it.
   */
  private async lookPoint(): Promise<[number, number, number]> {
    const t = this.camera.controls.target;
    const fallback: [number, number, number] = [t.x, t.y, t.z];
    const r = this.renderer;
    if (!r) return fallback;
    await r.whenBuilt();
    const hit = await Promise.race([r.pick(0, 0), new Promise<null>((done) => setTimeout(() => done(null), 1500))]);
    if (!hit || hit.t < 0) return fallback;
    const cam = this.camera.camera;
    cam.updateMatrixWorld();
    const near = new Vector3(0, 0, -1).unproject(cam);
    const far = new Vector3(0, 0, 1).unproject(cam);
    const p = near.clone().addScaledVector(far.sub(near).normalize(), hit.t);
    return [p.x, p.y, p.z];
  }

  /** Adds a node of `kind` where the person is looking (beside the selection, or inside the combiner the add palette says). */
  addNode(kind: OpKind): Promise<void> {
    const into = this.addInside ?? this.nodes.selectionWantsChildren();
    const job = this.adding.then(() => this.lookPoint()).then((at) => { this.nodes.addNode(kind, at, into); });
    this.adding = job.catch(() => undefined);
    return job;
  }

  /** Downloads the scene as shader code for another tool. */
  exportShader(target: ExportTarget): void {
    const e = exportShader(this.store.doc, target);
    downloadText(e.fileName, e.text, 'text/plain');
    this.store.say({ kind: 'info', text: `Exported ${e.fileName}` });
  }

  /** Puts a link that opens this scene on the clipboard (and in `lastShareLink`). */
  async shareLink(): Promise<void> {
    const r = shareFragment(this.store.doc);
    if (!r.ok) {
      this.store.say({ kind: 'error', text: r.error });
      return;
    }
    const url = `${location.origin}${location.pathname}${r.fragment}`;
    this.lastShareLink = url;
    try {
      await navigator.clipboard.writeText(url);
      this.store.say({ kind: 'info', text: `Link copied (${url.length.toLocaleString('en')} characters)` });
    } catch {
      // No clipboard permission (an embed, an insecure origin): offer the link to copy by hand.
      window.prompt('Copy this link to share the scene:', url);
    }
  }

  /** Nodes of the drawn document whose frame is 2D (their output is a 2D field), as codegen frames them. */
  private flatNodes: ReadonlySet<string> = new Set();

  /** Whether a node's frame is 2D. */
  private readonly flatOf = (id: string): boolean => this.flatNodes.has(id);

  /** Opens the Scenes dialog (set once the document library is open). */
  showScenes: (() => void) | null = null;

  /** Resolves once every build has settled, the last frame is drawn and the GPU is done. */
  async idle(): Promise<void> {
    await this.adding;
    for (let i = 0; i < 200; i++) {
      const r = this.renderer;
      if (!r) return;
      await r.whenBuilt();
      await new Promise<void>((done) => requestAnimationFrame(() => done()));
      // Settled: built, drawn, back at full resolution, and no device swapped in meanwhile.
      if (!r.framePending && !this.interacting && r === this.renderer) break;
    }
    await this.renderer?.finished();
  }

  /** A 320 x 200 picture of the viewport for the scene list, or null without a renderer. */
  thumbnail(): string | null {
    return this.renderer?.snapshot(320, 200) ?? null;
  }

  /** The last link `shareLink` made. */
  lastShareLink: string | null = null;

  /**
   * Points the camera at the selection (F), or at the whole scene when
   * nothing is selected; unbounded nodes (a plane) count as a unit sphere at their origin.
   */
  frameSelection(): void {
    const doc = this.store.doc;
    const compiled = this.compiled;
    if (!compiled) return;
    const bounds = nodeBounds(doc);
    const ids = this.store.selected.length > 0 ? this.store.selected : [doc.root.id];
    const points: Vector3[] = [];
    for (const id of ids) {
      const m = worldMatrix(doc.root, id, this.flatOf);
      if (!m) continue;
      const b = bounds.get(id);
      if (!b) {
        for (const d of [-1, 1]) for (const k of [0, 1, 2]) points.push(new Vector3(k === 0 ? d : 0, k === 1 ? d : 0, k === 2 ? d : 0).applyMatrix4(m));
        continue;
      }
      for (let k = 0; k < 8; k++) {
        points.push(new Vector3(k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]).applyMatrix4(m));
      }
    }
    if (points.length === 0) return;
    const min = points.reduce((a, p) => a.min(p), points[0]!.clone());
    const max = points.reduce((a, p) => a.max(p), points[0]!.clone());
    const centre = min.clone().add(max).multiplyScalar(0.5);
    this.camera.frame([centre.x, centre.y, centre.z], max.distanceTo(min) / 2);
  }

  private soloBanner: HTMLElement | null = null;

  /** The strip that says a solo view is on, with a way out. */
  private showSolo(): void {
    const solo = this.store.solo;
    if (!this.soloBanner) {
      const leave = h('button', { class: 'button small' }, 'Show all');
      leave.addEventListener('click', () => this.store.setSolo([]));
      this.soloBanner = h('div', { class: 'solo-banner', role: 'status' }, h('span', {}), leave);
      this.el.viewport.append(this.soloBanner);
    }
    this.soloBanner.hidden = solo.length === 0;
    if (solo.length === 0) return;
    // Runs on every edit: touch the DOM only when the text changes.
    const text = `Solo: ${solo.map((id) => findNode(this.store.doc.root, id)?.name ?? id).join(', ')} (Shift+H to leave)`;
    const label = this.soloBanner.firstElementChild!;
    if (label.textContent !== text) label.textContent = text;
  }

  /** Duplicates the selection next to itself and selects the copies (no move; scripts and tests). */
  duplicateSelection(): void {
    this.nodes.duplicateSelection();
  }

  /** What the command table acts on. */
  private commandHost(): CommandHost {
    // Built before the panels exist: everything below is read when a command runs.
    const store = this.store;
    const gizmo = () => this.gizmo;
    return {
      store,
      get hasGizmo() { const g = gizmo(); return g !== null && !g.unavailable; },
      showScenes: () => this.showScenes?.(),
      openFile: () => void this.files.open(),
      save: (as) => void (as ? this.files.saveAs() : this.files.save()),
      shareLink: () => void this.shareLink(),
      embed: () => (this.embedDialog ??= new EmbedDialog(store)).open(),
      exportShader: (target) => this.exportShader(target),
      exportMesh: () => {
        this.meshDialog ??= new MeshDialog({
          get doc() { return store.doc; },
          get name() { return store.name; },
          showPreview: (meshes) => { this.meshPreview = meshes; this.pushMeshes(); },
        });
        this.meshDialog.open();
      },
      deleteSelection: () => this.nodes.deleteSelection(),
      duplicateAndMove: () => this.modes.duplicateAndMove(),
      copy: () => void this.copySelection(),
      paste: () => void navigator.clipboard.readText().then((t) => this.nodes.pasteNodes(t), () => this.sayWhy('Paste: this page may not read the clipboard here; press Ctrl+V instead')),
      toggleHistory: () => this.history.toggle(),
      openAdd: (inside) => this.addPalette.open(inside),
      add: (kind) => void this.addNode(kind),
      addModifier: (kind) => this.nodes.addModifierToSelection(kind),
      rename: () => { if (store.selection) this.outliner.startRename(store.selection); },
      group: (kind) => this.nodes.groupSelection(kind),
      startBoolean: (kind) => this.modes.startBoolean(kind),
      toggleHidden: () => this.nodes.toggleHidden(),
      showAll: () => this.nodes.showAll(),
      toggleSolo: () => this.nodes.toggleSolo(),
      selectAll: () => this.nodes.selectAll(),
      escape: () => { if (!this.modes.cancel() && !this.gizmo?.cancelDrag()) store.select(null); },
      frameSelection: () => this.frameSelection(),
      toggleProjection: () => this.toggleProjection(),
      toggleGrid: () => this.setGrid(!this.grid),
      resetView: () => this.camera.setState({ ...defaultCamera, projection: this.camera.projection }),
      toggleCode: () => this.code.toggle(),
      toggleRenderPanel: () => this.renderPanel.toggle(),
      setDebugView: (v) => this.setDebugView(v),
      gizmoMode: (m) => this.gizmo?.setMode(m),
      gizmoSpace: () => this.gizmo?.toggleSpace(),
      showShortcuts: () => this.shortcutsOverlay.toggle(),
      showCommands: () => this.commandPalette.open(),
    };
  }

  /** Copies the selection to the system clipboard (the palette's Copy; Ctrl+C goes through the copy event). */
  private async copySelection(): Promise<void> {
    const text = copyNodes(this.store.doc, this.store.selected);
    if (!text) return;
    try {
      await navigator.clipboard.writeText(text);
      this.store.say({ kind: 'info', text: `Copied ${this.store.selected.length === 1 ? 'the node' : `${this.store.selected.length} nodes`}` });
    } catch {
      this.sayWhy('Copy: this page may not write the clipboard here; press Ctrl+C instead');
    }
  }

  private installShortcuts(): void {
    const typing = (t: EventTarget | null) => t instanceof HTMLElement && t.closest('input, select, textarea') !== null;
    // The system clipboard carries subtrees as JSON, so they paste into other tabs and documents too.
    document.addEventListener('copy', (e) => {
      if (typing(e.target) || document.getSelection()?.toString()) return;
      const text = copyNodes(this.store.doc, this.store.selected);
      if (!text || !e.clipboardData) return;
      e.clipboardData.setData('text/plain', text);
      e.preventDefault();
      this.store.say({ kind: 'info', text: `Copied ${this.store.selected.length === 1 ? 'the node' : `${this.store.selected.length} nodes`}` });
    });
    document.addEventListener('paste', (e) => {
      if (typing(e.target)) return;
      const text = e.clipboardData?.getData('text/plain') ?? '';
      e.preventDefault();
      this.nodes.pasteNodes(text);
    });
    // Every other key goes through the command table; in a field or a dialog only the `anywhere` ones act.
    window.addEventListener('keydown', (e) => {
      const target = e.target as HTMLElement;
      // Any key but Esc puts moving copies down (and then does what it does).
      if (this.modes.isMoving && e.key !== 'Escape' && !['Shift', 'Control', 'Alt', 'Meta'].includes(e.key)) {
        this.modes.confirm();
        if (e.key === 'Enter') { e.preventDefault(); return; }
      }
      const inDialog = document.querySelector('dialog[open]') !== null || target.closest('.menu:not([hidden])') !== null;
      this.commands.handleKey(e, typing(target) || inDialog, this.sayWhy);
    });
  }

  private showViewportMessage(text: string): void {
    this.el.message.textContent = text;
    this.el.message.hidden = false;
  }

  /** Test hook: makes the next structural shader build fail to compile. */
  breakNextCompile(): void {
    this.breakNextBuild = true;
  }
}
