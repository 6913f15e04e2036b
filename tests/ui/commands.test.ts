/** The command table: keys, labels, the palettes' search, and the key of an event. */
import { describe, expect, it } from 'vitest';
import { getOp, modifierKinds, opKinds } from '../../src/ops/index.ts';
import { createDefaultScene } from '../../src/scene/index.ts';
import { CommandRegistry, keyOf, normalizeKey, type Command } from '../../src/ui/commands/commands.ts';
import { editorCommands, type CommandHost } from '../../src/ui/commands/editorCommands.ts';
import { rankItems, type PaletteItem } from '../../src/ui/commands/palette.ts';
import { Store } from '../../src/ui/pipeline/store.ts';

/** A host whose every action records its name, so a test can see what a command did. */
function stubHost(calls: string[] = []): CommandHost {
  const store = new Store(createDefaultScene());
  return new Proxy({ store, hasGizmo: true } as unknown as CommandHost, {
    get: (target, prop) => (prop in target ? (target as unknown as Record<string | symbol, unknown>)[prop] : (...args: unknown[]) => calls.push(`${String(prop)}(${args.join(',')})`)),
  });
}

const table = (): Command[] => editorCommands(stubHost());

describe('the command table', () => {
  it('every command has an id, a label and a category; ids are unique', () => {
    const commands = table();
    expect(commands.length).toBeGreaterThan(150);
    for (const c of commands) {
      expect(c.label.trim(), c.id).not.toBe('');
      expect(c.id).toMatch(/^[a-z]+\.[A-Za-z0-9.]+$/);
    }
    expect(new Set(commands.map((c) => c.id)).size).toBe(commands.length);
  });

  it('no two commands share a key (the registry refuses a table that does)', () => {
    const seen = new Map<string, string>();
    for (const c of table()) {
      for (const k of c.keys ?? []) {
        const key = normalizeKey(k);
        expect(seen.get(key), `${k}: ${c.id} and ${seen.get(key)}`).toBeUndefined();
        seen.set(key, c.id);
      }
    }
    expect(() => new CommandRegistry(table())).not.toThrow();
    const clash: Command[] = [{ id: 'a.one', label: 'One', category: 'Edit', keys: ['Ctrl+K'], run: () => {} }, { id: 'a.two', label: 'Two', category: 'Edit', keys: ['ctrl+k'], run: () => {} }];
    expect(() => new CommandRegistry(clash)).toThrow('a.two and a.one both take ctrl+k');
  });

  it('every op and modifier has an add command, and no two ops share a label', () => {
    const ids = new Set(table().map((c) => c.id));
    // Instances are added from the palette's Components group, one entry per component.
    for (const k of opKinds.filter((x) => x !== 'instance')) expect(ids.has(`add.${k}`), k).toBe(true);
    expect(ids.has('add.instance')).toBe(false);
    for (const k of modifierKinds) expect(ids.has(`modifier.${k}`), k).toBe(true);
    const labels = opKinds.map((k) => getOp(k).label);
    expect(labels.filter((l, i) => labels.indexOf(l) !== i)).toEqual([]);
  });

  it('dispatches: a key finds its command; one that does not apply says why and does nothing', () => {
    const calls: string[] = [];
    const host = stubHost(calls);
    const r = new CommandRegistry(editorCommands(host));
    expect(r.forKey('Shift+A')?.id).toBe('add.palette');
    expect(r.forKey('ctrl+shift+z')?.id).toBe('edit.redo');
    expect(r.run('add.sphere')).toBe(true);
    expect(calls).toEqual(['add(sphere)']);
    const said: string[] = [];
    expect(r.run('edit.delete', (w) => said.push(w))).toBe(false);
    expect(said).toEqual(['Delete: select a node first']);
    expect(r.run('edit.undo', (w) => said.push(w))).toBe(false);
    expect(said[1]).toBe('Undo: nothing to undo');
    host.store.select('n4');
    expect(r.run('edit.delete')).toBe(true);
    expect(calls.at(-1)).toBe('deleteSelection()');
  });

  it('Undo says what it would undo', () => {
    const host = stubHost();
    const undo = editorCommands(host).find((c) => c.id === 'edit.undo')!;
    expect(undo.title!()).toBe('Undo');
    host.store.apply('Move Ball', (d) => ({ ok: true, doc: { ...d, root: { ...d.root, name: 'Moved' } } }));
    expect(undo.title!()).toBe('Undo: Move Ball');
  });
});

describe('keys of events', () => {
  const ev = (key: string, mods: Partial<Record<'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey', boolean>> = {}) =>
    ({ key, ctrlKey: false, metaKey: false, altKey: false, shiftKey: false, ...mods });
  it('writes modifiers in one order, letters upper case, Cmd as Ctrl, and a symbol without its Shift', () => {
    expect(keyOf(ev('z', { ctrlKey: true, shiftKey: true }))).toBe('Ctrl+Shift+Z');
    expect(keyOf(ev('Z', { metaKey: true, shiftKey: true }))).toBe('Ctrl+Shift+Z');
    expect(keyOf(ev('A', { shiftKey: true }))).toBe('Shift+A');
    expect(keyOf(ev('?', { shiftKey: true }))).toBe('?');
    expect(keyOf(ev('F3'))).toBe('F3');
    expect(keyOf(ev('h', { altKey: true }))).toBe('Alt+H');
    expect(normalizeKey('shift+a')).toBe('Shift+A');
    expect(normalizeKey('Cmd+K')).toBe('Ctrl+K');
  });
});

describe('the palettes\' search', () => {
  const items: PaletteItem[] = table()
    .filter((c) => c.category === 'Add' || c.category === 'Modifier')
    .map((c) => ({ id: c.id, label: c.label.replace(/^Add (modifier: )?/, ''), group: c.category, aliases: c.aliases }));

  it('finds by name, by another word for it, and by category', () => {
    expect(rankItems(items, 'death')[0]?.id).toBe('add.deathStar');
    expect(rankItems(items, 'ball')[0]?.id).toBe('add.sphere');
    expect(rankItems(items, 'sph')[0]?.id).toBe('add.sphere');
    expect(rankItems(items, 'cut').map((i) => i.id)).toContain('add.subtraction');
    expect(rankItems(items, 'twist')[0]?.id).toBe('modifier.twist');
    expect(rankItems(items, 'round box')[0]?.id).toBe('add.roundBox');
    expect(rankItems(items, 'zzzz')).toEqual([]);
    const combiners = rankItems(items, 'combiner');
    expect(combiners.length).toBeGreaterThan(10);
    expect(combiners.every((i) => i.id.startsWith('add.'))).toBe(true);
  });

  it('puts recent items first: alone while browsing, among equals while searching', () => {
    expect(rankItems(items, '', ['add.torus', 'modifier.twist']).slice(0, 2).map((i) => i.id)).toEqual(['add.torus', 'modifier.twist']);
    const capped = rankItems(items, 'cap', ['add.cappedTorus']);
    expect(capped[0]?.id).toBe('add.cappedTorus');
  });
});
