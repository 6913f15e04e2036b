/**
 * The history panel: every undo step by name, oldest first; the current one
 * marked, steps that can be redone dimmed. Clicking a step undoes or redoes
 * to just after it; "Start" goes back before the first.
 */
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

export class HistoryPanel {
  readonly el: HTMLElement;
  private readonly list: HTMLElement;
  onToggle: ((open: boolean) => void) | null = null;

  constructor(parent: HTMLElement, private readonly store: Store) {
    const close = h('button', { class: 'icon-button', 'aria-label': 'Close the history', title: 'Close' }, '✕');
    this.list = h('ol', { class: 'history-list', 'aria-label': 'Undo history' });
    this.el = h('section', { class: 'history-panel', 'aria-label': 'History', hidden: '' },
      h('div', { class: 'history-header' }, h('span', {}, 'History'), close), this.list);
    close.addEventListener('click', () => this.toggle(false));
    parent.append(this.el);
    store.subscribe((e) => { if ((e === 'document' || e === 'opened') && this.open) this.render(); });
  }

  get open(): boolean {
    return !this.el.hidden;
  }

  toggle(open = !this.open): void {
    this.el.hidden = !open;
    if (open) this.render();
    this.onToggle?.(open);
  }

  private render(): void {
    const { labels, done } = this.store.steps;
    const row = (label: string, to: number) => {
      const b = h('button', {
        class: `history-step${to === done ? ' current' : ''}${to > done ? ' undone' : ''}`,
        'aria-current': to === done ? 'step' : undefined,
        title: to === done ? 'Where you are' : to < done ? `Undo back to here (${done - to} step${done - to === 1 ? '' : 's'})` : `Redo up to here (${to - done} step${to - done === 1 ? '' : 's'})`,
      }, label);
      b.addEventListener('click', () => this.store.goTo(to));
      return h('li', {}, b);
    };
    this.list.replaceChildren(row('Start', 0), ...labels.map((l, i) => row(l, i + 1)));
    this.list.querySelector('[aria-current]')?.scrollIntoView({ block: 'nearest' });
  }
}
