/**
 * Code nodes: a person's WGSL subset, parsed into the AST and checked. What
 * it accepts prints to every target (Tint and glslang accept it; the
 * JavaScript target computes what the GPU computes); what it refuses is
 * refused with its line and column, and in a document at the source's path.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';
import { compileJs, compileScene, exportShader, packValues } from '../../src/codegen/index.ts';
import { codeInputsOf, compileCode, type ParamValues } from '../../src/ops/index.ts';
import { setCodeSource, validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, evaluateGlsl, evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';

afterAll(closeGpu);

/** Sources a person might write, each with its inputs; every construct the subset has is used by one of them. */
const sources: { name: string; source: string; params: ParamValues; modifiers?: unknown[] }[] = [
  {
    name: 'sphere', params: { radius: 0.5 },
    source: 'fn sdf(p: vec3f) -> f32 { return length(p) - radius; }',
  },
  {
    name: 'superquadric', params: { size: [0.5, 0.4, 0.3], e: 3 },
    source: `// A rounded cube-ish shape: |x|^e + |y|^e + |z|^e = 1.
fn sdf(p: vec3f) -> f32 {
  let q = pow(abs(p) / size, vec3f(e));
  let s = min(size.x, min(size.y, size.z));
  return (pow(q.x + q.y + q.z, 1.0 / e) - 1.0) * s * 0.5;
}`,
  },
  {
    name: 'folded', params: { shrink: 0.3 },
    source: `/* a loop with a constant bound, a helper, var and assignment */
fn ball(q: vec3f, r: f32) -> f32 { return length(q) - r; }
fn sdf(p: vec3f) -> f32 {
  var q = p;
  var d = ball(q, 0.6);
  for (var i = 0; i < 4; i++) {
    q = abs(q) - vec3f(shrink);
    d = min(d, ball(q, 0.15 + f32(i) * 0.01));
  }
  return d;
}`,
  },
  {
    name: 'gear', params: { teeth: 9, depth: 0.08 }, modifiers: [{ kind: 'extrude', params: { halfHeight: 0.1 } }],
    source: `fn sdf(p: vec2f) -> f32 {
  let seg = 6.2831853 / teeth;
  let a = atan2(p.y, p.x);
  let k = a - seg * floor(a / seg + 0.5);
  let r = length(p);
  let tooth = select(0.0, depth, abs(k) < seg * 0.25);
  return r - 0.5 - tooth;
}`,
  },
  {
    name: 'twisted', params: { turn: 1.5 },
    source: `fn sdf(p: vec3f) -> f32 {
  let t = p.y * turn;
  let m = mat2x2f(cos(t), sin(t), -sin(t), cos(t));
  let xz = m * p.xz;
  var b = vec3f(xz.x, p.y % 0.7, xz.y);
  b.y = b.y * 0.5;
  if (b.y > 0.2) {
    return length(max(abs(b) - vec3f(0.3, 0.2, 0.2), vec3f(0.0)));
  } else {
    return length(max(abs(b) - vec3f(0.3, 0.2, 0.2), 0.0)) - 0.01;
  }
}`,
  },
];

function docOf(list = sources): SceneDocument {
  const r = validateDocument({
    format: 'isoform-scene', version: 6,
    root: {
      id: 'n1', kind: 'union', name: 'Scene', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, params: {}, modifiers: [],
      children: list.map((s, i) => ({
        id: `n${i + 2}`, kind: 'code', name: s.name, source: s.source, params: s.params,
        transform: { position: [(i - 2) * 1.6, 0.3 * i, 0], rotation: [0, 20 * i, 0], scale: 1 + 0.1 * i },
        material: { color: [0.2 + 0.15 * i, 0.5, 0.6] }, modifiers: s.modifiers ?? [], children: [],
      })),
    },
  });
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
}

const refusal = (source: string, params: ParamValues = {}) => {
  const r = compileCode(source, codeInputsOf(params));
  if (r.ok) throw new Error(`accepted: ${source}`);
  return `${r.line}:${r.column}: ${r.message}`;
};

describe('code nodes', () => {
  it('print to WGSL that Tint accepts (live and exported), and to GLSL and HLSL that glslang accepts', async () => {
    const doc = docOf();
    const live = compileScene(doc);
    expect(await tintErrors(live.wgsl)).toEqual([]);
    expect(await tintErrors(compileScene(doc, { values: 'inline' }).wgsl)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const hlsl = exportShader(doc, 'hlsl').text;
    expect(hlslErrors(`${hlsl}\nfloat4 main(float4 pos : SV_Position) : SV_Target { Sample s = sceneSample(pos.xyz); return float4(s.d, s.color); }`)).toEqual([]);
    // Two nodes of one source and inputs share its functions.
    const twice = docOf([sources[0]!, sources[0]!]);
    expect(compileScene(twice, { values: 'inline' }).wgsl.match(/fn usr[0-9a-f]{8}_sdf\(/g)).toHaveLength(1);
  });

  it('compute the same field live, exported, in JavaScript, and as a CPU reference for the sphere', async () => {
    const doc = docOf();
    const points: [number, number, number][] = [];
    for (let i = 0; i < 400; i++) points.push([Math.sin(i * 1.3) * 4, Math.cos(i * 0.7) * 1.5 + 0.6, Math.sin(i * 2.1) * 1.2]);
    const live = compileScene(doc);
    const [gpuLive, gpuExport] = [await evaluateScene(live.wgsl, packValues(doc, live.layout), points), await evaluateScene(compileScene(doc, { values: 'inline' }).wgsl, new Float32Array(4), points)];
    const dir = mkdtempSync(join(tmpdir(), 'isoform-code-'));
    const file = join(dir, 'scene.mjs');
    writeFileSync(file, compileJs(doc));
    execFileSync(process.execPath, ['--check', file], { stdio: 'pipe' });
    const js = await import(pathToFileURL(file).href) as { sceneDistance(p: number[]): number };
    const glsl = await evaluateGlsl(exportShader(doc, 'glsl').text, points);
    // f32 in another order, and the GPU's own sin and atan2; `%` jumps where p.y / 0.7 is whole, and one ulp decides the side there.
    let worst = 0;
    let beyond = 0;
    points.forEach((p, i) => {
      const d = gpuExport[i]!.d;
      const off = Math.max(...[gpuLive[i]!.d, js.sceneDistance([...p]), glsl[i]!.d].map((x) => Math.abs(x - d) / Math.max(1, Math.abs(d))));
      if (off > 1e-3) beyond++; else worst = Math.max(worst, off);
    });
    expect(worst).toBeLessThan(1e-3);
    expect(beyond).toBeLessThanOrEqual(2);
    // The sphere alone against its formula.
    const ball = docOf([sources[0]!]);
    const moved = (p: readonly number[]) => [p[0]! + 3.2, p[1]!, p[2]!];
    const got = await evaluateScene(compileScene(ball).wgsl, packValues(ball, compileScene(ball).layout), points);
    points.forEach((p, i) => expect(got[i]!.d).toBeCloseTo(Math.hypot(...moved(p)) - 0.5, 4));
  });

  it('refuse what the subset does not have, each with its line and column', () => {
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  let t = textureSample(tex, s, p.xy);\n  return 0.0;\n}')).toBe('2:11: textures and samplers are not allowed in a code node');
    expect(refusal('@group(0) @binding(0) var<uniform> u: f32;\nfn sdf(p: vec3f) -> f32 { return 0.0; }')).toMatch(/^1:1: attributes/);
    expect(refusal('var<private> x: f32;\nfn sdf(p: vec3f) -> f32 { return 0.0; }')).toMatch(/^1:1: only functions may be declared/);
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  let q: ptr<function, f32> = 1.0;\n  return 0.0;\n}')).toBe('2:10: pointers are not allowed in a code node');
    expect(refusal('fn sdf(p: vec3f) -> f32 { let a = atomicAdd(x, 1); return 0.0; }')).toMatch(/^1:35: atomics/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return dpdx(p.x); }')).toMatch(/^1:34: derivatives/);
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  var d = 0.0;\n  while (d < 1.0) { d += 0.1; }\n  return d;\n}')).toMatch(/^3:3: while is not allowed: loops need a constant bound/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { loop { } }')).toMatch(/^1:27: loop is not allowed/);
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  var d = 0.0;\n  for (var i = 0; i < 300; i++) { d += 1.0; }\n  return d;\n}')).toBe('3:3: this loop runs 300 times; a code node\'s loops run at most 256');
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  var d = 0.0;\n  for (var i = 0; i < n; i++) { d += 1.0; }\n  return d;\n}', { n: 4 })).toMatch(/^3:23: the loop's bound must be a whole number written out/);
    expect(refusal('fn f(x: f32) -> f32 { return g(x); }\nfn g(x: f32) -> f32 { return f(x); }\nfn sdf(p: vec3f) -> f32 { return f(p.x); }')).toMatch(/^\d:\d+: recursion is not allowed: (f → g → f|g → f → g)/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return sdf(p); }')).toBe('1:34: recursion is not allowed: sdf calls itself');
    expect(refusal(`fn sdf(p: vec3f) -> f32 { return 0.0; }\n${' '.repeat(20_001)}`)).toMatch(/^1:1: the source is 20041 characters long; a code node holds at most 20000/);
    expect(refusal('fn sdf(p: vec3f) -> f32 {\n  let texture = 1.0;\n  return texture;\n}')).toMatch(/^2:3: "texture" is the name of a built-in function or type/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { let gl_x = 1.0; return gl_x; }')).toMatch(/^1:27: "gl_x" is reserved/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { let a__b = 1.0; return a__b; }')).toMatch(/is reserved: names may not start with gl_ or hold __/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { let length = 1.0; return length; }')).toMatch(/built-in function/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return 1.0 ? 2.0 : 3.0; }')).toMatch(/^1:38: there is no \?: in WGSL/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return lenght(p); }')).toMatch(/^1:34: unknown function "lenght"/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return radius; }')).toBe('1:34: unknown name "radius"');
    expect(refusal('fn sdf(p: vec3f) -> f32 { return p; }')).toBe('1:27: fn sdf returns f32, not vec3f');
    expect(refusal('fn sdf(p: vec3f) -> f32 { let a = 1.0; a = 2.0; return a; }')).toMatch(/^1:40: a cannot be changed: declare it with var/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { if (p.x > 0.0) { return 1.0; } }')).toMatch(/can reach its end without returning/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { length(p); return 0.0; }')).toMatch(/^1:27: this statement does nothing/);
    expect(refusal('fn shape(p: vec3f) -> f32 { return 0.0; }')).toMatch(/defines fn sdf/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return 0.0 }')).toMatch(/^1:38: expected ";"/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { let q = p; let q = p; return 0.0; }')).toMatch(/"q" is already declared \(1:27\)/);
    expect(refusal('fn sdf(p: vec3f) -> f32 { return p.w; }')).toMatch(/vec3f has no component \.w/);
  });

  it('a refused source in a document names its path; an edit to a bad source keeps the last good one', () => {
    const r = validateDocument({
      format: 'isoform-scene', version: 6,
      root: {
        id: 'n1', kind: 'union', name: 'S', transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, params: {}, modifiers: [],
        children: [{ id: 'n2', kind: 'code', name: 'c', source: 'fn sdf(p: vec3f) -> f32 {\n  return length(p) - r;\n}', params: {}, transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 }, material: { color: [1, 1, 1] }, modifiers: [], children: [] }],
      },
    });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors).toEqual([{ path: 'root.children[0].source', message: '2:22: unknown name "r"' }]);
    const doc = docOf([sources[0]!]);
    const bad = setCodeSource(doc, 'n2', 'fn sdf(p: vec3f) -> f32 { return length(p) - radius }');
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.error).toBe('1:53: expected ";" but found "}"');
  });
});
