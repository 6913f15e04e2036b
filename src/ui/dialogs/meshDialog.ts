/**
 * Export → Mesh…: the box (from the scene's bounds, editable), the
 * resolution with what it will cost, the format and colours; then a
 * progress bar with Cancel while a worker (meshWorker.ts) makes the mesh
 * from the scene's JavaScript module and the editor stays usable; then the figures, the
 * mesh drawn over the field, and Download. Nothing here changes the document.
 */
import { compileJs, compileScene, meshAtlasData } from '../../codegen/index.ts';
import { defaultMeshBounds, gridFor, MESH_RESOLUTION, partsOf, withoutInfinite, type Box, type MeshFormat } from '../../mesh/index.ts';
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

/**
 * The formats, with what a file of T triangles and V vertices takes: binary STL 50 bytes a
 * triangle; OBJ about 30 a vertex line and 20 a face line; binary PLY 12 (+3 colour) a vertex
 * and 13 a face; GLB 12 (+12 colour) a vertex and 12 a triangle; 3MF's XML about 55 a vertex
 * and 50 a triangle, zipped to about a third.
 */
const formats: readonly { value: MeshFormat; label: string; colors: boolean; bytes: (t: number, v: number, colors: boolean) => number }[] = [
  { value: 'stl', label: 'Binary STL', colors: false, bytes: (t) => 84 + 50 * t },
  { value: 'obj', label: 'OBJ', colors: false, bytes: (t, v) => 30 * v + 20 * t },
  { value: 'ply', label: 'PLY (with colours)', colors: true, bytes: (t, v, c) => (c ? 15 : 12) * v + 13 * t },
  { value: 'glb', label: 'GLB (glTF, with colours)', colors: true, bytes: (t, v, c) => (c ? 24 : 12) * v + 12 * t },
  { value: '3mf', label: '3MF (3D printing, with colours, z up, millimetres)', colors: true, bytes: (t, v) => (55 * v + 50 * t) / 3 },
];

/** The default resolution aims at about this many triangles: a part prints well, and the file stays small. */
const TRIANGLE_BUDGET = 300_000;
/** The coarse pass the estimate scales up from, in cells along the longest side. */
const PROBE = 24;

export class MeshDialog {
  readonly dialog: HTMLDialogElement;
  private readonly boundsInputs: HTMLInputElement[];
  private readonly resolution: HTMLInputElement;
  private readonly estimate: HTMLElement;
  private readonly format: HTMLSelectElement;
  private readonly colors: HTMLInputElement;
  private readonly edges: HTMLSelectElement;
  private readonly parts: HTMLInputElement;
  private readonly infinite: HTMLInputElement;
  private readonly infiniteNote: HTMLElement;
  private readonly maxTriangles: HTMLInputElement;
  private readonly maxError: HTMLInputElement;
  /** Triangles of the coarse pass (PROBE cells) for the box it was made in, to scale the estimate by. */
  private probe: { key: string; triangles: number } | null = null;
  private probing: Worker | null = null;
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
    this.resolution = h('input', { type: 'number', min: MESH_RESOLUTION.min, max: MESH_RESOLUTION.max, step: 1, value: 128, class: 'number', 'aria-label': 'Resolution' }) as HTMLInputElement;
    this.estimate = h('p', { class: 'muted mesh-estimate' });
    this.format = h('select', { class: 'select', 'aria-label': 'Format' }, ...formats.map((f) => h('option', { value: f.value }, f.label))) as HTMLSelectElement;
    this.colors = h('input', { type: 'checkbox', 'aria-label': 'Vertex colours' }) as HTMLInputElement;
    this.parts = h('input', { type: 'checkbox', 'aria-label': 'One mesh per top-level child' }) as HTMLInputElement;
    this.infinite = h('input', { type: 'checkbox', 'aria-label': 'Include infinite parts' }) as HTMLInputElement;
    this.infiniteNote = h('span', { class: 'muted mesh-infinite' });
    this.maxTriangles = h('input', { type: 'number', min: 4, step: 1000, placeholder: 'all', class: 'number', style: 'width: 6.5em', 'aria-label': 'Most triangles' }) as HTMLInputElement;
    this.maxError = h('input', { type: 'number', min: 0, step: 'any', placeholder: 'none', class: 'number', style: 'width: 5.5em', 'aria-label': 'Largest error' }) as HTMLInputElement;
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
      h('p', { class: 'muted' }, 'A closed, manifold triangle mesh with no degenerate triangle, for 3D printing, game engines and Blender.'),
      h('div', { class: 'mesh-row' }, h('span', { class: 'mesh-label' }, 'Box from'), ...this.boundsInputs.slice(0, 3)),
      h('div', { class: 'mesh-row' }, h('span', { class: 'mesh-label' }, 'to'), ...this.boundsInputs.slice(3)),
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Cells along the longest side'), this.resolution),
      this.estimate,
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Format'), this.format),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.colors, ' Vertex colours (PLY, GLB)')),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.parts, ' One mesh per top-level child (GLB, 3MF)')),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.infinite, ' Include infinite parts, cut by the box'), this.infiniteNote),
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Simplify to at most'), this.maxTriangles, h('span', { class: 'muted' }, 'triangles, within'), this.maxError, h('span', { class: 'muted' }, 'of the surface')),
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Edges'), this.edges),
      // Kept in view at the bottom however small the window: what to do, and how it went.
      h('div', { class: 'mesh-actions' }, h('div', { class: 'mesh-row' }, this.start, this.cancel, this.download), this.progress, this.status));
    close.addEventListener('click', () => this.close());
    this.dialog.addEventListener('close', () => this.close());
    for (const input of [...this.boundsInputs, this.resolution]) input.addEventListener('input', () => { this.showEstimate(); this.preview(); });
    this.resolution.addEventListener('input', () => { this.resolutionChosen = true; });
    this.infinite.addEventListener('change', () => { this.probe = null; this.showEstimate(); });
    this.format.addEventListener('change', () => this.showEstimate());
    this.colors.addEventListener('change', () => this.showEstimate());
    // Any change of a setting makes the last result stale: Download would otherwise give the old file.
    for (const input of [...this.boundsInputs, this.resolution, this.format, this.colors, this.parts, this.edges, this.infinite, this.maxTriangles, this.maxError]) {
      input.addEventListener('input', () => this.invalidate());
      input.addEventListener('change', () => this.invalidate());
    }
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
    this.probe = null;
    this.resolutionChosen = false;
    this.download.disabled = true;
    this.progress.value = 0;
    this.status.textContent = '';
    this.showEstimate();
    this.preview();
    // Not modal: the viewport stays in view (the finished mesh is drawn over the field) and usable.
    if (!this.dialog.open) this.dialog.show();
  }

  /** Whether the person has set the resolution (then it is theirs, not the default). */
  private resolutionChosen = false;

  /** A setting changed after a mesh was made: that mesh is not what Download would now promise. */
  private invalidate(): void {
    if (!this.result) return;
    this.result = null;
    this.download.disabled = true;
    this.status.textContent = 'The settings changed: make the mesh again to download it.';
  }

  /** The scene as it will be meshed: without its infinite parts unless they are asked for. */
  private meshed(): { doc: SceneDocument; left: readonly string[] } {
    if (this.infinite.checked) return { doc: this.host.doc, left: [] };
    // Every keystroke in the box or resolution asks again: the scene's bounds once per document.
    if (this.finite?.from !== this.host.doc) this.finite = { from: this.host.doc, ...withoutInfinite(this.host.doc) };
    return this.finite;
  }

  /** The document without its infinite parts, for the document it was made from. */
  private finite: { from: SceneDocument; doc: SceneDocument; left: readonly string[] } | null = null;

  private close(): void {
    this.stop?.();
    this.probing?.terminate();
    this.probing = null;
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
    if (!Number.isInteger(resolution) || resolution < MESH_RESOLUTION.min || resolution > MESH_RESOLUTION.max) {
      return `The resolution is a whole number from ${MESH_RESOLUTION.min} to ${MESH_RESOLUTION.max}`;
    }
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
    const { left } = this.meshed();
    this.infiniteNote.textContent = left.length === 0 ? '' : this.infinite.checked ? ''
      : `Left out: ${left.join(', ')} (infinite)`;
    if (typeof s === 'string') { this.estimate.textContent = s; return; }
    const { cells, h: cell } = gridFor(s.bounds, s.resolution);
    const key = JSON.stringify([s.bounds, this.infinite.checked]);
    if (this.probe?.key !== key) {
      this.estimate.textContent = `${cells.join(' × ')} cells of ${cell.toPrecision(3)}: estimating…`;
      this.startProbe(key, s.bounds);
      return;
    }
    // The surface's triangles grow with the square of the resolution: the coarse pass's count, scaled.
    const triangles = Math.round(this.probe.triangles * (s.resolution / PROBE) ** 2);
    const vertices = Math.round(triangles / 2);
    const format = formats.find((f) => f.value === this.format.value)!;
    const bytes = format.bytes(triangles, vertices, this.colors.checked && format.colors);
    this.estimate.textContent = `${cells.join(' × ')} cells of ${cell.toPrecision(3)}: about ${triangles.toLocaleString('en')} triangles, `
      + `${(bytes / 1048576).toFixed(1)} MB as ${format.value.toUpperCase()}`
      + (triangles > TRIANGLE_BUDGET ? '; simplify below to make it smaller' : '');
  }

  /** Meshes the box coarsely in a worker, to estimate from (and to choose the default resolution by). */
  private startProbe(key: string, bounds: Box): void {
    this.probing?.terminate();
    const doc = this.meshed().doc;
    const worker = new Worker(new URL('./meshWorker.ts', import.meta.url), { type: 'module' });
    this.probing = worker;
    worker.onmessage = (e: MessageEvent<MeshWorkerMessage>) => {
      if (e.data.kind === 'progress') return;
      worker.terminate();
      if (this.probing !== worker) return;
      this.probing = null;
      if (e.data.kind !== 'done') { this.estimate.textContent = `No estimate: ${e.data.kind === 'failed' ? e.data.message : 'no answer'}`; return; }
      this.probe = { key, triangles: Math.max(1, e.data.triangles) };
      if (!this.resolutionChosen) {
        // The resolution that makes about TRIANGLE_BUDGET triangles, to a multiple of 8, within 48 to 256.
        const best = PROBE * Math.sqrt(TRIANGLE_BUDGET / this.probe.triangles);
        this.resolution.value = String(Math.max(48, Math.min(256, Math.round(best / 8) * 8)));
      }
      this.showEstimate();
      this.preview();
    };
    worker.postMessage({
      parts: [{ name: 'probe', source: compileJs(doc), wgsl: '', atlas: meshAtlasData(visibleScene(doc)) }],
      bounds, resolution: PROBE, format: 'stl', colors: false, sharp: false, cpu: true,
    } satisfies MeshJob);
  }

  private async run(): Promise<void> {
    const s = this.settings();
    if (typeof s === 'string') { this.status.textContent = s; return; }
    const format = this.format.value as MeshFormat;
    const { doc, left } = this.meshed();
    const most = this.maxTriangles.value.trim() === '' ? undefined : Number(this.maxTriangles.value);
    const within = this.maxError.value.trim() === '' ? undefined : Number(this.maxError.value);
    if ((most !== undefined && !(most >= 4)) || (within !== undefined && !(within >= 0))) {
      this.status.textContent = 'Simplify to 4 triangles or more, within an error of 0 or more (or leave them empty)';
      return;
    }
    const job: MeshJob = {
      parts: ((format === 'glb' || format === '3mf') && this.parts.checked ? partsOf(doc) : [{ name: doc.root.name, doc }])
        .map((p) => ({ name: p.name, source: compileJs(p.doc), wgsl: compileScene(p.doc, { values: 'inline' }).wgsl, atlas: meshAtlasData(visibleScene(p.doc)) })),
      bounds: s.bounds, resolution: s.resolution, format,
      colors: format === '3mf' || (this.colors.checked && formats.find((f) => f.value === format)!.colors),
      sharp: this.edges.value === 'sharp',
      ...(most === undefined && within === undefined ? {} : { simplify: { maxTriangles: most, maxError: within } }),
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
      + (r.simplified ? `simplified from ${r.simplified.before.toLocaleString('en')} triangles, within ${r.simplified.error.toPrecision(2)} of the full mesh; ` : '')
      + (left.length > 0 ? `left out ${left.join(', ')} (infinite); ` : '')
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
