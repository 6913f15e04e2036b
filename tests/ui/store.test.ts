/**
 * The store: the view kept in the document outside the history, steps by name, jumps, messages that go
 * stale, and a room's shared history.
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import * as Y from 'yjs';
import { createDefaultScene, deleteNode, findNode, renameNode, setParam, setTransform } from '../../src/scene/index.ts';
import { SceneBinding } from '../../src/sync/binding.ts';
import { INFO_MESSAGE_MS, Store } from '../../src/ui/pipeline/store.ts';

const view = { position: [5, 1, 2] as [number, number, number], target: [0, 1, 0] as [number, number, number], fov: 40, projection: 'orthographic' as const };

describe('the store', () => {
  afterEach(() => vi.useRealTimers());

  it('keeps the camera in the document without an undo step, and undo and redo leave it where it is', () => {
    const store = new Store(createDefaultScene());
    const events: string[] = [];
    store.subscribe((e) => events.push(e));
    store.apply('Move Ball', (d) => setTransform(d, 'n4', { position: [1, 1, 1] }));
    store.setCamera(view);
    expect(events).toEqual(['document', 'camera']);
    expect(store.doc.camera).toEqual(view);
    expect(store.steps).toEqual({ labels: ['Move Ball'], done: 1 });
    store.undo();
    expect(store.doc.camera).toEqual(view);
    expect(store.doc.root.children[1]!.children[0]!.transform.position).toEqual([-0.45, 0.7, 0]);
    store.redo();
    expect(store.doc.camera).toEqual(view);
    // The same view again is no change at all.
    const doc = store.doc;
    store.setCamera({ ...view });
    expect(store.doc).toBe(doc);
  });

  it('names the steps and jumps to any of them', () => {
    const store = new Store(createDefaultScene());
    store.apply('Rename Ball', (d) => renameNode(d, 'n4', 'A'));
    store.apply('Rename Block', (d) => renameNode(d, 'n5', 'B'));
    store.apply('Rename Ring', (d) => renameNode(d, 'n6', 'C'));
    expect(store.undoLabel).toBe('Rename Ring');
    store.goTo(1);
    expect(store.steps).toEqual({ labels: ['Rename Ball', 'Rename Block', 'Rename Ring'], done: 1 });
    expect(store.redoLabel).toBe('Rename Block');
    expect(store.doc.root.children[2]!.name).toBe('Ring');
    expect(store.doc.root.children[1]!.children[0]!.name).toBe('A');
    store.goTo(3);
    expect(store.doc.root.children[2]!.name).toBe('C');
    store.goTo(0);
    expect(store.canUndo).toBe(false);
    expect(store.doc.root.children[1]!.children[0]!.name).toBe('Ball');
  });

  it('an info message goes after a few seconds; an error stays', () => {
    vi.useFakeTimers();
    const store = new Store(createDefaultScene());
    store.say({ kind: 'info', text: 'Embed code copied' });
    vi.advanceTimersByTime(INFO_MESSAGE_MS - 10);
    expect(store.message?.text).toBe('Embed code copied');
    vi.advanceTimersByTime(20);
    expect(store.message).toBeNull();
    store.say({ kind: 'error', text: 'bad' });
    vi.advanceTimersByTime(INFO_MESSAGE_MS * 3);
    expect(store.message?.text).toBe('bad');
  });
});

describe('a store in a room (its history shared through the sync binding)', () => {
  it('edits go to the room; undo takes back only this person\'s; a remote delete of the selection leaves it, and says which', () => {
    const start = createDefaultScene();
    const a = new Y.Doc(), b = new Y.Doc();
    const mine = new SceneBinding(a, start);
    Y.applyUpdate(b, Y.encodeStateAsUpdate(a));
    const theirs = new SceneBinding(b);
    a.on('update', (u: Uint8Array, origin: unknown) => { if (origin !== 'remote') Y.applyUpdate(b, u, 'remote'); });
    b.on('update', (u: Uint8Array, origin: unknown) => { if (origin !== 'remote') Y.applyUpdate(a, u, 'remote'); });
    const store = new Store(start);
    store.load(mine.doc!, 'Shared', 'room', 'room:x');
    store.share(mine);
    const gone: string[][] = [];
    mine.onRemote = (c) => gone.push(store.receive(c.doc));
    const ball = start.root.children[1]!.children[0]!;
    store.apply('Radius', (d) => setParam(d, ball.id, 'radius', 0.42));
    expect(findNode(theirs.doc!.root, ball.id)!.params.radius).toBe(0.42);
    const r = setTransform(theirs.doc!, ball.id, { position: [0.7, 0, 0] });
    if (!r.ok) throw new Error(r.error);
    theirs.push(r.doc, 'Move');
    expect(findNode(store.doc.root, ball.id)!.transform.position).toEqual([0.7, 0, 0]);
    expect(store.undoLabel).toBe('Radius');
    expect(store.steps).toEqual({ labels: ['Radius'], done: 1 });
    store.undo();
    expect(findNode(store.doc.root, ball.id)!.params.radius).toBe(ball.params.radius);
    expect(findNode(store.doc.root, ball.id)!.transform.position).toEqual([0.7, 0, 0]);
    expect(store.redoLabel).toBe('Radius');
    store.redo();
    expect(findNode(theirs.doc!.root, ball.id)!.params.radius).toBe(0.42);
    // The other person deletes the selected node: it leaves the selection, and the store says which went.
    store.select(ball.id);
    const d = deleteNode(theirs.doc!, ball.id);
    if (!d.ok) throw new Error(d.error);
    theirs.push(d.doc, 'Delete');
    expect(store.selection).toBeNull();
    expect(gone.at(-1)).toEqual([ball.name]);
    // Opening another document leaves the shared history.
    store.load(createDefaultScene(), 'Mine', 'new');
    expect(store.isShared).toBe(false);
  });
});
