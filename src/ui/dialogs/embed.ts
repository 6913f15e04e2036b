/**
 * The Embed dialog: the HTML that puts the open scene on any page with
 * `<isoform-viewer>`, with the scene inline (one snippet, nothing else to
 * host) or as a file to host next to the page, and a live preview of it.
 */
import { documentJson, serializeDocument, type SceneDocument } from '../../scene/index.ts';
// Defines <isoform-viewer> for the preview.
import '../../viewer/index.ts';
import type { IsoformViewer } from '../../viewer/index.ts';
import { downloadText, h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

type Mode = 'inline' | 'file';

/** Where this deployment serves the viewer's library build. */
export const viewerScriptUrl = (): string => `${location.origin}/viewer/isoform-viewer.js`;

const escapeAttr = (s: string) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');

/** The snippet for a document: the element's script, then the element (with its scene inline, or `src` naming the file). */
export function embedSnippet(doc: SceneDocument, name: string, mode: Mode, fileName = 'scene.json'): string {
  const script = `<script type="module" src="${viewerScriptUrl()}"></script>`;
  const alt = escapeAttr(name);
  if (mode === 'file') return `${script}\n<isoform-viewer src="${escapeAttr(fileName)}" alt="${alt}" style="width: 480px; height: 320px"></isoform-viewer>\n`;
  // `<` as \u003c: a name holding "</script>" cannot end the data block early.
  const json = JSON.stringify(documentJson(doc)).replace(/</g, '\\u003c');
  return `${script}\n<isoform-viewer alt="${alt}" style="width: 480px; height: 320px">\n  <script type="application/json">${json}</script>\n</isoform-viewer>\n`;
}

/** A file name for the scene: its name, lower-cased, dashes for the rest. */
const fileNameOf = (name: string) => `${name.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '') || 'scene'}.json`;

export class EmbedDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly code: HTMLTextAreaElement;
  private readonly preview: IsoformViewer;
  private readonly previewProblem = h('p', { class: 'field-error', role: 'status' });
  private readonly download: HTMLButtonElement;
  private readonly note: HTMLElement;
  private mode: Mode = 'inline';

  constructor(private readonly store: Store) {
    const close = h('button', { class: 'button' }, 'Close');
    const radios = (['inline', 'file'] as const).map((m) => {
      const input = h('input', { type: 'radio', name: 'embed-mode', value: m }) as HTMLInputElement;
      input.checked = m === this.mode;
      input.addEventListener('change', () => { this.mode = m; this.render(); });
      return h('label', { class: 'inline-label' }, input, m === 'inline' ? ' Scene inside the snippet' : ' Scene as a file to host');
    });
    this.code = h('textarea', { class: 'embed-code', readonly: '', rows: 7, spellcheck: 'false', 'aria-label': 'Embed code' }) as HTMLTextAreaElement;
    const copy = h('button', { class: 'button primary' }, 'Copy code');
    copy.addEventListener('click', () => void this.copy());
    this.download = h('button', { class: 'button' }, 'Download the scene file') as HTMLButtonElement;
    this.download.addEventListener('click', () => this.downloadScene());
    this.note = h('p', { class: 'muted' });
    this.preview = h('isoform-viewer', { class: 'embed-preview', loading: 'eager', alt: 'Preview of the embedded scene' });
    this.dialog = h('dialog', { class: 'scenes-dialog embed-dialog', 'aria-label': 'Embed' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Embed this scene'), close),
      h('p', { class: 'muted' }, 'Paste this into any web page: it plays the scene with <isoform-viewer>, without the editor.'),
      h('div', { class: 'embed-modes', role: 'radiogroup', 'aria-label': 'Where the scene goes' }, ...radios),
      this.code,
      h('div', { class: 'embed-actions' }, copy, this.download),
      this.note,
      h('h3', {}, 'Preview'),
      this.preview,
      this.previewProblem,
    );
    // What the preview could not do (an environment image it could not load) is said here, as a page would hear it.
    this.preview.addEventListener('error', (e) => { this.previewProblem.textContent = `The preview says: ${(e as unknown as CustomEvent<{ message: string }>).detail.message}`; });
    close.addEventListener('click', () => this.dialog.close());
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.dialog.close(); });
    document.body.append(this.dialog);
  }

  open(): void {
    this.render();
    // The editor serves the environment images itself (the dev server has none beside the viewer's source).
    const env = this.store.fullDoc.render.environment;
    if (env === 'sky') this.preview.removeAttribute('environment-src');
    else this.preview.setAttribute('environment-src', `${import.meta.env.BASE_URL}environments/${env}.png`);
    this.previewProblem.textContent = '';
    this.preview.document = JSON.parse(serializeDocument(this.store.fullDoc));
    this.dialog.showModal();
  }

  private render(): void {
    const file = fileNameOf(this.store.name);
    this.code.value = embedSnippet(this.store.fullDoc, this.store.name, this.mode, file);
    this.download.hidden = this.mode !== 'file';
    this.note.textContent = this.mode === 'file'
      ? `Put ${file} next to the page (or change src to where it is). The viewer loads it when it scrolls into view.`
      : `${(this.code.value.length / 1024).toFixed(1)} KB, the whole scene included. The viewer script comes from ${viewerScriptUrl()}.`;
  }

  private async copy(): Promise<void> {
    try {
      await navigator.clipboard.writeText(this.code.value);
      this.store.say({ kind: 'info', text: 'Embed code copied' });
    } catch {
      this.code.select();
      this.store.say({ kind: 'info', text: 'Select the code and copy it (the clipboard is not available here)' });
    }
  }

  private downloadScene(): void {
    downloadText(fileNameOf(this.store.name), serializeDocument(this.store.fullDoc), 'application/json');
  }
}
