/**
 * A parser for a small, target-neutral subset of WGSL, so op helpers can be
 * written as readable shader text and still become AST (and so print to every
 * target). It accepts functions only:
 *
 *   fn name(a: f32, p: vec3f) -> f32 { let q: vec2f = ...; if (...) {...} else {...} return ...; }
 *
 * Rules of the subset: `let` and `var` always name their type (GLSL and HLSL
 * need it); a bare number is an f32 literal (`2` is `2.0`) except as an array
 * index, and `1i` / `1u` are integers; `a += b` is sugar for `a = a + b`;
 * calls to built-ins become intrinsics, calls to a type become constructors,
 * anything else is a call to another helper. `select(f, t, c)` is written in
 * WGSL's argument order.
 *
 * `parseUserFunctions` reads the same subset as written by a person (a code
 * node's source): `let` and `var` may leave out their type, a counted `for`
 * loop is allowed, block comments too, and every statement and expression is
 * given its line and column (`SourcePositions`), so that the checker
 * (`check.ts`) can say where a problem is. Constructs outside the subset are
 * refused by name (bindings, pointers, textures, atomics, derivatives,
 * unbounded loops), never skipped.
 */
import {
  binary, bool, call, construct, float, fnDecl, for_, ident, if_, index, int, intrinsic, let_, member, param, ret,
  structType, unary, var_, assign, exprStmt, vecType,
} from './factory.ts';
import { intrinsicNames, type BinaryOp, type Decl, type Expr, type Intrinsic, type Param, type Stmt, type Type } from './nodes.ts';
import { binaryPrecedence } from './precedence.ts';

export class WgslParseError extends Error {
  constructor(message: string, readonly line: number, readonly column: number) {
    super(`${line}:${column}: ${message}`);
    this.name = 'WgslParseError';
  }
}

interface Token {
  readonly text: string;
  readonly kind: 'ident' | 'number' | 'punct' | 'eof';
  readonly line: number;
  readonly column: number;
}

const puncts = ['->', '<=', '>=', '==', '!=', '&&', '||', '+=', '-=', '*=', '/=', '++', '--', '(', ')', '{', '}', '[', ']',
  ',', ':', ';', '.', '=', '<', '>', '+', '-', '*', '/', '%', '!'];

/** Why a character outside the subset is refused, where it says more than "unexpected". */
const characterReasons: Readonly<Record<string, string>> = {
  '@': 'attributes (@group, @binding, @builtin) are not allowed: a code node reads only its point and its parameters',
  '&': 'pointers and references (&) are not allowed in a code node',
  '|': 'bitwise operators are not allowed; use || for "or"',
  '^': 'bitwise operators are not allowed; use pow(a, b) for a power',
  '~': 'bitwise operators are not allowed',
  '?': 'there is no ?: in WGSL; use select(ifFalse, ifTrue, condition)',
  '#': 'there is no preprocessor in WGSL',
  '"': 'there are no strings in WGSL',
  "'": 'there are no strings in WGSL',
};

function tokenize(src: string): Token[] {
  const out: Token[] = [];
  let i = 0, line = 1, col = 1;
  const advance = (n: number) => {
    for (let k = 0; k < n; k++) {
      if (src[i] === '\n') { line++; col = 1; } else col++;
      i++;
    }
  };
  while (i < src.length) {
    const c = src[i]!;
    if (/\s/.test(c)) { advance(1); continue; }
    if (src.startsWith('//', i)) { while (i < src.length && src[i] !== '\n') advance(1); continue; }
    if (src.startsWith('/*', i)) {
      const at = { line, col };
      let depth = 0;
      do {
        if (src.startsWith('/*', i)) { depth++; advance(2); } else if (src.startsWith('*/', i)) { depth--; advance(2); } else advance(1);
      } while (depth > 0 && i < src.length);
      if (depth > 0) throw new WgslParseError('unclosed /* comment', at.line, at.col);
      continue;
    }
    const rest = src.slice(i);
    const num = /^(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?[iuf]?/.exec(rest);
    if (num) { out.push({ text: num[0], kind: 'number', line, column: col }); advance(num[0].length); continue; }
    const id = /^[A-Za-z_][A-Za-z0-9_]*/.exec(rest);
    if (id) { out.push({ text: id[0], kind: 'ident', line, column: col }); advance(id[0].length); continue; }
    const p = puncts.find((x) => src.startsWith(x, i));
    if (!p) throw new WgslParseError(characterReasons[c] ?? `unexpected character ${JSON.stringify(c)}`, line, col);
    out.push({ text: p, kind: 'punct', line, column: col });
    advance(p.length);
  }
  out.push({ text: '', kind: 'eof', line, column: col });
  return out;
}

const scalarTypes: Readonly<Record<string, Type>> = {
  f32: { kind: 'scalar', name: 'f32' }, i32: { kind: 'scalar', name: 'i32' },
  u32: { kind: 'scalar', name: 'u32' }, bool: { kind: 'scalar', name: 'bool' },
};

/** Reads a type name of the subset, or null when `name` is not one. */
function typeNamed(name: string): Type | null {
  if (scalarTypes[name]) return scalarTypes[name]!;
  const v = /^vec([234])([fiu])$/.exec(name);
  if (v) return vecType(Number(v[1]) as 2 | 3 | 4, ({ f: 'f32', i: 'i32', u: 'u32' } as const)[v[2] as 'f' | 'i' | 'u']);
  const m = /^mat([234])x([234])f$/.exec(name);
  if (m) return Object.freeze({ kind: 'mat', cols: Number(m[1]) as 2 | 3 | 4, rows: Number(m[2]) as 2 | 3 | 4 });
  return null;
}

const intrinsicSet: ReadonlySet<string> = new Set(intrinsicNames);
const compound: Readonly<Record<string, BinaryOp>> = { '+=': '+', '-=': '-', '*=': '*', '/=': '/' };

/** Where each statement and expression of a person's source starts (1-based). */
export type SourcePositions = WeakMap<object, { readonly line: number; readonly column: number }>;

/** What user mode records beside the nodes. */
interface UserMode {
  readonly positions: SourcePositions;
  /** Float literals written without a point or exponent (`2`): an integer where the checker needs one. */
  readonly wholeLiterals: WeakSet<object>;
}

/** Words of WGSL outside the subset, each with the reason it is refused. */
const refuse = (list: string, reason: (word: string) => string): [string, string][] => list.trim().split(/\s+/).map((w) => [w, reason(w)]);
const refusedWords: Readonly<Record<string, string>> = Object.fromEntries([
  ...refuse('ptr ref', () => 'pointers are not allowed in a code node'),
  ...refuse(`atomic atomicLoad atomicStore atomicAdd atomicSub atomicMax atomicMin atomicAnd atomicOr atomicXor atomicExchange
    atomicCompareExchangeWeak`, () => 'atomics are not allowed in a code node'),
  ...refuse('dpdx dpdy fwidth dpdxCoarse dpdyCoarse dpdxFine dpdyFine fwidthCoarse fwidthFine',
    () => 'derivatives are not allowed in a code node: its field is evaluated at single points'),
  ...refuse(`sampler sampler_comparison textureSample textureSampleLevel textureSampleGrad textureLoad textureStore textureDimensions
    texture_1d texture_2d texture_2d_array texture_3d texture_cube texture_cube_array texture_storage_2d texture_storage_3d
    texture_depth_2d texture_external`, () => 'textures and samplers are not allowed in a code node'),
  ...refuse('loop while', (w) => `${w} is not allowed: loops need a constant bound; write for (var i = 0; i < N; i++) with N at most 256`),
  ...refuse(`switch break continue continuing discard struct alias override const_assert enable requires diagnostic
    workgroupBarrier storageBarrier textureBarrier arrayLength array bitcast`, (w) => `${w} is not supported in a code node (docs/parameters.md lists what is)`),
  ...refuse('uniform storage workgroup private', () => 'bindings and module variables are not allowed: a code node reads only its point and its parameters'),
]);

/** The greatest number of times a code node's loop may run. */
export const MAX_LOOP_COUNT = 256;

class Parser {
  private pos = 0;
  constructor(private readonly toks: Token[], private readonly structs: ReadonlySet<string>, private readonly user: UserMode | null = null) {}

  /** Records where a node starts (user mode) and returns it. */
  private at<T extends object>(node: T, t: Token): T {
    this.user?.positions.set(node, { line: t.line, column: t.column });
    return node;
  }

  private peek(offset = 0): Token { return this.toks[Math.min(this.pos + offset, this.toks.length - 1)]!; }
  private next(): Token { return this.toks[this.pos++]!; }
  private fail(message: string, t = this.peek()): never { throw new WgslParseError(message, t.line, t.column); }
  private is(text: string): boolean { return this.peek().text === text && this.peek().kind !== 'number'; }
  private eat(text: string): boolean {
    if (!this.is(text)) return false;
    this.pos++;
    return true;
  }
  private expect(text: string): Token {
    if (!this.is(text)) this.fail(`expected "${text}" but found "${this.peek().text || 'end of input'}"`);
    return this.next();
  }
  private name(): string {
    const t = this.next();
    if (t.kind !== 'ident') this.fail(`expected a name but found "${t.text || 'end of input'}"`, t);
    this.refuseWord(t);
    return t.text;
  }

  /** In user mode, a word outside the subset is refused with its reason. */
  private refuseWord(t: Token): void {
    if (!this.user || t.kind !== 'ident') return;
    const reason = Object.prototype.hasOwnProperty.call(refusedWords, t.text) ? refusedWords[t.text] : undefined;
    if (reason) this.fail(reason, t);
    if (/^(vec[234]|mat[234]x[234])$/.test(t.text) && this.peek().text === '<') this.fail(`write ${t.text}f (or i, u): the <...> spelling of a type is not part of the subset`);
  }
  private type(): Type {
    const t = this.peek();
    const n = this.name();
    const ty = typeNamed(n) ?? (this.structs.has(n) ? structType(n) : null);
    if (!ty) this.fail(`unknown type "${n}"`, t);
    return ty;
  }

  functions(): Decl[] {
    const out: Decl[] = [];
    while (this.peek().kind !== 'eof') out.push(this.fn());
    return out;
  }

  private fn(): Decl {
    const start = this.peek();
    if (this.user && start.text !== 'fn') {
      this.refuseWord(start);
      if (start.text === 'var' || start.text === 'let' || start.text === 'const') this.fail('only functions may be declared at the top of a code node; use its parameters for values');
      this.fail(`expected "fn" but found "${start.text || 'end of input'}"`);
    }
    this.expect('fn');
    const name = this.name();
    this.expect('(');
    const params: Param[] = [];
    while (!this.is(')')) {
      const pn = this.name();
      this.expect(':');
      params.push(param(pn, this.type()));
      if (!this.eat(',')) break;
    }
    this.expect(')');
    const returnType = this.eat('->') ? this.type() : null;
    return this.at(fnDecl(name, params, returnType, this.block()), start);
  }

  private block(): Stmt[] {
    this.expect('{');
    const out: Stmt[] = [];
    while (!this.eat('}')) {
      if (this.peek().kind === 'eof') this.fail('unclosed "{"');
      out.push(this.stmt());
    }
    return out;
  }

  private stmt(): Stmt {
    const start = this.peek();
    return this.at(this.statement(), start);
  }

  /** A declaration's type, or in user mode the placeholder the checker replaces with the initialiser's. */
  private declaredType(n: string, mutable: boolean): Type {
    if (this.eat(':')) return this.type();
    if (!this.user) this.fail(`"${n}" needs a type: write ${mutable ? 'var' : 'let'} ${n}: <type> = ...`);
    return INFERRED;
  }

  private statement(): Stmt {
    this.refuseWord(this.peek());
    if (this.is('let') || this.is('var') || (this.user && this.is('const'))) {
      const mutable = this.next().text === 'var';
      const n = this.name();
      const ty = this.declaredType(n, mutable);
      this.expect('=');
      const init = this.expr();
      this.expect(';');
      return mutable ? var_(n, ty, init) : let_(n, ty, init);
    }
    if (this.user && this.is('for')) return this.forLoop();
    if (this.eat('return')) {
      const value = this.is(';') ? null : this.expr();
      this.expect(';');
      return ret(value);
    }
    if (this.eat('if')) {
      const cond = this.expr();
      const then = this.block();
      let otherwise: Stmt[] = [];
      if (this.eat('else')) otherwise = this.is('if') ? [this.stmt()] : this.block();
      return if_(cond, then, otherwise);
    }
    const target = this.expr();
    if (this.eat('=')) {
      const value = this.expr();
      this.expect(';');
      return assign(target, value);
    }
    const op = compound[this.peek().text];
    if (op && this.peek().kind === 'punct') {
      this.next();
      const value = this.expr();
      this.expect(';');
      return assign(target, binary(op, target, value));
    }
    this.expect(';');
    return exprStmt(target);
  }

  /** `for (var i = 0; i < 8; i++) { ... }`: a counter from one whole number to another, by one, at most MAX_LOOP_COUNT times. */
  private forLoop(): Stmt {
    const start = this.next();
    this.expect('(');
    if (!this.eat('var')) this.fail('a for loop starts with its counter: for (var i = 0; i < N; i++)');
    const counter = this.name();
    const declared = this.eat(':') ? this.type() : scalarTypes.i32!;
    if (declared.kind !== 'scalar' || (declared.name !== 'i32' && declared.name !== 'u32')) this.fail('a loop counter is an i32 or a u32');
    this.expect('=');
    const from = this.wholeNumber('start');
    this.expect(';');
    if (this.name() !== counter) this.fail(`the condition must test the counter ${counter}: ${counter} < N`);
    const inclusive = this.is('<=');
    if (!this.eat('<') && !this.eat('<=')) this.fail(`the condition must be ${counter} < N or ${counter} <= N, with N a whole number`);
    const bound = this.wholeNumber('bound') + (inclusive ? 1 : 0);
    this.expect(';');
    if (this.name() !== counter) this.fail(`the loop must step its counter: ${counter}++`);
    if (!this.eat('++')) {
      const step = this.eat('+=') ? this.wholeNumber('step') : -1;
      if (step !== 1) this.fail(`the loop must step its counter by one: ${counter}++`);
    }
    this.expect(')');
    if (bound - from > MAX_LOOP_COUNT) this.fail(`this loop runs ${bound - from} times; a code node's loops run at most ${MAX_LOOP_COUNT}`, start);
    if (bound < from) this.fail('this loop never runs: its bound is below its start', start);
    const unsigned = declared.kind === 'scalar' && declared.name === 'u32';
    if (unsigned && from < 0) this.fail('a u32 counter cannot start below zero', start);
    return for_(counter, declared, int(from, unsigned), int(bound, unsigned), this.block());
  }

  /** A whole-number literal (a loop's start, bound or step), optionally negative. */
  private wholeNumber(what: string): number {
    const negative = this.eat('-');
    const t = this.next();
    if (t.kind !== 'number' || !/^\d+[iu]?$/.test(t.text)) this.fail(`the loop's ${what} must be a whole number written out (a constant bound)`, t);
    const v = Number(t.text.replace(/[iu]$/, ''));
    return negative ? -v : v;
  }

  private expr(minPrec = 1): Expr {
    let left = this.unaryExpr();
    for (;;) {
      const t = this.peek();
      const prec = t.kind === 'punct' ? binaryPrecedence[t.text as BinaryOp] : undefined;
      if (prec === undefined || prec < minPrec) return left;
      this.next();
      left = this.at(binary(t.text as BinaryOp, left, this.expr(prec + 1)), t);
    }
  }

  private unaryExpr(): Expr {
    const t = this.peek();
    if (this.eat('-')) return this.at(unary('-', this.unaryExpr()), t);
    if (this.eat('!')) return this.at(unary('!', this.unaryExpr()), t);
    if (this.user && (t.text === '*' || t.text === '&')) this.fail('pointers are not allowed in a code node');
    return this.postfix(this.primary());
  }

  private postfix(e: Expr): Expr {
    for (;;) {
      const t = this.peek();
      if (this.eat('.')) e = this.at(member(e, this.name()), t);
      else if (this.eat('[')) {
        const n = this.peek();
        const at = n.kind === 'number' && /^\d+$/.test(n.text) ? (this.next(), int(Number(n.text))) : this.expr();
        this.expect(']');
        e = this.at(index(e, at), t);
      } else return e;
    }
  }

  private args(): Expr[] {
    this.expect('(');
    const out: Expr[] = [];
    while (!this.is(')')) {
      out.push(this.expr());
      if (!this.eat(',')) break;
    }
    this.expect(')');
    return out;
  }

  private primary(): Expr {
    const t = this.peek();
    return this.at(this.primaryAt(), t);
  }

  private primaryAt(): Expr {
    const t = this.next();
    this.refuseWord(t);
    if (t.kind === 'number') {
      if (t.text.endsWith('u') || t.text.endsWith('i')) return int(Number(t.text.slice(0, -1)), t.text.endsWith('u'));
      const f = float(Number(t.text.replace(/f$/, '')));
      if (this.user && /^\d+$/.test(t.text)) {
        // A fresh node, so that marking this literal marks no other.
        const whole = Object.freeze({ ...f });
        this.user.wholeLiterals.add(whole);
        return whole;
      }
      return f;
    }
    if (t.text === '(') {
      const e = this.expr();
      this.expect(')');
      return e;
    }
    if (t.kind !== 'ident') this.fail(`unexpected "${t.text || 'end of input'}"`, t);
    if (t.text === 'true' || t.text === 'false') return bool(t.text === 'true');
    if (!this.is('(')) return ident(t.text);
    const ty = typeNamed(t.text) ?? (this.structs.has(t.text) ? structType(t.text) : null);
    const args = this.args();
    if (ty) return construct(ty, ...args);
    if (intrinsicSet.has(t.text)) {
      // select is written in WGSL order (ifFalse, ifTrue, cond); the AST's order is (cond, ifTrue, ifFalse).
      return t.text === 'select' ? intrinsic('select', args[2]!, args[1]!, args[0]!) : intrinsic(t.text as Intrinsic, ...args);
    }
    return call(t.text, ...args);
  }
}

/**
 * Parses functions written in the WGSL subset. `structs` names the struct
 * types the source may use (for example `Sample`).
 */
export function parseFunctions(source: string, structs: readonly string[] = []): Decl[] {
  return new Parser(tokenize(source), new Set(structs)).functions();
}

/** The type a user-mode `let x = ...` carries until the checker gives it the initialiser's. */
export const INFERRED: Type = Object.freeze({ kind: 'struct', name: '<inferred>' });

export interface UserParse {
  readonly decls: readonly Decl[];
  readonly positions: SourcePositions;
  readonly wholeLiterals: WeakSet<object>;
}

/**
 * Parses a person's source in user mode (see the top of this file). Throws
 * WgslParseError, with line and column, for anything outside the subset.
 */
export function parseUserFunctions(source: string): UserParse {
  const mode: UserMode = { positions: new WeakMap(), wholeLiterals: new WeakSet() };
  const decls = new Parser(tokenize(source), new Set(), mode).functions();
  return { decls, positions: mode.positions, wholeLiterals: mode.wholeLiterals };
}
