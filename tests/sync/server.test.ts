/**
 * `isoform serve` as a real process: rooms and links made by `isoform
 * invite`, peers that converge, view links that cannot edit, wrong and
 * revoked tokens refused, invalid and malformed updates refused without
 * taking the server down, and a server killed and restarted from its SQLite
 * files that lost nothing it acknowledged.
 */
import { spawnSync } from 'node:child_process';
import { afterAll, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import * as Y from 'yjs';
import { findNode, serializeDocument, setParam, type SceneDocument } from '../../src/scene/index.ts';
import { roomLink } from '../../src/sync/links.ts';
import { nodesMap } from '../../src/sync/ydoc.ts';
import { connectPeer, invite, startServer, until, type Peer, type ServerProcess } from '../helpers/syncServer.ts';

const SCENE = 'public/examples/hello-sdf.json';
const servers: ServerProcess[] = [];
const peers: Peer[] = [];
afterAll(async () => {
  for (const p of peers) p.destroy();
  for (const s of servers) await s.kill('SIGKILL');
});

const track = <T extends Peer>(p: T) => { peers.push(p); return p; };
const firstLeaf = (d: SceneDocument) => {
  let n = d.root;
  while (n.children.length) n = n.children[0]!;
  return n;
};

describe('isoform serve', () => {
  it('invite prints two links; peers on the edit link converge; a view link sees edits and cannot make them', async () => {
    const server = await startServer();
    servers.push(server);
    const { edit, view, out } = invite(SCENE, server.port);
    expect(out).toMatch(/^edit: http:\/\/localhost:5173\/#room=[\w-]{22}&token=[\w-]{22}&server=ws%3A%2F%2F127\.0\.0\.1%3A\d+\nview: /);
    expect(edit.room).toBe(view.room);
    expect(edit.token).not.toBe(view.token);
    const a = track(await connectPeer(edit, server.port));
    const b = track(await connectPeer(edit, server.port));
    const v = track(await connectPeer(view, server.port));
    expect(a.scope).toBe('read-write');
    expect(v.scope).toBe('readonly');
    const leaf = firstLeaf(a.binding.doc!);
    const param = Object.keys(leaf.params).find((k) => typeof leaf.params[k] === 'number')!;
    const r = setParam(a.binding.doc!, leaf.id, param, 0.123);
    if (!r.ok) throw new Error(r.error);
    a.binding.push(r.doc, 'Edit');
    for (const p of [b, v]) await until(() => findNode(p.binding.doc!.root, leaf.id)?.params[param] === 0.123, 'the edit reaches every peer');
    expect(serializeDocument(b.binding.doc!)).toBe(serializeDocument(a.binding.doc!));
    // The view link's own edit stays its own: the server does not take it.
    const w = setParam(v.binding.doc!, leaf.id, param, 0.456);
    if (!w.ok) throw new Error(w.error);
    v.binding.push(w.doc, 'Edit');
    await new Promise((r) => setTimeout(r, 500));
    expect(findNode(a.binding.doc!.root, leaf.id)!.params[param]).toBe(0.123);
  }, 60_000);

  it('a wrong or revoked token is refused with the reason; revoke needs the link', async () => {
    const server = servers[0]!;
    const { edit, view } = invite(SCENE, server.port);
    const wrong = track(await connectPeer({ ...edit, token: 'AAAAAAAAAAAAAAAAAAAAAA' }, server.port, true));
    expect(wrong.refusals[0]).toMatch(/not valid for this room/);
    // Another room's token does not open this one.
    const other = invite(SCENE, server.port);
    const crossed = track(await connectPeer({ ...edit, token: other.edit.token }, server.port, true));
    expect(crossed.refusals[0]).toMatch(/not valid for this room/);
    const watcher = track(await connectPeer(view, server.port));
    const link = roomLink('http://localhost:5173/', view);
    const r = spawnSync(process.execPath, ['bin/isoform.mjs', 'revoke', link, '--server', `ws://127.0.0.1:${server.port}`], { encoding: 'utf8' });
    expect(r.stderr).toBe('');
    expect(r.stdout).toMatch(/^revoked the view link of room/);
    // Whoever was on it is let go, and it opens nothing any more.
    await until(() => watcher.closes.some((c) => /revoked/.test(c.reason)), 'the revoked peer is closed');
    const late = track(await connectPeer(view, server.port, true));
    expect(late.refusals[0]).toMatch(/revoked/);
    // The edit link still works.
    const ok = track(await connectPeer(edit, server.port));
    expect(ok.scope).toBe('read-write');
    const bad = spawnSync(process.execPath, ['bin/isoform.mjs', 'revoke', 'http://x/#nothing'], { encoding: 'utf8' });
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/not a room link/);
  }, 60_000);

  it('an update that would make the scene invalid is refused and that client told; malformed bytes do not stop the server', async () => {
    const server = servers[0]!;
    const { edit } = invite(SCENE, server.port);
    const good = track(await connectPeer(edit, server.port));
    const evil = track(await connectPeer(edit, server.port));
    const leaf = firstLeaf(evil.binding.doc!);
    // Around the binding: a kind no op has, straight into the shared map.
    nodesMap(evil.ydoc).get(leaf.id)!.set('kind', 'rm -rf');
    await until(() => evil.refusals.length > 0, 'the refusal reaches the client');
    expect(evil.refusals[0]).toMatch(/the scene would not be valid: .*kind/);
    await new Promise((r) => setTimeout(r, 300));
    expect(findNode(good.binding.doc!.root, leaf.id)!.kind).toBe(leaf.kind);
    expect(server.lines.some((l) => l.startsWith('refused an update'))).toBe(true);
    // A number that is not one (Yjs carries NaN, JSON cannot): refused with the field's path.
    const nan = track(await connectPeer(edit, server.port));
    const numeric = Object.keys(leaf.params).find((k) => typeof leaf.params[k] === 'number')!;
    (nodesMap(nan.ydoc).get(leaf.id)!.get('params') as Y.Map<unknown>).set(numeric, Number.NaN);
    await until(() => nan.refusals.length > 0, 'the NaN is refused');
    expect(nan.refusals[0]).toMatch(new RegExp(`params\\.${numeric}`));
    // Garbage on a raw socket: the server closes that socket and goes on.
    await new Promise<void>((resolve) => {
      const ws = new WebSocket(`ws://127.0.0.1:${server.port}`);
      ws.on('open', () => { ws.send(new Uint8Array([255, 255, 255, 255, 1, 2, 3])); ws.send(Buffer.alloc(1 << 16, 7)); setTimeout(() => { ws.close(); resolve(); }, 300); });
      ws.on('error', () => resolve());
    });
    const health = await fetch(`http://127.0.0.1:${server.port}/health`).then((r) => r.json());
    expect(health).toEqual({ ok: true });
    // The room goes on taking good edits after a refusal.
    const r = setParam(good.binding.doc!, leaf.id, Object.keys(leaf.params).find((k) => typeof leaf.params[k] === 'number')!, 0.77);
    if (!r.ok) throw new Error(r.error);
    good.binding.push(r.doc, 'Edit');
    await until(() => !good.provider.hasUnsyncedChanges, 'the good edit is acknowledged');
    const after = track(await connectPeer(edit, server.port));
    expect(serializeDocument(after.binding.doc!)).toBe(serializeDocument(good.binding.doc!));
  }, 60_000);

  it('killed without warning and started again from its data folder, it has every acknowledged edit', async () => {
    const first = await startServer();
    servers.push(first);
    const { edit } = invite(SCENE, first.port);
    const a = track(await connectPeer(edit, first.port));
    const leaf = firstLeaf(a.binding.doc!);
    const param = Object.keys(leaf.params).find((k) => typeof leaf.params[k] === 'number')!;
    for (const value of [0.21, 0.22, 0.23]) {
      const r = setParam(a.binding.doc!, leaf.id, param, value);
      if (!r.ok) throw new Error(r.error);
      a.binding.push(r.doc, 'Edit');
    }
    // Acknowledged: the provider has nothing unsynced.
    await until(() => !a.provider.hasUnsyncedChanges, 'the server acknowledges the edits');
    await first.kill('SIGKILL');
    const again = await startServer(first.dataDir, first.port);
    servers.push(again);
    const b = track(await connectPeer(edit, again.port));
    expect(findNode(b.binding.doc!.root, leaf.id)!.params[param]).toBe(0.23);
    // And the first peer, which kept its document, reconnects on its own and stays in step.
    const r = setParam(a.binding.doc!, leaf.id, param, 0.3);
    if (!r.ok) throw new Error(r.error);
    a.binding.push(r.doc, 'Edit');
    await until(() => findNode(b.binding.doc!.root, leaf.id)!.params[param] === 0.3, 'the first peer reconnects and its edit arrives', 40_000);
    expect(Y.encodeStateVector(a.ydoc)).toEqual(Y.encodeStateVector(b.ydoc));
  }, 60_000);
});
