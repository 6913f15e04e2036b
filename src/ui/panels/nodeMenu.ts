import { getModifier, modifierKinds, opsInCategory } from '../../ops/index.ts';
import type { CommandRegistry } from '../commands/commands.ts';
import { findNode, type SceneNode } from '../../scene/index.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

/** What the menu's items run: commands of the table, and where a refusal is said. */
export interface NodeMenuActions {
  readonly registry: CommandRegistry;
  say(why: string): void;
}

/**
 * The node menu (right-click a row, or Shift+F10): acts on the selection.
 * "Wrap in" and "Add modifier" open a second page with every combiner or
 * modifier; Esc or a click elsewhere closes it; arrow keys move through it.
 */
export class NodeMenu {
  private readonly el: HTMLElement;

  constructor(
    private readonly store: Store, private readonly actions: NodeMenuActions,
    private readonly rename: (id: string) => void, private readonly refocus: () => void,
  ) {
    this.el = h('div', { class: 'menu context-menu', role: 'menu', 'aria-label': 'Node', hidden: '' });
    document.body.append(this.el);
    this.el.addEventListener('keydown', (e) => this.onKey(e));
    document.addEventListener('pointerdown', (e) => {
      if (!this.el.hidden && !this.el.contains(e.target as Node)) this.close(false);
    }, { capture: true });
  }

  open(x: number, y: number): void {
    this.page('main');
    this.el.hidden = false;
    const w = this.el.offsetWidth, hgt = this.el.offsetHeight;
    this.el.style.left = `${Math.max(4, Math.min(x, innerWidth - w - 4))}px`;
    this.el.style.top = `${Math.max(4, Math.min(y, innerHeight - hgt - 4))}px`;
    this.el.querySelector<HTMLElement>('[role="menuitem"]')?.focus();
  }

  close(refocus = true): void {
    if (this.el.hidden) return;
    this.el.hidden = true;
    if (refocus) this.refocus();
  }

  private item(label: string, hint: string, run: () => void, keepOpen = false): HTMLElement {
    const b = h('button', { class: 'menu-item', role: 'menuitem', tabindex: -1 }, h('span', {}, label), h('span', { class: 'menu-hint' }, hint));
    b.addEventListener('click', () => {
      if (!keepOpen) this.close();
      run();
    });
    return b;
  }

  /** An item for a command of the table, when it applies now. */
  private command(id: string, label?: string): HTMLElement[] {
    const r = this.actions.registry;
    if (r.unavailable(id)) return [];
    return [this.item(label ?? r.get(id).label, r.keyLabel(id), () => r.run(id, (why) => this.actions.say(why)))];
  }

  private page(which: 'main' | 'wrap' | 'modifier'): void {
    const doc = this.store.doc;
    const ids = this.store.selected.filter((id) => id !== doc.root.id);
    const nodes = ids.map((id) => findNode(doc.root, id)).filter((n): n is SceneNode => n !== null);
    const none = nodes.length === 0;
    const items: HTMLElement[] = [];
    if (which === 'main') {
      const allHidden = !none && nodes.every((n) => n.hidden);
      const soloNow = !none && ids.length === this.store.solo.length && ids.every((id) => this.store.solo.includes(id));
      items.push(...this.command('node.rename'), ...this.command('node.addInside'), ...this.command('edit.duplicate'), ...this.command('node.group'));
      if (!none) items.push(this.item('Wrap in…', '▸', () => this.show('wrap'), true));
      if (this.store.selection) items.push(this.item('Add modifier…', '▸', () => this.show('modifier'), true));
      items.push(
        ...this.command('node.subtraction'), ...this.command('node.intersection'),
        ...this.command('node.smoothSubtraction'), ...this.command('node.smoothIntersection'),
        ...this.command('node.editSource'), ...this.command('component.make'), ...this.command('component.open'), ...this.command('component.unlink'),
        ...this.command('node.hide', allHidden ? 'Show' : 'Hide'), ...this.command('node.solo', soloNow ? 'Leave solo' : 'Solo'),
        ...(none ? [] : this.command('edit.delete')),
      );
    } else {
      items.push(this.item('Back', '◂', () => this.show('main'), true));
      if (which === 'wrap') for (const o of opsInCategory('combiner')) items.push(...this.command(`node.wrap.${o.kind}`, o.label));
      else for (const k of modifierKinds) items.push(...this.command(`modifier.${k}`, getModifier(k).label));
    }
    const title = which === 'main' ? (nodes.length > 1 ? `${nodes.length} nodes` : nodes[0]?.name ?? doc.root.name) : which === 'wrap' ? 'Wrap in' : 'Add modifier';
    this.el.replaceChildren(h('div', { class: 'menu-heading' }, title), ...items);
  }

  private show(which: 'main' | 'wrap' | 'modifier'): void {
    this.page(which);
    this.el.querySelector<HTMLElement>('[role="menuitem"]')?.focus();
  }

  private onKey(e: KeyboardEvent): void {
    const items = [...this.el.querySelectorAll<HTMLElement>('[role="menuitem"]')];
    const at = items.indexOf(document.activeElement as HTMLElement);
    if (e.key === 'ArrowDown') items[(at + 1) % items.length]?.focus();
    else if (e.key === 'ArrowUp') items[(at - 1 + items.length) % items.length]?.focus();
    else if (e.key === 'Escape') this.close();
    else if (e.key === 'Tab') this.close();
    else return;
    e.preventDefault();
    e.stopPropagation();
  }
}
