/**
 * Room links: `EDITOR#room=ROOM&token=TOKEN&server=WS_URL`. The token is in
 * the fragment, which browsers never send to the editor's own host; the sync
 * server checks it (docs/collaboration.md).
 */

export const ROOM_PREFIX = '#room=';

export interface RoomLink {
  /** The sync server's WebSocket address (ws:// or wss://). */
  readonly server: string;
  readonly room: string;
  readonly token: string;
}

/** The default editor address in links the command line makes (`npm start`'s). */
export const DEFAULT_EDITOR = 'http://localhost:5173/';

const ID = /^[A-Za-z0-9_-]{16,64}$/;

export function roomLink(editor: string, link: RoomLink): string {
  const base = editor.replace(/#.*$/, '');
  return `${base}${ROOM_PREFIX}${link.room}&token=${link.token}&server=${encodeURIComponent(link.server)}`;
}

/** A link's room, token and server, or what is wrong with it. */
export function parseRoomLink(text: string): RoomLink | { readonly error: string } {
  const hash = text.indexOf(ROOM_PREFIX);
  if (hash < 0) return { error: 'this is not a room link (it has no #room=…)' };
  const params = new URLSearchParams(text.slice(hash + 1));
  const room = params.get('room') ?? '', token = params.get('token') ?? '', server = params.get('server') ?? '';
  if (!ID.test(room)) return { error: 'the link\'s room id is malformed' };
  if (!ID.test(token)) return { error: 'the link\'s token is missing or malformed' };
  const s = checkServer(server);
  if ('error' in s) return s;
  return { room, token, server: s.url };
}

/** A sync server address: ws:// or wss:// with a host. */
export function checkServer(text: string): { readonly url: string } | { readonly error: string } {
  let u: URL;
  try {
    u = new URL(text);
  } catch {
    return { error: `the server address ${JSON.stringify(text)} is not a URL: give ws://host:port` };
  }
  if (u.protocol !== 'ws:' && u.protocol !== 'wss:') return { error: `the server address ${JSON.stringify(text)} must start with ws:// or wss://` };
  return { url: `${u.protocol}//${u.host}${u.pathname.replace(/\/$/, '')}` };
}

/** The server's HTTP address for its room requests (ws → http, wss → https). */
export function httpOf(server: string): string {
  return server.replace(/^ws/, 'http');
}
