import { describe, expect, it } from 'vitest';
import { compileScene, packValues, structureKey } from '../../src/codegen/index.ts';
import {
  createDefaultScene, changeKind, setColor, setParam, setTransform, addNode, deleteNode, makeNode, addModifier, removeModifier,
  moveModifier, setModifierParam, type EditResult, type SceneDocument,
} from '../../src/scene/index.ts';
import { raymarchWgsl } from '../../src/renderer/raymarchShader.ts';
import { tintErrors } from '../helpers/gpu.ts';
import { makeDoc, sceneOfSize } from '../helpers/scenes.ts';

const ok = (r: EditResult): SceneDocument => {
  if (!r.ok) throw new Error(r.error);
  return r.doc;
};

describe('compileScene', () => {
  const doc = createDefaultScene();

  it('generates the expected module for the default scene', () => {
    expect(compileScene(doc).wgsl).toMatchSnapshot();
  });

  it('emits a distance and a sample function per plan, the entry points, and each helper once', () => {
    const { wgsl, functionNames } = compileScene(doc);
    for (const id of ['n1', 'n2', 'n3', 'n4', 'n5', 'n6']) {
      const fn = functionNames.get(id)!;
      expect(fn).toMatch(/_d$/);
      expect(wgsl).toContain(`fn ${fn}(p: vec3f, rec: u32) -> f32`);
      expect(wgsl).toContain(`fn ${fn.replace(/_d$/, '_s')}(p: vec3f, rec: u32) -> Sample`);
    }
    expect(functionNames.get('n4')).toBe('sphere_0_d');
    expect(wgsl).toContain('fn sceneDistance(p: vec3f) -> f32');
    expect(wgsl).toContain('fn sceneSample(p: vec3f) -> Sample');
    // The distance path does no colour work.
    const start = wgsl.indexOf('fn smoothUnion_0_d(');
    const distance = wgsl.slice(start, wgsl.indexOf('\n}\n', start));
    expect(distance).not.toMatch(/Sample|color|finish/);
    // Each helper once, even though two nodes use sdBox (round box calls it).
    expect(wgsl.match(/fn sdBox\(/g)).toHaveLength(1);
    expect(wgsl.indexOf('fn sdBox(')).toBeLessThan(wgsl.indexOf('fn sdRoundBox('));
  });

  it('passes Tint on its own, with the raymarcher, and with values inlined', async () => {
    const c = compileScene(doc);
    expect(await tintErrors(c.wgsl)).toEqual([]);
    expect(await tintErrors(`${c.wgsl}\n${raymarchWgsl}`)).toEqual([]);
    expect(await tintErrors(compileScene(doc, { values: 'inline' }).wgsl)).toEqual([]);
  });

  it('passes Tint for every kind switch and larger scenes', async () => {
    for (const kind of ['sphere', 'box', 'roundBox', 'torus', 'capsule', 'cylinder', 'plane']) {
      const d = ok(changeKind(doc, 'n4', kind));
      expect(await tintErrors(compileScene(d).wgsl), kind).toEqual([]);
    }
    for (const kind of ['union', 'intersection', 'subtraction', 'smoothUnion', 'smoothIntersection', 'smoothSubtraction']) {
      const d = ok(changeKind(doc, 'n3', kind));
      expect(await tintErrors(compileScene(d).wgsl), kind).toEqual([]);
    }
    expect(await tintErrors(compileScene(sceneOfSize(100)).wgsl)).toEqual([]);
  });

  it('reports an empty combiner as a diagnostic on that node and still compiles', async () => {
    const d = makeDoc({ kind: 'union', id: 'n1', children: [{ kind: 'sphere', id: 'n2' }, { kind: 'smoothUnion', id: 'n3', name: 'Empty' }] });
    const c = compileScene(d);
    expect(c.diagnostics).toEqual([{ nodeId: 'n3', severity: 'warning', message: 'Empty: Smooth union has no 3D children, so it is empty' }]);
    expect(await tintErrors(c.wgsl)).toEqual([]);
  });
});

describe('structure and values', () => {
  // The default scene with a modifier stack on the ring: round, then onion.
  const doc = ok(addModifier(ok(addModifier(createDefaultScene(), 'n6', 'round')), 'n6', 'onion'));
  const base = compileScene(doc);

  const runtimeEdits: [string, SceneDocument][] = [
    ['a radius', ok(setParam(doc, 'n4', 'radius', 0.8))],
    ['a blend thickness', ok(setParam(doc, 'n3', 'k', 0.6))],
    ['a vec3 parameter', ok(setParam(doc, 'n5', 'halfExtents', [0.2, 0.7, 0.3]))],
    ['a position', ok(setTransform(doc, 'n6', { position: [1, 2, 3] }))],
    ['a rotation', ok(setTransform(doc, 'n5', { rotation: [10, 20, 30] }))],
    ['a scale', ok(setTransform(doc, 'n3', { scale: 1.5 }))],
    ['a colour', ok(setColor(doc, 'n4', [0, 1, 0]))],
    ['a modifier parameter', ok(setModifierParam(doc, 'n6', 0, 'radius', 0.2))],
  ];

  for (const [what, edited] of runtimeEdits) {
    it(`changing ${what} keeps the key and the WGSL byte for byte, and changes the packed values`, () => {
      expect(structureKey(edited)).toBe(base.shape);
      expect(compileScene(edited).wgsl).toBe(base.wgsl);
      const before = packValues(doc, base.layout);
      const after = packValues(edited, base.layout);
      expect(Array.from(after)).not.toEqual(Array.from(before));
    });
  }

  const structuralEdits: [string, SceneDocument][] = [
    ['a kind (sphere -> box)', ok(changeKind(doc, 'n4', 'box'))],
    ['a combiner (smooth union -> union)', ok(changeKind(doc, 'n3', 'union'))],
    ['an added node of a kind its parent has none of', ok(addNode(doc, 'n1', makeNode(doc, 'capsule')))],
    ['a deleted node, the last of its kind in its parent', ok(deleteNode(doc, 'n6'))],
    ['an added modifier', ok(addModifier(doc, 'n4', 'twist'))],
    ['a removed modifier', ok(removeModifier(doc, 'n6', 0))],
    ['the order of modifiers', ok(moveModifier(doc, 'n6', 0, 1))],
    ['a smooth kernel', ok(setParam(doc, 'n3', 'kernel', 'cubic'))],
    ['a modifier\'s structural parameter (onion layers)', ok(setModifierParam(doc, 'n6', 1, 'layers', 3))],
  ];
  for (const [what, edited] of structuralEdits) {
    it(`changing ${what} changes the key and the WGSL`, () => {
      expect(structureKey(edited)).not.toBe(base.shape);
      expect(compileScene(edited).wgsl).not.toBe(base.wgsl);
    });
  }

  it('refuses to pack a document whose structure differs from the layout', () => {
    expect(() => packValues(ok(deleteNode(doc, 'n6')), base.layout)).toThrow(/layout does not match/);
  });
});
