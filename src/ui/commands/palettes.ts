/**
 * The two palettes drawn from the command table: Add (Shift+A, the toolbar's
 * Add button) lists the add and modifier commands, recent ones first; the
 * command palette (F3, Ctrl+K) lists every command with its key.
 */
import { categoryLabels, getOp } from '../../ops/index.ts';
import type { Command, CommandRegistry } from './commands.ts';
import { h } from '../dom.ts';
import { Palette, type PaletteItem } from './palette.ts';

const RECENT_KEY = 'isoform.recentAdds';
const RECENT_MAX = 6;

function readRecent(): string[] {
  try {
    const v = JSON.parse(localStorage.getItem(RECENT_KEY) ?? '[]') as unknown;
    return Array.isArray(v) ? v.filter((x): x is string => typeof x === 'string').slice(0, RECENT_MAX) : [];
  } catch {
    return [];
  }
}

/** What the add palette's switch says and does. */
export interface AddTarget {
  /** The selected combiner's name when there is one to add into, else null. */
  combiner(): string | null;
  /** Whether adds go into it by default (it has fewer than two children). */
  wantsChildren(): boolean;
  /** The switch, while the palette is open; null once it closes. */
  setInside(inside: boolean | null): void;
  /** Items beyond the command table (the Components group), and what choosing one does (false: not one of them). */
  extraItems?(): PaletteItem[];
  chooseExtra?(id: string): boolean;
}

export class AddPalette {
  readonly palette: Palette;
  private readonly insideBox: HTMLInputElement;
  private readonly insideLabel: HTMLElement;
  private readonly insideRow: HTMLElement;
  private recent = readRecent();

  constructor(private readonly registry: CommandRegistry, private readonly target: AddTarget, say: (why: string) => void) {
    this.insideBox = h('input', { type: 'checkbox' }) as HTMLInputElement;
    this.insideLabel = h('span', {});
    this.insideRow = h('label', { class: 'palette-switch', title: 'Unticked, the new node goes beside the selection, in its parent' }, this.insideBox, this.insideLabel);
    this.insideBox.addEventListener('change', () => target.setInside(this.insideBox.checked));
    const items = (): PaletteItem[] => [
      ...registry.commands.filter((c) => (c.category === 'Add' && c.id !== 'add.palette') || c.category === 'Modifier').map((c) => this.item(c)),
      ...(target.extraItems?.() ?? []),
    ];
    this.palette = new Palette({
      title: 'Add', placeholder: 'Find a shape, combiner or modifier ("ball", "cut", "twist")',
      items, recent: () => this.recent, extra: this.insideRow,
      choose: (item) => {
        this.recent = [item.id, ...this.recent.filter((id) => id !== item.id)].slice(0, RECENT_MAX);
        try { localStorage.setItem(RECENT_KEY, JSON.stringify(this.recent)); } catch { /* private mode: recents last this session */ }
        if (!target.chooseExtra?.(item.id)) registry.run(item.id, say);
      },
    });
    this.palette.dialog.addEventListener('close', () => target.setInside(null));
  }

  private item(c: Command): PaletteItem {
    const kind = c.id.slice(c.id.indexOf('.') + 1);
    const isModifier = c.category === 'Modifier';
    const label = isModifier ? c.label.replace(/^Add modifier: /, '') : c.label.replace(/^Add /, '');
    const group = isModifier ? categoryLabels.modifier : categoryLabels[getOp(kind).category];
    const image = `${import.meta.env.BASE_URL}ops/${kind}.png`;
    return { id: c.id, label, group, description: c.description, aliases: c.aliases, image, disabled: c.unavailable?.() ?? null };
  }

  /** Opens the palette; `inside` forces adding into the selected combiner. */
  open(inside?: boolean): void {
    const combiner = this.target.combiner();
    const on = combiner !== null && (inside ?? this.target.wantsChildren());
    this.insideRow.hidden = combiner === null;
    this.insideBox.checked = on;
    this.insideLabel.textContent = combiner ? ` Inside ${combiner}` : '';
    this.target.setInside(on);
    this.palette.open();
  }
}

export class CommandPalette {
  readonly palette: Palette;

  constructor(registry: CommandRegistry, say: (why: string) => void) {
    this.palette = new Palette({
      title: 'Commands', label: 'Command palette', placeholder: 'Type a command ("undo", "export", "frame")',
      items: () => registry.commands.map((c) => ({
        id: c.id, label: c.title?.() ?? c.label, group: c.category, hint: c.keys?.[0], description: c.description,
        aliases: [...(c.aliases ?? []), c.label], disabled: c.unavailable?.() ?? null,
      })),
      choose: (item) => registry.run(item.id, say),
    });
  }

  open(): void {
    this.palette.open();
  }
}
