/**
 * The reserved-word tables (src/ast/reserved.ts) against the compilers: every
 * word that Tint or glslang refuses as an identifier is in that target's
 * table. The candidates are every word of all three tables, so a word one
 * language's list has and another's lacks is caught where it matters.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { glslReserved, hlslReserved, reservedPatterns, wgslReserved } from '../../src/ast/index.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { closeGpu, page } from '../helpers/gpu.ts';

afterAll(closeGpu);

const candidates = [...new Set([...wgslReserved, ...glslReserved, ...hlslReserved, 'gl_x', '__x', 'x__y'])].sort();

describe('reserved words', () => {
  it('every candidate Tint refuses as a WGSL identifier is in the WGSL table', async () => {
    const p = await page();
    const refused: string[] = await p.evaluate(async (words) => {
      const device = (globalThis as unknown as { device: GPUDevice }).device;
      const out: string[] = [];
      for (const w of words) {
        const info = await device.createShaderModule({ code: `fn f() -> f32 { let ${w} = 1.0; return ${w}; }` }).getCompilationInfo();
        if (info.messages.some((m) => m.type === 'error')) out.push(w);
      }
      return out;
    }, candidates);
    expect(refused.length).toBeGreaterThan(100);
    expect(refused.filter((w) => !wgslReserved.has(w) && !reservedPatterns.wgsl.test(w))).toEqual([]);
  }, 120_000);

  it('every candidate glslang refuses as a GLSL ES 3.00 or HLSL identifier is in that table', () => {
    const glsl = candidates.filter((w) => glslErrors(`#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() { float ${w} = 1.0; o = vec4(${w}); }\n`).length > 0);
    expect(glsl.length).toBeGreaterThan(100);
    expect(glsl.filter((w) => !glslReserved.has(w) && !reservedPatterns.glsl.test(w))).toEqual([]);
    const hlsl = candidates.filter((w) => hlslErrors(`float4 main() : SV_Target { float ${w} = 1.0; return float4(${w}, 0.0, 0.0, 1.0); }\n`).length > 0);
    expect(hlsl.length).toBeGreaterThan(50);
    expect(hlsl.filter((w) => !hlslReserved.has(w) && !reservedPatterns.hlsl.test(w))).toEqual([]);
  }, 120_000);
});
