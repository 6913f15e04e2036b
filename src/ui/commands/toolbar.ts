/**
 * The toolbar: buttons drawn from the command table (Add, Delete, Undo,
 * Redo, Scenes, Open, Save, Share, Embed, Export, History, help), each with
 * its key in its tooltip; Undo and Redo say what they would do.
 */
import { DEBUG_VIEWS } from '../../renderer/index.ts';
import type { CommandRegistry } from './commands.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

export interface ToolbarActions {
  setDebugView(view: number): void;
  /** Where a command that cannot run says why. */
  say(why: string): void;
}

export class Toolbar {
  private readonly buttons: { el: HTMLButtonElement; id: string }[] = [];
  private readonly saveButton: HTMLButtonElement;
  private readonly brand: HTMLElement;
  /** The room's connection (connected, offline with n unsynced changes, reconnecting); hidden outside a room. */
  private readonly roomStatus: HTMLElement;
  /** The others in the room (presence.ts fills it). */
  readonly avatars: HTMLElement;
  /** The debug-view picker; the app places it over the viewport. */
  readonly viewControl: HTMLElement;
  readonly viewSelect: HTMLSelectElement;

  constructor(private readonly root: HTMLElement, private readonly store: Store, private readonly registry: CommandRegistry, actions: ToolbarActions) {
    this.brand = h('span', { class: 'brand' }, 'Isoform');
    this.roomStatus = h('span', { class: 'room-status', role: 'status', 'aria-label': 'Room', hidden: '' });
    this.avatars = h('span', { class: 'room-peers', role: 'group', 'aria-label': 'People in the room' });
    const button = (id: string, text: string, cls = 'button', extra: Record<string, string> = {}) => {
      const el = h('button', { class: cls, ...extra }, text);
      el.addEventListener('click', (e) => {
        // Shift-click on Save: save as.
        registry.run(id === 'file.save' && e.shiftKey ? 'file.saveAs' : id, actions.say);
      });
      this.buttons.push({ el, id });
      return el;
    };
    const exportTo = h('select', {
      'aria-label': 'Export', class: 'select',
      title: 'Download the scene as shader code (Shadertoy, GLSL, HLSL, Unity, WGSL) or as a mesh',
    },
      h('option', { value: '' }, 'Export…'),
      ...registry.commands.filter((c) => c.category === 'Export').map((c) => h('option', { value: c.id.replace(/^export\./, '') }, c.label.replace(/^Export /, '').replace(/^mesh/, 'Mesh'))));
    exportTo.addEventListener('change', () => {
      if (exportTo.value) registry.run(`export.${exportTo.value}`, actions.say);
      exportTo.value = '';
    });

    const view = h('select', { 'aria-label': 'Debug view', class: 'select' },
      ...DEBUG_VIEWS.map((v) => h('option', { value: v.value }, v.label)));
    this.viewSelect = view;
    view.addEventListener('change', () => actions.setDebugView(Number(view.value)));

    this.saveButton = button('file.save', 'Save');
    root.replaceChildren(
      this.brand, this.roomStatus, this.avatars,
      button('add.palette', 'Add…', 'button primary', { 'aria-haspopup': 'dialog' }),
      button('edit.delete', 'Delete'), button('edit.undo', 'Undo'), button('edit.redo', 'Redo'),
      button('edit.history', 'History', 'button wide-only', { 'aria-pressed': 'false' }),
      h('span', { class: 'spacer' }),
      button('file.scenes', 'Scenes'), button('file.open', 'Open'), this.saveButton,
      button('file.share', 'Share link'), button('file.invite', 'Invite', 'button wide-only'), button('file.embed', 'Embed'),
      exportTo,
      button('help.commands', '⋯', 'button narrow-only', { 'aria-label': 'More commands' }),
      button('help.shortcuts', '?', 'button help-button', { 'aria-label': 'Help: keys, mouse and commands' }),
    );
    this.viewControl = h('label', { class: 'inline-label viewport-view' }, 'View ', view);
    store.subscribe(() => this.sync());
    this.sync();
  }

  /** Marks the History button while its panel is open. */
  setHistoryOpen(open: boolean): void {
    this.buttons.find((b) => b.id === 'edit.history')?.el.setAttribute('aria-pressed', String(open));
  }

  /** Shows the room's connection state (`state` colours it), or hides it (null: not in a room). */
  showRoom(text: string | null, state = ''): void {
    this.roomStatus.hidden = text === null;
    this.root.classList.toggle('in-room', text !== null);
    this.roomStatus.textContent = text ?? '';
    this.roomStatus.title = text ?? '';
    this.roomStatus.dataset.state = state;
  }

  /** Shows the document's name, with a dot while there are changes not saved to a file. */
  showFile(name: string, fileName: string, dirty: boolean): void {
    this.brand.textContent = 'Isoform';
    const title = `${dirty ? 'Changes not saved to a file' : 'Saved'} (${fileName}); autosaved in this browser`;
    this.brand.append(h('span', { class: `file-name${dirty ? ' dirty' : ''}`, title }, ` ${name}${dirty ? ' •' : ''}`));
    this.saveButton.classList.toggle('primary', dirty);
    document.title = `${dirty ? '• ' : ''}${name} — Isoform`;
  }

  /** Labels, tooltips and disabled states from the table, now. */
  sync(): void {
    for (const { el, id } of this.buttons) {
      const c = this.registry.get(id);
      const why = c.unavailable?.() ?? null;
      const key = this.registry.keyLabel(id);
      const what = c.title?.() ?? c.description ?? c.label;
      // Runs on every edit (each step of a drag): the DOM is touched only where something changed.
      const title = `${what}${key ? ` (${key})` : ''}${why ? ` — ${why}` : ''}`;
      if (el.title !== title) el.title = title;
      // Undo, Redo and Delete are greyed when they cannot run; the rest say why on click.
      const disabled = (id === 'edit.undo' || id === 'edit.redo' || id === 'edit.delete') && why !== null;
      if (el.disabled !== disabled) el.disabled = disabled;
    }
  }
}
