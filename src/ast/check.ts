/**
 * The type checker of the WGSL subset as a person writes it (a code node's
 * source, parsed by `parseUserFunctions`). It gives every expression a type
 * and returns the functions rewritten into what every printer prints the
 * same way:
 *  - `let x = ...` gets the initialiser's type;
 *  - a whole-number literal (`2`) is an i32 or u32 where one is needed, an
 *    f32 elsewhere;
 *  - a scalar beside a vector in min, max, clamp, mix, step, smoothstep, pow
 *    and atan2 is spread to the vector (GLSL's habit; WGSL needs it written);
 *  - `a % b` on floats becomes `a - b * trunc(a / b)` (WGSL's meaning: GLSL
 *    has no float `%`, HLSL's fmod differs for negative numbers);
 *  - matrix times vector becomes the `mulMatVec` intrinsic (HLSL's mul);
 *  - `distance(a, b)` becomes `length(a - b)`.
 * It refuses, with line and column: unknown names and functions, type
 * mismatches, assignments to what is not a `var`, a name declared twice or
 * hiding another, names any target reserves, recursion, functions that can
 * end without returning, statements that do nothing, and vector
 * comparisons. Functions come back callee first (GLSL needs that order).
 */
import { binary, call, construct, float, fnDecl, for_, ident, if_, index, int, intrinsic, let_, member, assign, ret, types as T, unary, var_ } from './factory.ts';
import type { Decl, Expr, Intrinsic, ScalarName, Stmt, Type } from './nodes.ts';
import { INFERRED, WgslParseError, type UserParse } from './parse.ts';
import { elemOf, isInt, isNumeric, rules, same, scalarOf, scalarPart, show, sizeOf, typeIntrinsic, withSize } from './checkIntrinsics.ts';
import { declaredNameProblem } from './reserved.ts';

type Fn = Decl & { kind: 'fn' };

/** A value the source may read without declaring it (a code node's point is a parameter; its inputs are these). */
export interface Global {
  readonly name: string;
  readonly type: Type;
}

export interface CheckedFunctions {
  /** The functions, rewritten (see above), callee first. */
  readonly functions: readonly Fn[];
}

interface Local {
  readonly type: Type;
  readonly mutable: boolean;
  readonly where: string;
  /** A loop counter: its loop steps it, nothing else may. */
  readonly counter?: boolean;
}

class Checker {
  private readonly scopes: Map<string, Local>[] = [];
  private readonly fns = new Map<string, Fn>();
  /** User functions each function calls, with where (for the recursion message). */
  readonly calls = new Map<string, { callee: string; at: object }[]>();
  private current: Fn | null = null;

  constructor(private readonly parse: UserParse, private readonly globals: readonly Global[]) {}

  private pos(node: object | null | undefined): { line: number; column: number } {
    return (node && this.parse.positions.get(node)) ?? { line: 1, column: 1 };
  }

  fail(message: string, node?: object | null): never {
    const { line, column } = this.pos(node ?? this.current);
    throw new WgslParseError(message, line, column);
  }

  private where(node: object): string {
    const { line, column } = this.pos(node);
    return `${line}:${column}`;
  }

  private lookup(name: string): Local | undefined {
    for (let i = this.scopes.length - 1; i >= 0; i--) {
      const hit = this.scopes[i]!.get(name);
      if (hit) return hit;
    }
    return undefined;
  }

  private declare(name: string, local: Local, node: object): void {
    const problem = declaredNameProblem(name);
    if (problem) this.fail(problem, node);
    const before = this.lookup(name);
    if (before) this.fail(`"${name}" is already declared (${before.where}); give it another name`, node);
    if (this.fns.has(name)) this.fail(`"${name}" is the name of a function; give it another name`, node);
    this.scopes[this.scopes.length - 1]!.set(name, local);
  }

  run(): Fn[] {
    const decls = this.parse.decls as Fn[];
    for (const f of decls) {
      this.current = f;
      const problem = declaredNameProblem(f.name);
      if (problem) this.fail(problem, f);
      if (this.fns.has(f.name)) this.fail(`a function named "${f.name}" is declared twice`, f);
      if (this.globals.some((g) => g.name === f.name)) this.fail(`"${f.name}" is the name of a parameter; give the function another name`, f);
      if (!f.returnType) this.fail(`fn ${f.name} must return a value: write -> f32 (or another type) after its parameters`, f);
      this.fns.set(f.name, f);
    }
    const checked = decls.map((f) => this.fn(f));
    this.noRecursion();
    return this.calleeFirst(checked);
  }

  private fn(f: Fn): Fn {
    this.current = f;
    this.calls.set(f.name, []);
    this.scopes.length = 0;
    this.scopes.push(new Map(this.globals.map((g) => [g.name, { type: g.type, mutable: false, where: 'a parameter of the node' }])));
    this.scopes.push(new Map());
    for (const p of f.params) this.declare(p.name, { type: p.type, mutable: false, where: `a parameter of ${f.name}` }, f);
    const body = this.block(f.body);
    if (!endsInReturn(body)) this.fail(`fn ${f.name} can reach its end without returning a value`, f);
    this.scopes.length = 0;
    return fnDecl(f.name, [...f.params], f.returnType, body, null) as Fn;
  }

  private block(stmts: readonly Stmt[]): Stmt[] {
    this.scopes.push(new Map());
    const out = stmts.map((s) => this.stmt(s));
    this.scopes.pop();
    return out;
  }

  private stmt(s: Stmt): Stmt {
    const keep = <X extends object>(x: X): X => { this.parse.positions.set(x, this.pos(s)); return x; };
    switch (s.kind) {
      case 'let':
      case 'var': {
        const inferred = s.type === INFERRED;
        const init = this.expr(s.init, inferred ? null : s.type);
        const type = inferred ? init.t : s.type;
        if (!inferred && !same(init.t, type)) this.fail(`${s.name} is declared ${show(type)} but is given a ${show(init.t)}`, s);
        this.declare(s.name, { type, mutable: s.kind === 'var', where: this.where(s) }, s);
        return keep(s.kind === 'var' ? var_(s.name, type, init.e) : let_(s.name, type, init.e));
      }
      case 'assign': {
        const target = this.assignable(s.target);
        const value = this.expr(s.value, target.t);
        if (!same(value.t, target.t)) this.fail(`cannot assign a ${show(value.t)} to a ${show(target.t)}`, s);
        return keep(assign(target.e, value.e));
      }
      case 'return': {
        const want = this.current!.returnType!;
        if (!s.value) this.fail(`return needs a ${show(want)} value`, s);
        const v = this.expr(s.value, want);
        if (!same(v.t, want)) this.fail(`fn ${this.current!.name} returns ${show(want)}, not ${show(v.t)}`, s);
        return keep(ret(v.e));
      }
      case 'if': {
        const c = this.expr(s.cond, T.bool);
        if (!same(c.t, T.bool)) this.fail(`an if needs a bool condition, not a ${show(c.t)}`, s.cond);
        return keep(if_(c.e, this.block(s.then), this.block(s.else)));
      }
      case 'for': {
        this.scopes.push(new Map());
        this.declare(s.counter, { type: s.type, mutable: false, where: this.where(s), counter: true }, s);
        const body = this.block(s.body);
        this.scopes.pop();
        return keep(for_(s.counter, s.type, s.from, s.to, body));
      }
      case 'exprStmt':
        return this.fail('this statement does nothing: a code node\'s functions only compute values (assign the result, or return it)', s);
      case 'comment':
        return s;
    }
  }

  /** What an assignment may write: a var, or one component or element of one. */
  private assignable(e: Expr): { e: Expr; t: Type } {
    const root = e.kind === 'member' || e.kind === 'index' ? e.target : e;
    if (root.kind !== 'ident') this.fail('only a var (or one component of one) can be assigned', e);
    const local = this.lookup(root.name);
    if (!local) this.fail(`unknown name "${root.name}"`, root);
    if (local.counter) this.fail(`${root.name} is the loop's counter: the loop steps it`, e);
    if (!local.mutable) this.fail(`${root.name} cannot be changed: declare it with var, not let`, e);
    if (e.kind === 'member' && e.member.length !== 1) this.fail('assign one component at a time (v.x = ...); WGSL cannot assign a swizzle', e);
    return this.expr(e, null);
  }

  /** Checks an expression; `want` is the type the context expects (whole-number literals take it). */
  expr(e: Expr, want: Type | null): { e: Expr; t: Type } {
    const r = this.exprAt(e, want);
    if (r.e !== e && !this.parse.positions.has(r.e)) this.parse.positions.set(r.e, this.pos(e));
    return r;
  }

  private exprAt(e: Expr, want: Type | null): { e: Expr; t: Type } {
    switch (e.kind) {
      case 'float':
        if (this.parse.wholeLiterals.has(e) && want && isInt(want)) return { e: int(e.value, (want as { name: string }).name === 'u32'), t: want };
        return { e, t: T.f32 };
      case 'int':
        return { e, t: e.unsigned ? T.u32 : T.i32 };
      case 'bool':
        return { e, t: T.bool };
      case 'ident': {
        const local = this.lookup(e.name);
        if (local) return { e, t: local.type };
        if (this.fns.has(e.name)) this.fail(`${e.name} is a function: call it, ${e.name}(...)`, e);
        return this.fail(`unknown name "${e.name}"`, e);
      }
      case 'unary': {
        const v = this.expr(e.operand, want);
        if (e.op === '!' && !same(v.t, T.bool)) this.fail(`! needs a bool, not a ${show(v.t)}`, e);
        if (e.op === '-' && (!isNumeric(v.t) && v.t.kind !== 'mat' || elemOf(v.t) === 'u32')) this.fail(`cannot negate a ${show(v.t)}`, e);
        return { e: unary(e.op, v.e), t: v.t };
      }
      case 'binary':
        return this.binaryExpr(e);
      case 'member': {
        const v = this.expr(e.target, null);
        if (v.t.kind !== 'vec') this.fail(`only vectors have components; this is a ${show(v.t)}`, e);
        const size = v.t.size;
        const ok = /^[xyzw]{1,4}$/.test(e.member) || /^[rgba]{1,4}$/.test(e.member);
        const highest = Math.max(...[...e.member].map((c) => 'xyzwrgba'.indexOf(c) % 4));
        if (!ok || highest >= size) this.fail(`${show(v.t)} has no component .${e.member}`, e);
        return { e: member(v.e, e.member), t: withSize(v.t.elem, e.member.length) };
      }
      case 'index': {
        const v = this.expr(e.target, null);
        const i = this.expr(e.index, T.i32);
        if (!isInt(i.t)) this.fail(`an index is an i32 or u32, not a ${show(i.t)}`, e.index);
        if (v.t.kind === 'vec') return { e: index(v.e, i.e), t: scalarOf(v.t.elem) };
        if (v.t.kind === 'mat') return { e: index(v.e, i.e), t: withSize('f32', v.t.rows) };
        return this.fail(`a ${show(v.t)} cannot be indexed`, e);
      }
      case 'call':
        return this.userCall(e);
      case 'intrinsic':
        return this.intrinsicCall(e);
      case 'construct':
        return this.constructor_(e);
      case 'bitcast':
        return this.fail('bitcast is not supported in a code node', e);
    }
  }

  private binaryExpr(e: Expr & { kind: 'binary' }): { e: Expr; t: Type } {
    // A whole-number literal takes the other side's type: check that side first.
    const literal = (x: Expr) => x.kind === 'float' && this.parse.wholeLiterals.has(x);
    let l: { e: Expr; t: Type }, r: { e: Expr; t: Type };
    if (literal(e.left) && !literal(e.right)) { r = this.expr(e.right, null); l = this.expr(e.left, scalarPart(r.t)); }
    else { l = this.expr(e.left, null); r = this.expr(e.right, scalarPart(l.t)); }
    const op = e.op;
    if (op === '&&' || op === '||') {
      if (!same(l.t, T.bool) || !same(r.t, T.bool)) this.fail(`${op} needs two bools, not ${show(l.t)} and ${show(r.t)}`, e);
      return { e: binary(op, l.e, r.e), t: T.bool };
    }
    if (op === '==' || op === '!=' || op === '<' || op === '<=' || op === '>' || op === '>=') {
      if (l.t.kind !== 'scalar' || r.t.kind !== 'scalar') this.fail('only scalars can be compared; compare components, or use step or select', e);
      if (!same(l.t, r.t)) this.fail(`cannot compare a ${show(l.t)} with a ${show(r.t)}`, e);
      if ((op !== '==' && op !== '!=') && same(l.t, T.bool)) this.fail(`${op} compares numbers, not bools`, e);
      return { e: binary(op, l.e, r.e), t: T.bool };
    }
    // Arithmetic.
    if (l.t.kind === 'mat' || r.t.kind === 'mat') return this.matrixArithmetic(e, l, r);
    if (!isNumeric(l.t) || !isNumeric(r.t)) this.fail(`${op} needs numbers, not ${show(l.t)} and ${show(r.t)}`, e);
    if (elemOf(l.t) !== elemOf(r.t)) this.fail(`cannot mix ${show(l.t)} and ${show(r.t)}: convert one (f32(x), i32(x))`, e);
    if (l.t.kind === 'vec' && r.t.kind === 'vec' && l.t.size !== r.t.size) this.fail(`cannot combine a ${show(l.t)} with a ${show(r.t)}`, e);
    const t = l.t.kind === 'vec' ? l.t : r.t;
    if (op === '%' && elemOf(t) === 'f32') {
      // WGSL's remainder has the sign of a; printed the same way in every target.
      return { e: binary('-', l.e, binary('*', r.e, intrinsic('trunc', binary('/', l.e, r.e)))), t };
    }
    return { e: binary(op, l.e, r.e), t };
  }

  private matrixArithmetic(e: Expr & { kind: 'binary' }, l: { e: Expr; t: Type }, r: { e: Expr; t: Type }): { e: Expr; t: Type } {
    if (e.op === '*' && l.t.kind === 'mat' && r.t.kind === 'vec' && r.t.elem === 'f32') {
      if (r.t.size !== l.t.cols) this.fail(`a ${show(l.t)} multiplies a vec${l.t.cols}f, not a ${show(r.t)}`, e);
      return { e: intrinsic('mulMatVec', l.e, r.e), t: withSize('f32', l.t.rows) };
    }
    if ((e.op === '*' || e.op === '/') && l.t.kind === 'mat' && same(r.t, T.f32)) return { e: binary(e.op, l.e, r.e), t: l.t };
    if (e.op === '*' && r.t.kind === 'mat' && same(l.t, T.f32)) return { e: binary(e.op, l.e, r.e), t: r.t };
    if ((e.op === '+' || e.op === '-') && same(l.t, r.t)) return { e: binary(e.op, l.e, r.e), t: l.t };
    return this.fail(`${show(l.t)} ${e.op} ${show(r.t)} is not supported here (matrix times vector, or times a number)`, e);
  }

  private userCall(e: Expr & { kind: 'call' }): { e: Expr; t: Type } {
    if (e.callee === 'distance') {
      if (e.args.length !== 2) this.fail('distance takes 2 arguments', e);
      return this.expr(intrinsic('length', binary('-', e.args[0]!, e.args[1]!)), null);
    }
    const f = this.fns.get(e.callee);
    if (!f) {
      if (this.lookup(e.callee)) this.fail(`${e.callee} is a value, not a function`, e);
      return this.fail(`unknown function "${e.callee}" (a code node may call the functions it declares and the built-ins in docs/parameters.md)`, e);
    }
    if (e.args.length !== f.params.length) this.fail(`${f.name} takes ${f.params.length} argument${f.params.length === 1 ? '' : 's'}, not ${e.args.length}`, e);
    const args = e.args.map((a, i) => {
      const want = f.params[i]!.type;
      const v = this.expr(a, want);
      if (!same(v.t, want)) this.fail(`argument ${i + 1} of ${f.name} is a ${show(want)}, not a ${show(v.t)}`, a);
      return v.e;
    });
    this.calls.get(this.current!.name)!.push({ callee: f.name, at: e });
    return { e: call(f.name, ...args), t: f.returnType! };
  }

  private intrinsicCall(e: Expr & { kind: 'intrinsic' }): { e: Expr; t: Type } {
    const rule = rules[e.fn];
    if (!rule) return this.fail(`${e.fn} is not one of the built-ins a code node may use (docs/parameters.md lists them)`, e);
    if (e.args.length !== rule.arity) this.fail(`${e.fn} takes ${rule.arity} argument${rule.arity === 1 ? '' : 's'}, not ${e.args.length}`, e);
    const literal = (x: Expr) => x.kind === 'float' && this.parse.wholeLiterals.has(x);
    // Non-literal arguments first: they decide the type the literals take.
    const checked: ({ e: Expr; t: Type } | null)[] = e.args.map((a) => (literal(a) ? null : this.expr(a, null)));
    const lead = checked.find((c) => c !== null)?.t ?? null;
    const args = e.args.map((a, i) => checked[i] ?? this.expr(a, lead ? scalarPart(lead) : T.f32));
    return typeIntrinsic(e.fn, rule, args, (message) => this.fail(message, e));
  }

  private constructor_(e: Expr & { kind: 'construct' }): { e: Expr; t: Type } {
    const t = e.type;
    if (t.kind === 'scalar') {
      if (e.args.length !== 1) this.fail(`${show(t)}(...) converts one value`, e);
      const v = this.expr(e.args[0]!, t);
      if (v.t.kind !== 'scalar') this.fail(`${show(t)}(...) converts a scalar, not a ${show(v.t)}`, e);
      return { e: same(v.t, t) ? v.e : construct(t, v.e), t };
    }
    if (t.kind === 'vec') {
      if (e.args.length === 0) return { e: construct(t, t.elem === 'f32' ? float(0) : int(0, t.elem === 'u32')), t };
      const args = e.args.map((a) => this.expr(a, scalarOf(t.elem)));
      if (args.length === 1 && args[0]!.t.kind === 'vec' && args[0]!.t.size === t.size) return { e: construct(t, args[0]!.e), t };
      if (args.length === 1 && args[0]!.t.kind === 'scalar') {
        if (args[0]!.t.name !== t.elem) this.fail(`${show(t)} is made of ${t.elem}, not ${show(args[0]!.t)}`, e);
        return { e: construct(t, args[0]!.e), t };
      }
      let count = 0;
      for (const a of args) {
        if (elemOf(a.t) !== t.elem || a.t.kind === 'mat') this.fail(`${show(t)} is made of ${t.elem} values, not a ${show(a.t)}`, e);
        count += sizeOf(a.t);
      }
      if (count !== t.size) this.fail(`${show(t)} needs ${t.size} components, not ${count}`, e);
      return { e: construct(t, ...args.map((a) => a.e)), t };
    }
    if (t.kind === 'mat') {
      if (t.cols !== t.rows) this.fail('only square matrices (mat2x2f, mat3x3f, mat4x4f) are supported', e);
      const args = e.args.map((a) => this.expr(a, T.f32));
      const columns = args.every((a) => same(a.t, withSize('f32', t.rows))) && args.length === t.cols;
      const scalars = args.every((a) => same(a.t, T.f32)) && args.length === t.cols * t.rows;
      if (!columns && !scalars) this.fail(`${show(t)} is built from ${t.cols} column vectors (vec${t.rows}f) or ${t.cols * t.rows} numbers`, e);
      return { e: construct(t, ...args.map((a) => a.e)), t };
    }
    return this.fail('structs are not supported in a code node', e);
  }

  private noRecursion(): void {
    const state = new Map<string, 'open' | 'done'>();
    const visit = (name: string, path: string[]): void => {
      if (state.get(name) === 'done') return;
      state.set(name, 'open');
      for (const c of this.calls.get(name) ?? []) {
        if (state.get(c.callee) === 'open') {
          const cycle = [...path.slice(path.indexOf(c.callee)), name, c.callee];
          this.fail(c.callee === name ? `recursion is not allowed: ${name} calls itself` : `recursion is not allowed: ${cycle.join(' → ')}`, c.at);
        }
        visit(c.callee, [...path, name]);
      }
      state.set(name, 'done');
    };
    for (const name of this.fns.keys()) visit(name, []);
  }

  private calleeFirst(fns: Fn[]): Fn[] {
    const byName = new Map(fns.map((f) => [f.name, f]));
    const out: Fn[] = [];
    const seen = new Set<string>();
    const visit = (name: string): void => {
      if (seen.has(name)) return;
      seen.add(name);
      for (const c of this.calls.get(name) ?? []) visit(c.callee);
      out.push(byName.get(name)!);
    };
    for (const f of fns) visit(f.name);
    return out;
  }
}

/** Whether every way through the statements ends in a return. */
function endsInReturn(stmts: readonly Stmt[]): boolean {
  const last = stmts[stmts.length - 1];
  if (!last) return false;
  if (last.kind === 'return') return true;
  return last.kind === 'if' && endsInReturn(last.then) && endsInReturn(last.else);
}

/**
 * Checks parsed user functions against the globals they may read. Throws
 * WgslParseError (line:column message) at the first problem.
 */
export function checkUserFunctions(parse: UserParse, globals: readonly Global[]): CheckedFunctions {
  return { functions: new Checker(parse, globals).run() };
}

/** The WGSL spelling of a type, for messages. */
export const typeName = show;
