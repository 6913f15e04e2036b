/**
 * Joining a room: the editor's document becomes the room's shared Yjs
 * document (docs/collaboration.md). Local edits go out through the sync
 * binding as the fields they change; remote ones come in as documents the
 * store receives (a remote value edit builds no pipeline: it is a values
 * change like a local one). The Yjs document is kept in IndexedDB
 * (y-indexeddb), so edits made offline survive a reload and merge when the
 * server is back; Hocuspocus's provider reconnects with backoff.
 * Yjs and the provider load with the first room joined.
 */
import type { RoomLink } from '../../sync/links.ts';
import type { Store } from '../pipeline/store.ts';
import type { AwarenessLike } from './presence.ts';

/** What the toolbar shows about the room's connection. */
export interface RoomStatus {
  readonly state: 'connecting' | 'connected' | 'offline' | 'refused';
  /** Local changes the server has not acknowledged yet. */
  readonly unsynced: number;
  readonly readOnly: boolean;
  /** Why the server refused (a link, an update). */
  readonly reason?: string;
}

export interface RoomSession {
  readonly link: RoomLink;
  readonly status: RoomStatus;
  /** Who is in the room (presence.ts). */
  readonly awareness: AwarenessLike;
  leave(): void;
}

export const statusText = (s: RoomStatus): string => {
  const view = s.readOnly ? ', view only' : '';
  if (s.state === 'refused') return `Refused${s.reason ? `: ${s.reason}` : ''}`;
  if (s.state === 'connected') return s.unsynced > 0 ? `Syncing (${s.unsynced})${view}` : `Connected${view}`;
  if (s.state === 'offline') return `Offline (${s.unsynced} unsynced change${s.unsynced === 1 ? '' : 's'})${view}`;
  return `Reconnecting${view}`;
};

const VIEW_ONLY = 'This is a view link: you can look and move the camera, not edit. Ask for an edit link to change the scene.';

/**
 * Joins the room of `link`: resolves once the document is here (from this
 * browser's copy, or else from the server), or rejects with the reason the
 * server gave. `onStatus` hears every change of the connection's state.
 */
export async function joinRoom(store: Store, link: RoomLink, onStatus: (s: RoomStatus) => void, name = 'Shared scene'): Promise<RoomSession> {
  const [Y, { HocuspocusProvider }, { IndexeddbPersistence }, { SceneBinding }] = await Promise.all([
    import('yjs'), import('@hocuspocus/provider'), import('y-indexeddb'), import('../../sync/binding.ts'),
  ]);
  const ydoc = new Y.Doc();
  const local = typeof indexedDB === 'undefined' ? null : new IndexeddbPersistence(`isoform-room:${link.room}`, ydoc);
  if (local) await local.whenSynced;
  let status: RoomStatus = { state: 'connecting', unsynced: 0, readOnly: false };
  const set = (s: Partial<RoomStatus>) => { status = { ...status, ...s }; onStatus(status); };
  let binding: InstanceType<typeof SceneBinding> | null = null;
  let opened = false;
  let failed: ((reason: string) => void) | null = null;
  const open = () => {
    if (opened) return;
    binding = new SceneBinding(ydoc);
    const doc = binding.doc;
    if (!doc) return;
    opened = true;
    store.load(doc, name, 'room', `room:${link.room}`);
    store.share(binding);
    if (status.readOnly) store.setReadOnly(VIEW_ONLY);
    binding.onRemote = (change) => {
      const gone = store.receive(change.doc);
      if (gone.length > 0 && !change.undo) store.say({ kind: 'info', text: `Someone else deleted ${gone.map((n) => JSON.stringify(n)).join(', ')}, which you had selected` });
    };
    binding.onInvalid = (r) => {
      store.say({ kind: 'error', text: `The shared scene merged into one this editor cannot show (${r.ok ? '' : r.errors[0]?.path ?? ''}); the last good one stays` });
    };
  };
  const provider = new HocuspocusProvider({
    url: link.server,
    name: link.room,
    document: ydoc,
    token: link.token,
    onStatus: ({ status: s }) => set({ state: s === 'connected' ? 'connected' : s === 'disconnected' ? 'offline' : 'connecting' }),
    onAuthenticated: ({ scope }) => {
      set({ readOnly: scope === 'readonly' });
      if (scope === 'readonly' && opened) store.setReadOnly(VIEW_ONLY);
    },
    onAuthenticationFailed: ({ reason }) => {
      set({ state: 'refused', reason });
      failed?.(`The sync server refused this link: ${reason}`);
      provider.disconnect();
    },
    onSynced: () => {
      open();
      if (opened) settle?.();
      else failed?.('the room holds no scene');
    },
    onUnsyncedChanges: ({ number }) => set({ unsynced: number }),
    onStateless: ({ payload }) => {
      let m: { type?: string; reason?: string };
      try { m = JSON.parse(payload); } catch { return; }
      if (m.type === 'refused') store.say({ kind: 'error', text: `The sync server refused an edit: ${m.reason}` });
      if (m.type === 'revoked') {
        set({ state: 'refused', reason: m.reason });
        store.setReadOnly(`This link was revoked; the scene stays here as it was. ${m.reason ?? ''}`.trim());
        provider.disconnect();
      }
    },
  });
  let settle: (() => void) | null = null;
  // With this browser's copy the scene opens at once, offline too; without it, when the server sends it.
  if (nodesIn(ydoc) > 0) open();
  if (!opened) {
    await new Promise<void>((resolve, reject) => {
      settle = resolve;
      failed = (reason) => { provider.destroy(); void local?.destroy(); reject(new Error(reason)); };
    });
  }
  failed = null;
  return {
    link,
    get status() { return status; },
    awareness: provider.awareness as unknown as AwarenessLike,
    leave() {
      provider.destroy();
      void local?.destroy();
      binding?.destroy();
    },
  };
}

function nodesIn(ydoc: { getMap(name: string): { size: number } }): number {
  return ydoc.getMap('nodes').size;
}
