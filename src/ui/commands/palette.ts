/**
 * A searchable list in a dialog over the editor: the add palette (Shift+A)
 * and the command palette (F3, Ctrl+K) are two of these. Type to filter (by
 * name, category or alias), arrow keys and Enter or a click choose, Esc
 * closes. It is a modal <dialog>, so it lies over everything at any window
 * size, and the list scrolls inside it.
 */
import { h } from '../dom.ts';

export interface PaletteItem {
  readonly id: string;
  readonly label: string;
  /** The category, shown beside the label and searched. */
  readonly group: string;
  /** A key that does the same, shown at the right. */
  readonly hint?: string;
  readonly description?: string;
  /** A picture of it (the add palette's op thumbnails), shown with the description. */
  readonly image?: string;
  readonly aliases?: readonly string[];
  /** Why it cannot be chosen now; still listed, greyed, with the reason. */
  readonly disabled?: string | null;
}

const words = (s: string) => s.toLowerCase().split(/[^a-z0-9]+/).filter(Boolean);

/**
 * The items that match a query, best first. Every word of the query must
 * start a word of the label, an alias or the category (or lie inside the
 * label); labels that start with the query come first, then recent items.
 * An empty query gives the recent items, then the rest in their order.
 */
export function rankItems(items: readonly PaletteItem[], query: string, recent: readonly string[] = []): PaletteItem[] {
  const q = words(query);
  const recentAt = (id: string) => { const i = recent.indexOf(id); return i < 0 ? recent.length : i; };
  if (q.length === 0) {
    return items.map((item, i) => ({ item, i })).sort((a, b) => recentAt(a.item.id) - recentAt(b.item.id) || a.i - b.i).map((x) => x.item);
  }
  const whole = q.join(' ');
  const scored: { item: PaletteItem; score: number; i: number }[] = [];
  items.forEach((item, i) => {
    const label = item.label.toLowerCase();
    const labelWords = words(item.label);
    const aliasWords = (item.aliases ?? []).flatMap(words);
    const groupWords = words(item.group);
    let score = label.startsWith(whole) ? 0 : 10;
    for (const t of q) {
      if (labelWords.some((w) => w.startsWith(t))) score += 1;
      else if (label.includes(t)) score += 2;
      else if (aliasWords.some((w) => w.startsWith(t))) score += 3;
      else if (groupWords.some((w) => w.startsWith(t))) score += 4;
      else return;
    }
    scored.push({ item, score, i });
  });
  return scored.sort((a, b) => a.score - b.score || recentAt(a.item.id) - recentAt(b.item.id) || a.i - b.i).map((x) => x.item);
}

export interface PaletteOptions {
  readonly title: string;
  /** The dialog's accessible name (default: "<title> palette"). */
  readonly label?: string;
  readonly placeholder: string;
  readonly items: () => readonly PaletteItem[];
  readonly choose: (item: PaletteItem) => void;
  /** Ids of recently chosen items, most recent first (shown first, under "Recent", while the query is empty). */
  readonly recent?: () => readonly string[];
  /** Shown between the search field and the list (the add palette's "inside" switch). */
  readonly extra?: HTMLElement;
}

export class Palette {
  readonly dialog: HTMLDialogElement;
  readonly input: HTMLInputElement;
  private readonly list: HTMLElement;
  private readonly footer: HTMLElement;
  private static count = 0;
  private readonly prefix = `palette${++Palette.count}`;
  private shown: PaletteItem[] = [];
  private active = 0;

  constructor(private readonly options: PaletteOptions) {
    this.input = h('input', {
      type: 'text', class: 'palette-input', placeholder: options.placeholder, 'aria-label': `Search ${options.title.toLowerCase()}`,
      role: 'combobox', 'aria-expanded': 'true', 'aria-autocomplete': 'list', autocomplete: 'off', spellcheck: 'false',
    }) as HTMLInputElement;
    this.list = h('div', { class: 'palette-list', role: 'listbox', 'aria-label': `${options.title} results` });
    this.footer = h('div', { class: 'palette-footer muted' });
    // Named "… palette", apart from the toolbar's Add button and the inspector's Add select.
    this.dialog = h('dialog', { class: 'palette', 'aria-label': options.label ?? `${options.title} palette` },
      h('div', { class: 'palette-title' }, options.title, h('span', { class: 'muted' }, '↑↓ Enter · Esc')),
      this.input, ...(options.extra ? [options.extra] : []), this.list, this.footer) as HTMLDialogElement;
    this.input.addEventListener('input', () => this.filter());
    this.input.addEventListener('keydown', (e) => this.onKey(e));
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.close(); });
    document.body.append(this.dialog);
  }

  open(query = ''): void {
    if (!this.dialog.open) this.dialog.showModal();
    this.input.value = query;
    this.filter();
    this.input.focus();
  }

  close(): void {
    if (this.dialog.open) this.dialog.close();
  }

  private filter(): void {
    const recent = this.options.recent?.() ?? [];
    const query = this.input.value;
    this.shown = rankItems(this.options.items(), query, recent);
    const rows: HTMLElement[] = [];
    let group = '';
    this.shown.forEach((item, i) => {
      // Headings only while browsing: a search is one ranked list.
      const heading = query.trim() ? '' : recent.includes(item.id) ? 'Recent' : item.group;
      if (heading && heading !== group) rows.push(h('div', { class: 'palette-heading', role: 'presentation' }, heading));
      group = heading || group;
      const row = h('div', {
        class: `palette-item${item.disabled ? ' disabled' : ''}`, role: 'option', id: `${this.prefix}-${i}`,
        'aria-disabled': item.disabled ? 'true' : undefined, 'data-id': item.id, 'aria-label': item.label,
        title: item.disabled ?? item.description ?? '',
      },
      h('span', { class: 'palette-label' }, item.label),
      h('span', { class: 'palette-group' }, query.trim() ? item.group : ''),
      h('kbd', { class: 'palette-key' }, item.hint ?? ''));
      row.addEventListener('pointermove', () => { if (this.active !== i) this.setActive(i, false); });
      row.addEventListener('click', () => this.choose(i));
      rows.push(row);
    });
    if (this.shown.length === 0) rows.push(h('div', { class: 'palette-empty muted' }, `Nothing matches "${query.trim()}"`));
    this.list.replaceChildren(...rows);
    this.setActive(0);
  }

  private setActive(i: number, scroll = true): void {
    this.active = Math.max(0, Math.min(i, this.shown.length - 1));
    const rows = this.list.querySelectorAll<HTMLElement>('[role="option"]');
    rows.forEach((r, k) => r.setAttribute('aria-selected', String(k === this.active)));
    const row = rows[this.active];
    if (row) {
      this.input.setAttribute('aria-activedescendant', row.id);
      if (scroll) row.scrollIntoView({ block: 'nearest' });
    }
    const item = this.shown[this.active];
    const text = item ? item.disabled ?? item.description ?? '' : '';
    if (item?.image) {
      const img = h('img', { src: item.image, alt: '', width: 100, height: 80, class: 'palette-thumb' });
      img.addEventListener('error', () => img.remove());
      this.footer.replaceChildren(img, h('span', {}, text));
    } else {
      this.footer.textContent = text;
    }
  }

  private choose(i: number): void {
    const item = this.shown[i];
    if (!item || item.disabled) return;
    this.close();
    this.options.choose(item);
  }

  private onKey(e: KeyboardEvent): void {
    const page = Math.max(1, Math.floor(this.list.clientHeight / 28));
    if (e.key === 'ArrowDown') this.setActive((this.active + 1) % Math.max(1, this.shown.length));
    else if (e.key === 'ArrowUp') this.setActive((this.active - 1 + this.shown.length) % Math.max(1, this.shown.length));
    else if (e.key === 'PageDown') this.setActive(this.active + page);
    else if (e.key === 'PageUp') this.setActive(this.active - page);
    else if (e.key === 'Enter') this.choose(this.active);
    else if (e.key === 'Escape') this.close();
    else return;
    e.preventDefault();
    e.stopPropagation();
  }
}
