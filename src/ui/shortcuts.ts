/** The "?" overlay: every keyboard shortcut, in one place. */
import { h } from './dom.ts';

export const shortcuts: readonly (readonly [string, string])[] = [
  ['Click', 'select what is under the cursor (the sky: nothing)'],
  ['Shift+click', 'add to the selection, or take out'],
  ['W / E / R', 'gizmo: move / rotate / scale'],
  ['Q', 'gizmo: local or world axes'],
  ['Ctrl (while dragging)', 'snap: 0.1 units, 15°, 0.1 scale (handles: 0.05, 5°)'],
  ['F', 'frame the selection (nothing selected: the scene)'],
  ['O', 'perspective or orthographic view'],
  ['G', 'world grid over the picture'],
  ['Shift+D', 'duplicate the selection'],
  ['Ctrl+G', 'group the selection (siblings) into a new union'],
  ['H / Alt+H', 'hide or show the selection / show every hidden node'],
  ['Shift+H', 'solo: show only the selection (again: show everything)'],
  ['Right-click a tree row, or Shift+F10', 'node menu: wrap in a combiner, add a modifier, hide, solo…'],
  ['Drag a handle', 'set that parameter (dots on the selected node; Ctrl snaps)'],
  ['Delete / Backspace', 'delete the selection'],
  ['Ctrl+C / Ctrl+V', 'copy / paste nodes (as JSON, also between tabs)'],
  ['Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y', 'undo / redo'],
  ['Ctrl+S / Ctrl+Shift+S / Ctrl+O', 'save / save as / open a file'],
  ['Esc', 'cancel a drag, close a menu, clear the selection'],
  ['?', 'this list'],
];

export class ShortcutsOverlay {
  private readonly dialog: HTMLDialogElement;

  constructor() {
    const close = h('button', { class: 'button' }, 'Close');
    this.dialog = h('dialog', { class: 'scenes-dialog shortcuts-dialog', 'aria-label': 'Keyboard shortcuts' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Keyboard shortcuts'), close),
      h('p', { class: 'muted' }, 'Keys act on the viewport and the scene; while you type in a field they type.'),
      h('table', { class: 'shortcut-table' }, ...shortcuts.map(([k, what]) => h('tr', {}, h('th', {}, k), h('td', {}, what)))),
    );
    close.addEventListener('click', () => this.dialog.close());
    this.dialog.addEventListener('click', (e) => { if (e.target === this.dialog) this.dialog.close(); });
    document.body.append(this.dialog);
  }

  toggle(): void {
    if (this.dialog.open) this.dialog.close();
    else this.dialog.showModal();
  }
}
