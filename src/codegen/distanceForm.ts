/**
 * A modifier is declared once, as a wrapper body on `Sample`s (ops/types.ts).
 * Codegen needs it twice: as written, for the sample path (colour, id,
 * finish), and on distances alone, for the distance queries that are most of
 * a frame's work. `distanceForm` derives the second from the first on the AST:
 * `Sample` locals become f32, `Sample(d, ...)` becomes `d`, `s.d` becomes `s`,
 * and calls of the wrapped field go to its distance function. A body that
 * reads a colour, id or finish cannot be written on distances and is refused.
 */
import {
  assertNever, bitcast, call, construct, for_, ident, if_, index, intrinsic, let_, member, ret, types as t, unary, var_, assign,
  binary, exprStmt, type Expr, type Stmt, type Type,
} from '../ast/index.ts';

/** The placeholder the modifier's emitter is given as the wrapped field's name. */
export const INNER = 'inner_field';

const isSample = (type: Type) => type.kind === 'struct' && type.name === 'Sample';

/** Rewrites every call of `from` to `to` with `extra` arguments appended (both paths need the record base). */
export function renameCalls(body: readonly Stmt[], from: string, to: string, extra: readonly Expr[]): Stmt[] {
  const e = (x: Expr): Expr => mapExpr(x, (y) => (y.kind === 'call' && y.callee === from ? call(to, ...y.args.map(e), ...extra) : null));
  return body.map((s) => mapStmt(s, e));
}

/** The body on distances: see the file comment. `inner` is the distance function of the wrapped field. */
export function distanceForm(body: readonly Stmt[], inner: string, extra: readonly Expr[], where: string): Stmt[] {
  const samples = new Set<string>();
  const fail = (why: string): never => { throw new Error(`${where}: cannot be evaluated on distances alone (${why})`); };
  const e = (x: Expr): Expr => {
    switch (x.kind) {
      case 'call':
        if (x.callee === INNER) return call(inner, ...x.args.map(e), ...extra);
        if (x.callee === 'opUnion') return intrinsic('min', e(x.args[0]!), e(x.args[1]!));
        return call(x.callee, ...x.args.map(e));
      case 'construct':
        if (isSample(x.type)) return e(x.args[0]!);
        return construct(x.type, ...x.args.map(e));
      case 'member':
        if (x.target.kind === 'ident' && samples.has(x.target.name)) {
          if (x.member !== 'd') fail(`it reads .${x.member}`);
          return ident(x.target.name);
        }
        return member(e(x.target), x.member);
      case 'ident':
        return x;
      default:
        return mapExpr(x, (y) => (y === x ? null : e(y)));
    }
  };
  // Statements as `mapStmt` rebuilds them, but for Sample locals and writes to their `.d`.
  const own = (st: Stmt): Stmt | null => {
    if (st.kind === 'let' || st.kind === 'var') {
      if (!isSample(st.type)) return null;
      samples.add(st.name);
      return st.kind === 'let' ? let_(st.name, t.f32, e(st.init)) : var_(st.name, t.f32, e(st.init));
    }
    if (st.kind === 'assign' && st.target.kind === 'member' && st.target.target.kind === 'ident' && samples.has(st.target.target.name)) {
      if (st.target.member !== 'd') fail(`it writes .${st.target.member}`);
      return assign(ident(st.target.target.name), e(st.value));
    }
    return null;
  };
  return body.map((st) => mapStmt(st, e, own));
}

/**
 * Rebuilds `x` with `f` applied to its children: `f` returns a replacement
 * for a node, or null to recurse into it unchanged.
 */
function mapExpr(x: Expr, f: (y: Expr) => Expr | null): Expr {
  const r = f(x);
  if (r) return r;
  const m = (y: Expr) => mapExpr(y, f);
  switch (x.kind) {
    case 'float':
    case 'int':
    case 'bool':
    case 'ident':
      return x;
    case 'binary':
      return binary(x.op, m(x.left), m(x.right));
    case 'unary':
      return unary(x.op, m(x.operand));
    case 'intrinsic':
      return intrinsic(x.fn, ...x.args.map(m));
    case 'call':
      return call(x.callee, ...x.args.map(m));
    case 'construct':
      return construct(x.type, ...x.args.map(m));
    case 'member':
      return member(m(x.target), x.member);
    case 'index':
      return index(m(x.target), m(x.index));
    case 'bitcast':
      return bitcast(x.type, m(x.value));
    default:
      return assertNever(x);
  }
}

/** Rebuilds `st` with `e` applied to its expressions; `own` may rebuild a statement itself (null: the usual way). */
function mapStmt(st: Stmt, e: (x: Expr) => Expr, own: (st: Stmt) => Stmt | null = () => null): Stmt {
  const mine = own(st);
  if (mine) return mine;
  const m = (x: Stmt) => mapStmt(x, e, own);
  switch (st.kind) {
    case 'let':
      return let_(st.name, st.type, e(st.init));
    case 'var':
      return var_(st.name, st.type, e(st.init));
    case 'assign':
      return assign(e(st.target), e(st.value));
    case 'return':
      return ret(st.value && e(st.value));
    case 'if':
      return if_(e(st.cond), st.then.map(m), st.else.map(m));
    case 'for':
      return for_(st.counter, st.type, e(st.from), e(st.to), st.body.map(m));
    case 'exprStmt':
      return exprStmt(e(st.expr));
    case 'comment':
      return st;
    default:
      return assertNever(st);
  }
}
