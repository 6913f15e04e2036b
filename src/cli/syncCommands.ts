/**
 * `isoform serve`, `isoform invite` and `isoform revoke` (docs/collaboration.md):
 *   isoform serve [--port 1234] [--data ./isoform-data] [--host ADDRESS]
 *   isoform invite <scene.json> --server ws://host:port [--editor http://host:port/]
 *   isoform revoke <LINK> [--server ws://host:port]
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { checkServer, DEFAULT_EDITOR, httpOf, parseRoomLink, roomLink } from '../sync/links.ts';

interface Io {
  out(text: string): void;
  err(text: string): void;
}

export const syncUsage = `  isoform serve [--port 1234] [--data ./isoform-data] [--host ADDRESS]
  isoform invite <scene.json> --server ws://host:port [--editor http://host:port/]
  isoform revoke <LINK> [--server ws://host:port]`;

const option = (rest: readonly string[], name: string) => { const i = rest.indexOf(name); return i >= 0 ? rest[i + 1] : undefined; };

/** Runs the server until SIGINT or SIGTERM, then stores every room and exits 0. */
export async function runServe(rest: readonly string[], io: Io): Promise<number> {
  const portText = option(rest, '--port') ?? '1234';
  const port = Number(portText);
  if (!Number.isInteger(port) || port < 0 || port > 65535) {
    io.err(`--port ${JSON.stringify(portText)}: give a port number from 0 to 65535`);
    return 2;
  }
  const dataDir = resolve(option(rest, '--data') ?? './isoform-data');
  const host = option(rest, '--host');
  // Loaded here: the server and its native SQLite binding are optional packages, needed by this command alone.
  let startSyncServer: typeof import('../sync/server.ts').startSyncServer;
  try {
    ({ startSyncServer } = await import('../sync/server.ts'));
  } catch (e) {
    io.err(`isoform serve needs the optional packages @hocuspocus/server, @hocuspocus/extension-sqlite and better-sqlite3 (npm install them): ${(e as Error).message}`);
    return 2;
  }
  let server;
  try {
    server = await startSyncServer({ port, dataDir, host, log: (line) => io.out(line) });
  } catch (e) {
    io.err(`isoform serve: cannot start on port ${port}: ${(e as Error).message}`);
    return 1;
  }
  io.out(`isoform sync server on ws://${host ?? 'localhost'}:${server.port} (data in ${dataDir}); Ctrl+C stops it`);
  await new Promise<void>((done) => {
    process.once('SIGINT', done);
    process.once('SIGTERM', done);
  });
  await server.close();
  io.out('stopped; every room is stored');
  return 0;
}

async function post(url: string, body: string, io: Io): Promise<{ status: number; json: Record<string, unknown> } | null> {
  try {
    const r = await fetch(url, { method: 'POST', body, headers: { 'Content-Type': 'application/json' } });
    return { status: r.status, json: await r.json() as Record<string, unknown> };
  } catch (e) {
    io.err(`cannot reach the sync server at ${url}: ${(e as Error).cause instanceof Error ? ((e as Error).cause as Error).message : (e as Error).message}`);
    return null;
  }
}

/** Uploads a scene into a new room and prints its two links. */
export async function runInvite(rest: readonly string[], io: Io): Promise<number> {
  const file = rest.find((a, i) => !a.startsWith('--') && !['--server', '--editor'].includes(rest[i - 1]!));
  const serverText = option(rest, '--server');
  if (!file || !serverText) {
    io.err(`give a scene and a server:\n${syncUsage}`);
    return 2;
  }
  const server = checkServer(serverText);
  if ('error' in server) { io.err(`--server: ${server.error}`); return 2; }
  let text: string;
  try {
    text = readFileSync(file, 'utf8');
  } catch (e) {
    io.err(`${file}: cannot read the file: ${(e as Error).message}`);
    return 1;
  }
  const r = await post(`${httpOf(server.url)}/rooms`, text, io);
  if (!r) return 1;
  if (r.status !== 201) { io.err(`${file}: the server refused it: ${String(r.json.error ?? r.status)}`); return 1; }
  const editor = option(rest, '--editor') ?? DEFAULT_EDITOR;
  const room = String(r.json.room);
  io.out(`edit: ${roomLink(editor, { server: server.url, room, token: String(r.json.edit) })}`);
  io.out(`view: ${roomLink(editor, { server: server.url, room, token: String(r.json.view) })}`);
  return 0;
}

/** Revokes one link: whoever holds it is refused from then on. */
export async function runRevoke(rest: readonly string[], io: Io): Promise<number> {
  const text = rest.find((a, i) => !a.startsWith('--') && rest[i - 1] !== '--server');
  if (!text) { io.err(`give the link to revoke:\n${syncUsage}`); return 2; }
  const link = parseRoomLink(text);
  if ('error' in link) { io.err(`${link.error}`); return 2; }
  const serverText = option(rest, '--server');
  const server = serverText === undefined ? { url: link.server } : checkServer(serverText);
  if ('error' in server) { io.err(`--server: ${server.error}`); return 2; }
  const r = await post(`${httpOf(server.url)}/rooms/revoke`, JSON.stringify({ room: link.room, token: link.token, revoke: link.token }), io);
  if (!r) return 1;
  if (r.status !== 200) { io.err(`the server refused: ${String(r.json.error ?? r.status)}`); return 1; }
  io.out(`revoked the ${String(r.json.revoked)} link of room ${link.room}`);
  return 0;
}
