/**
 * Components and instances (format version 6): the file form, what is
 * refused with its path, expansion, and the edits (make, set, unlink,
 * rename, delete, import, the open view).
 */
import { describe, expect, it } from 'vitest';
import {
  componentView, deleteComponent, expandedScene, findNode, fromComponentView, importComponents, makeComponent, parseDocument,
  renameParameter, serializeDocument, setInstanceParam, setParameterValue, shownScene, sourceId, unlinkInstance, validateDocument, walk,
  type SceneNode,
} from '../../src/scene/index.ts';
import { errors, fileNode as node, ok, transform as t } from './fileForm.ts';

const peg = {
  id: 'c1', name: 'Peg', parameters: { height: { value: 0.5, min: 0.1, max: 3 }, cap: { value: { expr: 'height / 4' } } },
  root: node('n10', 'union', {}, { material: { color: [1, 1, 1] }, children: [
    node('n11', 'sphere', { radius: { expr: 'cap' } }, { transform: t([0, { expr: 'height' }, 0]) }),
    node('n12', 'box', { halfExtents: [0.1, { expr: 'height / 2' }, 0.1] }, { transform: t([0, { expr: 'height / 2' }, 0]) }),
  ] }),
};
const file = (children: unknown[], extra: Record<string, unknown> = {}) => ({
  format: 'isoform-scene', version: 6, components: [peg],
  root: node('n1', 'union', {}, { material: { color: [1, 1, 1] }, children }), ...extra,
});
const inst = (id: string, params: Record<string, unknown> = {}, extra: Record<string, unknown> = {}) =>
  node(id, 'instance', params, { component: 'c1', material: { color: [1, 1, 1] }, ...extra });

describe('components and instances', () => {
  it('expand into unions of the definition evaluated with each instance\'s values; defaults given by expressions follow', () => {
    const doc = ok(validateDocument(file([inst('n2', { height: 2 }, { transform: t([1, 0, 0]) }), inst('n3')])));
    const drawn = expandedScene(doc);
    const [a, b] = drawn.root.children as [SceneNode, SceneNode];
    expect(a).toMatchObject({ id: 'n2', kind: 'union', component: 'c1', transform: { position: [1, 0, 0] } });
    expect(a.children[0]!.id).toBe('n2.n10');
    const ballA = findNode(a, 'n2.n11')!;
    expect(ballA.params.radius).toBe(0.5);
    expect(ballA.transform.position).toEqual([0, 2, 0]);
    expect(findNode(b, 'n3.n12')!.params.halfExtents).toEqual([0.1, 0.25, 0.1]);
    expect(sourceId('n2.n11')).toBe('n2');
    // The definition itself keeps its defaults.
    expect(findNode(doc.components![0]!.root, 'n11')!.params.radius).toBe(0.125);
    expect(shownScene(doc).root.children).toHaveLength(2);
  });

  it('survive a save and a load exactly', () => {
    const doc = ok(validateDocument(file([inst('n2', { height: { expr: 'w * 2' } })], { parameters: { w: { value: 0.4 } } })));
    const text = serializeDocument(doc);
    expect(JSON.parse(text).root.children[0].params).toEqual({ height: { expr: 'w * 2' } });
    expect(serializeDocument(ok(parseDocument(text)))).toBe(text);
    expect(doc.root.children[0]!.params.height).toBe(0.8);
  });

  it('refuse, with the path: a missing component, a component inside itself, values out of range or unknown, values that break the definition', () => {
    expect(errors(file([node('n2', 'instance', {}, { component: 'c9' })]))).toEqual([{ path: 'root.children[0].component', message: '"c9" is not a component of this document' }]);
    const selfish = { ...peg, root: { ...peg.root, children: [...peg.root.children, node('n13', 'instance', {}, { component: 'c1' })] } };
    expect(errors({ ...file([]), components: [selfish] })[0]).toEqual({
      path: 'components[0].root.children[2].component', message: 'the component "c1" contains an instance of itself (c1 → c1)',
    });
    const a = { id: 'c2', name: 'A', parameters: {}, root: node('n20', 'instance', {}, { component: 'c3' }) };
    const b = { id: 'c3', name: 'B', parameters: {}, root: node('n30', 'instance', {}, { component: 'c2' }) };
    expect(errors({ ...file([]), components: [peg, a, b] })[0]!.message).toMatch(/contains an instance of itself \(c2 → c3 → c2\)/);
    expect(errors(file([inst('n2', { height: 9 })]))).toEqual([{ path: 'root.children[0].params.height', message: "9 is above the parameter's maximum 3" }]);
    expect(errors(file([inst('n2', { depth: 1 })]))[0]).toEqual({ path: 'root.children[0].params.depth', message: expect.stringMatching(/not a parameter of the component "Peg" \(it has: height, cap\)/) });
    const strict = { ...peg, parameters: { height: { value: 0.5 }, cap: { value: { expr: 'height / 4' } } } };
    const broken = errors({ ...file([inst('n2', { height: -1 })]), components: [strict] });
    expect(broken[0]!.path).toBe('root.children[0]');
    expect(broken[0]!.message).toMatch(/^with its values, components\[0\]\.root\.children\[0\]\.params\.radius: "cap" gives -0\.25/);
    expect(errors(file([node('n2', 'instance', {}, { component: 'c1', children: [node('n3', 'sphere')] })]))[0]!.message).toMatch(/an instance has no children/);
    expect(errors(file([inst('n10')]))[0]).toEqual({ path: 'root.children[0].id', message: '"n10" is already used by components[0].root' });
  });

  it('Make component: the subtree becomes a definition at the origin with the chosen numbers as parameters; an instance takes its place', () => {
    const doc = ok(validateDocument({
      format: 'isoform-scene', version: 6, parameters: { w: { value: 0.3 } },
      root: node('n1', 'union', {}, { material: { color: [1, 1, 1] }, children: [
        node('n2', 'union', {}, { transform: t([2, 0, 0]), children: [
          node('n3', 'sphere', { radius: 0.4 }), node('n4', 'box', { halfExtents: [{ expr: 'w' }, 0.2, 0.2] }, { transform: t([0.5, 0, 0]) }),
        ] }),
      ] }),
    }));
    const made = ok(makeComponent(doc, 'n2', 'Pair', [{ name: 'size', uses: [{ nodeId: 'n3', key: 'params.radius' }] }]));
    const c = made.components![0]!;
    expect(c).toMatchObject({ id: 'c1', name: 'Pair', parameters: { w: { value: 0.3 }, size: { value: 0.4 } } });
    expect(c.root.transform.position).toEqual([0, 0, 0]);
    expect(findNode(c.root, 'n3')!.exprs).toEqual({ 'params.radius': 'size' });
    const instance = made.root.children[0]!;
    expect(instance).toMatchObject({ kind: 'instance', component: 'c1', transform: { position: [2, 0, 0] }, params: { w: 0.3 }, exprs: { 'params.w': 'w' } });
    // The document parameter still drives it, through the instance.
    const wider = ok(setParameterValue(made, 'w', 0.5));
    expect(findNode(expandedScene(wider).root, `${instance.id}.n4`)!.params.halfExtents).toEqual([0.5, 0.2, 0.2]);
    // What is drawn is what was drawn: the same field at the same place.
    const before = findNode(expandedScene(doc).root, 'n3')!;
    const after = findNode(expandedScene(made).root, `${instance.id}.n3`)!;
    expect(after.params).toEqual(before.params);
    expect(makeComponent(doc, 'n1', 'All').ok).toBe(false);
  });

  it('instances set, reset and unlink; a component in use cannot be deleted; renaming a component parameter renames it in every instance', () => {
    const doc = ok(validateDocument(file([inst('n2', { height: 1 }), inst('n3')])));
    const taller = ok(setInstanceParam(doc, 'n3', 'height', 2));
    expect(findNode(expandedScene(taller).root, 'n3.n11')!.params.radius).toBe(0.5);
    expect(setInstanceParam(doc, 'n3', 'height', 5).ok).toBe(false);
    expect(ok(setInstanceParam(taller, 'n3', 'height', null)).root.children[1]!.params).toEqual({});
    const plain = ok(unlinkInstance(doc, 'n2'));
    const copy = plain.root.children[0]!;
    expect(copy.kind).toBe('union');
    expect(copy.component).toBeUndefined();
    expect(findNode(copy, copy.children[0]!.id)!.params.radius).toBe(0.25);
    const ids: string[] = [];
    walk(plain.root, (n) => { ids.push(n.id); });
    expect(new Set(ids).size).toBe(ids.length);
    expect(deleteComponent(doc, 'c1').ok).toBe(false);
    const renamed = ok(renameParameter(doc, 'height', 'tall', 'c1'));
    expect(renamed.root.children[0]!.params).toEqual({ tall: 1 });
    expect(renamed.components![0]!.parameters.cap!.expr).toBe('tall / 4');
    expect(findNode(renamed.components![0]!.root, 'n11')!.exprs!['transform.position[1]']).toBe('tall');
  });

  it('the open view edits the definition; imported components get fresh ids', () => {
    const doc = ok(validateDocument(file([inst('n2')])));
    const view = componentView(doc, 'c1')!;
    expect(view.root.id).toBe('n10');
    expect(Object.keys(view.parameters!)).toEqual(['height', 'cap']);
    const edited = fromComponentView(doc, 'c1', { ...view, root: { ...view.root, name: 'Peg root' } });
    expect(edited.components![0]!.root.name).toBe('Peg root');
    expect(edited.root).toBe(doc.root);
    const imported = importComponents(doc, [doc.components![0]!]);
    expect(imported.ok).toBe(true);
    if (imported.ok) {
      expect(imported.doc.components!.map((c) => c.id)).toEqual(['c1', 'c2']);
      const ids: string[] = [];
      for (const c of imported.doc.components!) walk(c.root, (n) => { ids.push(n.id); });
      expect(new Set(ids).size).toBe(ids.length);
    }
  });
});
