/**
 * The editor: wires the store, panels, camera and renderer together and
 * carries out the flow of one edit (DESIGN.md): an edit changes the document;
 * codegen checks its structure key; unchanged structure only repacks values,
 * a new structure compiles and swaps the pipeline when ready.
 */
import { exportShader, nodeBounds, packValues, pickIdsOf, prepareScene, type CompiledScene, type ExportTarget } from '../codegen/index.ts';
import { defaultParams, getModifier, getOp, type OpKind } from '../ops/index.ts';
import {
  addModifier, addNode, copyNodes, setHidden, shownScene, soloScene, walk, deleteNode, duplicateNodes, findNode, findParent, groupNodes, insertNodes, makeNode, parseClipboard, shareFragment,
  countNodes, setRender, typecheckScene, valueDiagnostics, withFreshIds, type Environment, type SceneDocument, type SceneNode,
} from '../scene/index.ts';
import {
  AO_TAPS, COST_VIEW_PRIMITIVES, loadEnvironment, Renderer, requestGpu, PresentationError, SHADOW_STEPS, ShaderCompileError, WebGpuUnavailableError, type EnvironmentMap, type ReferenceMesh,
} from '../renderer/index.ts';
import { CodePanel } from './codePanel.ts';
import { DiagnosticsPanel } from './diagnosticsPanel.ts';
import { downloadText, h } from './dom.ts';
import { Vector3 } from 'three';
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
    new Outliner(el.outliner, this.store, {
      delete: (id) => this.deleteNode(id),
      deleteSelection: () => this.deleteSelection(),
      duplicate: () => this.duplicateSelection(),
      group: (kind) => this.groupSelection(kind),
      addModifier: (kind) => this.addModifierToSelection(kind),
      toggleHidden: (ids) => this.toggleHidden(ids),
      toggleSolo: () => this.toggleSolo(),
    });
    new Inspector(el.inspector, this.store);
    this.files = new SceneFiles(this.store);
    const toolbar = new Toolbar(el.toolbar, this.store, {
      add: (kind) => this.addNode(kind),
      scenes: () => this.showScenes?.(),
      exportShader: (target) => this.exportShader(target),
      exportMesh: () => {
        const store = this.store;
        this.meshDialog ??= new MeshDialog({
          get doc() { return store.doc; },
          get name() { return store.name; },
          showPreview: (meshes) => { this.meshPreview = meshes; this.pushMeshes(); },
        });
        this.meshDialog.open();
      },
      shareLink: () => void this.shareLink(),
      embed: () => (this.embedDialog ??= new EmbedDialog(this.store)).open(),
      open: () => void this.files.open(),
      save: (as) => void (as ? this.files.saveAs() : this.files.save()),
      deleteSelection: () => this.deleteSelection(),
      setDebugView: (v) => this.setDebugView(v),
    });
    this.files.onChange = () => toolbar.showFile(this.store.name, this.files.name, this.files.dirty);
    this.files.onChange();
    this.camera = new ViewportCamera(el.canvas, doc.camera);
    this.camera.controls.addEventListener('start', () => this.setInteracting(true));
    this.camera.controls.addEventListener('end', () => this.setInteracting(false));
    this.camera.onChange = () => {
      this.renderer?.setCamera(this.camera.uniforms());
      if (this.viewHandles) this.viewHandles.place();
      else this.gizmo?.render();
    };
    this.store.subscribe((e) => {
      if (e === 'document' || e === 'opened') this.viewHandles?.place();
      if (e === 'document') this.sync();
      if (e === 'selection') this.pushHighlight();
      if (e === 'solo') this.sync();
      if (e === 'opened') this.camera.setState(this.store.doc.camera);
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
    this.renderer.setScene(compiled, values).then(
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

  /** Where new nodes go: into the selected combiner, or after the selected node in its parent (default: the root's end). */
  private insertionPoint(): { parent: SceneNode; index: number | undefined } {
    const doc = this.store.doc;
    const selected = this.store.selection ? findNode(doc.root, this.store.selection) : null;
    if (selected && getOp(selected.kind).category === 'combiner') return { parent: selected, index: undefined };
    const parent = selected ? findParent(doc.root, selected.id) : null;
    if (!selected || !parent) return { parent: doc.root, index: undefined };
    return { parent, index: parent.children.findIndex((c) => c.id === selected.id) + 1 };
  }

  addNode(kind: OpKind): void {
    const doc = this.store.doc;
    const { parent } = this.insertionPoint();
    const category = getOp(kind).category;
    const made = makeNode(doc, kind, undefined, {
      position: category === 'combiner' ? [0, 0, 0] : [0, 0.5, 0], rotation: [0, 0, 0], scale: 1,
    });
    // A 2D shape added where a 3D field goes comes extruded, so it shows at once.
    const wants3d = typecheckScene(doc).nodes.get(parent.id)?.core !== 'sdf2';
    const node = category === 'primitive2d' && wants3d
      ? { ...made, modifiers: [{ kind: 'extrude' as const, params: defaultParams(getModifier('extrude')) }] }
      : made;
    if (this.store.apply(`Add ${getOp(kind).label}`, (d) => addNode(d, parent.id, node)) === null) this.store.select(node.id);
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

  deleteNode(id: string): void {
    const parent = findParent(this.store.doc.root, id);
    if (this.store.apply('Delete', (d) => deleteNode(d, id)) === null) this.store.select(parent?.id ?? null);
  }

  /** Deletes every selected node (not the root) as one undo step. */
  deleteSelection(): void {
    const ids = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (ids.length <= 1) {
      if (ids[0]) this.deleteNode(ids[0]);
      return;
    }
    const parent = findParent(this.store.doc.root, ids.at(-1)!);
    const error = this.store.apply(`Delete ${ids.length} nodes`, (d) => ids.reduce<ReturnType<typeof deleteNode>>(
      (r, id) => (r.ok && findNode(r.doc.root, id) ? deleteNode(r.doc, id) : r), { ok: true, doc: d }));
    if (error === null) this.store.select(parent && findNode(this.store.doc.root, parent.id) ? parent.id : null);
  }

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

  /**
   * Puts the selected siblings into a new combiner where the first was, and
   * selects it: Ctrl+G makes a union; the node menu's "Wrap in" any combiner.
   */
  groupSelection(kind: OpKind = 'union'): void {
    const ids = this.store.selected;
    if (ids.length === 0) return;
    const op = getOp(kind);
    const group = makeNode(this.store.doc, kind, kind === 'union' ? 'Group' : op.label);
    const what = ids.length === 1 ? 'the node' : `${ids.length} nodes`;
    const label = kind === 'union' ? `Group ${what}` : `Wrap ${what} in ${op.label}`;
    if (this.store.apply(label, (d) => groupNodes(d, ids, group)) === null) this.store.select(group.id);
  }

  /** Adds a modifier (defaults) to the end of every selected node's stack, as one step. */
  addModifierToSelection(kind: string): void {
    const ids = this.store.selected;
    if (ids.length === 0) return;
    const label = `Add ${getModifier(kind).label}`;
    this.store.apply(label, (d) => ids.reduce<ReturnType<typeof addModifier>>((r, id) => (r.ok ? addModifier(r.doc, id, kind) : r), { ok: true, doc: d }));
  }

  /** Hides the selection, or shows it when all of it is hidden (H). */
  toggleHidden(ids: readonly string[] = this.store.selected): void {
    const doc = this.store.doc;
    const nodes = ids.filter((id) => id !== doc.root.id).map((id) => findNode(doc.root, id)).filter((n): n is SceneNode => n !== null);
    if (nodes.length === 0) return;
    const hide = !nodes.every((n) => n.hidden);
    const what = nodes.length === 1 ? nodes[0]!.name : `${nodes.length} nodes`;
    this.store.apply(`${hide ? 'Hide' : 'Show'} ${what}`, (d) => setHidden(d, nodes.map((n) => n.id), hide));
  }

  /** Shows every hidden node, as one step (Alt+H). */
  showAll(): void {
    const hidden: string[] = [];
    walk(this.store.doc.root, (n) => { if (n.hidden) hidden.push(n.id); });
    if (hidden.length > 0) this.store.apply('Show all', (d) => setHidden(d, hidden, false));
  }

  /** Shows only the selection (Shift+H); again, or with nothing selected, shows everything. */
  toggleSolo(): void {
    const sel = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    const same = sel.length === this.store.solo.length && sel.every((id) => this.store.solo.includes(id));
    this.store.setSolo(same ? [] : sel);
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

  /** Duplicates the selection next to itself and selects the copies (Shift+D). */
  duplicateSelection(): void {
    const ids = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (ids.length === 0) return;
    let made: readonly string[] = [];
    const error = this.store.apply(ids.length === 1 ? 'Duplicate' : `Duplicate ${ids.length} nodes`, (d) => {
      const r = duplicateNodes(d, ids);
      if (r.ok) made = r.ids ?? [];
      return r;
    });
    if (error === null) this.store.selectMany(made);
  }


  /** Pastes clipboard text holding copied nodes where new nodes go; returns false when the text is not nodes. */
  pasteNodes(text: string): boolean {
    const parsed = parseClipboard(text);
    if (!parsed.ok) {
      if (text.includes('isoform-nodes')) this.store.say({ kind: 'error', text: `Paste: ${parsed.error}` });
      return false;
    }
    const { parent, index } = this.insertionPoint();
    const nodes = withFreshIds(this.store.doc, parsed.nodes);
    const label = nodes.length === 1 ? `Paste ${nodes[0]!.name}` : `Paste ${nodes.length} nodes`;
    if (this.store.apply(label, (d) => insertNodes(d, parent.id, nodes, index)) === null) this.store.selectMany(nodes.map((n) => n.id));
    return true;
  }

  private readonly shortcutsOverlay = new ShortcutsOverlay();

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
      const text = e.clipboardData?.getData('text/plain');
      if (text && this.pasteNodes(text)) e.preventDefault();
    });
    window.addEventListener('keydown', (e) => {
      const target = e.target as HTMLElement;
      const mod = e.ctrlKey || e.metaKey;
      // Saving and opening work from anywhere, fields included.
      if (mod && (e.key.toLowerCase() === 's' || e.key.toLowerCase() === 'o')) {
        e.preventDefault();
        if (e.key.toLowerCase() === 'o') void this.files.open();
        else void (e.shiftKey ? this.files.saveAs() : this.files.save());
        return;
      }
      if (target.closest('input, select, textarea')) return;
      if (mod && e.key.toLowerCase() === 'z') {
        e.preventDefault();
        if (e.shiftKey) this.store.redo();
        else this.store.undo();
      } else if (!mod && e.key.toLowerCase() === 'h') {
        e.preventDefault();
        if (e.altKey) this.showAll();
        else if (e.shiftKey) this.toggleSolo();
        else this.toggleHidden();
      } else if (mod && e.key.toLowerCase() === 'g') {
        e.preventDefault();
        this.groupSelection();
      } else if (mod && e.key.toLowerCase() === 'y') {
        e.preventDefault();
        this.store.redo();
      } else if (e.key === 'Escape' && !document.querySelector('dialog[open], .menu:not([hidden])')) {
        if (!this.gizmo?.cancelDrag()) this.store.select(null);
      } else if (!mod && !e.altKey && this.gizmo && ['w', 'e', 'r', 'q'].includes(e.key.toLowerCase())) {
        const k = e.key.toLowerCase();
        if (k === 'q') this.gizmo.toggleSpace();
        else this.gizmo.setMode(k === 'w' ? 'translate' : k === 'e' ? 'rotate' : 'scale');
      } else if (!mod && !e.altKey && !e.shiftKey && e.key.toLowerCase() === 'o') {
        this.toggleProjection();
      } else if (!mod && !e.altKey && !e.shiftKey && e.key.toLowerCase() === 'g') {
        this.setGrid(!this.grid);
      } else if (e.key === '?') {
        this.shortcutsOverlay.toggle();
      } else if (!mod && !e.shiftKey && e.key.toLowerCase() === 'f') {
        this.frameSelection();
      } else if (!mod && e.shiftKey && e.key.toLowerCase() === 'd') {
        e.preventDefault();
        this.duplicateSelection();
      } else if ((e.key === 'Delete' || e.key === 'Backspace') && this.store.selection) {
        e.preventDefault();
        this.deleteSelection();
      }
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
