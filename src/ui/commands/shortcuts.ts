/** The "?" overlay: every command that has a key, from the command table, and the mouse and camera gestures. */
import { gestures, type CommandRegistry } from './commands.ts';
import { h } from '../dom.ts';

export class ShortcutsOverlay {
  private readonly dialog: HTMLDialogElement;

  constructor(registry: CommandRegistry, openPalette: () => void) {
    const close = h('button', { class: 'button' }, 'Close');
    const palette = h('button', { class: 'button' }, 'All commands (F3)');
    const keyed = registry.commands.filter((c) => (c.keys?.length ?? 0) > 0);
    const categories = [...new Set(keyed.map((c) => c.category))];
    this.dialog = h('dialog', { class: 'scenes-dialog shortcuts-dialog', 'aria-label': 'Keyboard shortcuts' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Keys and mouse'), palette, close),
      h('p', { class: 'muted' }, 'Keys act on the viewport and the scene; while you type in a field they type (Ctrl+S and Ctrl+O still work). Ctrl is Cmd on a Mac.'),
      h('div', { class: 'shortcut-columns' },
        h('table', { class: 'shortcut-table', 'aria-label': 'Mouse and camera' },
          h('caption', {}, 'Mouse and camera'),
          ...gestures.map(([k, what]) => h('tr', {}, h('th', {}, k), h('td', {}, what)))),
        ...categories.map((cat) => h('table', { class: 'shortcut-table', 'aria-label': `${cat} keys` },
          h('caption', {}, cat),
          ...keyed.filter((c) => c.category === cat).map((c) => h('tr', { 'data-command': c.id },
            h('th', {}, c.keys!.join(' / ')), h('td', {}, c.label, c.description ? h('span', { class: 'muted' }, ` — ${c.description}`) : '')))))),
    );
    close.addEventListener('click', () => this.dialog.close());
    palette.addEventListener('click', () => { this.dialog.close(); openPalette(); });
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.dialog.close(); });
    document.body.append(this.dialog);
  }

  toggle(): void {
    if (this.dialog.open) this.dialog.close();
    else this.dialog.showModal();
  }
}
