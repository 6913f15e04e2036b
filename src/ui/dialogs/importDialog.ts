/**
 * Import mesh…: a mesh file (STL, OBJ, PLY, glTF) as an imported-mesh node
 * (docs/import.md). The dialog says what the file holds (triangles, closed
 * or not, its box) and what each resolution costs (grid, memory, time), and
 * runs the work in a worker with a progress bar and Cancel. The node keeps
 * the file's coordinates; "Fit the view" frames it.
 */
import { gridCost, MAX_FILE_BYTES, MESH_EXTENSIONS } from '../../import/index.ts';
import { gridCell, type MeshGrid } from '../../scene/index.ts';
import { h, pickFile } from '../dom.ts';
import type { ImportMessage, ImportRequest } from './importWorker.ts';

export interface ImportDialogHost {
  /** Adds the node (one undo step) and selects it; returns why it could not, or null. */
  addMesh(grid: MeshGrid, fit: boolean): string | null;
}

/** The resolutions offered: samples along the grid's longest side. */
export const IMPORT_RESOLUTIONS = [64, 96, 128, 192, 256] as const;
/**
 * Milliseconds per grid sample on this project's two-core test machine, roughly: 9.7 s for the
 * 124 × 128 × 68 grid of a 100,000-triangle torus knot (BENCH=import). Most of it is the samples
 * near the surface, so a mesh with more surface in its box takes longer.
 */
const MS_PER_SAMPLE = 0.009;

export class ImportDialog {
  readonly dialog: HTMLDialogElement;
  private readonly fileLine: HTMLElement;
  private readonly facts: HTMLElement;
  private readonly resolution: HTMLSelectElement;
  private readonly fit: HTMLInputElement;
  private readonly start: HTMLButtonElement;
  private readonly cancel: HTMLButtonElement;
  private readonly progress: HTMLProgressElement;
  private readonly status: HTMLElement;
  private worker: Worker | null = null;
  private stop: (() => void) | null = null;
  private read: Extract<ImportMessage, { kind: 'read' }> | null = null;
  private file: { name: string; bytes: Uint8Array } | null = null;

  constructor(private readonly host: ImportDialogHost) {
    const close = h('button', { class: 'button', type: 'button' }, 'Close');
    this.fileLine = h('p', { class: 'muted' });
    this.facts = h('p', { class: 'import-facts', role: 'status', 'aria-label': 'What the file holds' });
    this.resolution = h('select', { class: 'select', 'aria-label': 'Resolution' }) as HTMLSelectElement;
    this.fit = h('input', { type: 'checkbox', checked: '', 'aria-label': 'Fit the view to it' }) as HTMLInputElement;
    this.start = h('button', { class: 'button primary', type: 'button', disabled: true }, 'Import') as HTMLButtonElement;
    this.cancel = h('button', { class: 'button', type: 'button', disabled: true }, 'Cancel') as HTMLButtonElement;
    this.progress = h('progress', { max: 1, value: 0, 'aria-label': 'Import progress', class: 'mesh-progress' }) as HTMLProgressElement;
    this.status = h('p', { class: 'mesh-status', role: 'status', 'aria-label': 'Import status' });
    this.dialog = h('dialog', { class: 'scenes-dialog mesh-dialog', 'aria-label': 'Import mesh' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Import a mesh'), close),
      this.fileLine,
      this.facts,
      h('div', { class: 'mesh-row' }, h('label', { class: 'mesh-label' }, 'Samples along the longest side'), this.resolution),
      h('div', { class: 'mesh-row' }, h('label', { class: 'inline-label' }, this.fit, ' Fit the view to it')),
      h('p', { class: 'muted' }, 'The mesh keeps the file\'s coordinates and becomes a shape like any other: move it, blend it, carve it, round it.'),
      h('div', { class: 'mesh-actions' }, h('div', { class: 'mesh-row' }, this.start, this.cancel), this.progress, this.status));
    close.addEventListener('click', () => this.close());
    this.dialog.addEventListener('close', () => this.close());
    this.start.addEventListener('click', () => void this.build());
    this.cancel.addEventListener('click', () => this.stop?.());
    document.body.append(this.dialog);
  }

  /** Opens the dialog on a file and reads it (in the worker). */
  async open(file: File): Promise<void> {
    this.reset();
    if (!this.dialog.open) this.dialog.show();
    this.fileLine.textContent = `${file.name}, ${(file.size / 2 ** 20).toFixed(file.size < 2 ** 20 ? 2 : 1)} MB`;
    if (file.size > MAX_FILE_BYTES) {
      this.fail(`${file.name} is ${(file.size / 2 ** 20).toFixed(0)} MB; the importer reads files up to ${MAX_FILE_BYTES / 2 ** 20} MB`);
      return;
    }
    this.facts.textContent = 'Reading…';
    this.file = { name: file.name, bytes: new Uint8Array(await file.arrayBuffer()) };
    const r = await this.ask({ kind: 'read', ...this.file });
    if (!r) return;
    if (r.kind !== 'read') { this.fail(r.kind === 'failed' ? r.message : 'no answer'); return; }
    this.read = r;
    const box = `[${r.min.map((v) => Number(v.toPrecision(4))).join(', ')}] to [${r.max.map((v) => Number(v.toPrecision(4))).join(', ')}]`;
    this.facts.textContent = `${r.triangles.toLocaleString('en')} triangles${r.dropped > 0 ? ` (${r.dropped.toLocaleString('en')} degenerate left out)` : ''}; `
      + `${r.closed ? 'closed' : 'not closed: the winding number finds the inside, and a sheet with no inside becomes a thin shell'}; box ${box}`;
    this.resolution.replaceChildren(...IMPORT_RESOLUTIONS.map((n) => {
      const { size, bytes } = gridCost(r.min, r.max, n);
      const seconds = Math.max(0.5, (bytes * MS_PER_SAMPLE) / 1000);
      return h('option', { value: String(n) }, `${n}: ${size.join(' × ')}, ${(bytes / 2 ** 20).toFixed(1)} MB, about ${seconds.toFixed(0)} s`);
    }));
    this.resolution.value = '128';
    this.start.disabled = false;
    this.status.textContent = '';
  }

  private reset(): void {
    this.stop?.();
    this.read = null;
    this.file = null;
    this.start.disabled = true;
    this.cancel.disabled = true;
    this.progress.value = 0;
    this.status.textContent = '';
    this.facts.textContent = '';
    this.resolution.replaceChildren();
  }

  private fail(message: string): void {
    this.facts.textContent = '';
    this.progress.value = 0;
    this.status.textContent = `The mesh could not be imported: ${message}. The scene is as it was.`;
    this.start.disabled = true;
  }

  /** Sends a request to the worker (started on demand) and waits for its answer; null when cancelled. */
  private ask(req: ImportRequest): Promise<ImportMessage | null> {
    this.worker ??= new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module' });
    const worker = this.worker;
    return new Promise((resolve) => {
      worker.onmessage = (e: MessageEvent<ImportMessage>) => {
        if (e.data.kind === 'progress') this.progress.value = e.data.done;
        else { this.stop = null; resolve(e.data); }
      };
      worker.onerror = (e) => { this.stop = null; resolve({ kind: 'failed', message: e.message || 'the import worker stopped' }); };
      // Cancel ends the worker: a new one reads the file again for the next try.
      this.stop = () => {
        worker.terminate();
        if (this.worker === worker) this.worker = null;
        this.stop = null;
        resolve(null);
      };
      worker.postMessage(req);
    });
  }

  private async build(): Promise<void> {
    if (!this.read || !this.file) return;
    const resolution = Number(this.resolution.value);
    this.start.disabled = true;
    this.cancel.disabled = false;
    this.progress.value = 0;
    this.status.textContent = 'Building the distance grid…';
    // A cancelled worker took the read mesh with it.
    if (!this.worker) {
      const again = await this.ask({ kind: 'read', ...this.file });
      if (!again || again.kind !== 'read') { this.cancelled(again); return; }
    }
    const r = await this.ask({ kind: 'build', resolution });
    this.cancel.disabled = true;
    if (!r || r.kind !== 'done') { this.cancelled(r); return; }
    const error = this.host.addMesh(r.grid, this.fit.checked);
    if (error) { this.fail(error); return; }
    this.progress.value = 1;
    const cell = gridCell(r.grid)[0];
    this.status.textContent = `Imported: ${r.grid.size.join(' × ')} samples of ${cell.toPrecision(3)} in ${(r.ms / 1000).toFixed(1)} s`
      + `${r.shell ? `; it has no inside, so it is a shell ${r.grid.shell!.toPrecision(3)} thick` : ''}.`;
    this.start.disabled = false;
  }

  private cancelled(r: ImportMessage | null): void {
    this.start.disabled = false;
    this.cancel.disabled = true;
    this.progress.value = 0;
    if (r && r.kind === 'failed') this.fail(r.message);
    else this.status.textContent = 'Cancelled: nothing was added, and the scene is as it was.';
  }

  close(): void {
    this.stop?.();
    this.worker?.terminate();
    this.worker = null;
    if (this.dialog.open) this.dialog.close();
  }
}

/** Import mesh…: opens the dialog (made on first use) on a file, or on one chosen in a file chooser first. */
export function meshImporter(host: ImportDialogHost): (file?: File) => void {
  let dialog: ImportDialog | null = null;
  const open = (file?: File): void => {
    if (!file) { pickFile(MESH_EXTENSIONS.join(','), open); return; }
    dialog ??= new ImportDialog(host);
    void dialog.open(file);
  };
  return open;
}
