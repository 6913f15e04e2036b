/**
 * The outliner: the scene tree as an ARIA tree. Click selects, Shift-click
 * adds to the selection; the toolbar's Add menu inserts next to the primary
 * selection; Delete removes it. Drag a row onto another to reorder (the upper
 * or lower edge of a row: before or after it) or reparent (the middle of a
 * combiner: into it); a drop that the scene would refuse (into a primitive,
 * into its own subtree, a field type its new slot cannot take) is marked and
 * does nothing. Double-click or F2 renames in place. Arrow keys move through
 * the tree (Left and Right collapse and expand), as an ARIA tree should.
 * The eye on each row hides or shows that node; right-click (or Shift+F10)
 * opens the node menu: wrap in a combiner, add a modifier, hide, solo.
 */
import { getOp } from '../../ops/index.ts';
import { NodeMenu, type NodeMenuActions } from './nodeMenu.ts';
import { findComponent, findNode, findParent, moveNode, renameNode, typecheckScene, walk, type SceneDocument, type SceneNode } from '../../scene/index.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

const NODE_TYPE = 'application/x-isoform-node';

/** Where a drop would put the dragged node. */
interface DropTarget {
  readonly parentId: string;
  readonly index: number;
  readonly zone: 'before' | 'after' | 'inside';
  readonly rowId: string;
}

/** What the tree's buttons and node menu do; the editor carries them out on the selection. */
export interface OutlinerActions extends NodeMenuActions {
  delete(id: string): void;
  toggleHidden(ids: readonly string[]): void;
}

const EYE = '<svg viewBox="0 0 16 16" width="14" height="14" aria-hidden="true"><path d="M1 8s2.5-5 7-5 7 5 7 5-2.5 5-7 5-7-5-7-5z" fill="none" stroke="currentColor" stroke-width="1.4"/><circle cx="8" cy="8" r="2.2" fill="currentColor"/></svg>';
const EYE_OFF = '<svg viewBox="0 0 16 16" width="14" height="14" aria-hidden="true"><path d="M1 8s2.5-5 7-5 7 5 7 5-2.5 5-7 5-7-5-7-5z" fill="none" stroke="currentColor" stroke-width="1.4" opacity=".5"/><path d="M2 14L14 2" stroke="currentColor" stroke-width="1.6"/></svg>';

/** What a row says a node is: its op, or for an instance, the component it stands for. */
function kindLabel(doc: SceneDocument, n: SceneNode): string {
  if (n.kind !== 'instance') return getOp(n.kind).label;
  return findComponent(doc, n.component ?? '')?.name ?? 'Instance';
}

export class Outliner {
  private readonly tree: HTMLElement;
  private readonly collapsed = new Set<string>();
  private dragging: string | null = null;
  private renaming: string | null = null;

  private readonly menu: NodeMenu;

  constructor(private readonly root: HTMLElement, private readonly store: Store, private readonly actions: OutlinerActions) {
    this.tree = h('ul', { role: 'tree', 'aria-label': 'Scene tree', 'aria-multiselectable': 'true', class: 'tree' });
    // While a component's definition is open, the tree is the definition's: this bar says so and leads back.
    this.focusPath = h('span', { class: 'focus-path' });
    const close = h('button', { type: 'button', class: 'small-button', title: 'Back to the scene (every instance shows what you changed)' }, 'Close');
    close.addEventListener('click', () => store.openComponent(null));
    this.focusBar = h('div', { class: 'focus-bar', hidden: true }, this.focusPath, close);
    this.title = h('h2', { class: 'panel-title' }, 'Scene');
    root.replaceChildren(this.title, this.focusBar, this.tree);
    this.menu = new NodeMenu(store, actions, (id) => this.startRename(id), () => this.focusPrimary());
    store.subscribe((e) => {
      if (e === 'document' || e === 'selection' || e === 'solo' || e === 'focus') this.render();
    });
    this.tree.addEventListener('keydown', (e) => this.onKey(e));
    this.render();
  }

  private readonly focusBar: HTMLElement;
  private readonly focusPath: HTMLElement;
  private readonly title: HTMLElement;

  private showFocus(): void {
    const c = this.store.focus ? findComponent(this.store.fullDoc, this.store.focus) : null;
    this.focusBar.hidden = c === null;
    this.title.textContent = c ? 'Component' : 'Scene';
    this.focusPath.textContent = c ? `Scene › ${c.name}` : '';
    this.focusBar.title = c ? `Editing the component ${c.name}: every instance of it follows. Close goes back to the scene.` : '';
  }

  /** What the tree shows; value edits (every slider step) leave it alone, so the DOM is not rebuilt. */
  private shown = '';

  private render(force = false): void {
    this.showFocus();
    const parts: string[] = [this.store.focus ?? '', this.store.selected.join(','), [...this.collapsed].join(','), this.renaming ?? '', this.store.solo.join(',')];
    const doc = this.store.doc;
    walk(doc.root, (n, depth) => parts.push(`${depth}:${n.id}:${kindLabel(doc, n)}:${n.name}:${n.hidden ? 'h' : ''}`));
    const shown = parts.join('\n');
    if (shown === this.shown && !force) return;
    this.shown = shown;
    const hadFocus = this.tree.contains(document.activeElement);
    // Rows a solo view leaves out are dimmed: neither a soloed node, inside one, nor above one.
    const solo = new Set(this.store.solo);
    const aboveSolo = new Set<string>();
    for (const id of solo) for (let p = findParent(this.store.doc.root, id); p; p = findParent(this.store.doc.root, p.id)) aboveSolo.add(p.id);
    this.soloView = solo.size > 0 ? { solo, aboveSolo } : null;
    this.tree.replaceChildren(this.item(this.store.doc.root, 1, false, false));
    if (hadFocus) this.focusPrimary();
  }

  private focusPrimary(): void {
    const id = this.store.selection;
    const li = id ? this.tree.querySelector<HTMLElement>(`li[data-node-id="${CSS.escape(id)}"]`) : null;
    (li ?? this.tree.querySelector<HTMLElement>('li'))?.focus();
  }

  private soloView: { solo: ReadonlySet<string>; aboveSolo: ReadonlySet<string> } | null = null;

  /** `underHidden`: an ancestor is hidden; `inSolo`: an ancestor is soloed. */
  private item(n: SceneNode, level: number, underHidden: boolean, inSolo: boolean): HTMLElement {
    const op = getOp(n.kind);
    const isRoot = n.id === this.store.doc.root.id;
    const soloed = inSolo || !!this.soloView?.solo.has(n.id);
    const outOfSolo = this.soloView !== null && !soloed && !this.soloView.aboveSolo.has(n.id) && !isRoot;
    const selected = this.store.selected.includes(n.id);
    const primary = this.store.selection === n.id;
    const open = !this.collapsed.has(n.id);
    const twisty = n.children.length > 0
      // Hidden from the accessibility tree: the item's aria-expanded says it, and Left / Right toggle it.
      ? h('button', { class: 'tree-twisty', tabindex: -1, 'aria-hidden': 'true', title: open ? 'Collapse' : 'Expand' }, open ? '▾' : '▸')
      : h('span', { class: 'tree-twisty', 'aria-hidden': 'true' });
    twisty.addEventListener('click', (e) => {
      e.stopPropagation();
      this.setOpen(n.id, !open);
    });
    const name = this.renaming === n.id ? this.renameInput(n) : h('span', { class: 'tree-name' }, n.name);
    const kind = kindLabel(this.store.doc, n);
    const row = h('div', { class: 'tree-row', draggable: n.id !== this.store.doc.root.id ? 'true' : undefined },
      twisty,
      h('span', { class: `tree-icon ${op.category}`, 'aria-hidden': 'true' }, op.category === 'combiner' ? '◆' : op.category === 'instance' ? '❖' : '●'),
      name,
      // The kind, unless the name already says it ("Cylinder", "Cylinder copy"); an instance, its component.
      ...(kind.startsWith(n.name) || n.name.startsWith(kind) ? [] : [h('span', { class: 'tree-kind' }, kind)]),
    );
    row.title = `${n.name} (${kind})`;
    if (!isRoot) {
      const eye = h('button', {
        class: `tree-eye${n.hidden ? ' off' : ''}`, tabindex: -1,
        title: n.hidden ? 'Show (H)' : 'Hide (H)', 'aria-label': `${n.hidden ? 'Show' : 'Hide'} ${n.name}`,
      });
      eye.innerHTML = n.hidden ? EYE_OFF : EYE;
      eye.addEventListener('click', (e) => {
        e.stopPropagation();
        this.actions.toggleHidden([n.id]);
      });
      row.append(eye);
    }
    row.addEventListener('contextmenu', (e) => {
      e.preventDefault();
      e.stopPropagation();
      if (!this.store.selected.includes(n.id)) this.store.select(n.id);
      this.menu.open(e.clientX, e.clientY);
    });
    const classes = [selected ? 'selected' : '', n.hidden || underHidden ? 'is-hidden' : '', outOfSolo ? 'out-of-solo' : ''].filter(Boolean).join(' ');
    const li = h('li', {
      role: 'treeitem', 'aria-level': level, 'aria-selected': selected ? 'true' : 'false', 'data-node-id': n.id,
      'aria-expanded': n.children.length > 0 ? String(open) : undefined, tabindex: primary ? 0 : -1, class: classes,
      'aria-description': n.hidden ? 'hidden' : underHidden ? 'inside a hidden node' : outOfSolo ? 'not in the solo view' : undefined,
    }, row);
    row.addEventListener('click', (e) => {
      e.stopPropagation();
      if (e.shiftKey) this.store.toggleSelected(n.id);
      else this.store.select(n.id);
    });
    row.addEventListener('dblclick', (e) => {
      e.stopPropagation();
      this.startRename(n.id);
    });
    this.installDrag(row, n);
    if (primary && n.id !== this.store.doc.root.id) {
      const del = h('button', { class: 'icon-button', title: 'Delete (Del)', 'aria-label': `Delete ${n.name}` }, '✕');
      del.addEventListener('click', (e) => {
        e.stopPropagation();
        this.actions.delete(n.id);
      });
      row.append(del);
    }
    if (n.children.length > 0 && open) {
      li.append(h('ul', { role: 'group' }, ...n.children.map((c) => this.item(c, level + 1, underHidden || !!n.hidden, soloed))));
    }
    return li;
  }

  private setOpen(id: string, open: boolean): void {
    if (open) this.collapsed.delete(id);
    else this.collapsed.add(id);
    this.render();
  }

  // --- rename in place

  startRename(id: string): void {
    this.renaming = id;
    this.render(true);
    const input = this.tree.querySelector<HTMLInputElement>('.tree-rename');
    input?.focus();
    input?.select();
  }

  private renameInput(n: SceneNode): HTMLInputElement {
    const input = h('input', { class: 'tree-rename', value: n.name, 'aria-label': `Rename ${n.name}`, spellcheck: 'false' });
    let done = false;
    const finish = (keep: boolean) => {
      if (done) return;
      done = true;
      this.renaming = null;
      const name = input.value.trim();
      if (keep && name && name !== n.name) this.store.apply('Rename', (d) => renameNode(d, n.id, name));
      this.render(true);
      this.focusPrimary();
    };
    input.addEventListener('keydown', (e) => {
      e.stopPropagation();
      if (e.key === 'Enter') finish(true);
      if (e.key === 'Escape') finish(false);
    });
    input.addEventListener('blur', () => finish(true));
    input.addEventListener('click', (e) => e.stopPropagation());
    return input;
  }

  // --- keyboard

  /** The visible rows, top to bottom. */
  private visibleIds(): string[] {
    return [...this.tree.querySelectorAll<HTMLElement>('li[role="treeitem"]')].map((li) => li.dataset.nodeId!);
  }

  private onKey(e: KeyboardEvent): void {
    if ((e.target as HTMLElement).closest('input')) return;
    const id = this.store.selection;
    const doc = this.store.doc;
    const ids = this.visibleIds();
    const at = id ? ids.indexOf(id) : -1;
    const node = id ? findNode(doc.root, id) : null;
    let handled = true;
    switch (e.key) {
      case 'ArrowDown': this.store.select(ids[Math.min(ids.length - 1, at + 1)] ?? null); break;
      case 'ArrowUp': this.store.select(ids[Math.max(0, at - 1)] ?? null); break;
      case 'Home': this.store.select(ids[0] ?? null); break;
      case 'End': this.store.select(ids.at(-1) ?? null); break;
      case 'ArrowRight':
        if (node && node.children.length > 0) {
          if (this.collapsed.has(node.id)) this.setOpen(node.id, true);
          else this.store.select(node.children[0]!.id);
        }
        break;
      case 'ArrowLeft':
        if (node && node.children.length > 0 && !this.collapsed.has(node.id)) this.setOpen(node.id, false);
        else if (node) this.store.select(findParent(doc.root, node.id)?.id ?? node.id);
        break;
      case 'F2': case 'Enter': if (id) this.startRename(id); break;
      case 'ContextMenu': this.openMenuAtRow(); break;
      case 'F10': if (e.shiftKey) this.openMenuAtRow(); else handled = false; break;
      default: handled = false;
    }
    if (handled) {
      e.preventDefault();
      e.stopPropagation();
      this.focusPrimary();
    }
  }

  /** Opens the node menu under the primary row (keyboard: Shift+F10, the menu key). */
  private openMenuAtRow(): void {
    const id = this.store.selection;
    const row = id ? this.tree.querySelector<HTMLElement>(`li[data-node-id="${CSS.escape(id)}"] > .tree-row`) : null;
    if (!row) return;
    const r = row.getBoundingClientRect();
    this.menu.open(r.left + 24, r.bottom);
  }

  // --- drag and drop

  /** Why the scene would refuse this move, or null when it takes it. */
  private refusal(id: string, t: DropTarget): string | null {
    const r = moveNode(this.store.doc, id, t.parentId, t.index);
    if (!r.ok) return r.error;
    if (!this.draggedWasIncluded) return null;
    const after = typecheckScene(r.doc);
    if (after.nodes.get(id)?.included !== false) return null;
    return after.diagnostics.find((d) => d.nodeId === id)?.message ?? 'its field does not fit there';
  }

  /** Whether the dragged node fits where it is now (typed once per drag, not per dragover). */
  private draggedWasIncluded = false;

  private dropTarget(row: HTMLElement, n: SceneNode, clientY: number): DropTarget | null {
    const doc = this.store.doc;
    const rect = row.getBoundingClientRect();
    const f = (clientY - rect.top) / Math.max(1, rect.height);
    const combiner = getOp(n.kind).category === 'combiner';
    const parent = findParent(doc.root, n.id);
    if (!parent || (combiner && f > 0.25 && f < 0.75)) {
      return combiner ? { parentId: n.id, index: n.children.length, zone: 'inside', rowId: n.id } : null;
    }
    const index = parent.children.findIndex((c) => c.id === n.id) + (f >= 0.5 ? 1 : 0);
    return { parentId: parent.id, index, zone: f >= 0.5 ? 'after' : 'before', rowId: n.id };
  }

  private clearMarks(): void {
    for (const el of this.tree.querySelectorAll('.drop-before, .drop-after, .drop-inside, .drop-refused')) {
      el.classList.remove('drop-before', 'drop-after', 'drop-inside', 'drop-refused');
      el.removeAttribute('title');
    }
  }

  private installDrag(row: HTMLElement, n: SceneNode): void {
    row.addEventListener('dragstart', (e) => {
      this.dragging = n.id;
      this.draggedWasIncluded = typecheckScene(this.store.doc).nodes.get(n.id)?.included ?? false;
      e.dataTransfer?.setData(NODE_TYPE, n.id);
      e.dataTransfer?.setData('text/plain', n.name);
      if (e.dataTransfer) e.dataTransfer.effectAllowed = 'move';
    });
    row.addEventListener('dragend', () => {
      this.dragging = null;
      this.clearMarks();
    });
    row.addEventListener('dragover', (e) => {
      const id = this.dragging;
      if (!id) return;
      const t = this.dropTarget(row, n, e.clientY);
      this.clearMarks();
      const why = t ? this.refusal(id, t) : 'the scene root has no siblings';
      if (!t || why) {
        row.classList.add('drop-refused');
        row.title = `Cannot move here: ${why}`;
        if (e.dataTransfer) e.dataTransfer.dropEffect = 'none';
        return;
      }
      e.preventDefault();
      if (e.dataTransfer) e.dataTransfer.dropEffect = 'move';
      row.classList.add(`drop-${t.zone}`);
    });
    row.addEventListener('dragleave', () => row.classList.remove('drop-before', 'drop-after', 'drop-inside', 'drop-refused'));
    row.addEventListener('drop', (e) => {
      const id = this.dragging;
      this.clearMarks();
      if (!id) return;
      e.preventDefault();
      e.stopPropagation();
      const t = this.dropTarget(row, n, e.clientY);
      const why = t ? this.refusal(id, t) : 'the scene root has no siblings';
      const name = findNode(this.store.doc.root, id)?.name ?? id;
      if (!t || why) {
        this.store.say({ kind: 'error', text: `${name} cannot move there: ${why}` });
        return;
      }
      if (this.store.apply(`Move ${name}`, (d) => moveNode(d, id, t.parentId, t.index)) === null) this.store.select(id);
    });
  }
}
