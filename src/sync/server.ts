/**
 * The sync server (`isoform serve`): Hocuspocus with its SQLite persistence,
 * plus what a shared scene needs around it (docs/collaboration.md):
 * - rooms and their links: each room has an unguessable id and tokens for
 *   "can edit" and "can view" links, kept in the data folder and checked by
 *   the authentication hook; a revoked token is refused;
 * - every update a client sends is decoded and the scene it would make is
 *   checked by the editor's own validator: an invalid, oversized or
 *   malformed update is refused and that client told why, and the server
 *   goes on;
 * - a per-connection rate limit;
 * - a journal: each accepted update is written to SQLite before it is
 *   applied (and so before it is acknowledged), and replayed over the last
 *   stored snapshot when a room is loaded, so a server killed between the
 *   persistence extension's debounced stores loses nothing it acknowledged.
 * HTTP, beside the WebSocket: `POST /rooms` (a scene's JSON: a new room and
 * its two links), `POST /rooms/revoke` and `GET /health`.
 */
import { randomBytes } from 'node:crypto';
import { mkdirSync } from 'node:fs';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { join } from 'node:path';
import { SQLite } from '@hocuspocus/extension-sqlite';
import { Server, type Extension } from '@hocuspocus/server';
import BetterSqlite3 from 'better-sqlite3';
import * as Y from 'yjs';
import { formatErrors, parseDocument } from '../scene/index.ts';
import { SceneReader, writeScene } from './ydoc.ts';

export type Role = 'edit' | 'view';

export interface SyncServerOptions {
  readonly port: number;
  /** The folder for the SQLite files (made if missing). */
  readonly dataDir: string;
  /** The address to listen on (default all). */
  readonly host?: string;
  /** Largest update a client may send, in bytes (default 16 MiB). */
  readonly maxUpdateBytes?: number;
  /** Messages a connection may send per second on average, and in a burst (default 200 and 1,000). */
  readonly ratePerSecond?: number;
  readonly rateBurst?: number;
  /** Called with one line for each refusal and each room made (the command prints them). */
  readonly log?: (line: string) => void;
}

export interface SyncServer {
  readonly port: number;
  close(): Promise<void>;
}

/**
 * Close codes of the server's refusals (4000–4999 are the application's). Hocuspocus sends a
 * document's close as a message with the reason alone, so clients go by the reason and by the
 * stateless message (`{ type: 'refused' | 'revoked', reason }`) sent just before it.
 */
export const REFUSED_UPDATE = 4400;
export const RATE_LIMITED = 4429;
export const LINK_REVOKED = 4401;

/** 128 random bits, base64url: room ids and tokens. */
export const randomId = (): string => randomBytes(16).toString('base64url');

interface Link { token: string; room: string; role: Role; revoked: number }

/** The links table and the update journal, in the data folder's rooms.sqlite. */
class Rooms {
  private readonly db: BetterSqlite3.Database;
  constructor(file: string) {
    this.db = new BetterSqlite3(file);
    this.db.pragma('journal_mode = WAL');
    this.db.exec(`CREATE TABLE IF NOT EXISTS links (token TEXT PRIMARY KEY, room TEXT NOT NULL, role TEXT NOT NULL, created TEXT NOT NULL, revoked INTEGER NOT NULL DEFAULT 0);
      CREATE TABLE IF NOT EXISTS journal (id INTEGER PRIMARY KEY AUTOINCREMENT, room TEXT NOT NULL, data BLOB NOT NULL);
      CREATE INDEX IF NOT EXISTS journal_room ON journal (room, id);`);
  }
  link(token: string): Link | undefined {
    return this.db.prepare('SELECT token, room, role, revoked FROM links WHERE token = ?').get(token) as Link | undefined;
  }
  create(room: string): { edit: string; view: string } {
    const edit = randomId(), view = randomId();
    const add = this.db.prepare('INSERT INTO links (token, room, role, created) VALUES (?, ?, ?, ?)');
    const now = new Date().toISOString();
    this.db.transaction(() => { add.run(edit, room, 'edit', now); add.run(view, room, 'view', now); })();
    return { edit, view };
  }
  revoke(token: string): void {
    this.db.prepare('UPDATE links SET revoked = 1 WHERE token = ?').run(token);
  }
  roomExists(room: string): boolean {
    return this.db.prepare('SELECT 1 FROM links WHERE room = ? LIMIT 1').get(room) !== undefined;
  }
  append(room: string, update: Uint8Array): void {
    this.db.prepare('INSERT INTO journal (room, data) VALUES (?, ?)').run(room, Buffer.from(update));
  }
  journal(room: string): { id: number; data: Buffer }[] {
    return this.db.prepare('SELECT id, data FROM journal WHERE room = ? ORDER BY id').all(room) as { id: number; data: Buffer }[];
  }
  lastJournalId(room: string): number {
    return (this.db.prepare('SELECT MAX(id) AS id FROM journal WHERE room = ?').get(room) as { id: number | null }).id ?? 0;
  }
  trim(room: string, upTo: number): void {
    this.db.prepare('DELETE FROM journal WHERE room = ? AND id <= ?').run(room, upTo);
  }
  close(): void {
    this.db.close();
  }
}

/** An error the server's hooks throw to close one connection with a reason. */
class Refusal extends Error {
  constructor(readonly code: number, readonly reason: string) {
    super(reason);
  }
}

/** A WebSocket close reason is at most 123 bytes. */
const closeReason = (text: string): string => {
  let s = text;
  while (Buffer.byteLength(s) > 123) s = `${s.slice(0, -2)}…`;
  return s;
};

async function readBody(request: IncomingMessage, limit: number): Promise<string> {
  const chunks: Buffer[] = [];
  let size = 0;
  for await (const chunk of request) {
    size += (chunk as Buffer).length;
    if (size > limit) throw new Error(`the request is over ${limit} bytes`);
    chunks.push(chunk as Buffer);
  }
  return Buffer.concat(chunks).toString('utf8');
}

function reply(response: ServerResponse, status: number, body: unknown): void {
  response.writeHead(status, {
    'Content-Type': 'application/json',
    // Tokens, not cookies, say who may do what: any page may ask.
    'Access-Control-Allow-Origin': '*',
    'Access-Control-Allow-Headers': 'Content-Type',
    'Access-Control-Allow-Methods': 'GET, POST, OPTIONS',
  });
  response.end(JSON.stringify(body));
}

/** Starts the sync server; resolves once it listens. */
export async function startSyncServer(options: SyncServerOptions): Promise<SyncServer> {
  mkdirSync(options.dataDir, { recursive: true });
  const rooms = new Rooms(join(options.dataDir, 'rooms.sqlite'));
  const maxUpdate = options.maxUpdateBytes ?? 16 * 1024 * 1024;
  const rate = options.ratePerSecond ?? 200, burst = options.rateBurst ?? 1000;
  const log = options.log ?? (() => {});
  const buckets = new WeakMap<object, { tokens: number; at: number }>();
  /**
   * Per loaded room, a copy that updates are tried on before the room takes them, and its reader (which
   * reads only the nodes an update touched). A copy that took a refused update is dropped and made again.
   */
  const probes = new Map<string, { doc: Y.Doc; reader: SceneReader }>();
  const dropProbe = (room: string) => {
    const p = probes.get(room);
    if (!p) return;
    p.reader.destroy();
    p.doc.destroy();
    probes.delete(room);
  };
  const probeFor = (room: string, live: Y.Doc) => {
    let p = probes.get(room);
    if (!p) {
      const doc = new Y.Doc();
      Y.applyUpdate(doc, Y.encodeStateAsUpdate(live));
      p = { doc, reader: new SceneReader(doc) };
      p.reader.read();
      probes.set(room, p);
    }
    return p;
  };
  /** Journal ids covered by the store that is running, per room. */
  const storing = new Map<string, number>();

  const hooks: Extension = {
    async onAuthenticate({ token, documentName, connectionConfig }) {
      const link = token ? rooms.link(token) : undefined;
      if (!link || link.room !== documentName) throw Object.assign(new Error('denied'), { reason: 'this link is not valid for this room: ask its owner for a new one' });
      if (link.revoked) throw Object.assign(new Error('denied'), { reason: 'this link was revoked: ask its owner for a new one' });
      connectionConfig.readOnly = link.role === 'view';
      return { token: link.token, role: link.role };
    },
    async onLoadDocument({ document, documentName }) {
      // After the SQLite extension's snapshot: the updates accepted since it was stored (applying one twice changes nothing).
      for (const entry of rooms.journal(documentName)) Y.applyUpdate(document, entry.data);
    },
    async beforeHandleMessage({ connection }) {
      const now = Date.now();
      const b = buckets.get(connection) ?? { tokens: burst, at: now };
      b.tokens = Math.min(burst, b.tokens + ((now - b.at) / 1000) * rate);
      b.at = now;
      buckets.set(connection, b);
      if (b.tokens < 1) {
        log(`refused: too many messages on one connection to ${connection.document.name}`);
        throw new Refusal(RATE_LIMITED, `too many updates (over ${rate} a second): slow down and reconnect`);
      }
      b.tokens -= 1;
    },
    async beforeSync({ type, payload, document, documentName, connection }) {
      // 1: sync step 2 and 2: an update both carry a Yjs update; a view link's are refused by Hocuspocus itself.
      if ((type !== 1 && type !== 2) || connection.readOnly) return;
      const refuse = (why: string): never => {
        log(`refused an update to ${documentName}: ${why}`);
        connection.sendStateless(JSON.stringify({ type: 'refused', reason: why }));
        throw new Refusal(REFUSED_UPDATE, closeReason(`refused: ${why}`));
      };
      if (payload.byteLength > maxUpdate) refuse(`the update is ${payload.byteLength} bytes, over the ${maxUpdate} this server takes`);
      const probe = probeFor(documentName, document);
      try {
        Y.applyUpdate(probe.doc, payload);
      } catch (e) {
        dropProbe(documentName);
        refuse(`the update cannot be decoded (${(e as Error).message})`);
      }
      const r = probe.reader.read();
      if (!r.ok) {
        dropProbe(documentName);
        refuse(`the scene would not be valid: ${formatErrors(r.errors.slice(0, 3)).replace(/\n/g, '; ')}`);
      }
      rooms.append(documentName, payload);
    },
    async afterUnloadDocument({ documentName }) {
      dropProbe(documentName);
    },
    async onStoreDocument({ documentName }) {
      storing.set(documentName, rooms.lastJournalId(documentName));
    },
    async afterStoreDocument({ documentName }) {
      const upTo = storing.get(documentName);
      if (upTo !== undefined) rooms.trim(documentName, upTo);
    },
    async onRequest({ request, response }) {
      const url = new URL(request.url ?? '/', 'http://localhost');
      if (request.method === 'OPTIONS') { reply(response, 204, {}); throw null; }
      if (request.method === 'GET' && url.pathname === '/health') { reply(response, 200, { ok: true }); throw null; }
      if (request.method === 'POST' && url.pathname === '/rooms') {
        try {
          const parsed = parseDocument(await readBody(request, maxUpdate));
          if (!parsed.ok) { reply(response, 400, { error: `the scene is not valid: ${formatErrors(parsed.errors.slice(0, 5))}` }); throw null; }
          const room = randomId();
          const links = rooms.create(room);
          const direct = await server.hocuspocus.openDirectConnection(room, { role: 'edit' });
          await direct.transact((doc) => {
            writeScene(doc, parsed.doc, null);
            rooms.append(room, Y.encodeStateAsUpdate(doc));
          });
          await direct.disconnect();
          log(`made room ${room.slice(0, 6)}…`);
          reply(response, 201, { room, ...links });
        } catch (e) {
          if (e === null) throw e;
          reply(response, 400, { error: (e as Error).message });
        }
        throw null;
      }
      if (request.method === 'POST' && url.pathname === '/rooms/revoke') {
        let body: { room?: unknown; token?: unknown; revoke?: unknown };
        try { body = JSON.parse(await readBody(request, 4096)); } catch { reply(response, 400, { error: 'give JSON: {"room", "token", "revoke"}' }); throw null; }
        const by = typeof body.token === 'string' ? rooms.link(body.token) : undefined;
        const target = typeof body.revoke === 'string' ? rooms.link(body.revoke) : undefined;
        // A link may revoke itself; an edit link (revoked or not: revoking only takes away) may revoke any link of its room.
        if (!target || target.room !== body.room || !by || by.room !== target.room || (by.role !== 'edit' && by.token !== target.token)) {
          reply(response, 403, { error: 'that link cannot be revoked with this token' });
          throw null;
        }
        rooms.revoke(target.token);
        // Whoever is connected with it now is let go.
        for (const conn of server.hocuspocus.documents.get(target.room)?.getConnections() ?? []) {
          if ((conn.context as { token?: string }).token !== target.token) continue;
          conn.sendStateless(JSON.stringify({ type: 'revoked', reason: 'this link was revoked: ask its owner for a new one' }));
          conn.close({ code: LINK_REVOKED, reason: 'this link was revoked' });
        }
        log(`revoked a ${target.role} link of room ${target.room.slice(0, 6)}…`);
        reply(response, 200, { revoked: target.role });
        throw null;
      }
      reply(response, 404, { error: 'not found: this is an Isoform sync server (POST /rooms, POST /rooms/revoke, GET /health, and WebSocket)' });
      throw null;
    },
  };

  const server = new Server({
    port: options.port,
    address: options.host,
    quiet: true,
    stopOnSignals: false,
    // A second between stores: the journal holds what comes in meanwhile.
    debounce: 1000,
    maxDebounce: 5000,
    websocketOptions: { maxPayload: maxUpdate + 1024 },
    extensions: [hooks, new SQLite({ database: join(options.dataDir, 'documents.sqlite') })],
  });
  await server.listen();
  return {
    port: server.address.port,
    async close() {
      await server.destroy();
      rooms.close();
    },
  };
}
