/**
 * A real `isoform serve` child process and Node peers on it (Hocuspocus's
 * provider over the `ws` package), for the collaboration tests.
 */
import { spawn, spawnSync, type ChildProcess } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { HocuspocusProvider, HocuspocusProviderWebsocket } from '@hocuspocus/provider';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { SceneBinding } from '../../src/sync/binding.ts';
import { parseRoomLink, type RoomLink } from '../../src/sync/links.ts';

export interface ServerProcess {
  readonly port: number;
  readonly dataDir: string;
  readonly child: ChildProcess;
  /** Lines the server printed. */
  readonly lines: string[];
  kill(signal?: NodeJS.Signals): Promise<void>;
}

let nextPort = 20_000 + Math.floor(Math.random() * 20_000);

/** Starts `isoform serve` (a new data folder unless one is given) and waits until it listens. */
export async function startServer(dataDir = mkdtempSync(join(tmpdir(), 'isoform-sync-')), port = nextPort++): Promise<ServerProcess> {
  const child = spawn(process.execPath, ['bin/isoform.mjs', 'serve', '--port', String(port), '--data', dataDir], { stdio: ['ignore', 'pipe', 'pipe'] });
  const lines: string[] = [];
  await new Promise<void>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`the server did not start: ${lines.join('\n')}`)), 30_000);
    const take = (chunk: Buffer) => {
      for (const line of chunk.toString().split('\n').filter(Boolean)) {
        lines.push(line);
        if (line.startsWith('isoform sync server on')) { clearTimeout(timer); resolve(); }
      }
    };
    child.stdout!.on('data', take);
    child.stderr!.on('data', take);
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`the server exited (${code}): ${lines.join('\n')}`)); });
  });
  return {
    port, dataDir, child, lines,
    kill: (signal = 'SIGTERM') => new Promise((resolve) => {
      if (child.exitCode !== null || child.signalCode !== null) { resolve(); return; }
      child.once('exit', () => resolve());
      child.kill(signal);
    }),
  };
}

/** `isoform invite` as a real process: the edit and view links. */
export function invite(scene: string, port: number, editor?: string): { edit: RoomLink; view: RoomLink; out: string } {
  const r = spawnSync(process.execPath, ['bin/isoform.mjs', 'invite', scene, '--server', `ws://127.0.0.1:${port}`, ...(editor ? ['--editor', editor] : [])], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`invite failed (${r.status}): ${r.stderr}`);
  const links = Object.fromEntries(r.stdout.trim().split('\n').map((l) => [l.slice(0, l.indexOf(':')), parseRoomLink(l.slice(l.indexOf(':') + 2))]));
  return { edit: links.edit as RoomLink, view: links.view as RoomLink, out: r.stdout };
}

export interface Peer {
  readonly ydoc: Y.Doc;
  readonly provider: HocuspocusProvider;
  binding: SceneBinding;
  /** Why the server refused this peer (authentication, an update), as it said. */
  readonly refusals: string[];
  readonly closes: { code: number; reason: string }[];
  scope: string | null;
  destroy(): void;
}

/** A peer on a room: resolves once synced (or once refused, when `expectRefusal`). */
export async function connectPeer(link: RoomLink, port: number, expectRefusal = false): Promise<Peer> {
  const ydoc = new Y.Doc();
  const refusals: string[] = [];
  const closes: { code: number; reason: string }[] = [];
  const socket = new HocuspocusProviderWebsocket({ url: `ws://127.0.0.1:${port}`, WebSocketPolyfill: WebSocket });
  let peer!: Peer;
  const ready = new Promise<void>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('the peer did not sync in time')), 20_000);
    const provider = new HocuspocusProvider({
      websocketProvider: socket, name: link.room, document: ydoc, token: link.token,
      onSynced: () => { clearTimeout(timer); resolve(); },
      onAuthenticated: ({ scope }) => { peer.scope = scope; },
      onAuthenticationFailed: ({ reason }) => { refusals.push(reason); if (expectRefusal) { clearTimeout(timer); resolve(); } },
      onStateless: ({ payload }) => { const m = JSON.parse(payload) as { type: string; reason: string }; if (m.type === 'refused') refusals.push(m.reason); },
      onClose: ({ event }) => { closes.push({ code: event.code, reason: event.reason }); },
    });
    provider.attach();
    peer = {
      ydoc, provider, refusals, closes, scope: null,
      binding: null as unknown as SceneBinding,
      destroy: () => { provider.destroy(); socket.destroy(); },
    };
  });
  await ready;
  // The binding reads what the sync brought.
  peer.binding = new SceneBinding(ydoc);
  return peer;
}

/** Waits until `f` holds (polling), or fails with `what`. */
export async function until(f: () => boolean, what: string, ms = 15_000): Promise<void> {
  const end = Date.now() + ms;
  while (!f()) {
    if (Date.now() > end) throw new Error(`timed out waiting: ${what}`);
    await new Promise((r) => setTimeout(r, 25));
  }
}
