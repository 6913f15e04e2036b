/**
 * Instances in codegen: all instances of one component are one set of
 * functions in the live module, read from the values buffer, so adding,
 * duplicating or deleting one builds nothing and the module does not grow
 * with their number; exports print one function per component, called once
 * per instance with its values; every path draws the same field.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compileScene, exportShader, packValues, prepareScene } from '../../src/codegen/index.ts';
import {
  addNode, deleteNode, duplicateNodes, makeInstance, setInstanceParam, setParameterValue, validateDocument, type EditResult, type SceneDocument, type SceneNode,
} from '../../src/scene/index.ts';
import { closeGpu, evaluateGlsl, evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';

afterAll(closeGpu);

const t = (position: unknown[] = [0, 0, 0], rotation: unknown[] = [0, 0, 0]) => ({ position, rotation, scale: 1 });
const node = (id: string, kind: string, params: Record<string, unknown> = {}, extra: Record<string, unknown> = {}) => ({
  id, kind, name: id, transform: t(), material: { color: [0.6, 0.4, 0.3] }, params, modifiers: [], children: [], ...extra,
});
const peg = {
  id: 'c1', name: 'Peg', parameters: { height: { value: 0.5, min: 0.05, max: 3 }, cap: { value: { expr: 'height / 3' } } },
  root: node('n1000', 'smoothUnion', { k: 0.05 }, { material: { color: [1, 1, 1] }, children: [
    node('n1001', 'sphere', { radius: { expr: 'cap' } }, { transform: t([0, { expr: 'height' }, 0]) }),
    node('n1002', 'cappedCylinder', { a: [0, 0, 0], b: [0, { expr: 'height' }, 0], radius: 0.05 }),
  ] }),
};
function pegs(count: number): SceneDocument {
  const r = validateDocument({
    format: 'isoform-scene', version: 6, components: [peg], parameters: { lift: { value: 0.2 } },
    root: node('n1', 'union', {}, { material: { color: [1, 1, 1] }, children: [
      node('n2', 'plane', { normal: [0, 1, 0], height: 0 }),
      ...Array.from({ length: count }, (_, i) => node(`n${i + 3}`, 'instance', { height: 0.2 + (i % 7) * 0.1 }, {
        component: 'c1', transform: t([(i % 20) * 0.4 - 4, { expr: 'lift' }, Math.floor(i / 20) * 0.4 - 2], [0, i * 7, 0]),
        material: { color: [1, 0.9 - (i % 3) * 0.2, 0.8] },
      })),
    ] }),
  });
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
}
const ok = (r: EditResult): SceneDocument => { if (!r.ok) throw new Error(r.error); return r.doc; };
const lines = (wgsl: string) => wgsl.split('\n').length;

describe('instances', () => {
  it('are one set of functions in the live module, whose size does not grow from 3 to 300 instances', () => {
    const [few, some, many] = [compileScene(pegs(3)), compileScene(pegs(30)), compileScene(pegs(300))];
    expect(lines(many.wgsl)).toBe(lines(some.wgsl));
    // From twelve children on, a union is pruned by region: its grid is a fixed 23 lines, whatever the count.
    expect(lines(many.wgsl) - lines(few.wgsl)).toBe(23);
    expect(many.wgsl.match(/fn sphere_\d+_d\(/g)).toHaveLength(1);
  });

  it('adding, duplicating, deleting and setting one builds nothing, and draws what a fresh compile draws', async () => {
    const doc = pegs(3);
    const first = prepareScene(doc, null).compiled;
    const added = ok(addNode(doc, 'n1', makeInstance(doc, 'c1', t([1, 0, 1]) as never) as SceneNode));
    const duplicated = ok(duplicateNodes(added, ['n4']));
    const deleted = ok(deleteNode(duplicated, 'n3'));
    const set = ok(setInstanceParam(deleted, 'n5', 'height', 1.5));
    const lifted = ok(setParameterValue(set, 'lift', 0.5));
    for (const d of [added, duplicated, deleted, set, lifted]) expect(prepareScene(d, first).compiled).toBe(first);
    const points: [number, number, number][] = [];
    for (let i = 0; i < 200; i++) points.push([Math.sin(i * 1.7) * 4, (i % 10) * 0.2, Math.cos(i * 1.1) * 2]);
    const kept = await evaluateScene(first.wgsl, prepareScene(lifted, first).values, points);
    const fresh = compileScene(lifted);
    const want = await evaluateScene(fresh.wgsl, packValues(lifted, fresh.layout), points);
    kept.forEach((s, i) => expect(s.d).toBeCloseTo(want[i]!.d, 5));
  });

  it('export as one function per component, taking its parameters, called once per instance; every target compiles and draws the live field', async () => {
    const doc = pegs(5);
    const wgsl = exportShader(doc, 'wgsl').text;
    expect(wgsl.match(/^fn peg_n1000\(p_parent: vec3f, height: f32, cap: f32\) -> Sample/m)).not.toBeNull();
    expect(wgsl.match(/peg_n1000_d\(p, /g)).toHaveLength(5);
    expect(wgsl).toMatch(/^const lift: f32 = 0\.2;$/m);
    expect(wgsl).toMatch(/const n3_position = vec3f\(-4\.0, lift, -2\.0\);|const n3_position: vec3f = vec3f\(-4\.0, lift, -2\.0\);/);
    // A default given by an expression is computed from the values passed before it.
    expect(wgsl).toMatch(/peg_n1000_d\(p, n3_arg_height, n3_arg_height \/ 3\.0\)/);
    expect(await tintErrors(wgsl)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const hlsl = exportShader(doc, 'hlsl').text;
    expect(hlslErrors(`${hlsl}\nfloat4 main(float4 pos : SV_Position) : SV_Target { return sceneDistance(pos.xyz).xxxx; }\n`)).toEqual([]);
    const points: [number, number, number][] = [];
    for (let i = 0; i < 200; i++) points.push([Math.sin(i * 1.7) * 4, (i % 10) * 0.15, Math.cos(i * 1.1) * 2.2]);
    const live = compileScene(doc);
    const [a, b, c] = [
      await evaluateScene(live.wgsl, packValues(doc, live.layout), points),
      await evaluateScene(compileScene(doc, { values: 'inline' }).wgsl, new Float32Array(4), points),
      await evaluateGlsl(glsl, points),
    ];
    a.forEach((s, i) => {
      expect(b[i]!.d).toBeCloseTo(s.d, 4);
      expect(c[i]!.d).toBeCloseTo(s.d, 4);
    });
  });
});
