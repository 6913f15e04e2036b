import { describe, expect, it } from 'vitest';
import { createDefaultScene, defaultSceneJson, parseDocument, serializeDocument, validateDocument } from '../../src/scene/index.ts';

const clone = <T>(v: T): T => JSON.parse(JSON.stringify(v)) as T;
type Json = Record<string, any>; // eslint-disable-line @typescript-eslint/no-explicit-any

function errorsOf(mutate: (doc: Json) => void): { path: string; message: string }[] {
  const doc = clone(defaultSceneJson) as Json;
  mutate(doc);
  const r = validateDocument(doc);
  if (r.ok) throw new Error('expected the document to be refused');
  return [...r.errors];
}

describe('validateDocument', () => {
  it('accepts the default scene and survives a save and load unchanged', () => {
    const doc = createDefaultScene();
    const again = parseDocument(serializeDocument(doc));
    expect(again.ok).toBe(true);
    if (again.ok) expect(again.doc).toEqual(doc);
  });

  const cases: [string, (d: Json) => void, string, RegExp][] = [
    ['a negative radius', (d) => { d.root.children[1].children[0].params.radius = -1; }, 'root.children[1].children[0].params.radius', /below the minimum 0/],
    ['a string where a number belongs', (d) => { d.root.children[2].params.majorRadius = 'big'; }, 'root.children[2].params.majorRadius', /finite number, got a string/],
    ['a vec3 with two components', (d) => { d.root.children[1].children[1].params.halfExtents = [1, 2]; }, 'root.children[1].children[1].params.halfExtents', /array of 3 numbers, got an array of 2 items/],
    ['an unknown op kind', (d) => { d.root.children[0].kind = 'blob'; }, 'root.children[0].kind', /unknown op kind "blob"/],
    ['an unknown parameter', (d) => { d.root.children[2].params.thickness = 1; }, 'root.children[2].params.thickness', /not a parameter of torus/],
    ['a duplicate id', (d) => { d.root.children[2].id = 'n2'; }, 'root.children[2].id', /already used by root.children\[0\]/],
    ['a zero scale', (d) => { d.root.children[2].transform.scale = 0; }, 'root.children[2].transform.scale', /below the minimum/],
    ['a colour out of range', (d) => { d.root.children[2].material.color = [2, 0, 0]; }, 'root.children[2].material.color[0]', /above the maximum 1/],
    ['children on a primitive', (d) => { d.root.children[2].children = [clone(d.root.children[0])]; }, 'root.children[2].children', /primitive and cannot have children/],
    ['a zero plane normal', (d) => { d.root.children[0].params.normal = [0, 0, 0]; }, 'root.children[0].params.normal', /zero vector/],
    ['a modifier of unknown kind', (d) => { d.root.children[2].modifiers = [{ kind: 'wobble', params: {} }]; }, 'root.children[2].modifiers[0].kind', /unknown modifier kind "wobble"/],
    ['a bad modifier parameter', (d) => { d.root.children[2].modifiers = [{ kind: 'round', params: { radius: -1 } }]; }, 'root.children[2].modifiers[0].params.radius', /below the minimum 0/],
    ['a fractional layer count', (d) => { d.root.children[2].modifiers = [{ kind: 'onion', params: { layers: 1.5 } }]; }, 'root.children[2].modifiers[0].params.layers', /whole number/],
    ['an unknown top-level field', (d) => { d.extra = 1; }, '$.extra', /not a known field/],
  ];
  for (const [what, mutate, path, message] of cases) {
    it(`refuses ${what}, naming the path`, () => {
      const errors = errorsOf(mutate);
      expect(errors.map((e) => e.path)).toContain(path);
      expect(errors.find((e) => e.path === path)!.message).toMatch(message);
    });
  }

  it('refuses files of a newer version with a clear message', () => {
    const r = validateDocument({ ...clone(defaultSceneJson), version: 99 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.message).toMatch(/version 99, made by a newer Isoform/);
  });

  it('refuses things that are not scenes, and invalid JSON', () => {
    const a = validateDocument({ hello: 1 });
    expect(!a.ok && a.errors[0]!.message).toMatch(/not an Isoform scene/);
    const b = parseDocument('{ "format": ');
    expect(!b.ok && b.errors[0]!.path).toBe('$');
    expect(!b.ok && b.errors[0]!.message).toMatch(/not valid JSON/);
  });

  it('fills missing parameters with their defaults', () => {
    const d = clone(defaultSceneJson) as Json;
    delete d.root.children[2].params.minorRadius;
    const r = validateDocument(d);
    expect(r.ok && r.doc.root.children[2]!.params.minorRadius).toBe(0.15);
  });
});
