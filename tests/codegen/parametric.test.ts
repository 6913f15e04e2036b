/**
 * Exports are parametric code: parameters print as named constants and each
 * expression as code over them, through the AST, so changing a parameter in
 * the pasted shader changes the shape as the editor would.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compileScene, exportShader, exportTargets, packValues } from '../../src/codegen/index.ts';
import { setParameterValue, validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, evaluateGlsl, evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';

afterAll(closeGpu);

const t = (position: unknown[], rotation: unknown[] = [0, 0, 0], scale: unknown = 1) => ({ position, rotation, scale });
const node = (id: string, kind: string, params: Record<string, unknown>, extra: Record<string, unknown> = {}) => ({
  id, kind, name: id, transform: t([0, 0, 0]), material: { color: [0.7, 0.5, 0.3] }, params, modifiers: [], children: [], ...extra,
});
const r = validateDocument({
  format: 'isoform-scene', version: 6,
  parameters: { width: { value: 2, min: 0.5, max: 5 }, half: { value: { expr: 'width / 2' } }, turn: { value: 30 } },
  root: node('n1', 'union', {}, { material: { color: [1, 1, 1] }, children: [
    node('n2', 'box', { halfExtents: [{ expr: 'half' }, 0.2, { expr: 'half^2 / 4' }] }, { transform: t([0, 0.3, 0], [0, { expr: 'turn' }, 0]) }),
    node('n3', 'sphere', { radius: { expr: 'max(0.1, min(half, 0.4))' } }, { transform: t([{ expr: 'width' }, { expr: '0.5 + sin(width) * 0.1' }, 0], [0, 0, 0], { expr: 'clamp(half, 0.5, 2)' }) }),
    node('n4', 'torus', { majorRadius: { expr: '0.3 + width % 0.7' }, minorRadius: 0.08 }, {
      transform: t([{ expr: '-width' }, 0.2, 0]), material: { color: [{ expr: 'clamp(width / 5, 0, 1)' }, 0.4, 0.3], roughness: { expr: 'half / 5' } },
      modifiers: [{ kind: 'round', params: { radius: { expr: 'turn / 600' } } }],
    }),
  ] }),
});
if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
const doc: SceneDocument = r.doc;

const points: [number, number, number][] = [];
for (let i = 0; i < 240; i++) points.push([Math.sin(i * 1.9) * 3.5, Math.cos(i * 0.8) * 0.8 + 0.3, Math.sin(i * 0.6) * 1.5]);

describe('parametric exports', () => {
  it('print each parameter as a named constant and each expression as code over them, in every target, all compiling', async () => {
    const wgsl = exportShader(doc, 'wgsl').text;
    expect(wgsl).toMatch(/^const width: f32 = 2\.0;$/m);
    expect(wgsl).toMatch(/^const half_2: f32 = width \/ 2\.0;$/m);
    expect(wgsl).toContain('max(0.1, min(half_2, 0.4))');
    expect(wgsl).toContain('half_2 * half_2 / 4.0');
    expect(wgsl).toContain('width - 0.7 * trunc(width / 0.7)');
    expect(wgsl).toContain('isoInverseRotationXYZ(n2_rotation)');
    for (const target of exportTargets) expect(exportShader(doc, target).text, target).toContain('width');
    expect(await tintErrors(wgsl)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glsl).toMatch(/^const float width = 2\.0;$/m);
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const toy = exportShader(doc, 'shadertoy').text;
    expect(glslErrors(`#version 300 es\nprecision highp float;\nuniform vec3 iResolution;\nuniform vec4 iMouse;\nuniform float iTime;\n${toy}\nout vec4 o;\nvoid main() { mainImage(o, gl_FragCoord.xy); }\n`)).toEqual([]);
    for (const target of ['hlsl', 'unity'] as const) {
      const hlsl = exportShader(doc, target).text;
      expect(hlsl).toMatch(/^static const float width = 2\.0;$/m);
      expect(hlslErrors(`${hlsl}\nfloat4 main(float4 pos : SV_Position) : SV_Target { return sceneDistance(pos.xyz).xxxx; }\n`), target).toEqual([]);
    }
  });

  it('draw the editor\'s field, and after width is changed in the exported code, the editor\'s field with that width', async () => {
    const live = compileScene(doc);
    const want = await evaluateScene(live.wgsl, packValues(doc, live.layout), points);
    const glsl = exportShader(doc, 'glsl').text;
    const got = await evaluateGlsl(glsl, points);
    got.forEach((s, i) => expect(s.d).toBeCloseTo(want[i]!.d, 4));
    const edited = glsl.replace(/^const float width = 2\.0;$/m, 'const float width = 3.1;');
    expect(edited).not.toBe(glsl);
    const wider = setParameterValue(doc, 'width', 3.1);
    if (!wider.ok) throw new Error(wider.error);
    const liveWider = compileScene(wider.doc);
    const [byHand, byEditor] = [await evaluateGlsl(edited, points), await evaluateScene(liveWider.wgsl, packValues(wider.doc, liveWider.layout), points)];
    let moved = 0;
    byHand.forEach((s, i) => {
      expect(s.d).toBeCloseTo(byEditor[i]!.d, 4);
      if (Math.abs(s.d - want[i]!.d) > 1e-3) moved++;
    });
    expect(moved).toBeGreaterThan(points.length / 4);
  });
});
