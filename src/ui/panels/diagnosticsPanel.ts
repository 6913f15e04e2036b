/**
 * The diagnostics strip: scene problems from codegen, shader compile errors,
 * refused edits. Clicking a problem with a node selects that node.
 */
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

export interface DiagnosticItem {
  readonly severity: 'error' | 'warning' | 'info';
  readonly message: string;
  readonly nodeId: string | null;
}

export class DiagnosticsPanel {
  private scene: readonly DiagnosticItem[] = [];
  private compile: readonly DiagnosticItem[] = [];
  private status = '';

  constructor(private readonly root: HTMLElement, private readonly store: Store) {
    store.subscribe((e) => {
      if (e === 'message') this.render();
    });
    this.render();
  }

  setSceneDiagnostics(items: readonly DiagnosticItem[]): void {
    this.scene = items;
    this.render();
  }

  setCompileErrors(items: readonly DiagnosticItem[]): void {
    this.compile = items;
    this.render();
  }

  setStatus(text: string): void {
    this.status = text;
    this.render();
  }

  private render(): void {
    const msg = this.store.message;
    const items: DiagnosticItem[] = [
      ...(msg ? [{ severity: msg.kind === 'error' ? 'error' : 'info', message: msg.text, nodeId: null } as DiagnosticItem] : []),
      ...this.compile,
      ...this.scene,
    ];
    const list = h('ul', { class: 'diag-list' }, ...items.map((d) => {
      const li = h('li', { class: `diag ${d.severity}`, 'data-severity': d.severity }, h('span', { class: 'diag-badge' }, d.severity), d.message);
      if (d.nodeId) {
        li.classList.add('clickable');
        li.addEventListener('click', () => this.store.select(d.nodeId));
      }
      return li;
    }));
    const status = h('span', { class: 'diag-status' }, this.status);
    this.root.replaceChildren(items.length > 0 ? list : h('span', { class: 'diag-ok' }, 'No problems'), status);
  }
}
