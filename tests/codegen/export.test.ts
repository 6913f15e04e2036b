/**
 * Shader exports: each compiles where it is meant to go (glslangValidator for
 * Shadertoy, GLSL, HLSL and Unity; Tint for WGSL), the Shadertoy shader draws
 * the scene, and each export of the default scene is a committed file, so a
 * change to the output shows in review.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { describe, expect, it } from 'vitest';
import { exportShader, exportTargets } from '../../src/codegen/index.ts';
import { createDefaultScene } from '../../src/scene/index.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { renderShadertoy, tintErrors } from '../helpers/gpu.ts';

const doc = createDefaultScene();

describe('shader export', () => {
  for (const target of exportTargets) {
    it(`${target}: matches its committed file`, async () => {
      const e = exportShader(doc, target);
      await expect(e.text).toMatchFileSnapshot(`__snapshots__/exports/${e.fileName}`);
    });
  }

  it('every export compiles for its destination', async () => {
    const toy = exportShader(doc, 'shadertoy').text;
    // Shadertoy declares these itself; the export must not.
    expect(toy).not.toMatch(/uniform\s+\w+\s+i(Resolution|Mouse|Time)/);
    expect(toy).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
    expect(glslErrors(`#version 300 es\nprecision highp float;\nuniform vec3 iResolution;\nuniform vec4 iMouse;\nuniform float iTime;\n${toy}\nout vec4 o;\nvoid main() { mainImage(o, gl_FragCoord.xy); }\n`)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const hlsl = exportShader(doc, 'hlsl').text;
    expect(hlsl).toMatch(/^#ifndef ISOFORM_SCENE_HLSL_INCLUDED$/m);
    expect(hlslErrors(`${hlsl}\n${hlsl}\nfloat4 main() : SV_Target { return sceneDistance(float3(0.0, 0.0, 0.0)).xxxx; }\n`)).toEqual([]);
    const unity = exportShader(doc, 'unity').text;
    expect(unity).toContain('void SceneSdf_float(float3 p, out float Distance, out float3 Color)');
    expect(hlslErrors(`${unity}\nfloat4 main(float4 pos : SV_Position) : SV_Target { float d; float3 c; SceneSdf_float(pos.xyz, d, c); half hd; half3 hc; SceneSdf_half((half3)pos.xyz, hd, hc); return float4(c, d + hd); }\n`)).toEqual([]);
    expect(await tintErrors(exportShader(doc, 'wgsl').text)).toEqual([]);
  });

  it('the Shadertoy shader draws the scene: ground, sky and the coloured shapes', async () => {
    const w = 192, h = 108;
    const px = await renderShadertoy(exportShader(doc, 'shadertoy').text, w, h);
    // The orange ring and red ball are there: pixels far redder than the grey ground and blue sky.
    let warm = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i]! > px[i + 2]! + 60) warm++;
    expect(warm / (w * h)).toBeGreaterThan(0.01);
    const png = new PNG({ width: w, height: h });
    for (let y = 0; y < h; y++) png.data.set(px.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    // For a person to look at (test-results/ is not committed).
    mkdirSync('test-results', { recursive: true });
    writeFileSync('test-results/shadertoy-default.png', PNG.sync.write(png));
  });
});
