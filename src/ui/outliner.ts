/**
 * The outliner: the scene tree as an ARIA tree. Click selects, Shift-click
 * adds to the selection; the toolbar's Add menu inserts next to the primary
 * selection; Delete removes it.
 */
import { getOp } from '../ops/index.ts';
import { walk, type SceneNode } from '../scene/index.ts';
import { h } from './dom.ts';
import type { Store } from './store.ts';

export class Outliner {
  private readonly tree: HTMLElement;

  constructor(private readonly root: HTMLElement, private readonly store: Store, private readonly onDelete: (id: string) => void) {
    this.tree = h('ul', { role: 'tree', 'aria-label': 'Scene tree', 'aria-multiselectable': 'true', class: 'tree' });
    root.replaceChildren(h('h2', { class: 'panel-title' }, 'Scene'), this.tree);
    store.subscribe((e) => {
      if (e === 'document' || e === 'selection') this.render();
    });
    this.render();
  }

  /** What the tree shows; value edits (every slider step) leave it alone, so the DOM is not rebuilt. */
  private shown = '';

  private render(): void {
    const parts: string[] = [this.store.selected.join(',')];
    walk(this.store.doc.root, (n, depth) => parts.push(`${depth}:${n.id}:${n.kind}:${n.name}`));
    const shown = parts.join('\n');
    if (shown === this.shown) return;
    this.shown = shown;
    this.tree.replaceChildren(this.item(this.store.doc.root, 1));
  }

  private item(n: SceneNode, level: number): HTMLElement {
    const op = getOp(n.kind);
    const selected = this.store.selected.includes(n.id);
    const primary = this.store.selection === n.id;
    const row = h('div', { class: 'tree-row' },
      h('span', { class: `tree-icon ${op.category}`, 'aria-hidden': 'true' }, op.category === 'combiner' ? '◆' : '●'),
      h('span', { class: 'tree-name' }, n.name),
      h('span', { class: 'tree-kind' }, op.label),
    );
    const li = h('li', {
      role: 'treeitem', 'aria-level': level, 'aria-selected': selected ? 'true' : 'false', 'data-node-id': n.id,
      'aria-expanded': n.children.length > 0 ? 'true' : undefined, tabindex: primary ? 0 : -1, class: selected ? 'selected' : '',
    }, row);
    row.addEventListener('click', (e) => {
      e.stopPropagation();
      if (e.shiftKey) this.store.toggleSelected(n.id);
      else this.store.select(n.id);
    });
    if (primary && n.id !== this.store.doc.root.id) {
      const del = h('button', { class: 'icon-button', title: 'Delete (Del)', 'aria-label': `Delete ${n.name}` }, '✕');
      del.addEventListener('click', (e) => {
        e.stopPropagation();
        this.onDelete(n.id);
      });
      row.append(del);
    }
    if (n.children.length > 0) {
      li.append(h('ul', { role: 'group' }, ...n.children.map((c) => this.item(c, level + 1))));
    }
    return li;
  }
}
