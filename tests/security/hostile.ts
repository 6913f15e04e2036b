/**
 * Hostile documents: names, ids and numbers an attacker or an accident could
 * put in a scene, and a seeded mutator that plants them in real documents
 * (the examples). The fuzz test and the regression tests share them.
 */
import { rng } from '../../scripts/random.ts';
import { compileScene, exportShader, exportTargets } from '../../src/codegen/index.ts';
import type { SceneDocument } from '../../src/scene/index.ts';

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
    } else if (what < 0.95) {
      n.modifiers = [{ kind: pick(['round', 'twist', 'bend', 'onion', 'nope']), params: { amount: pick(hostileNumbers) } }];
    } else {
      doc.version = pick([1, 2, 3, 4, 5, 6, '5', null]);
    }
  }
  return doc;
}

/** Markers of the payloads in hostileNames: none may reach code. */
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
    ...exportTargets.map((t) => ({ label: t, text: exportShader(doc, t).text })),
  ];
}

