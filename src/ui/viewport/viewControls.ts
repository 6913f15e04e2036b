/**
 * The view's own state and its controls over the viewport (none of it is in
 * the document): the debug view and its legend, the world grid, the
 * distance-slice plane and its panel, and the reference meshes shown with
 * the scene. `changed` tells the editor to push the settings to the renderer.
 */
import { AO_TAPS, COST_VIEW_PRIMITIVES, SHADOW_STEPS, type ReferenceMesh } from '../../renderer/index.ts';
import { h } from '../dom.ts';
import { loadReferenceFile } from './referenceMesh.ts';
import type { Store } from '../pipeline/store.ts';
import { sliceAxis, type SlicePlane } from './viewHandles.ts';

export interface ViewControlsHost {
  /** The view settings changed: push them (and the handles that show them). */
  changed(): void;
  /** The meshes to draw with the scene changed. */
  meshesChanged(meshes: readonly ReferenceMesh[]): void;
}

export class ViewControls {
  debugView = 0;
  grid = false;
  slice: SlicePlane = { normal: [0, 0, 1], offset: 0, spacing: 0.1 };
  readonly gridButton: HTMLButtonElement;
  readonly meshButton: HTMLButtonElement;
  readonly meshInput: HTMLInputElement;
  /** The colour ramp's legend, for the step-count and cost views. */
  readonly legend = h('div', { class: 'view-legend', hidden: '' });
  readonly slicePanel: HTMLElement;
  private showSlice: () => void = () => {};
  /** Reference meshes shown with the scene (this session only). */
  private referenceMeshes: readonly ReferenceMesh[] = [];
  /** The mesh dialog's finished mesh, drawn over the field while the dialog is open. */
  private meshPreview: readonly ReferenceMesh[] = [];

  constructor(private readonly store: Store, private readonly viewSelect: HTMLSelectElement, private readonly host: ViewControlsHost) {
    this.gridButton = h('button', { class: 'gizmo-button', title: 'World grid over the picture (G)', 'aria-pressed': 'false' }, 'Grid');
    this.gridButton.addEventListener('click', () => this.setGrid(!this.grid));
    this.meshButton = h('button', { class: 'gizmo-button', title: 'Show a reference mesh (glTF or OBJ) with the scene, for scale or tracing; Export → Mesh makes one from the scene' }, 'Ref. mesh…');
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
    this.slicePanel = this.buildSlicePanel();
  }

  setGrid(on: boolean): void {
    this.grid = on;
    this.gridButton.setAttribute('aria-pressed', String(on));
    this.host.changed();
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
    this.slicePanel.hidden = view !== 7;
    this.host.changed();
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
    this.host.changed();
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
    const panel = h('div', { class: 'slice-panel', role: 'group', 'aria-label': 'Distance slice', hidden: '' },
      h('span', {}, 'Slice'), axis, offset, offsetText, spacing);
    this.showSlice();
    return panel;
  }

  /** Every mesh drawn with the scene: the reference meshes and the mesh dialog's result. */
  get meshes(): readonly ReferenceMesh[] {
    return [...this.referenceMeshes, ...this.meshPreview];
  }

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

  setReferenceMeshes(meshes: readonly ReferenceMesh[]): void {
    this.referenceMeshes = meshes;
    this.host.meshesChanged(this.meshes);
    this.meshButton.textContent = meshes.length > 0 ? 'Ref. mesh ✕' : 'Ref. mesh…';
    this.meshButton.title = meshes.length > 0 ? 'Remove the reference mesh' : 'Show a reference mesh (glTF or OBJ) with the scene, for scale or tracing';
  }

  /** The mesh dialog's preview (its box, then its mesh), or none. */
  setMeshPreview(meshes: readonly ReferenceMesh[]): void {
    this.meshPreview = meshes;
    this.host.meshesChanged(this.meshes);
  }
}
