/**
 * Identifiers across a whole module: every name it declares or uses
 * (functions, constants, parameters, locals, loop counters, structs), and a
 * rename of them all at once. Struct fields and members are not identifiers
 * here: they live in their struct's scope.
 */
import type { Decl, Expr, Module, Stmt } from './nodes.ts';
import { assertNever } from './nodes.ts';

type Rename = (name: string) => string;
/** Rewrites a call once its arguments are rewritten (renameCalls). */
type CallHook = (callee: string, args: Expr[]) => Expr;
let callHook: CallHook | null = null;

function expr(e: Expr, f: Rename): Expr {
  switch (e.kind) {
    case 'float': case 'int': case 'bool':
      return e;
    case 'ident':
      return { ...e, name: f(e.name) };
    case 'binary':
      return { ...e, left: expr(e.left, f), right: expr(e.right, f) };
    case 'unary':
      return { ...e, operand: expr(e.operand, f) };
    case 'intrinsic':
    case 'construct':
      return { ...e, args: e.args.map((a) => expr(a, f)) };
    case 'call': {
      const args = e.args.map((a) => expr(a, f));
      return callHook ? callHook(e.callee, args) : { ...e, callee: f(e.callee), args };
    }
    case 'member':
      return { ...e, target: expr(e.target, f) };
    case 'index':
      return { ...e, target: expr(e.target, f), index: expr(e.index, f) };
    case 'bitcast':
      return { ...e, value: expr(e.value, f) };
    default:
      return assertNever(e);
  }
}

function stmt(s: Stmt, f: Rename): Stmt {
  switch (s.kind) {
    case 'let': case 'var':
      return { ...s, name: f(s.name), init: expr(s.init, f) };
    case 'assign':
      return { ...s, target: expr(s.target, f), value: expr(s.value, f) };
    case 'return':
      return s.value === null ? s : { ...s, value: expr(s.value, f) };
    case 'if':
      return { ...s, cond: expr(s.cond, f), then: s.then.map((x) => stmt(x, f)), else: s.else.map((x) => stmt(x, f)) };
    case 'exprStmt':
      return { ...s, expr: expr(s.expr, f) };
    case 'for':
      return { ...s, counter: f(s.counter), from: expr(s.from, f), to: expr(s.to, f), body: s.body.map((x) => stmt(x, f)) };
    case 'comment':
      return s;
    default:
      return assertNever(s);
  }
}

function decl(d: Decl, f: Rename): Decl {
  switch (d.kind) {
    case 'fn':
      return { ...d, name: f(d.name), params: d.params.map((p) => ({ ...p, name: f(p.name) })), body: d.body.map((s) => stmt(s, f)) };
    case 'const':
      return { ...d, name: f(d.name), value: expr(d.value, f) };
    case 'struct': case 'binding': case 'private': case 'gridTexture': case 'table':
      return { ...d, name: f(d.name) };
    case 'comment':
      return d;
    default:
      return assertNever(d);
  }
}

/** The module with every identifier passed through `f` (a fresh tree; the input is untouched). */
export function renameIdentifiers(m: Module, f: Rename): Module {
  return { ...m, decls: m.decls.map((d) => decl(d, f)) };
}

/** Every identifier the module declares or uses. */
export function identifiersOf(m: Module): Set<string> {
  const out = new Set<string>();
  renameIdentifiers(m, (name) => { out.add(name); return name; });
  return out;
}

/**
 * Functions with every call rewritten by `rewrite` (given the callee and its
 * already rewritten arguments) and every declared function renamed by
 * `renameFn`; other identifiers are kept.
 */
export function rewriteCalls(decls: readonly Decl[], renameFn: Rename, rewrite: CallHook): Decl[] {
  callHook = rewrite;
  try {
    return decls.map((d) => (d.kind === 'fn' ? { ...decl(d, (n) => n), name: renameFn(d.name) } : d));
  } finally {
    callHook = null;
  }
}
