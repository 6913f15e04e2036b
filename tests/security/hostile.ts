/**
 * Hostile documents: names, ids and numbers an attacker or an accident could
 * put in a scene, and a seeded mutator that plants them in real documents
 * (the examples). The fuzz test and the regression tests share them.
 */
import { rng } from '../../scripts/random.ts';
import { compileScene, exportShader, exportTargets, hasMeshes } from '../../src/codegen/index.ts';
import { visibleScene, type SceneDocument } from '../../src/scene/index.ts';

/** Names that end comments, inject code, reorder text, or break identifiers and limits. */
export const hostileNames: readonly string[] = [
  'S\nfn pwned() -> f32 { return 1.0; }\n//',
  'S\rfn pwned() -> f32 { return 1.0; }',
  'S\u000bfn pwned() -> f32 { return 1.0; }',
  'S\ffn pwned() -> f32 { return 1.0; }',
  'S\u0085fn pwned() -> f32 { return 1.0; }',
  'S\u2028fn pwned() -> f32 { return 1.0; }',
  'S\u2029fn pwned() -> f32 { return 1.0; }',
  'abc\u202efed',
  'nul\u0000byte',
  'lone \ud800 surrogate',
  'ends in a backslash \\',
  'trigraph ??/',
  '*/ fn pwned() {} /*',
  '#define sceneDistance pwned',
  '</script><script>globalThis.pwned = 1</script>',
  '<img src=x onerror="globalThis.pwned = 1">',
  'GL cube', 'static', 'row', 'gl_', '__x', 'a b', 'a', 'p', '', ' ', '3D', 'Würfel', '立方体', '🧊 ice',
  'x'.repeat(1100),
  'y'.repeat(201),
  'z'.repeat(200),
];

/** Ids that collide with generated names, are reserved somewhere, or break the id rules. */
export const hostileIds: readonly string[] = [
  'a', 'a_m0', 'a_shape', 'a_m0_radius', 'b_c', 'c', 'parent', 'p_parent', 'cast', 'major', 'row_major', 'static_cast',
  'gl_x', 'x__y', 'sceneSample', 'Sample', 'values', 'f'.repeat(64), 'g'.repeat(65), '1a', 'a-b', '', 'a\nb', '__proto__',
];

/** Numbers at and past the limits, and things that are not numbers. */
export const hostileNumbers: readonly unknown[] = [
  1e39, -1e39, 1e6, -1e6, 1e6 + 1, 3.5e38, 1e-45, 0, -0, 1e308, 'NaN', '1', null, true, [], {}, [1, 2, 3],
];

/** Expressions that try to become code, or to break the evaluation (version 6). */
export const hostileExpressions: readonly string[] = [
  '1; fn pwned() -> f32 { return 1.0; }', '1 */ pwned(', 'pwned(1)', '#define sceneDistance pwned', '1\nfn pwned', '1\u2028fn pwned',
  '</script><script>globalThis.pwned = 1</script>', 'sqrt(-1)', '1/0', '-2 ^ 0.5', '2 ^ 2000', '1e39', 'x'.repeat(600),
  `${'('.repeat(40)}1${')'.repeat(40)}`, '__proto__', 'constructor', 'toString', 'gl_Position', 'values[0]', 'width', 'width / 2 + sin(width)',
  'min()', 'clamp(1, 2)', 'atan2(1)', '((1)', '', ' ', '1e-45 * 1e-45', 'round(2.5) % 0', 'mix(0, 1, 2)',
];

/** Parameter names: reserved somewhere, clashing with generated names, or not names at all. */
export const hostileParameterNames: readonly string[] = [
  'pwned()', 'a b', 'x\ny', '1a', '__proto__', 'constructor', 'sceneDistance', 'Sample', 'values', 'fieldCost', 'texture', 'half', 'gl_x',
  'x__y', 'main', 'p', 'p_parent', 'acc', 'rec', 's', 'unscaled', 'sin', 'PI', 'e', 'a'.repeat(64), 'a'.repeat(65), '',
];

/** Code sources that try to leave the subset, or to carry text into the output. */
export const hostileSources: readonly string[] = [
  'fn sdf(p: vec3f) -> f32 { return 0.0; }\n#define sceneDistance pwned',
  'fn sdf(p: vec3f) -> f32 { return length(p) - 0.5; } // */ fn pwned() -> f32 { return 1.0; } /*',
  '/* </script><script>globalThis.pwned = 1</script> */ fn sdf(p: vec3f) -> f32 { return length(p) - 0.5; }',
  'fn sdf(p: vec3f) -> f32 { return length(p) - 0.5; } // \u2028 fn pwned() -> f32 { return 1.0; }',
  'fn sdf(p: vec3f) -> f32 { return length(p) - 0.5; }\u2028fn evil() -> f32 { return 1.0; }',
  'fn sdf(p: vec3f) -> f32 { let ß = 1.0; return length(p) - ß; }',
  '@group(0) @binding(0) var<storage> v: array<f32>; fn sdf(p: vec3f) -> f32 { return v[0]; }',
  'fn sdf(p: vec3f) -> f32 { return sceneDistance(p); }',
  'fn sceneDistance(p: vec3f) -> f32 { return 0.0; } fn sdf(p: vec3f) -> f32 { return sceneDistance(p); }',
  'fn Sample(p: vec3f) -> f32 { return 0.0; } fn sdf(p: vec3f) -> f32 { return Sample(p); }',
  'fn values(p: vec3f) -> f32 { return 0.0; } fn sdf(p: vec3f) -> f32 { return values(p); }',
  'fn evil(q: vec3f) -> f32 { return length(q); } fn sdf(p: vec3f) -> f32 { return evil(p) - 0.5; }',
  'fn sdf(p: vec3f) -> f32 { var d = 1.0; for (var i = 0; i < 256; i++) { d = min(d, length(p) - f32(i) * 0.001); } return d; }',
  'fn sdf(p: vec3f) -> f32 { return sdf(p); }',
  'fn sdf(p: vec3f) -> f32 { loop { } }',
  'fn sdf(p: vec3f) -> f32 { return 1.0 / 0.0; }',
  `fn sdf(p: vec3f) -> f32 { return ${'('.repeat(300)}1.0${')'.repeat(300)}; }`,
  'x'.repeat(20_001),
];

type Json = Record<string, unknown>;

const clone = <T>(v: T): T => JSON.parse(JSON.stringify(v)) as T;

function nodesOf(root: Json): Json[] {
  const out: Json[] = [];
  const walk = (n: unknown): void => {
    if (typeof n !== 'object' || n === null) return;
    out.push(n as Json);
    const kids = (n as Json).children;
    if (Array.isArray(kids)) kids.forEach(walk);
  };
  walk(root);
  return out;
}

/**
 * A mutated copy of a document (as JSON): one to three mutations, each a
 * hostile name, id or number in a random node or field, or a structural
 * break (a field removed, an unknown one, a kind swapped).
 */
export function mutate(base: Json, seed: number, kinds: readonly string[]): Json {
  const r = rng(seed);
  const pick = <T>(xs: readonly T[]): T => xs[Math.floor(r() * xs.length)]!;
  const doc = clone(base);
  const count = 1 + Math.floor(r() * 3);
  for (let i = 0; i < count; i++) {
    const nodes = nodesOf(doc.root as Json);
    const n = pick(nodes);
    const what = r();
    if (what < 0.3) n.name = pick(hostileNames);
    else if (what < 0.45) n.id = pick(hostileIds);
    else if (what < 0.55) {
      const t = n.transform as Json | undefined;
      if (t && Array.isArray(t.position)) (t.position as unknown[])[Math.floor(r() * 3)] = pick(hostileNumbers);
    } else if (what < 0.6) {
      const t = n.transform as Json | undefined;
      if (t) t[pick(['scale', 'rotation'])] = pick(hostileNumbers);
    } else if (what < 0.7) {
      const params = n.params as Json | undefined;
      const keys = params ? Object.keys(params) : [];
      if (params && keys.length > 0) params[pick(keys)] = pick(hostileNumbers);
    } else if (what < 0.75) {
      const m = n.material as Json | undefined;
      if (m) m.color = pick([[2, 0, 0], [0.5, 0.5], [0.1, 0.2, 0.3], 'red']);
    } else if (what < 0.8) {
      n.kind = pick([...kinds.slice(0, 12), 'noSuchKind', '']);
    } else if (what < 0.85) {
      delete n[pick(['id', 'kind', 'name', 'transform', 'material', 'params', 'modifiers', 'children'])];
    } else if (what < 0.9) {
      n[pick(['extra', '__proto__', 'constructor', 'x\u0000y'])] = pick(hostileNumbers);
    } else if (what < 0.92) {
      n.modifiers = [{ kind: pick(['round', 'twist', 'bend', 'onion', 'nope']), params: { amount: pick(hostileNumbers) } }];
    } else if (what < 0.945) {
      // A number as an expression (version 6), sometimes of a hostile parameter.
      const where = pick(['params', 'transform', 'material']);
      const group = n[where] as Json | undefined;
      const keys = group ? Object.keys(group) : [];
      if (group && keys.length > 0) {
        const key = pick(keys);
        const expr = { expr: pick(hostileExpressions) };
        if (Array.isArray(group[key])) (group[key] as unknown[])[Math.floor(r() * 3)] = expr; else group[key] = expr;
      }
      if (r() < 0.5) doc.parameters = { ...(doc.parameters as Json | undefined), [pick(hostileParameterNames)]: { value: pick([1, 0.5, -1, 1e39, { expr: pick(hostileExpressions) }]) } };
    } else if (what < 0.965) {
      // A component with a hostile name, and an instance of it here.
      doc.components = [{ id: pick(['c1', 'c2', ...hostileIds]), name: pick(hostileNames), parameters: { [pick(hostileParameterNames)]: { value: 1 } }, root: clone(n) }];
      const parent = pick(nodes.filter((x) => Array.isArray(x.children)));
      (parent.children as unknown[]).push({ ...clone(n), id: pick(['zz1', ...hostileIds]), kind: 'instance', component: 'c1', params: {}, children: [], name: pick(hostileNames) });
    } else if (what < 0.985) {
      // A code node with a hostile source or inputs.
      n.kind = 'code';
      n.children = [];
      n.source = pick(hostileSources);
      n.params = r() < 0.5 ? {} : { [pick(hostileParameterNames)]: pick([0.5, [1, 2, 3], { expr: pick(hostileExpressions) }]) };
    } else {
      doc.version = pick([1, 2, 3, 4, 5, 6, 7, '5', null]);
    }
  }
  return doc;
}

/** Markers of the payloads in hostileNames, hostileExpressions, hostileParameterNames and hostileSources: none may reach code. */
const INJECTED = ['pwned(', 'pwned ', '#define sceneDistance', '<script', '<img', 'onerror=', '*/', '??/'];

/** The code of an output: comments removed (every target here has only `//` comments). */
const code = (text: string): string => text.replace(/\/\/[^\n]*/g, '');

export function outputProblems(label: string, text: string): string[] {
  const c = code(text);
  const problems: string[] = [];
  const odd = /[^\x20-\x7e\n]/.exec(c);
  if (odd) problems.push(`${label}: code holds U+${odd[0].codePointAt(0)!.toString(16).padStart(4, '0')}`);
  for (const m of INJECTED) if (c.includes(m)) problems.push(`${label}: code holds "${m}"`);
  return problems;
}

/** Every output of a document: the live module, the inlined one, and the five exports. */
export function outputsOf(doc: SceneDocument): { label: string; text: string }[] {
  return [
    { label: 'live', text: compileScene(doc).wgsl },
    { label: 'inline', text: compileScene(doc, { values: 'inline' }).wgsl },
    // A scene with imported meshes is refused by Shadertoy (ExportRefused, a message), never half-exported.
    ...exportTargets.filter((t) => t !== 'shadertoy' || !hasMeshes(visibleScene(doc))).map((t) => ({ label: t, text: exportShader(doc, t).text })),
  ];
}

