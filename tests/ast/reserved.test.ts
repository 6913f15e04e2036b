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

/**
 * The words a compiler refuses, found by group testing: a block of words that compiles holds none (each is
 * declared in its own scope, so one cannot hide another); a block that fails is halved until single words
 * remain. Words outside a table compile, so their blocks mostly pass at once.
 */
function refusedBy(words: readonly string[], fails: (words: readonly string[]) => boolean): string[] {
  if (words.length === 0 || !fails(words)) return [];
  if (words.length === 1) return [...words];
  const half = Math.ceil(words.length / 2);
  return [...refusedBy(words.slice(0, half), fails), ...refusedBy(words.slice(half), fails)];
}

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
    const glsl = (ws: readonly string[]) => glslErrors(`#version 300 es\nprecision highp float;\nout vec4 o;\nvoid main() {\n${ws.map((w) => `  { float ${w} = 1.0; o = vec4(${w}); }\n`).join('')}}\n`).length > 0;
    const hlsl = (ws: readonly string[]) => hlslErrors(`float4 main() : SV_Target {\n  float4 o = 0.0;\n${ws.map((w) => `  { float ${w} = 1.0; o += float4(${w}, 0.0, 0.0, 1.0); }\n`).join('')}  return o;\n}\n`).length > 0;
    // The words outside a table must all compile; words of the table are avoided whether the compiler refuses them or not.
    expect(refusedBy(candidates.filter((w) => !glslReserved.has(w) && !reservedPatterns.glsl.test(w)), glsl)).toEqual([]);
    expect(refusedBy(candidates.filter((w) => !hlslReserved.has(w) && !reservedPatterns.hlsl.test(w)), hlsl)).toEqual([]);
    // And the check can fail: the compilers do refuse words of their tables, one at a time.
    expect(['float', 'while', 'sampler2D', 'vec3', 'out', 'gl_x'].filter((w) => glsl([w]))).toHaveLength(6);
    expect(['float4', 'return', 'cbuffer', 'for', 'if', 'struct'].filter((w) => hlsl([w]))).toHaveLength(6);
  }, 120_000);
});
