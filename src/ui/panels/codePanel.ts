/**
 * The code panel: the live generated WGSL of the scene (what the GPU runs,
 * values read from the buffer), over the right half of the viewport, with the
 * selected node's function highlighted and scrolled into view.
 */
import type { CompiledScene } from '../../codegen/index.ts';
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

export class CodePanel {
  private readonly panel: HTMLElement;
  private readonly pre: HTMLElement;
  readonly button: HTMLButtonElement;
  private shownKey = '';

  constructor(viewport: HTMLElement, private readonly store: Store, private readonly compiled: () => CompiledScene | null) {
    this.pre = h('pre', { class: 'code-text' });
    this.panel = h('section', { class: 'code-panel', 'aria-label': 'Generated WGSL', hidden: true },
      h('div', { class: 'code-header' }, 'Generated WGSL', h('span', { class: 'muted code-note' }, 'read-only; values come from the buffer')), this.pre);
    viewport.append(this.panel);
    this.button = h('button', { class: 'gizmo-button', 'aria-pressed': 'false', title: 'Show the generated shader code' }, 'Code');
    this.button.addEventListener('click', () => this.toggle());
    store.subscribe((e) => { if (e === 'selection' || e === 'document') this.render(); });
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

  /** Redraws when the code or the selection changed (value edits change neither). */
  render(): void {
    if (!this.open) return;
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
