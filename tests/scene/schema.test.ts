/**
 * docs/scene.schema.json is generated from the declarations, is itself a
 * valid JSON Schema, and agrees with the validator: documents the validator
 * accepts pass it, and documents with wrong shapes or values fail both.
 */
import { readFileSync } from 'node:fs';
import Ajv2020 from 'ajv/dist/2020.js';
import { describe, expect, it } from 'vitest';
import { createDefaultScene, sceneSchema, serializeDocument, validateDocument } from '../../src/scene/index.ts';
import { randomScenes } from '../helpers/randomScenes.ts';

const schema = sceneSchema();
const check = new Ajv2020({ allErrors: true, strict: false }).compile(schema);
const clone = <T>(x: T): T => JSON.parse(JSON.stringify(x));

describe('the scene schema', () => {
  it('is published in docs/ as generated (npm run docs:ops rewrites it)', () => {
    expect(JSON.parse(readFileSync('docs/scene.schema.json', 'utf8'))).toEqual(schema);
  });

  it('accepts what the validator accepts: the default scene, the gallery, random scenes with every op and modifier', () => {
    const docs = [createDefaultScene(), JSON.parse(readFileSync('public/examples/gallery.json', 'utf8')), ...randomScenes(16)];
    for (const d of docs) {
      const json = clone(d);
      expect(validateDocument(json).ok).toBe(true);
      expect(check(json), JSON.stringify(check.errors?.slice(0, 2))).toBe(true);
    }
  });

  const base = JSON.parse(serializeDocument(createDefaultScene()));
  const broken: [string, (d: typeof base) => void][] = [
    ['a wrong format', (d) => { d.format = 'other'; }],
    ['a newer version', (d) => { d.version = 11; }],
    ['an unknown kind', (d) => { d.root.children[0].kind = 'blob'; }],
    ['a negative radius', (d) => { d.root.children[1].children[0].params.radius = -1; }],
    ['a string for a number', (d) => { d.root.children[2].params.majorRadius = 'big'; }],
    ['an unknown parameter', (d) => { d.root.children[2].params.spin = 1; }],
    ['an unknown smooth kernel', (d) => { d.root.children[1].params.kernel = 'sharp'; }],
    ['children on a primitive', (d) => { d.root.children[2].children = [clone(d.root.children[0])]; }],
    ['a colour above 1', (d) => { d.root.children[2].material.color = [2, 0, 0]; }],
    ['a zero scale', (d) => { d.root.children[2].transform.scale = 0; }],
    ['an unknown modifier', (d) => { d.root.children[2].modifiers = [{ kind: 'wobble', params: {} }]; }],
    ['a fractional onion layer count', (d) => { d.root.children[2].modifiers = [{ kind: 'onion', params: { layers: 1.5 } }]; }],
    ['a bad id', (d) => { d.root.children[2].id = '9lives'; }],
    ['an unknown field', (d) => { d.root.children[2].colour = [1, 1, 1]; }],
  ];
  for (const [what, mutate] of broken) {
    it(`refuses ${what}, as the validator does`, () => {
      const d = clone(base);
      mutate(d);
      expect(validateDocument(d).ok).toBe(false);
      expect(check(d)).toBe(false);
    });
  }
});
