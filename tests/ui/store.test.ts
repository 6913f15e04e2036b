/** The store: the view kept in the document outside the history, steps by name, jumps, and messages that go stale. */
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createDefaultScene, renameNode, setTransform } from '../../src/scene/index.ts';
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
