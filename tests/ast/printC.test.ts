/**
 * The GLSL and HLSL printers: every scene (the default, the gallery of every
 * primitive, random trees using every op and modifier) prints to GLSL ES 3.00
 * and HLSL that glslangValidator accepts, and the GLSL computes what the WGSL
 * does (WebGL 2 and WebGPU in the same Chromium, both on SwiftShader).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { printGlsl, printHlsl } from '../../src/ast/index.ts';
import { compileScene, lowerScene } from '../../src/codegen/index.ts';
import { createDefaultScene, validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { evaluateGlsl, evaluateScene } from '../helpers/gpu.ts';
import { randomScenes } from '../helpers/randomScenes.ts';
import { rng } from '../ops/cases.ts';

const gallery = (() => {
  const r = validateDocument(JSON.parse(readFileSync('public/examples/gallery.json', 'utf8')));
  if (!r.ok) throw new Error('the gallery example is invalid');
  return r.doc;
})();
const scenes: [string, SceneDocument][] = [
  ['the default scene', createDefaultScene()], ['the gallery', gallery],
  ...randomScenes(16).map((d, i) => [`random scene ${i}`, d] as [string, SceneDocument]),
];

const glslShader = (module: string) => `#version 300 es
precision highp float;
${module}
out vec4 fragColor;
void main() { Sample s = sceneSample(gl_FragCoord.xyz); fragColor = vec4(s.color, sceneDistance(vec3(s.d))); }
`;
const hlslShader = (module: string) => `${module}
float4 main(float4 position : SV_Position) : SV_Target {
  Sample s = sceneSample(position.xyz);
  return float4(s.color, sceneDistance(s.d.xxx));
}
`;

describe('GLSL and HLSL printing', () => {
  it('prints modules glslangValidator accepts, for every op and modifier', () => {
    const problems: string[] = [];
    for (const [name, doc] of scenes) {
      const ast = lowerScene(doc, { values: 'inline' }).ast;
      problems.push(...glslErrors(glslShader(printGlsl(ast))).slice(0, 3).map((e) => `${name} (GLSL): ${e}`));
      problems.push(...hlslErrors(hlslShader(printHlsl(ast))).slice(0, 3).map((e) => `${name} (HLSL): ${e}`));
    }
    expect(problems).toEqual([]);
  }, 120_000);

  it('spells target differences from tables: matrices, constructors, intrinsics', () => {
    const ast = lowerScene(createDefaultScene(), { values: 'inline' }).ast;
    const g = printGlsl(ast), h = printHlsl(ast);
    expect(g).toContain('vec3 p = n5_rotation * (p_parent - n5_position);');
    expect(h).toContain('float3 p = mul(p_parent - n5_position, n5_rotation);');
    expect(g).toMatch(/return Sample\(/);
    expect(h).toMatch(/return make_Sample\(/);
    expect(h).toContain('static const float n4_radius = 0.55;');
    expect(h).toContain('lerp(a.color, b.color, dw.y)');
    expect(() => printGlsl(lowerScene(createDefaultScene()).ast)).toThrow(/values inlined/);
  });

  it('GLSL computes what WGSL computes, at 256 points per scene', async () => {
    const problems: string[] = [];
    for (const [name, doc] of scenes.slice(0, 8)) {
      const r = rng(name.length);
      const points = Array.from({ length: 256 }, () => [r() * 8 - 4, r() * 3 - 1, r() * 8 - 4] as [number, number, number]);
      // The same module printed twice: the export's AST as WGSL and as GLSL.
      const c = compileScene(doc, { values: 'inline' });
      const want = await evaluateScene(c.wgsl, new Float32Array(4), points);
      const got = await evaluateGlsl(printGlsl(lowerScene(doc, { values: 'inline' }).ast), points);
      got.forEach((s, i) => {
        const w = want[i]!;
        // Far from everything (an empty combiner's 1e9) only the relative size matters.
        if (Math.abs(s.d - w.d) > 1e-4 * Math.max(1, Math.abs(w.d)) || s.id !== w.id) {
          problems.push(`${name} at ${points[i]}: GLSL ${s.d} (id ${s.id}), WGSL ${w.d} (id ${w.id})`);
        }
        if (s.finish.some((f, k) => Math.abs(f - w.finish[k]!) > 1e-4)) {
          problems.push(`${name} at ${points[i]}: GLSL finish ${s.finish}, WGSL finish ${w.finish}`);
        }
      });
    }
    expect(problems.slice(0, 5)).toEqual([]);
  }, 180_000);
});
