/**
 * The editor: wires the store, panels, camera and renderer together. Its
 * parts: the edit pipeline (scenePipeline.ts: compile and swap), viewport
 * interaction (viewportPicking.ts, gizmo.ts, handles.ts, modes.ts), the
 * commands (editorCommands.ts, appCommands.ts), the view's own state
 * (viewControls.ts); here, the GPU's lifecycle and the viewport's size.
 */
import type { CompiledScene, ExportTarget } from '../codegen/index.ts';
import type { OpKind } from '../ops/index.ts';
import { setRender, type SceneDocument } from '../scene/index.ts';
import {
  Renderer, requestGpu, PresentationError, WebGpuUnavailableError,
} from '../renderer/index.ts';
import { CodePanel } from './panels/codePanel.ts';
import { DiagnosticsPanel } from './panels/diagnosticsPanel.ts';
import { h } from './dom.ts';
import { meshImporter } from './dialogs/importDialog.ts';
import { commandHostFor, installKeyboard } from './commands/appCommands.ts';
import { copyShareLink, downloadShader } from './commands/shareCommands.ts';
import { CommandRegistry } from './commands/commands.ts';
import { editorCommands } from './commands/editorCommands.ts';
import { HistoryPanel } from './panels/historyPanel.ts';
import { ViewportModes } from './viewport/modes.ts';
import { NodeActions } from './commands/nodeActions.ts';
import { AddPalette, CommandPalette } from './commands/palettes.ts';
import type { Gizmo } from './viewport/gizmo.ts';
import type { EmbedDialog } from './dialogs/embed.ts';
import type { InviteDialog } from './dialogs/invite.ts';
import { SceneFiles } from './storage/files.ts';
import type { ParamHandles } from './viewport/handles.ts';
import { Inspector } from './panels/inspector.ts';
import { ParametersPanel } from './panels/parametersPanel.ts';
import { ComponentCommands } from './commands/componentCommands.ts';
import { ComponentLibrary } from './storage/componentLibrary.ts';
import { Outliner } from './panels/outliner.ts';
import { RenderPanel } from './panels/renderPanel.ts';
import { ShortcutsOverlay } from './commands/shortcuts.ts';
import { Store } from './pipeline/store.ts';
import { recoverFromLoss } from './pipeline/deviceRecovery.ts';
import type { MeshDialog } from './dialogs/meshDialog.ts';
import { Toolbar } from './commands/toolbar.ts';
import { ViewportCamera } from './viewport/viewport.ts';
import { lightHandle, sliceHandles, ViewHandles, type SlicePlane, type ViewHandleHost } from './viewport/viewHandles.ts';
import { ViewControls } from './viewport/viewControls.ts';
import { viewportTools } from './viewport/tools.ts';
import { ViewportPicker } from './viewport/viewportPicking.ts';
import { ScenePipeline } from './pipeline/scenePipeline.ts';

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
  /** The edit pipeline: compile, swap, diagnostics, pick ids. */
  readonly pipeline: ScenePipeline;
  /** Test hook: the next structural build fails to compile. */
  private breakNextBuild = false;

  /** The scene program on screen (or being built). */
  get compiled(): CompiledScene | null {
    return this.pipeline.compiled;
  }
  readonly files: SceneFiles;
  readonly toolbar: Toolbar;
  embedDialog: EmbedDialog | null = null;
  inviteDialog: InviteDialog | null = null;
  onJoinRoom: ((link: string) => void) | null = null;

  constructor(private readonly el: AppElements, doc: SceneDocument) {
    this.store = new Store(doc);
    this.diagnostics = new DiagnosticsPanel(el.diagnostics, this.store);
    this.pipeline = new ScenePipeline(this.store, this.diagnostics, () => this.renderer);
    this.nodes = new NodeActions(this.store, this.flatOf);
    this.components = new ComponentCommands({
      store: this.store, componentLibrary: () => this.componentLibrary, addInstance: (id) => this.addInstance(id),
      editSource: (id) => this.code.editSource(id), sayWhy: this.sayWhy,
    });
    void ComponentLibrary.open().then((l) => { this.componentLibrary = l; });
    this.commands = new CommandRegistry(editorCommands(commandHostFor(this)));
    const say = this.sayWhy;
    this.outliner = new Outliner(el.outliner, this.store, {
      delete: (id) => this.nodes.deleteNode(id), toggleHidden: (ids) => this.nodes.toggleHidden(ids), registry: this.commands, say,
    });
    el.outliner.append(new ParametersPanel(this.store).element);
    new Inspector(el.inspector, this.store, { editSource: (id) => this.code.editSource(id) });
    this.files = new SceneFiles(this.store);
    this.files.onMeshFile = (file) => this.importMesh(file);
    const toolbar = this.toolbar = new Toolbar(el.toolbar, this.store, this.commands, { setDebugView: (v) => this.view.setDebugView(v), say });
    this.history = new HistoryPanel(el.viewport, this.store);
    this.history.onToggle = (open) => toolbar.setHistoryOpen(open);
    this.addPalette = new AddPalette(this.commands, {
      combiner: () => this.nodes.selectedCombiner()?.name ?? null,
      wantsChildren: () => this.nodes.selectionWantsChildren(),
      setInside: (on) => { this.addInside = on; },
      extraItems: () => this.components.paletteItems(),
      chooseExtra: (id) => this.components.choose(id),
    }, say);
    this.commandPalette = new CommandPalette(this.commands, say);
    this.shortcutsOverlay = new ShortcutsOverlay(this.commands, () => this.commandPalette.open());
    this.files.onChange = () => toolbar.showFile(this.store.name, this.files.name, this.files.dirty);
    this.files.onChange();
    this.camera = new ViewportCamera(el.canvas, doc.camera);
    this.modes = new ViewportModes(this.store, this.nodes, el.viewport, this.camera, this.flatOf);
    this.picker = new ViewportPicker({
      store: this.store, camera: this.camera, canvas: el.canvas, flatOf: this.flatOf,
      renderer: () => this.renderer, compiled: () => this.pipeline.compiled, gizmo: () => this.gizmo, pickIds: () => this.pipeline.pickIds,
    });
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
      if (e === 'selection') this.pipeline.pushHighlight();
      if (e === 'solo') this.sync();
      if (e === 'opened') {
        this.pipeline.freshDocument = true;
        this.camera.setState(this.store.doc.camera);
        clearTimeout(this.cameraTimer);
      }
      if (e === 'name') this.files.onChange?.();
      // Opening a component's definition (or closing it) frames what is now shown, once it is drawn.
      if (e === 'focus') void this.idle().then(() => this.frameSelection());
    });
    // After the subscription above, so it draws the code of the compile that edit made.
    this.code = new CodePanel(el.viewport, this.store, () => this.pipeline.compiled);
    this.renderPanel = new RenderPanel(el.viewport, this.store);
    this.renderPanel.onToggle = () => this.showViewHandles();
    this.projectionButton = h('button', { class: 'gizmo-button', title: 'Perspective or orthographic (O)', 'aria-label': 'Projection' }, 'Persp');
    this.projectionButton.addEventListener('click', () => this.toggleProjection());
    this.view = new ViewControls(this.store, toolbar.viewSelect, {
      changed: () => {
        this.pushSettings();
        this.showViewHandles();
        this.viewHandles?.place();
      },
      meshesChanged: (meshes) => this.renderer?.setMeshes(meshes),
    });
    const v = this.view;
    this.overlayBar = h('div', { class: 'viewport-bar' }, h('div', { class: 'viewport-tools' },
      this.code.button, this.projectionButton, v.gridButton, v.meshButton, v.meshInput, this.renderPanel.button, toolbar.viewControl));
    el.viewport.append(this.overlayBar, v.slicePanel, v.legend);
    this.camera.onProjection = () => {
      this.projectionButton.textContent = this.camera.projection === 'orthographic' ? 'Ortho' : 'Persp';
      this.projectionButton.title = `${this.camera.projection === 'orthographic' ? 'Orthographic' : 'Perspective'}: switch with O`;
      this.gizmo?.followCamera();
    };
    this.camera.onProjection();
    installKeyboard(this);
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
  readonly addPalette: AddPalette;
  readonly commandPalette: CommandPalette;
  readonly shortcutsOverlay: ShortcutsOverlay;
  /** The add palette's switch while it is open: new nodes go into the selected combiner (null: the default for the selection). */
  private addInside: boolean | null = null;
  private cameraTimer: ReturnType<typeof setTimeout> | undefined;
  /** The add in progress (it waits for the surface under the viewport centre); `idle` waits for it. */
  private adding: Promise<unknown> = Promise.resolve();
  readonly sayWhy = (why: string): void => this.store.say({ kind: 'info', text: why });
  private readonly projectionButton: HTMLButtonElement;
  /** The debug view, grid, slice plane and reference meshes (view state, not in the document). */
  readonly view: ViewControls;
  meshDialog: MeshDialog | null = null;

  /** The distance slice's plane now. */
  get slicePlane(): SlicePlane {
    return this.view.slice;
  }

  /** Switches between perspective and orthographic (O). */
  toggleProjection(): void {
    this.camera.setProjection(this.camera.projection === 'orthographic' ? 'perspective' : 'orthographic');
  }

  /** What the light and slice handles read and write. */
  private readonly viewHandleHost: ViewHandleHost = {
    target: () => this.camera.controls.target.clone(),
    distance: () => this.camera.camera.position.distanceTo(this.camera.controls.target),
    lightDirection: () => [...this.store.doc.render.lightDirection] as [number, number, number],
    setLightDirection: (d) => { this.store.apply('Render: light direction', (doc) => setRender(doc, { lightDirection: d }), 'render:lightDirection'); },
    commit: () => this.store.commit(),
    slice: () => this.view.slice,
    setSlice: (change) => this.view.setSlice(change),
  };

  /** The sun while the Render panel is open, the slice plane's dots in the slice view. */
  private showViewHandles(): void {
    this.viewHandles?.set([
      ...(this.renderPanel.open ? [lightHandle(this.viewHandleHost)] : []),
      ...(this.view.debugView === 7 ? sliceHandles(this.viewHandleHost) : []),
    ]);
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
    const tools = viewportTools({
      viewport: this.el.viewport, overlayBar: this.overlayBar, canvas: this.el.canvas, camera: this.camera, store: this.store,
      flatOf: this.flatOf, setInteracting: (on) => this.setInteracting(on),
    });
    this.gizmo = tools.gizmo;
    this.viewHandles = tools.viewHandles;
    this.handles = tools.handles;
    if (this.gizmo.unavailable) this.store.say({ kind: 'info', text: this.gizmo.unavailable });
    this.showViewHandles();
    new ResizeObserver(() => this.resize()).observe(this.el.viewport);
    this.picker.install();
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
    this.pipeline.environmentShown = null;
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
    this.renderer?.setMeshes(this.view.meshes);
    await this.pipeline.restore();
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
    this.pipeline.pushSettings(this.view);
  }

  /** Compiles if the structure changed, then sends values; runs after every document change. */
  private sync(): void {
    this.modes.showSolo();
    this.pushSettings();
    this.pipeline.sync();
  }

  /** Clicks in the viewport, the point new nodes go to, framing. */
  readonly picker: ViewportPicker;

  /** Selects what is drawn at a viewport point (see ViewportPicker.pickAt). */
  pickAt(clientX: number, clientY: number, additive: boolean): Promise<string | null> {
    return this.picker.pickAt(clientX, clientY, additive);
  }

  /** Milliseconds the last viewport pick took (benchmarks read it), and how many have finished. */
  get lastPickMs(): number { return this.picker.lastPickMs; }
  get picks(): number { return this.picker.picks; }

  /** Points the camera at the selection (F), or at the whole scene. */
  frameSelection(): void {
    this.picker.frameSelection();
  }

  /** Adds a node of `kind` where the person is looking (beside the selection, or inside the combiner the add palette says). */
  addNode(kind: OpKind): Promise<void> {
    return this.addWhereLooking((at, into) => { this.nodes.addNode(kind, at, into); });
  }

  /** Import mesh…: the dialog on `file`, or on one chosen now. */
  readonly importMesh = meshImporter({
    addMesh: (grid, fit) => {
      const error = this.nodes.addMesh(grid);
      if (!error && fit) void this.idle().then(() => this.frameSelection());
      return error;
    },
  });

  /** Adds an instance of a component of the document, as addNode adds a node. */
  addInstance(componentId: string): Promise<void> {
    return this.addWhereLooking((at, into) => { this.nodes.addInstance(componentId, at, into); });
  }

  private addWhereLooking(add: (at: [number, number, number], into: boolean) => void): Promise<void> {
    const into = this.addInside ?? this.nodes.selectionWantsChildren();
    const job = this.adding.then(() => this.picker.lookPoint()).then((at) => add(at, into));
    this.adding = job.catch(() => undefined);
    return job;
  }

  /** The component commands, and the library of components kept across scenes (null until it opens, or without IndexedDB). */
  readonly components: ComponentCommands;
  componentLibrary: ComponentLibrary | null = null;

  /** Downloads the scene as shader code for another tool. */
  exportShader(target: ExportTarget): void {
    downloadShader(this.store, target);
  }

  /** Puts a link that opens this scene on the clipboard and in `lastShareLink`, the last one made. */
  lastShareLink: string | null = null;
  async shareLink(): Promise<void> {
    this.lastShareLink = (await copyShareLink(this.store)) ?? this.lastShareLink;
  }

  /** Whether a node's frame is 2D. */
  private readonly flatOf = (id: string): boolean => this.pipeline.flatOf(id);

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

  /** Duplicates the selection next to itself and selects the copies (no move; scripts and tests). */
  duplicateSelection(): void {
    this.nodes.duplicateSelection();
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
