/**
 * Export → Mesh…: the box (from the scene's bounds, editable), the
 * resolution with what it will cost, the format and colours; then a
 * progress bar with Cancel while a worker (meshWorker.ts) makes the mesh
 * from the scene's JavaScript module and the editor stays usable; then the figures, the
 * mesh drawn over the field, and Download. Nothing here changes the document.
 */
import { compileJs, compileScene, meshAtlasData } from '../../codegen/index.ts';
import { defaultMeshBounds, gridFor, partsOf, type Box, type MeshFormat } from '../../mesh/index.ts';
import type { MeshJob, MeshWorkerMessage } from './meshWorker.ts';
import type { ReferenceMesh } from '../../renderer/index.ts';
import { visibleScene, type SceneDocument } from '../../scene/index.ts';
import { downloadText, h } from '../dom.ts';

export interface MeshDialogHost {
  readonly doc: SceneDocument;
  readonly name: string;
  /** Draws these over the field (the box, and the finished mesh); an empty list removes them. */
  showPreview(meshes: readonly ReferenceMesh[]): void;
}

const formats: readonly { value: MeshFormat; label: string; colors: boolean }[] = [
  { value: 'stl', label: 'Binary STL (3D printing)', colors: false },
  { value: 'obj', label: 'OBJ', colors: false },
  { value: 'ply', label: 'PLY (with colours)', colors: true },
  { value: 'glb', label: 'GLB (glTF, with colours)', colors: true },
];

export class MeshDialog {
  readonly dialog: HTMLDialogElement;
  private readonly boundsInputs: HTMLInputElement[];
  private readonly resolution: HTMLInputElement;
  private readonly estimate: HTMLElement;
  private readonly format: HTMLSelectElement;
  private readonly colors: HTMLInputElement;
  private readonly edges: HTMLSelectElement;
  private readonly parts: HTMLInputElement;
  private readonly start: HTMLButtonElement;
  private readonly cancel: HTMLButtonElement;
  private readonly download: HTMLButtonElement;
  private readonly progress: HTMLProgressElement;
  private readonly status: HTMLElement;
  /** Ends the running export (Cancel, Close). */
  private stop: (() => void) | null = null;
  private result: { bytes: Uint8Array; format: MeshFormat } | null = null;
  /** The finished mesh as drawn over the field. */
  private made: ReferenceMesh | null = null;

  constructor(private readonly host: MeshDialogHost) {
    const close = h('button', { class: 'button', type: 'button' }, 'Close');
    this.boundsInputs = ['min x', 'min y', 'min z', 'max x', 'max y', 'max z'].map((label) =>
      h('input', { type: 'number', step: 'any', class: 'number mesh-bound', 'aria-label': `Bounds ${label}` }) as HTMLInputElement);
    this.resolution = h('input', { type: 'number', min: 8, max: 512, step: 1, value: 128, class: 'number', 'aria-label': 'Resolution' }) as HTMLInputElement;
    this.estimate = h('p', { class: 'muted mesh-estimate' });
    this.format = h('select', { class: 'select', 'aria-label': 'Format' }, ...formats.map((f) => h('option', { value: f.value }, f.label))) as HTMLSelectElement;
    this.colors = h('input', { type: 'checkbox', 'aria-label': 'Vertex colours' }) as HTMLInputElement;
    this.parts = h('input', { type: 'checkbox', 'aria-label': 'One mesh per top-level child' }) as HTMLInputElement;
    this.edges = h('select', { class: 'select', 'aria-label': 'Edges' },
      h('option', { value: 'sharp' }, 'Sharp: vertices moved onto creases'),
      h('option', { value: 'smooth' }, 'Smooth: vertices on grid edges only')) as HTMLSelectElement;
    this.start = h('button', { class: 'button primary', type: 'button' }, 'Make the mesh') as HTMLButtonElement;
    this.cancel = h('button', { class: 'button', type: 'button', disabled: true }, 'Cancel') as HTMLButtonElement;
    this.download = h('button', { class: 'button', type: 'button', disabled: true }, 'Download') as HTMLButtonElement;
    this.progress = h('progress', { max: 1, value: 0, 'aria-label': 'Meshing progress', class: 'mesh-progress' }) as HTMLProgressElement;
    this.status = h('p', { class: 'mesh-status', role: 'status' });
    this.dialog = h('dialog', { class: 'scenes-dialog mesh-dialog', 'aria-label': 'Export mesh' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Export a mesh'), close),
      h('p', { class: 'muted' }, 'A closed, manifold triangle mesh, for 3D printing, game engines and Blender. The box cuts infinite parts (a ground) and closes them.'),
      h('div', { class: 'mesh-row' }, h('span', { class: 'mesh-label' }, 'Box from'), ...this.boundsInputs.slice(0, 3)),
      h('div', { class: 'mesh-row' }, h('span', { class: 'mesh-label' }, 'to'), ...this.boundsInputs.slice(3)),
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Cells along the longest side'), this.resolution),
      this.estimate,
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Format'), this.format),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.colors, ' Vertex colours (PLY, GLB)')),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.parts, ' One mesh per top-level child (GLB)')),
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Edges'), this.edges),
      // Kept in view at the bottom however small the window: what to do, and how it went.
      h('div', { class: 'mesh-actions' }, h('div', { class: 'mesh-row' }, this.start, this.cancel, this.download), this.progress, this.status));
    close.addEventListener('click', () => this.close());
    this.dialog.addEventListener('close', () => this.close());
    for (const input of [...this.boundsInputs, this.resolution]) input.addEventListener('input', () => { this.showEstimate(); this.preview(); });
    this.start.addEventListener('click', () => void this.run());
    this.cancel.addEventListener('click', () => this.stop?.());
    this.download.addEventListener('click', () => {
      if (!this.result) return;
      const base = this.host.name.replace(/[^A-Za-z0-9 _-]+/g, '').trim() || 'scene';
      downloadText(`${base}.${this.result.format}`, this.result.bytes, 'application/octet-stream');
    });
    document.body.append(this.dialog);
  }

  open(): void {
    const b = defaultMeshBounds(this.host.doc) ?? { min: [-2, -2, -2], max: [2, 2, 2] };
    [...b.min, ...b.max].forEach((x, i) => { this.boundsInputs[i]!.value = String(Number(x.toFixed(3))); });
    this.result = null;
    this.made = null;
    this.download.disabled = true;
    this.progress.value = 0;
    this.status.textContent = '';
    this.showEstimate();
    this.preview();
    // Not modal: the viewport stays in view (the finished mesh is drawn over the field) and usable.
    if (!this.dialog.open) this.dialog.show();
  }

  private close(): void {
    this.stop?.();
    this.made = null;
    this.host.showPreview([]);
    if (this.dialog.open) this.dialog.close();
  }

  /** The box and resolution as entered, or a reason they are not usable. */
  private settings(): { bounds: Box; resolution: number } | string {
    const v = this.boundsInputs.map((i) => Number(i.value));
    if (!v.every(Number.isFinite)) return 'Every bound must be a number';
    if (v[0]! >= v[3]! || v[1]! >= v[4]! || v[2]! >= v[5]!) return 'Each minimum must be below its maximum';
    const resolution = Number(this.resolution.value);
    if (!Number.isInteger(resolution) || resolution < 8 || resolution > 512) return 'The resolution is a whole number from 8 to 512';
    return { bounds: { min: [v[0]!, v[1]!, v[2]!], max: [v[3]!, v[4]!, v[5]!] }, resolution };
  }

  /** The box as entered (its twelve edges as thin bars), and the finished mesh, over the field. */
  private preview(): void {
    const s = this.settings();
    const box = typeof s === 'string' ? [] : [boxOutline(s.bounds)];
    this.host.showPreview(this.made ? [...box, this.made] : box);
  }

  private showEstimate(): void {
    const s = this.settings();
    if (typeof s === 'string') { this.estimate.textContent = s; return; }
    const { cells, h: cell } = gridFor(s.bounds, s.resolution);
    // Marching tetrahedra makes about four triangles per cell a surface crosses; a surface as large as
    // the box's biggest face crosses that many cells. 18 bytes a triangle (indices, and half a vertex).
    const sides = [...cells].sort((a, b) => b - a);
    const triangles = Math.round(sides[0]! * sides[1]! * 4);
    this.estimate.textContent = `${cells.join(' × ')} cells of ${cell.toPrecision(3)}: about ${triangles.toLocaleString('en')} triangles `
      + `(${(triangles * 18 / 1048576).toFixed(1)} MB) for each surface as large as the box's biggest face`;
  }

  private async run(): Promise<void> {
    const s = this.settings();
    if (typeof s === 'string') { this.status.textContent = s; return; }
    const format = this.format.value as MeshFormat;
    const job: MeshJob = {
      parts: (format === 'glb' && this.parts.checked ? partsOf(this.host.doc) : [{ name: this.host.doc.root.name, doc: this.host.doc }])
        .map((p) => ({ name: p.name, source: compileJs(p.doc), wgsl: compileScene(p.doc, { values: 'inline' }).wgsl, atlas: meshAtlasData(visibleScene(p.doc)) })),
      bounds: s.bounds, resolution: s.resolution, format,
      colors: this.colors.checked && formats.find((f) => f.value === format)!.colors,
      sharp: this.edges.value === 'sharp',
    };
    this.start.disabled = true;
    this.cancel.disabled = false;
    this.download.disabled = true;
    this.result = null;
    this.progress.value = 0;
    this.status.textContent = 'Meshing…';
    this.made = null;
    this.preview();
    const t0 = performance.now();
    // The whole export runs in a worker: the editor stays usable, and Cancel ends the worker.
    const worker = new Worker(new URL('./meshWorker.ts', import.meta.url), { type: 'module' });
    const finished = new Promise<MeshWorkerMessage | null>((resolve) => {
      worker.onmessage = (e: MessageEvent<MeshWorkerMessage>) => {
        if (e.data.kind === 'progress') this.progress.value = e.data.done;
        else resolve(e.data);
      };
      worker.onerror = (e) => resolve({ kind: 'failed', message: e.message || 'the mesh worker stopped' });
      this.stop = () => resolve(null);
    });
    worker.postMessage(job);
    const r = await finished;
    worker.terminate();
    this.stop = null;
    this.start.disabled = false;
    this.cancel.disabled = true;
    if (!r) {
      this.progress.value = 0;
      this.status.textContent = 'Cancelled: nothing was made, and the scene is as it was.';
      return;
    }
    if (r.kind !== 'done') {
      this.progress.value = 0;
      this.status.textContent = `The mesh could not be made: ${r.kind === 'failed' ? r.message : 'no answer'}`;
      return;
    }
    const seconds = (performance.now() - t0) / 1000;
    this.result = { bytes: r.bytes, format };
    this.download.disabled = false;
    this.status.textContent = `${r.parts > 1 ? `${r.parts} parts, ` : ''}${r.triangles.toLocaleString('en')} triangles, ${r.vertices.toLocaleString('en')} vertices, `
      + `${seconds.toFixed(1)} s, field by ${r.evaluator}; ${r.samplesEvaluated.toLocaleString('en')} samples evaluated, ${r.samplesSkipped.toLocaleString('en')} skipped; `
      + (r.sharp ? `${r.sharp.edges.toLocaleString('en')} vertices on edges, ${r.sharp.corners} on corners; ` : '')
      + `watertight: ${r.watertight ? 'yes' : 'no'}, manifold: ${r.manifold ? 'yes' : 'no'}; ${(r.bytes.byteLength / 1024).toFixed(0)} KB`;
    this.made = previewOf(r.positions, r.indices);
    this.preview();
  }
}

/** The mesh as the renderer's reference triangles (unindexed, with face normals). */
function previewOf(p: Float32Array, ix: Uint32Array): ReferenceMesh {
  const positions = new Float32Array(ix.length * 3), normals = new Float32Array(ix.length * 3);
  for (let t = 0; t < ix.length / 3; t++) {
    const [a, b, c] = [ix[t * 3]!, ix[t * 3 + 1]!, ix[t * 3 + 2]!];
    const u = [0, 1, 2].map((k) => p[b * 3 + k]! - p[a * 3 + k]!), w = [0, 1, 2].map((k) => p[c * 3 + k]! - p[a * 3 + k]!);
    const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
    const l = Math.hypot(...n) || 1;
    [a, b, c].forEach((v, k) => {
      for (let x = 0; x < 3; x++) { positions[(t * 3 + k) * 3 + x] = p[v * 3 + x]!; normals[(t * 3 + k) * 3 + x] = n[x]! / l; }
    });
  }
  return { positions, normals, color: [0.85, 0.85, 0.9] };
}

/** A box's twelve edges as square bars a few thousandths of its size thick, with face normals. */
export function boxOutline(b: Box): ReferenceMesh {
  const size = Math.max(...[0, 1, 2].map((a) => b.max[a]! - b.min[a]!));
  const t = size * 0.003;
  const positions: number[] = [], normals: number[] = [];
  const corner = (k: number) => [0, 1, 2].map((a) => ((k >> a) & 1 ? b.max[a]! : b.min[a]!));
  for (let k = 0; k < 8; k++) for (let a = 0; a < 3; a++) {
    if ((k >> a) & 1) continue;
    // The edge from corner k along axis a: a bar of half-width t round it.
    const p = corner(k), q = corner(k | (1 << a));
    const lo = p.map((x) => x - t), hi = q.map((x) => x + t);
    for (let axis = 0; axis < 3; axis++) for (const side of [0, 1]) {
      const u = (axis + 1) % 3, v = (axis + 2) % 3;
      const at = (du: number, dv: number) => {
        const x = [0, 0, 0];
        x[axis] = side ? hi[axis]! : lo[axis]!;
        x[u] = du ? hi[u]! : lo[u]!;
        x[v] = dv ? hi[v]! : lo[v]!;
        return x;
      };
      const quad = side ? [at(0, 0), at(1, 0), at(1, 1), at(0, 0), at(1, 1), at(0, 1)] : [at(0, 0), at(1, 1), at(1, 0), at(0, 0), at(0, 1), at(1, 1)];
      const n = [0, 0, 0];
      n[axis] = side ? 1 : -1;
      for (const x of quad) { positions.push(...x); normals.push(...n); }
    }
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), color: [1, 0.62, 0.15] };
}
