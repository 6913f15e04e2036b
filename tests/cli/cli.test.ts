import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import { runCli } from '../../src/cli/main.ts';
import { defaultSceneJson } from '../../src/scene/index.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { tintErrors } from '../helpers/gpu.ts';

const dir = mkdtempSync(join(tmpdir(), 'isoform-cli-'));
const file = (name: string, content: unknown) => {
  const p = join(dir, name);
  writeFileSync(p, typeof content === 'string' ? content : JSON.stringify(content));
  return p;
};

function run(...args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = runCli(args, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

describe('isoform validate', () => {
  it('accepts a valid scene', () => {
    const r = run('validate', file('ok.json', defaultSceneJson));
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/valid isoform-scene v10/);
  });

  it('lists errors with JSON paths and exits 1', () => {
    const bad = JSON.parse(JSON.stringify(defaultSceneJson));
    bad.root.children[2].params.minorRadius = -3;
    const r = run('validate', file('bad.json', bad));
    expect(r.code).toBe(1);
    expect(r.err).toContain('root.children[2].params.minorRadius: -3 is below the minimum 0');
  });

  it('reports type errors on nodes and fails, but only warns about empty combiners', () => {
    const doc = JSON.parse(JSON.stringify(defaultSceneJson));
    doc.root.children[2].modifiers = [{ kind: 'extrude', params: {} }];
    const r = run('validate', file('typed.json', doc));
    expect(r.code).toBe(1);
    expect(r.err).toContain('error at node n6: Ring: Extrude needs a 2D field, but Torus gives a 3D one here; the modifier is skipped');
    expect(r.out).toMatch(/with 1 error in its types or values/);
    const empty = JSON.parse(JSON.stringify(defaultSceneJson));
    empty.root.children[1].children = [];
    const w = run('validate', file('empty.json', empty));
    expect(w.code).toBe(0);
    expect(w.err).toMatch(/warning at node n3: .*has no 3D children/);
  });

  it('reports a limited repetition with a zero period', () => {
    const doc = JSON.parse(JSON.stringify(defaultSceneJson));
    doc.root.children[2].modifiers = [{ kind: 'limitedRepeat', params: { period: [0, 1, 1], count: [2, 0, 0] } }];
    const r = run('validate', file('zero.json', doc));
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/Repeat \(limited\): the period along X is 0/);
  });

  it('reports unreadable and malformed files', () => {
    expect(run('validate', join(dir, 'missing.json')).err).toMatch(/cannot read the file/);
    const r = run('validate', file('broken.json', '{ nope'));
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/\$: is not valid JSON/);
  });
});

describe('isoform compile', () => {
  it('prints WGSL that Tint accepts, with and without inlined values', async () => {
    const p = file('scene.json', defaultSceneJson);
    const buffer = run('compile', p, '--target', 'wgsl');
    const inline = run('compile', p, '--inline-values');
    expect(buffer.code).toBe(0);
    expect(buffer.out).toContain('var<storage, read> values');
    expect(inline.out).not.toContain('values[');
    expect(inline.out).toContain('const n4_radius: f32 = 0.55;');
    expect(await tintErrors(buffer.out)).toEqual([]);
    expect(await tintErrors(inline.out)).toEqual([]);
  });

  it('prints GLSL and HLSL modules that glslangValidator accepts', () => {
    const p = file('scene3.json', defaultSceneJson);
    const g = run('compile', p, '--target', 'glsl');
    const h = run('compile', p, '--target', 'hlsl');
    expect([g.code, h.code]).toEqual([0, 0]);
    expect(g.out).toContain('float sceneDistance(vec3 p) {');
    expect(h.out).toContain('float sceneDistance(float3 p) {');
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${g.out}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    expect(hlslErrors(`${h.out}\nfloat4 main() : SV_Target { return sceneDistance(float3(0.0, 0.0, 0.0)).xxxx; }\n`)).toEqual([]);
  });

  it('exports for Shadertoy, Unity and the rest, to standard output or a file', () => {
    const p = file('scene4.json', defaultSceneJson);
    expect(run('export', p, '--to', 'shadertoy').out).toContain('void mainImage(out vec4 fragColor, in vec2 fragCoord)');
    const out = join(dir, 'scene.hlsl');
    const r = run('export', p, '--to', 'unity', '--out', out);
    expect(r.code).toBe(0);
    expect(readFileSync(out, 'utf8')).toContain('void SceneSdf_float(float3 p, out float Distance, out float3 Color)');
    expect(run('export', p, '--to', 'msl').code).toBe(2);
    expect(run('export', p).err).toMatch(/missing --to <target>: choose shadertoy, glsl, hlsl, unity, wgsl/);
  });

  it('prints a JavaScript module that node accepts and that computes the distance', async () => {
    const r = run('compile', file('js.json', defaultSceneJson), '--target', 'js');
    expect(r.code).toBe(0);
    const out = join(dir, 'scene.mjs');
    writeFileSync(out, r.out);
    const m = (await import(pathToFileURL(out).href)) as { sceneDistance(p: number[]): number };
    // The ground plane is at height 0: a point 2 above it and far from the shapes is 2 away.
    expect(m.sceneDistance([20, 2, 20])).toBeCloseTo(2, 5);
  });

  it('refuses unknown targets and options', () => {
    const p = file('scene2.json', defaultSceneJson);
    expect(run('compile', p, '--target', 'msl').code).toBe(2);
    expect(run('compile', p, '--fast').code).toBe(2);
    expect(run('frobnicate').code).toBe(2);
  });

  it('lists the whole catalogue as JSON: kinds, categories, signatures, params, exactness', () => {
    const list = JSON.parse(run('ops', '--json').out) as {
      kind: string; category: string; exactness: string; signature: unknown; params: { name: string; type: string }[];
    }[];
    const count = (c: string) => list.filter((o) => o.category === c).length;
    expect([count('primitive'), count('primitive2d'), count('combiner'), count('instance'), count('modifier')]).toEqual([44, 18, 18, 1, 16]);
    const smooth = list.find((o) => o.kind === 'smoothUnion')!;
    expect(smooth.signature).toEqual({ children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' });
    expect(smooth.params.map((p) => `${p.name}:${p.type}`)).toEqual(['k:float', 'kernel:enum']);
    expect(list.find((o) => o.kind === 'extrude')!.signature).toEqual({ input: ['sdf2'], output: 'sdf3' });
    expect(new Set(list.map((o) => o.exactness))).toEqual(new Set(['exact', 'bound', 'approximate']));
  });

  it('lists the catalogue as text, by category', () => {
    const out = run('ops').out;
    expect(out).toMatch(/^Primitives:\n {2}sphere +exact +Sphere$/m);
    expect(out).toMatch(/^Modifiers:$/m);
  });
});

describe('isoform --help, exit codes and --param', () => {
  const parametric = {
    ...defaultSceneJson,
    parameters: { size: { value: 0.5, min: 0.1, max: 2 } },
    root: { ...defaultSceneJson.root, children: [{ ...defaultSceneJson.root.children[2], params: { majorRadius: { expr: 'size' }, minorRadius: 0.1 } }] },
  };

  it('prints the usage and the exit codes for --help, -h and help, and exits 0', () => {
    for (const flag of ['--help', '-h', 'help']) {
      const r = run(flag);
      expect(r.code, flag).toBe(0);
      expect(r.out).toMatch(/^usage:/);
      expect(r.out).toMatch(/exit codes:\n {2}0 {2}done/);
      expect(r.out).toContain('--param NAME=VALUE');
    }
    expect(run('--frobnicate').code).toBe(2);
  });

  it('--param sets a parameter for compile and export; an unknown name or a value out of range is exit 2 with a message', () => {
    const scene = file('param.json', parametric);
    const plain = run('compile', scene, '--target', 'glsl');
    const set = run('compile', scene, '--target', 'glsl', '--param', 'size=1.25');
    expect(plain.out).toMatch(/const float size = 0\.5;/);
    expect(set.code).toBe(0);
    expect(set.out).toMatch(/const float size = 1\.25;/);
    expect(run('export', scene, '--to', 'wgsl', '--param', 'size=0.75').out).toMatch(/const size: f32 = 0\.75;/);
    const unknown = run('compile', scene, '--param', 'width=2');
    expect(unknown.code).toBe(2);
    expect(unknown.err).toBe(`--param width=2: ${scene} has no parameter width (it has: size)`);
    const far = run('export', scene, '--to', 'glsl', '--param', 'size=9');
    expect(far.code).toBe(2);
    expect(far.err).toBe("--param size=9: size: 9 is above the parameter's maximum 2");
    expect(run('compile', scene, '--param', 'size').code).toBe(2);
  });

  it('render exits 1 on an invalid scene, as every command does; a NaN in a file is one line, quoted once', async () => {
    const nan = file('nan.json', '{\n  "format": "isoform-scene",\n  "version": 6,\n  "root": { "radius": NaN }\n}\n');
    const v = run('validate', nan);
    expect(v.code).toBe(1);
    expect(v.err).toBe(`${nan}: $: is not valid JSON: line 4, column 23: NaN, which JSON has no spelling for: write a number`);
    const r = runCli(['render', nan, '--out', join(dir, 'x.png')], { out: () => {}, err: () => {} });
    expect(await r).toBe(1);
  });
});
