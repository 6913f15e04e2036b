/**
 * The command table's machinery: what a command is, how a key press finds
 * one, and the one dispatcher everything goes through. The toolbar, the node
 * menu, the add palette, the command palette, the `?` overlay and the
 * keyboard are all drawn from one table (editorCommands.ts), so a command is
 * written once: its label, keys, when it applies and what it does.
 */

export type CommandCategory = 'File' | 'Edit' | 'Add' | 'Modifier' | 'Node' | 'Component' | 'Select' | 'View' | 'Gizmo' | 'Export' | 'Help';

export interface Command {
  /** Stable id ("edit.undo"); menus and tests name commands by it. */
  readonly id: string;
  readonly label: string;
  readonly category: CommandCategory;
  /** Keys as written in the overlay ("Ctrl+Shift+Z", "Shift+A", "F3", "?"); Ctrl is also Cmd. */
  readonly keys?: readonly string[];
  /**
   * Where the keys work: `editor` (default) everywhere but in a text field or
   * a dialog; `anywhere` in fields too (Ctrl+S); `native`: the browser's own
   * event carries them out (copy and paste), so the dispatcher only lists them.
   */
  readonly scope?: 'editor' | 'anywhere' | 'native';
  /** One line on what it does (the palette and the overlay show it). */
  readonly description?: string;
  /** Other words that find it in a palette ("ball" for Sphere). */
  readonly aliases?: readonly string[];
  /** Why it cannot run now ("Select a node first"), or null when it can. */
  readonly unavailable?: () => string | null;
  /** A label that says more, now ("Undo: move Ball"). */
  readonly title?: () => string;
  readonly run: () => void;
}

/** Mouse and camera gestures: not commands, but the overlay lists them beside the keys. */
export const gestures: readonly (readonly [string, string])[] = [
  ['Left-drag in the viewport', 'orbit the camera about its target'],
  ['Right-drag, or Shift / Ctrl + left-drag', 'pan the camera'],
  ['Wheel, or middle-drag', 'zoom (orthographic: the zoom, not the distance)'],
  ['Click', 'select what is under the cursor (the sky: nothing)'],
  ['Shift+click', 'add to the selection, or take out'],
  ['Drag a gizmo axis or a handle', 'move, turn or size the node; set that parameter (Ctrl snaps: 0.1 units, 15°; handles 0.05, 5°)'],
  ['Right-click a tree row', 'the node menu'],
  ['Double-click a tree row', 'rename'],
  ['Drag a tree row', 'reorder, or drop onto a combiner to move it in'],
];

const MODIFIER_ORDER = ['Ctrl', 'Alt', 'Shift'] as const;

/** The key of a keyboard event as the table writes keys: "Ctrl+Shift+Z", "Shift+A", "F3", "?", "Delete". */
export function keyOf(e: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey'>): string {
  let key = e.key;
  if (key === ' ') key = 'Space';
  else if (key === 'Esc') key = 'Escape';
  const letter = /^[a-z]$/i.test(key);
  if (letter) key = key.toUpperCase();
  // A printed symbol ("?", "+") already says whether Shift was down.
  const symbol = key.length === 1 && !letter && !/[0-9]/.test(key);
  const mods = [e.ctrlKey || e.metaKey ? 'Ctrl' : '', e.altKey ? 'Alt' : '', e.shiftKey && !symbol ? 'Shift' : ''].filter(Boolean);
  return [...mods, key].join('+');
}

/** A table key in the form keyOf gives ("shift+a" → "Shift+A"), so either may be written. */
export function normalizeKey(key: string): string {
  const parts = key.split('+');
  const last = parts.length > 1 && parts.at(-1) === '' ? '+' : parts.pop()!;
  const mods = new Set(parts.filter(Boolean).map((m) => (m.toLowerCase() === 'cmd' || m.toLowerCase() === 'meta' ? 'Ctrl' : m[0]!.toUpperCase() + m.slice(1).toLowerCase())));
  return keyOf({
    key: last, ctrlKey: mods.has('Ctrl'), metaKey: false, altKey: mods.has('Alt'), shiftKey: mods.has('Shift'),
  });
}

/** The table and its one dispatcher. */
export class CommandRegistry {
  private readonly byId = new Map<string, Command>();
  private readonly byKey = new Map<string, Command>();
  /** Called after any command runs (menus refresh their labels). */
  onRun: ((c: Command) => void) | null = null;

  constructor(readonly commands: readonly Command[]) {
    for (const c of commands) {
      if (this.byId.has(c.id)) throw new Error(`two commands have the id ${c.id}`);
      this.byId.set(c.id, c);
      for (const k of c.keys ?? []) {
        const key = normalizeKey(k);
        const other = this.byKey.get(key);
        if (other) throw new Error(`${c.id} and ${other.id} both take ${k}`);
        this.byKey.set(key, c);
      }
    }
  }

  get(id: string): Command {
    const c = this.byId.get(id);
    if (!c) throw new Error(`no command ${id}`);
    return c;
  }

  /** The command a key runs, if any. */
  forKey(key: string): Command | undefined {
    return this.byKey.get(normalizeKey(key));
  }

  /** Why a command cannot run now, or null. */
  unavailable(id: string): string | null {
    return this.get(id).unavailable?.() ?? null;
  }

  /** Runs a command; one that does not apply now says why and does nothing. Returns whether it ran. */
  run(id: string, say?: (why: string) => void): boolean {
    const c = this.get(id);
    const why = c.unavailable?.() ?? null;
    if (why) {
      say?.(`${c.label}: ${why}`);
      return false;
    }
    c.run();
    this.onRun?.(c);
    return true;
  }

  /**
   * The keyboard: finds the command for a key press and runs it. `typing`:
   * the focus is in a text field or a dialog, where only `anywhere` keys act.
   * Returns whether the event was taken.
   */
  handleKey(e: KeyboardEvent, typing: boolean, say?: (why: string) => void): boolean {
    const c = this.byKey.get(keyOf(e));
    if (!c || c.scope === 'native') return false;
    if (typing && c.scope !== 'anywhere') return false;
    e.preventDefault();
    this.run(c.id, say);
    return true;
  }

  /** The first key of a command, for menus and tooltips ("Ctrl+Z"), or ''. */
  keyLabel(id: string): string {
    return this.get(id).keys?.[0] ?? '';
  }
}
