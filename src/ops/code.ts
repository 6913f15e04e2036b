/**
 * The `code` primitive: a shape the catalogue lacks, written by a person in
 * the WGSL subset (docs/parameters.md). Its source is parsed into the AST by
 * the project's parser (`parseUserFunctions`), checked (`checkUserFunctions`)
 * and only then printed, to every target, like any op's helpers: text from a
 * document never reaches an output except through the AST.
 *
 * The source defines `fn sdf(p: vec3f) -> f32` (or `p: vec2f` for a 2D shape
 * under Extrude or Revolve) and may define helpers. The node's `params` are
 * its inputs: each number is an f32, each [x, y, z] a vec3f, named in the
 * source as they are in the document. Every function of the source gets the
 * inputs as trailing arguments and a name made from the source's hash
 * (`usr<hash>_sdf`), so two code nodes never clash, and two with one source
 * share their functions.
 */
import {
  call, checkUserFunctions, fnDecl, ident, param, parseUserFunctions, requirement, rewriteCalls, shortHash, types as t, WgslParseError,
  type Decl, type Global, type Requirement, type Type,
} from '../ast/index.ts';
import type { FieldType, FloatParam, NodeCode, ParamDecl, ParamValues, PrimitiveOp, Vec3Param } from './types.ts';

/** Longest source a code node holds, in characters. */
export const MAX_SOURCE_LENGTH = 20_000;
/** Most inputs a code node has. */
export const MAX_CODE_INPUTS = 32;

/** The source a new code node starts with. */
export const DEFAULT_CODE_SOURCE = `// A sphere: edit the source, or give the node more inputs.
fn sdf(p: vec3f) -> f32 {
  return length(p) - radius;
}
`;
export const DEFAULT_CODE_PARAMS: ParamValues = Object.freeze({ radius: 0.5 });

export interface CodeInput {
  readonly name: string;
  readonly type: 'f32' | 'vec3f';
}

/** A checked source: its functions as requirements, ready for any lowering. */
export interface CodeProgram {
  /** Equal keys, the same functions (the source and its inputs' names and types). */
  readonly key: string;
  readonly dim: 2 | 3;
  readonly inputs: readonly CodeInput[];
  /** The entry function's name in a module (`usr<hash>_sdf`). */
  readonly entry: string;
  /** The entry's requirement (the helpers it calls are its dependencies). */
  readonly requirement: Requirement;
}

export type CodeResult =
  | { readonly ok: true; readonly program: CodeProgram }
  | { readonly ok: false; readonly line: number; readonly column: number; readonly message: string };

/** The inputs a node's params give: numbers are f32, three-number arrays vec3f. */
export function codeInputsOf(params: ParamValues): CodeInput[] {
  return Object.entries(params).map(([name, v]) => ({ name, type: Array.isArray(v) ? 'vec3f' : 'f32' }));
}

/** Declarations for a code node's inputs, so the inspector, packing and exports treat them like any parameter. */
export function codeParamDecls(params: ParamValues): ParamDecl[] {
  return Object.entries(params).map(([name, v]): ParamDecl => {
    const help = `An input of this code node, named ${name} in its source.`;
    if (Array.isArray(v)) return { name, label: name, help, type: 'vec3', structural: false, default: [0, 0, 0], unit: 'none' } satisfies Vec3Param;
    const x = Math.abs(v as number);
    const span = x <= 1 ? 1 : 10 ** Math.ceil(Math.log10(x));
    return { name, label: name, help, type: 'float', structural: false, default: 0, range: [-span, span], step: span / 100, unit: 'none' } satisfies FloatParam;
  });
}

const RENAMED = /^usr[0-9a-f]{8}_/;
const cache = new Map<string, CodeResult>();
const CACHE_LIMIT = 256;

/**
 * Parses and checks a code node's source with the given inputs. Never
 * throws: a problem comes back with its line and column. Results are
 * cached by source and inputs.
 */
export function compileCode(source: string, inputs: readonly CodeInput[]): CodeResult {
  const signature = inputs.map((i) => `${i.name}:${i.type}`).join(',');
  const key = `${shortHash(source)}${shortHash(signature)}`;
  const cacheKey = `${signature}\n${source}`;
  const hit = cache.get(cacheKey);
  if (hit) return hit;
  const result = compile(source, inputs, key);
  if (cache.size >= CACHE_LIMIT) cache.delete(cache.keys().next().value!);
  cache.set(cacheKey, result);
  return result;
}

function compile(source: string, inputs: readonly CodeInput[], key: string): CodeResult {
  const fail = (message: string, line = 1, column = 1): CodeResult => ({ ok: false, line, column, message });
  if (source.length > MAX_SOURCE_LENGTH) return fail(`the source is ${source.length} characters long; a code node holds at most ${MAX_SOURCE_LENGTH}`);
  if (inputs.length > MAX_CODE_INPUTS) return fail(`a code node has at most ${MAX_CODE_INPUTS} inputs`);
  const globals: Global[] = inputs.map((i) => ({ name: i.name, type: i.type === 'f32' ? t.f32 : t.vec3f }));
  let functions: readonly (Decl & { kind: 'fn' })[];
  try {
    const parsed = parseUserFunctions(source);
    for (const d of parsed.decls) {
      if (d.kind === 'fn' && RENAMED.test(d.name)) {
        const at = parsed.positions.get(d) ?? { line: 1, column: 1 };
        return fail(`names starting with usr followed by eight hex digits and _ are kept for Isoform's own`, at.line, at.column);
      }
    }
    const entry = parsed.decls.find((d) => d.kind === 'fn' && d.name === 'sdf') as (Decl & { kind: 'fn' }) | undefined;
    if (!entry) return fail('a code node defines fn sdf(p: vec3f) -> f32 (or p: vec2f for a 2D shape)');
    const at = parsed.positions.get(entry) ?? { line: 1, column: 1 };
    const pt = entry.params[0]?.type;
    const isVec = (x: Type | undefined, n: number) => x?.kind === 'vec' && x.size === n && x.elem === 'f32';
    if (entry.params.length !== 1 || !(isVec(pt, 3) || isVec(pt, 2))) return fail('fn sdf takes one point: sdf(p: vec3f), or sdf(p: vec2f) for a 2D shape', at.line, at.column);
    if (!entry.returnType || entry.returnType.kind !== 'scalar' || entry.returnType.name !== 'f32') return fail('fn sdf returns the distance, an f32: -> f32', at.line, at.column);
    functions = checkUserFunctions(parsed, globals).functions;
  } catch (e) {
    if (e instanceof WgslParseError) return fail(e.message.replace(/^\d+:\d+: /, ''), e.line, e.column);
    throw e;
  }
  const prefix = `usr${key.slice(0, 8)}_`;
  const rename = (n: string) => `${prefix}${n}`;
  const extra = globals.map((g) => param(g.name, g.type));
  const rewritten = rewriteCalls(functions, rename, (callee, args) => call(rename(callee), ...args, ...globals.map((g) => ident(g.name))))
    .map((d) => (d.kind === 'fn' ? fnDecl(d.name, [...d.params, ...extra], d.returnType, [...d.body],
      d.name === rename('sdf') ? 'A code node\'s field: its sdf function, with its inputs as arguments.' : 'A helper of a code node.') : d));
  // One requirement per function, each depending on the functions it calls (already callee first).
  const reqs = new Map<string, Requirement>();
  for (const f of rewritten as (Decl & { kind: 'fn' })[]) {
    const deps = [...callees(f)].map((c) => reqs.get(c)!).filter(Boolean);
    reqs.set(f.name, requirement(f.name, deps, () => [f]));
  }
  const entryName = rename('sdf');
  const dim = (functions.find((f) => f.name === 'sdf')!.params[0]!.type as { size: number }).size as 2 | 3;
  return { ok: true, program: Object.freeze({ key, dim, inputs: [...inputs], entry: entryName, requirement: reqs.get(entryName)! }) };
}

/** The functions a function calls. */
function callees(f: Decl & { kind: 'fn' }): Set<string> {
  const out = new Set<string>();
  rewriteCalls([f], (n) => n, (callee, args) => { out.add(callee); return call(callee, ...args); });
  return out;
}

/** The field type a code node gives: 2D when its sdf takes a vec2f. */
export function codeOutput(node: NodeCode): FieldType {
  const r = compileCode(node.source ?? '', codeInputsOf(node.params));
  return r.ok && r.program.dim === 2 ? 'sdf2' : 'sdf3';
}

export const code: PrimitiveOp = {
  kind: 'code',
  category: 'primitive',
  label: 'Code',
  description: 'A shape written in a small, safe subset of WGSL: fn sdf(p: vec3f) -> f32, with the node\'s parameters as inputs.',
  signature: { children: 'none', output: 'sdf3' },
  params: [],
  exactness: 'approximate',
  exactnessNote: 'as its author declares (exact, bound or approximate); the Overstep view shows whether the declaration holds',
  citation: 'Written by the person; the WGSL subset is described in docs/parameters.md',
  outputOf: codeOutput,
  documentParams: true,
  emit: (ctx) => {
    const program = ctx.code;
    if (!program) throw new Error('a code node was lowered without its checked program');
    ctx.require(program.requirement);
    return call(program.entry, ctx.p, ...program.inputs.map((i) => ctx.param(i.name)));
  },
  bounds: () => null,
};
