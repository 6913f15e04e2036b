/**
 * Share → Invite: puts the open scene into a new room of a sync server
 * (`isoform serve`) and shows its two links, "can edit" and "can view",
 * each with Copy and Revoke; "Open the room here" joins it in this tab.
 * The server's address is remembered in this browser.
 */
import { serializeDocument } from '../../scene/index.ts';
import { checkServer, httpOf, roomLink, type RoomLink } from '../../sync/links.ts';
import { h } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

const SERVER_KEY = 'isoform:sync-server';
const DEFAULT_SERVER = 'ws://localhost:1234';

export class InviteDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly server: HTMLInputElement;
  private readonly status = h('p', { class: 'muted', role: 'status' });
  private readonly links = h('div', { class: 'invite-links' });
  /** The room made last, with both its tokens. */
  private made: { server: string; room: string; edit: string; view: string } | null = null;
  /** Opens a room link in this tab (main.ts joins it). */
  onJoin: ((link: string) => void) | null = null;

  constructor(private readonly store: Store) {
    const close = h('button', { class: 'button', type: 'button' }, 'Close');
    this.server = h('input', { type: 'text', class: 'field', 'aria-label': 'Sync server', spellcheck: 'false', value: localStorage.getItem(SERVER_KEY) ?? DEFAULT_SERVER }) as HTMLInputElement;
    const create = h('button', { class: 'button primary', type: 'button' }, 'Create room');
    create.addEventListener('click', () => void this.create());
    this.dialog = h('dialog', { class: 'scenes-dialog invite-dialog', 'aria-label': 'Invite' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Invite people to edit this scene'), close),
      h('p', { class: 'muted' }, 'The scene goes into a new room on a sync server (start one with npx isoform serve). Everyone with the edit link edits it with you, live; the view link only watches. Each link can be revoked.'),
      h('label', { class: 'inline-label' }, 'Server ', this.server, create),
      this.status, this.links);
    close.addEventListener('click', () => this.dialog.close());
    document.body.append(this.dialog);
  }

  open(): void {
    this.render();
    this.dialog.showModal();
  }

  private async create(): Promise<void> {
    const server = checkServer(this.server.value.trim());
    if ('error' in server) { this.status.textContent = server.error; return; }
    localStorage.setItem(SERVER_KEY, server.url);
    this.status.textContent = 'Creating the room…';
    let r: Response;
    try {
      r = await fetch(`${httpOf(server.url)}/rooms`, { method: 'POST', body: serializeDocument(this.store.fullDoc), headers: { 'Content-Type': 'application/json' } });
    } catch (e) {
      this.status.textContent = `The sync server at ${server.url} cannot be reached (${(e as Error).message}). Is npx isoform serve running there?`;
      return;
    }
    const json = await r.json().catch(() => ({})) as { room?: string; edit?: string; view?: string; error?: string };
    if (r.status !== 201 || !json.room || !json.edit || !json.view) {
      this.status.textContent = `The server refused the scene: ${json.error ?? r.status}`;
      return;
    }
    this.made = { server: server.url, room: json.room, edit: json.edit, view: json.view };
    this.status.textContent = 'The room is ready. Send a link; open the room here to edit with the others.';
    this.render();
  }

  private linkOf(token: string): string {
    const m = this.made!;
    const editor = `${location.origin}${location.pathname}`;
    return roomLink(editor, { server: m.server, room: m.room, token } satisfies RoomLink);
  }

  private render(): void {
    this.links.replaceChildren();
    if (!this.made) return;
    const m = this.made;
    for (const [label, token] of [['Can edit', m.edit], ['Can view', m.view]] as const) {
      const url = this.linkOf(token);
      const field = h('input', { type: 'text', class: 'field invite-link', readonly: '', value: url, 'aria-label': `${label} link` }) as HTMLInputElement;
      const copy = h('button', { class: 'button', type: 'button' }, 'Copy');
      copy.addEventListener('click', () => void navigator.clipboard.writeText(url).then(
        () => { this.status.textContent = `${label} link copied`; },
        () => { field.select(); this.status.textContent = 'Copy the selected link by hand (no clipboard permission here)'; },
      ));
      const revoke = h('button', { class: 'button', type: 'button' }, 'Revoke');
      revoke.addEventListener('click', () => void this.revoke(token, label, revoke));
      this.links.append(h('div', { class: 'invite-row' }, h('span', { class: 'invite-label' }, label), field, copy, revoke));
    }
    const join = h('button', { class: 'button primary', type: 'button' }, 'Open the room here');
    join.addEventListener('click', () => { this.dialog.close(); this.onJoin?.(this.linkOf(m.edit)); });
    this.links.append(join);
  }

  private async revoke(token: string, label: string, button: HTMLButtonElement): Promise<void> {
    const m = this.made!;
    try {
      const r = await fetch(`${httpOf(m.server)}/rooms/revoke`, { method: 'POST', body: JSON.stringify({ room: m.room, token: m.edit, revoke: token }), headers: { 'Content-Type': 'application/json' } });
      const json = await r.json().catch(() => ({})) as { error?: string };
      if (!r.ok) { this.status.textContent = `Not revoked: ${json.error ?? r.status}`; return; }
    } catch (e) {
      this.status.textContent = `Not revoked: the server cannot be reached (${(e as Error).message})`;
      return;
    }
    this.status.textContent = `The ${label.toLowerCase()} link is revoked: it opens nothing any more`;
    button.disabled = true;
    button.textContent = 'Revoked';
  }
}
