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
 */
import {
  binary, bool, call, construct, float, fnDecl, ident, if_, index, int, intrinsic, let_, member, param, ret,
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

const puncts = ['->', '<=', '>=', '==', '!=', '&&', '||', '+=', '-=', '*=', '/=', '(', ')', '{', '}', '[', ']',
  ',', ':', ';', '.', '=', '<', '>', '+', '-', '*', '/', '%', '!'];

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
    const rest = src.slice(i);
    const num = /^(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?[iuf]?/.exec(rest);
    if (num) { out.push({ text: num[0], kind: 'number', line, column: col }); advance(num[0].length); continue; }
    const id = /^[A-Za-z_][A-Za-z0-9_]*/.exec(rest);
    if (id) { out.push({ text: id[0], kind: 'ident', line, column: col }); advance(id[0].length); continue; }
    const p = puncts.find((x) => src.startsWith(x, i));
    if (!p) throw new WgslParseError(`unexpected character "${c}"`, line, col);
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

class Parser {
  private pos = 0;
  constructor(private readonly toks: Token[], private readonly structs: ReadonlySet<string>) {}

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
    return t.text;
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
    return fnDecl(name, params, returnType, this.block());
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
    if (this.is('let') || this.is('var')) {
      const mutable = this.next().text === 'var';
      const n = this.name();
      if (!this.is(':')) this.fail(`"${n}" needs a type: write ${mutable ? 'var' : 'let'} ${n}: <type> = ...`);
      this.expect(':');
      const ty = this.type();
      this.expect('=');
      const init = this.expr();
      this.expect(';');
      return mutable ? var_(n, ty, init) : let_(n, ty, init);
    }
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

  private expr(minPrec = 1): Expr {
    let left = this.unaryExpr();
    for (;;) {
      const t = this.peek();
      const prec = t.kind === 'punct' ? binaryPrecedence[t.text as BinaryOp] : undefined;
      if (prec === undefined || prec < minPrec) return left;
      this.next();
      left = binary(t.text as BinaryOp, left, this.expr(prec + 1));
    }
  }

  private unaryExpr(): Expr {
    if (this.eat('-')) return unary('-', this.unaryExpr());
    if (this.eat('!')) return unary('!', this.unaryExpr());
    return this.postfix(this.primary());
  }

  private postfix(e: Expr): Expr {
    for (;;) {
      if (this.eat('.')) e = member(e, this.name());
      else if (this.eat('[')) {
        const t = this.peek();
        const at = t.kind === 'number' && /^\d+$/.test(t.text) ? (this.next(), int(Number(t.text))) : this.expr();
        this.expect(']');
        e = index(e, at);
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
    const t = this.next();
    if (t.kind === 'number') {
      if (t.text.endsWith('u') || t.text.endsWith('i')) return int(Number(t.text.slice(0, -1)), t.text.endsWith('u'));
      return float(Number(t.text.replace(/f$/, '')));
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
