/**
 * Parameters and expressions in documents (format version 6): the file form,
 * validation with paths, cycles, ranges, NaN, the edits (set, rename, delete,
 * drags through a parameter) and the round trip through the file.
 */
import { describe, expect, it } from 'vitest';
import {
  addParameter, deleteParameter, dragNumbers, parseDocument, renameParameter, serializeDocument, setExpression, setParam,
  setParameterExpression, setParameterValue, setTransform, validateDocument, findNode,
} from '../../src/scene/index.ts';
import { errors, fileNode as leaf, ok, transform as t } from './fileForm.ts';

const file = (parameters: Record<string, unknown>, children: unknown[]) => ({
  format: 'isoform-scene', version: 6, parameters,
  root: { id: 'n1', kind: 'union', name: 'Scene', transform: t(), material: { color: [1, 1, 1] }, params: {}, modifiers: [], children },
});

const flange = file(
  { width: { value: 2, min: 0.1, max: 10, step: 0.01 }, half: { value: { expr: 'width / 2' } } },
  [
    leaf('n2', 'sphere', { radius: { expr: 'half / 2 + 0.1' } }, { transform: t([{ expr: '-width' }, 0, 0]) }),
    leaf('n3', 'box', { halfExtents: [{ expr: 'half' }, 0.2, 0.3] }, { material: { color: [{ expr: 'clamp(width / 10, 0, 1)' }, 0.5, 0.5], roughness: { expr: '0.1 * width' } } }),
    leaf('n4', 'torus', { majorRadius: 0.5, minorRadius: 0.1 }, { modifiers: [{ kind: 'round', params: { radius: { expr: 'width / 40' } } }] }),
  ],
);

describe('parameters and expressions', () => {
  it('evaluate in dependency order into every kind of number: parameters, params, vector components, transforms, materials, modifiers', () => {
    const doc = ok(validateDocument(flange));
    expect(doc.parameters!.half!.value).toBe(1);
    const [ball, brick, ring] = doc.root.children;
    expect(ball!.params.radius).toBe(0.6);
    expect(ball!.transform.position).toEqual([-2, 0, 0]);
    expect(brick!.params.halfExtents).toEqual([1, 0.2, 0.3]);
    expect(brick!.material.color[0]).toBeCloseTo(0.2, 12);
    expect(brick!.material.roughness).toBeCloseTo(0.2, 12);
    expect(ring!.modifiers[0]!.params.radius).toBe(0.05);
    expect(ball!.exprs).toEqual({ 'params.radius': 'half / 2 + 0.1', 'transform.position[0]': '-width' });
    expect(ring!.modifiers[0]!.exprs).toEqual({ 'params.radius': 'width / 40' });
  });

  it('survive a save and a load exactly, in the file form', () => {
    const doc = ok(validateDocument(flange));
    const text = serializeDocument(doc);
    expect(JSON.parse(text).root.children[0].params.radius).toEqual({ expr: 'half / 2 + 0.1' });
    expect(JSON.parse(text).parameters.half).toEqual({ value: { expr: 'width / 2' } });
    const again = ok(parseDocument(text));
    expect(serializeDocument(again)).toBe(text);
    expect(again).toEqual(doc);
  });

  it('refuse a cycle, naming the path of every member', () => {
    const e = errors(file({ a: { value: { expr: 'b + 1' } }, b: { value: { expr: 'c * 2' } }, c: { value: { expr: 'a' } } }, []));
    expect(e).toHaveLength(1);
    expect(e[0]!.message).toContain('parameters.a.value → parameters.b.value → parameters.c.value → parameters.a.value');
    expect(errors(file({ a: { value: { expr: 'a' } } }, []))[0]!.message).toMatch(/cycle/);
  });

  it('say what is wrong and where: an unknown name, a bad expression, NaN, infinity, a value out of its range, a structural field', () => {
    const one = (params: Record<string, unknown>, node: unknown) => errors(file(params, [node]));
    expect(one({}, leaf('n2', 'sphere', { radius: { expr: 'widht' } }))).toEqual([{ path: 'root.children[0].params.radius', message: expect.stringMatching(/"widht", which is not a parameter in parameters \(it has none\)/) }]);
    expect(one({ w: { value: 1 } }, leaf('n2', 'sphere', { radius: { expr: 'w +' } }))[0]!.message).toMatch(/incomplete/);
    expect(one({ w: { value: -1 } }, leaf('n2', 'sphere', { radius: { expr: 'sqrt(w)' } }))[0]).toEqual({ path: 'root.children[0].params.radius', message: expect.stringMatching(/not a finite number/) });
    expect(one({ w: { value: 0 } }, leaf('n2', 'sphere', { radius: { expr: '1 / w' } }))[0]!.message).toMatch(/not a finite number/);
    expect(one({ w: { value: 3 } }, leaf('n2', 'sphere', { radius: { expr: '1 - w' } }))[0]).toEqual({ path: 'root.children[0].params.radius', message: '"1 - w" gives -2, but that is below the minimum 0' });
    expect(one({}, leaf('n2', 'onion' as string, {}))[0]!.path).toBe('root.children[0].kind');
    const structural = one({ w: { value: 2 } }, leaf('n2', 'smoothUnion', { kernel: { expr: 'w' } }, { children: [] }));
    expect(structural[0]).toEqual({ path: 'root.children[0].params.kernel', message: expect.stringMatching(/structural/) });
    expect(one({ w: { value: 20, max: 10 } }, leaf('n2', 'sphere', {}))[0]).toEqual({ path: 'parameters.w.value', message: expect.stringMatching(/above the parameter's maximum 10/) });
    expect(one({ 'pi': { value: 1 } }, leaf('n2', 'sphere', {}))[0]!.path).toBe('parameters.pi');
    expect(one({}, leaf('n2', 'sphere', { radius: { expr: 'x'.repeat(600) } }))[0]!.message).toMatch(/at most 500/);
    expect(one({}, leaf('n2', 'sphere', { radius: { expr: `${'('.repeat(40)}1${')'.repeat(40)}` } }))[0]!.message).toMatch(/nested more than 32/);
    expect(one({}, leaf('n2', 'sphere', { radius: { expr: '1', extra: 2 } }))[0]!.message).toMatch(/written \{ "expr": "..." \}/);
  });

  it('move with their parameters as values, and a parameter edit that makes an expression NaN is refused with its path', () => {
    const doc = ok(validateDocument(flange));
    const wider = ok(setParameterValue(doc, 'width', 4));
    expect(wider.root.children[0]!.params.radius).toBe(1.1);
    expect(wider.root.children[0]!.transform.position[0]).toBe(-4);
    expect(wider.parameters!.half!.value).toBe(2);
    // Unchanged nodes are shared.
    expect(wider.root.children[2]!.params).toBe(doc.root.children[2]!.params);
    const bad = ok(setExpression(doc, 'n2', 'params.radius', 'sqrt(width - 1)'));
    const r = setParameterValue(bad, 'width', 0.5);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/^root\.children\[0\]\.params\.radius: "sqrt\(width - 1\)": the result is not a finite number/);
    expect(setParameterValue(doc, 'width', 11).ok).toBe(false);
  });

  it('a typed number replaces the expression on that field only', () => {
    const doc = ok(validateDocument(flange));
    const typed = ok(setParam(doc, 'n2', 'radius', 0.3));
    expect(typed.root.children[0]!.exprs).toEqual({ 'transform.position[0]': '-width' });
    const moved = ok(setTransform(typed, 'n2', { position: [-2, 1, 0] }));
    expect(moved.root.children[0]!.exprs).toEqual({ 'transform.position[0]': '-width' });
    const again = ok(setParameterValue(moved, 'width', 3));
    expect(again.root.children[0]!.transform.position).toEqual([-3, 1, 0]);
    expect(again.root.children[0]!.params.radius).toBe(0.3);
  });

  it('rename rewrites every expression that names the parameter, as written; delete is refused while it is used, saying where', () => {
    const doc = ok(validateDocument(flange));
    const renamed = ok(renameParameter(doc, 'width', 'span'));
    expect(Object.keys(renamed.parameters!)).toEqual(['span', 'half']);
    expect(renamed.parameters!.half!.expr).toBe('span / 2');
    expect(renamed.root.children[1]!.exprs!['material.color[0]']).toBe('clamp(span / 10, 0, 1)');
    expect(renamed.root.children[2]!.modifiers[0]!.exprs).toEqual({ 'params.radius': 'span / 40' });
    expect(serializeDocument(renamed)).not.toMatch(/width/);
    const r = deleteParameter(doc, 'width');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toMatch(/width is still used by the parameter half \(parameters\.half\.value\), n2 \(root\.children\[0\]\.transform\.position\[0\]\)/);
    const spare = ok(addParameter(doc, 'spare', { value: 1 }));
    expect(Object.keys(ok(deleteParameter(spare, 'spare')).parameters!)).toEqual(['width', 'half']);
    expect(renameParameter(doc, 'width', 'half').ok).toBe(false);
    expect(renameParameter(doc, 'width', 'sin').ok).toBe(false);
  });

  it('a drag on a field that is one parameter moves the parameter; on any other expression it is refused, saying why', () => {
    const doc = ok(validateDocument(file({ x: { value: 1 }, r: { value: 0.5 } }, [
      leaf('n2', 'sphere', { radius: { expr: 'r' } }, { transform: t([{ expr: 'x' }, { expr: 'x * 2' }, 0]) }),
      leaf('n3', 'sphere', { radius: { expr: 'r' } }),
    ])));
    const grown = ok(dragNumbers(doc, 'n2', { 'params.radius': 0.8 }));
    expect(grown.parameters!.r!.value).toBe(0.8);
    expect(findNode(grown.root, 'n3')!.params.radius).toBe(0.8);
    const slid = ok(dragNumbers(doc, 'n2', { 'transform.position[0]': 3, 'transform.position[2]': 0.5, 'transform.position[1]': 2 }));
    expect(slid.parameters!.x!.value).toBe(3);
    expect(findNode(slid.root, 'n2')!.transform.position).toEqual([3, 6, 0.5]);
    const refused = dragNumbers(doc, 'n2', { 'transform.position[1]': 5 });
    expect(refused.ok).toBe(false);
    if (!refused.ok) expect(refused.error).toBe('Position Y of n2 is the expression "x * 2": a drag cannot change it; edit the expression or the parameters it names');
    const derived = ok(setParameterExpression(doc, 'r', 'x / 2'));
    const r = dragNumbers(derived, 'n2', { 'params.radius': 0.9 });
    expect(!r.ok && r.error).toMatch(/the parameter r, itself the expression "x \/ 2"/);
  });

  it('an expression on a parameter follows the others; on a field of the wrong shape it is refused', () => {
    const doc = ok(validateDocument(flange));
    const derived = ok(setParameterExpression(doc, 'width', '3 + 1'));
    expect(derived.parameters!.width!.value).toBe(4);
    expect(derived.root.children[0]!.params.radius).toBe(1.1);
    expect(setParameterExpression(doc, 'width', 'half * 2').ok).toBe(false);
    expect(setExpression(doc, 'n3', 'params.halfExtents', 'width').ok).toBe(false);
    expect(setExpression(doc, 'n4', 'params.majorRadius', '1 +').ok).toBe(false);
  });
});
