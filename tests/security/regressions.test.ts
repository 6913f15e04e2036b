/**
 * Each defect found by trying hostile documents, as a test with its document.
 * Some documents are built past the validator (names it now refuses), to
 * show that code generation is safe on its own as well.
 */
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { runCli } from '../../src/cli/main.ts';
import { compileScene, exportShader, exportTargets } from '../../src/codegen/index.ts';
import { glslReserved, hlslReserved, wgslReserved } from '../../src/ast/index.ts';
import { mapNode, validateDocument, walk, type SceneDocument, type SceneNode } from '../../src/scene/index.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { closeGpu, tintErrors } from '../helpers/gpu.ts';
import { docJson, makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { outputProblems, outputsOf } from './hostile.ts';

afterAll(closeGpu);

/** A document with names set as given, past the validator. */
function named(spec: NodeSpec, names: Record<string, string>): SceneDocument {
  const doc = makeDoc(spec);
  let root: SceneNode = doc.root;
  for (const [id, name] of Object.entries(names)) root = mapNode(root, id, (n) => ({ ...n, name }));
  return { ...doc, root };
}

const glslModule = (doc: SceneDocument) => `#version 300 es\nprecision highp float;\nout vec4 o;\n${exportShader(doc, 'glsl').text}\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`;
const hlslModule = (doc: SceneDocument) => `${exportShader(doc, 'hlsl').text}\nfloat4 main() : SV_Target { return sceneDistance(float3(0.0, 0.0, 0.0)); }\n`;

/** Every output compiles where a compiler is at hand: the live module and WGSL export with Tint, GLSL and HLSL with glslang. */
async function compileProblems(doc: SceneDocument): Promise<string[]> {
  const problems = outputsOf(doc).flatMap((o) => outputProblems(o.label, o.text));
  for (const [label, text] of [['live', compileScene(doc).wgsl], ['wgsl', exportShader(doc, 'wgsl').text]] as const) {
    problems.push(...(await tintErrors(text)).map((e) => `${label}: ${e}`));
  }
  problems.push(...glslErrors(glslModule(doc)).map((e) => `glsl: ${e}`), ...hlslErrors(hlslModule(doc)).map((e) => `hlsl: ${e}`));
  problems.push(...glslErrors(exportShader(doc, 'shadertoy').text.replace(/^/, '#version 300 es\nprecision highp float;\nuniform vec3 iResolution; uniform vec4 iMouse; out vec4 o;\n') + '\nvoid main() { mainImage(o, gl_FragCoord.xy); }\n').map((e) => `shadertoy: ${e}`));
  return problems;
}

const sphere = (id: string, extra: Partial<NodeSpec> = {}): NodeSpec => ({ kind: 'sphere', id, ...extra });
const scene = (...children: NodeSpec[]): NodeSpec => ({ kind: 'union', id: 'root', children });

describe('names cannot inject code', () => {
  it('the banner: a root named to close its comment and declare a function', async () => {
    const doc = named(scene(sphere('s1')), { root: 'S\nfn pwned() -> f32 { return 1.0; }\n//' });
    for (const t of exportTargets) expect(exportShader(doc, t).text.split('\n')[1], t).toMatch(/^\/\/ fn pwned|^$/);
    expect(await compileProblems(doc)).toEqual([]);
  });

  it('every line terminator of every target, in any node name, stays inside its comment', async () => {
    for (const brk of ['\r', '\u000b', '\f', '\u0085', '\u2028', '\u2029', '\r\n']) {
      const doc = named(scene(sphere('s1'), sphere('s2', { position: [1, 0, 0] })), { root: `R${brk}fn pwned() {}`, s1: `A${brk}fn pwned() -> f32 { return 1.0; }`, s2: `B${brk}#define sceneDistance pwned` });
      expect(await compileProblems(doc), JSON.stringify(brk)).toEqual([]);
      const inlined = compileScene(doc, { values: 'inline' }).wgsl;
      expect(inlined.split('\n').filter((l) => l.includes('pwned(')).every((l) => l.trimStart().startsWith('//')), JSON.stringify(brk)).toBe(true);
    }
  });

  it('bidi overrides and controls show as code points, and a trailing backslash cannot splice lines', () => {
    const doc = named(scene(sphere('s1'), sphere('s2', { position: [1, 0, 0] })), { s1: 'abc\u202efed\u0000', s2: 'ends in \\' });
    for (const t of exportTargets) {
      const text = exportShader(doc, t).text;
      expect(text, t).toContain('abc<U+202E>fed<U+0000>');
      expect(text, t).not.toMatch(/[\u202e\u0000]/);
      expect(text.split('\n').some((l) => l.endsWith('\\')), t).toBe(false);
    }
  });
});

describe('identifiers are collision-free and never reserved', () => {
  const cases: [string, NodeSpec][] = [
    ['id a with a Round beside id a_m0', scene(sphere('a', { modifiers: [{ kind: 'round', params: { radius: 0.1 } }] }), sphere('a_m0', { position: [1, 0, 0] }))],
    ['id a with a Round beside id a_shape', scene(sphere('a', { modifiers: [{ kind: 'round' }] }), sphere('a_shape', { position: [1, 0, 0] }))],
    ['c named "a b" beside b_c named "a"', scene(sphere('c', { name: 'a b' }), sphere('b_c', { name: 'a', position: [1, 0, 0] }))],
    ['a_m0_radius twice', scene(sphere('a', { modifiers: [{ kind: 'round' }] }), sphere('a_m0', { position: [1, 0, 0] }))],
    ['a node named p with id parent', scene(sphere('parent', { name: 'p' }))],
    ['"GL cube"', scene({ kind: 'box', id: 'cube', name: 'GL cube' }, sphere('gl_x', { position: [1, 0, 0] }))],
    ['"static" with id "cast"', scene(sphere('cast', { name: 'static' }))],
    ['"row" with id "major"', scene(sphere('major', { name: 'row' }))],
    ['ids full of underscores', scene(sphere('x__y', { name: 'x' }), sphere('x_y', { name: 'x', position: [1, 0, 0] }))],
  ];
  for (const [label, spec] of cases) {
    it(label, async () => {
      expect(await compileProblems(makeDoc(spec))).toEqual([]);
    });
  }

  it('a name of 1,100 characters (an older file, or past the validator) gives short identifiers', async () => {
    const doc = named(scene(sphere('s1')), { s1: 'x'.repeat(1100) });
    const longest = Math.max(...exportShader(doc, 'glsl').text.replace(/\/\/[^\n]*/g, '').match(/[A-Za-z_][A-Za-z0-9_]*/g)!.map((w) => w.length));
    expect(longest).toBeLessThan(64);
    expect(await compileProblems(doc)).toEqual([]);
  });

  it('the printers refuse every reserved word in their tables, so generated names were checked against them', () => {
    // A name the namer made is never in any table: collect the export's identifiers for a document full of tempting names.
    const doc = makeDoc(scene(...['static', 'row', 'sample', 'texture', 'input', 'point', 'line', 'matrix', 'vector'].map((name, i) => sphere(['cast', 'major', 'x', 'y', 'z', 'w', 'u', 'v', 'q'][i]!, { name, position: [i, 0, 0] }))));
    const words = new Set(exportShader(doc, 'wgsl').text.replace(/\/\/[^\n]*/g, '').match(/[A-Za-z_][A-Za-z0-9_]*/g));
    const keywordsUsed = new Set(['fn', 'let', 'var', 'return', 'const', 'struct', 'for', 'if', 'else', 'true', 'false', 'f32', 'i32', 'u32', 'bool', 'vec2f', 'vec3f', 'vec4f', 'mat2x2f', 'mat3x3f', 'select']);
    const clashes = [...words].filter((w) => !keywordsUsed.has(w) && (wgslReserved.has(w) || glslReserved.has(w) || hlslReserved.has(w)));
    expect(clashes).toEqual([]);
  });
});

describe('names and numbers are limited', () => {
  it('NUL, CR and lone surrogates in names are refused with the path; an older file is repaired with a notice', () => {
    for (const [name, what] of [['a\u0000b', 'U+0000'], ['a\rb', 'U+000D'], ['a\ud800b', 'lone surrogate'], ['a\u202eb', 'U+202E']] as const) {
      const json = docJson(scene(sphere('s1')));
      const v5 = { ...json, version: 5, root: { ...(json.root as object), name } };
      const r = validateDocument(v5);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.errors[0]).toMatchObject({ path: 'root.name', message: expect.stringContaining(what) });
      const old = validateDocument({ ...v5, version: 4 });
      expect(old.ok && old.doc.root.name).toBe('a b');
      expect(old.ok && old.notices.join()).toMatch(/1 name held control characters/);
    }
  });

  it('a ten-million-character name is refused; in an older file it is cut to 200, so the export stays small', () => {
    const json = docJson(scene(sphere('s1', { name: 'n'.repeat(10_000_000) })));
    const r = validateDocument({ ...json, version: 5 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors[0]!.path).toBe('root.children[0].name');
    const old = validateDocument({ ...json, version: 4 });
    expect(old.ok && [...old.doc.root.children[0]!.name].length).toBe(200);
    if (old.ok) expect(exportShader(old.doc, 'wgsl').text.length).toBeLessThan(20_000);
  });

  it('numbers f32 cannot hold, or past ±1e6 where a field declares no range, are refused; an older file is clamped with a notice', () => {
    const json = docJson(scene(sphere('s1', { position: [1e39, 0, 0] }), { kind: 'plane', id: 'g', params: { height: 2e6 } }));
    const r = validateDocument({ ...json, version: 5 });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.errors.map((e) => e.path)).toEqual(['root.children[0].transform.position[0]', 'root.children[1].params.height']);
    const old = validateDocument({ ...json, version: 4 });
    expect(old.ok && old.doc.root.children[0]!.transform.position[0]).toBe(1e6);
    expect(old.ok && old.notices.join()).toMatch(/2 numbers were beyond ±1000000/);
  });

  it('an id longer than 64 characters is refused; in an older file it is replaced', () => {
    const json = docJson(scene(sphere('i'.repeat(65))));
    expect(validateDocument({ ...json, version: 5 }).ok).toBe(false);
    const old = validateDocument({ ...json, version: 4 });
    const ids: string[] = [];
    if (old.ok) walk(old.doc.root, (n) => { ids.push(n.id); });
    expect(ids).toEqual(['root', 'n1']);
  });
});

describe('the command line', () => {
  const dir = mkdtempSync(join(tmpdir(), 'isoform-hostile-'));
  const run = (...args: string[]) => {
    const out: string[] = [];
    const err: string[] = [];
    const code = runCli(args, { out: (t) => out.push(t), err: (t) => err.push(t) });
    return { code, out: out.join('\n'), err: err.join('\n') };
  };

  it('exports "row" with id "major" to HLSL, and prints no stack trace for any target', () => {
    const file = join(dir, 'row.json');
    writeFileSync(file, JSON.stringify(docJson(scene(sphere('major', { name: 'row' })))));
    for (const t of exportTargets) {
      const r = run('export', file, '--to', t);
      expect(r.code, `${t}: ${r.err}`).toBe(0);
      expect(r.err).not.toMatch(/\n\s+at /);
    }
  });

  it('says what a migration repaired, and prints hostile ids quoted', () => {
    const file = join(dir, 'old.json');
    const json = docJson(scene(sphere('s1', { name: 'bad\u0007name' })));
    writeFileSync(file, JSON.stringify({ ...json, version: 4 }));
    const r = run('validate', file);
    expect(r.code).toBe(0);
    expect(r.err).toMatch(/notice: 1 name held control characters/);
    writeFileSync(file, JSON.stringify({ ...json, version: 5, root: { ...(json.root as object), id: 'x\u001b[31m' } }));
    const bad = run('validate', file);
    expect(bad.code).toBe(1);
    expect(bad.err).not.toContain('\u001b');
    expect(bad.err).toContain('\\u001b');
  });
});
