/**
 * The code panel, over the right half of the viewport. For a selected code
 * node it shows the node's source to edit: each pause in typing compiles it
 * (a structural edit, one undo step per burst of typing); a source that does
 * not check shows its `line:column: message` under the text, the last good
 * program stays on screen, and the text stays as typed (kept per node, in
 * this tab, until it compiles or is reverted). Otherwise, or on its
 * Generated tab, it shows the live generated WGSL of the scene (what the GPU
 * runs, values read from the buffer), the selected node's function
 * highlighted and scrolled into view.
 */
import type { CompiledScene } from '../../codegen/index.ts';
import { codeProblem, findNode, setCodeSource } from '../../scene/index.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

/** Lines [first, last] (0-based) of `fn name(` … its closing brace, or null. */
export function functionLines(code: string, name: string): [number, number] | null {
  const lines = code.split('\n');
  const first = lines.findIndex((l) => l.startsWith(`fn ${name}(`));
  if (first < 0) return null;
  const last = lines.findIndex((l, i) => i > first && l === '}');
  return [first, last < 0 ? lines.length - 1 : last];
}

/** How long typing pauses before the source compiles. */
export const COMPILE_PAUSE_MS = 400;

export class CodePanel {
  private readonly panel: HTMLElement;
  private readonly pre: HTMLElement;
  private readonly title: HTMLElement;
  private readonly note: HTMLElement;
  private readonly sourceBox: HTMLElement;
  private readonly source: HTMLTextAreaElement;
  private readonly status: HTMLElement;
  private readonly tabs: { source: HTMLButtonElement; generated: HTMLButtonElement };
  readonly button: HTMLButtonElement;
  private shownKey = '';
  private mode: 'source' | 'generated' = 'generated';
  /** Text typed into a code node's source that has not compiled yet, by node id. */
  private readonly drafts = new Map<string, string>();
  private editing: string | null = null;
  private timer: ReturnType<typeof setTimeout> | undefined;

  constructor(viewport: HTMLElement, private readonly store: Store, private readonly compiled: () => CompiledScene | null) {
    this.pre = h('pre', { class: 'code-text' });
    this.title = h('span', {}, 'Generated WGSL');
    this.note = h('span', { class: 'muted code-note' }, 'read-only; values come from the buffer');
    const tab = (label: string, mode: 'source' | 'generated') => {
      const b = h('button', { type: 'button', class: 'code-tab', role: 'tab', 'aria-selected': 'false' }, label);
      b.addEventListener('click', () => { this.mode = mode; this.shownKey = ''; this.render(); });
      return b;
    };
    this.tabs = { source: tab('Source', 'source'), generated: tab('Generated WGSL', 'generated') };
    this.source = h('textarea', { class: 'code-source', spellcheck: 'false', 'aria-label': 'Code node source', wrap: 'off' }) as HTMLTextAreaElement;
    this.status = h('div', { class: 'code-status', role: 'status' });
    const revert = h('button', { type: 'button', class: 'small-button', title: 'Throw away what does not compile: back to the source the node draws' }, 'Revert');
    revert.addEventListener('click', () => this.revert());
    this.sourceBox = h('div', { class: 'code-source-box' }, this.source, h('div', { class: 'code-status-row' }, this.status, revert));
    this.panel = h('section', { class: 'code-panel', 'aria-label': 'Generated WGSL', hidden: true },
      h('div', { class: 'code-header' }, this.title, h('span', { class: 'code-tabs', role: 'tablist' }, this.tabs.source, this.tabs.generated), this.note),
      this.sourceBox, this.pre);
    viewport.append(this.panel);
    this.button = h('button', { class: 'gizmo-button', 'aria-pressed': 'false', title: 'Show the generated shader code, or a code node\'s source' }, 'Code');
    this.button.addEventListener('click', () => this.toggle());
    this.source.addEventListener('input', () => this.typed());
    // Tab indents instead of leaving the text.
    this.source.addEventListener('keydown', (e) => {
      if (e.key !== 'Tab' || e.shiftKey) return;
      e.preventDefault();
      this.source.setRangeText('  ', this.source.selectionStart, this.source.selectionEnd, 'end');
      this.typed();
    });
    store.subscribe((e) => { if (e === 'selection' || e === 'document' || e === 'focus') this.render(); });
  }

  get open(): boolean {
    return !this.panel.hidden;
  }

  toggle(): void {
    this.panel.hidden = !this.panel.hidden;
    this.button.setAttribute('aria-pressed', String(this.open));
    this.shownKey = '';
    this.render();
  }

  /** Opens the panel on a code node's source. */
  editSource(id: string): void {
    if (this.store.selection !== id) this.store.select(id);
    this.mode = 'source';
    if (!this.open) this.toggle();
    else { this.shownKey = ''; this.render(); }
    this.source.focus();
  }

  private codeNode() {
    const id = this.store.selection;
    const n = id ? findNode(this.store.doc.root, id) : null;
    return n && n.kind === 'code' ? n : null;
  }

  private typed(): void {
    const n = this.codeNode();
    if (!n) return;
    this.drafts.set(n.id, this.source.value);
    clearTimeout(this.timer);
    this.status.textContent = 'compiling when you pause…';
    this.status.className = 'code-status';
    const id = n.id;
    this.timer = setTimeout(() => this.compile(id), COMPILE_PAUSE_MS);
  }

  private compile(id: string): void {
    const text = this.drafts.get(id);
    if (text === undefined) return;
    const n = findNode(this.store.doc.root, id);
    if (!n) return;
    if (text === n.source) { this.drafts.delete(id); this.showStatus(null); return; }
    // Checked here first, so that a refused source says where, under the text, without an error in the status list.
    const problem = codeProblem(text, n.params);
    if (problem) { this.showStatus(problem); return; }
    const error = this.store.apply(`Edit the source of ${n.name}`, (d) => setCodeSource(d, id, text), `source:${id}`);
    if (error === null) this.drafts.delete(id);
    this.showStatus(error);
  }

  private revert(): void {
    const n = this.codeNode();
    if (!n) return;
    this.drafts.delete(n.id);
    clearTimeout(this.timer);
    this.source.value = n.source ?? '';
    this.showStatus(null);
  }

  private showStatus(problem: string | null): void {
    this.status.textContent = problem ?? 'compiled: this is what the node draws';
    this.status.className = `code-status ${problem ? 'error' : 'ok'}`;
    if (problem) this.status.textContent = `${problem} — the last good program is still drawn`;
  }

  /** Redraws when the code or the selection changed (value edits change neither). */
  render(): void {
    if (!this.open) return;
    const node = this.codeNode();
    const source = this.mode === 'source' && node !== null;
    this.tabs.source.hidden = node === null;
    this.tabs.generated.hidden = node === null;
    this.tabs.source.setAttribute('aria-selected', String(source));
    this.tabs.generated.setAttribute('aria-selected', String(!source));
    this.sourceBox.hidden = !source;
    this.pre.hidden = source;
    if (source) {
      this.title.textContent = `Source of ${node.name}`;
      this.panel.setAttribute('aria-label', this.title.textContent);
      this.note.textContent = 'fn sdf(p: vec3f) -> f32, or p: vec2f for a 2D shape; the inputs by name';
      if (this.editing !== node.id || document.activeElement !== this.source) {
        const draft = this.drafts.get(node.id);
        const wanted = draft ?? node.source ?? '';
        if (this.source.value !== wanted) this.source.value = wanted;
        if (this.editing !== node.id) this.showStatus(draft === undefined ? null : codeProblem(draft, node.params));
        this.editing = node.id;
      }
      this.shownKey = '';
      return;
    }
    this.editing = null;
    this.title.textContent = 'Generated WGSL';
    this.panel.setAttribute('aria-label', 'Generated WGSL');
    this.note.textContent = 'read-only; values come from the buffer';
    const c = this.compiled();
    if (!c) return;
    const id = this.store.selection;
    const fn = id ? c.functionNames.get(id) ?? null : null;
    const key = `${c.structureKey}\n${fn}`;
    if (key === this.shownKey) return;
    this.shownKey = key;
    const range = fn ? functionLines(c.wgsl, fn) : null;
    const lines = c.wgsl.split('\n');
    let mark: HTMLElement | null = null;
    this.pre.replaceChildren(...lines.map((text, i) => {
      const inside = range !== null && i >= range[0] && i <= range[1];
      const line = h('span', { class: inside ? 'code-line selected' : 'code-line' }, `${text}\n`);
      if (inside && i === range[0]) mark = line;
      return line;
    }));
    (mark as HTMLElement | null)?.scrollIntoView({ block: 'start' });
  }
}
