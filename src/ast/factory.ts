/**
 * Factory functions: the only way AST nodes are built. Each returns a frozen
 * object so accidental mutation fails loudly in development and tests.
 */
import type {
  BinaryOp, Decl, Expr, Intrinsic, Module, Param, ScalarName, Stmt, StructField, Type, UnaryOp,
} from './nodes.ts';

function freeze<T extends object>(node: T): T {
  return Object.freeze(node);
}

// ---------------------------------------------------------------- types

export const types = {
  f32: freeze({ kind: 'scalar', name: 'f32' }) as Type,
  i32: freeze({ kind: 'scalar', name: 'i32' }) as Type,
  u32: freeze({ kind: 'scalar', name: 'u32' }) as Type,
  bool: freeze({ kind: 'scalar', name: 'bool' }) as Type,
  vec2f: freeze({ kind: 'vec', size: 2, elem: 'f32' }) as Type,
  vec3f: freeze({ kind: 'vec', size: 3, elem: 'f32' }) as Type,
  vec4f: freeze({ kind: 'vec', size: 4, elem: 'f32' }) as Type,
  mat2: freeze({ kind: 'mat', cols: 2, rows: 2 }) as Type,
  mat3: freeze({ kind: 'mat', cols: 3, rows: 3 }) as Type,
  mat4: freeze({ kind: 'mat', cols: 4, rows: 4 }) as Type,
} as const;

export function vecType(size: 2 | 3 | 4, elem: ScalarName = 'f32'): Type {
  return freeze({ kind: 'vec', size, elem });
}

export function structType(name: string): Type {
  return freeze({ kind: 'struct', name });
}

export function arrayType(elem: Type, length: number | null): Type {
  return freeze({ kind: 'array', elem, length });
}

// ---------------------------------------------------------------- expressions

/** A float literal. Non-finite values are refused: they have no portable spelling. */
export function float(value: number): Expr {
  if (!Number.isFinite(value)) throw new RangeError(`float literal must be finite, got ${value}`);
  return freeze({ kind: 'float', value });
}

export function int(value: number, unsigned = false): Expr {
  if (!Number.isInteger(value) || (unsigned && value < 0)) {
    throw new RangeError(`invalid ${unsigned ? 'unsigned' : 'signed'} integer literal ${value}`);
  }
  return freeze({ kind: 'int', value, unsigned });
}

export function bool(value: boolean): Expr {
  return freeze({ kind: 'bool', value });
}

export function ident(name: string): Expr {
  return freeze({ kind: 'ident', name });
}

export function binary(op: BinaryOp, left: Expr, right: Expr): Expr {
  return freeze({ kind: 'binary', op, left, right });
}

export const add = (a: Expr, b: Expr): Expr => binary('+', a, b);
export const sub = (a: Expr, b: Expr): Expr => binary('-', a, b);
export const mul = (a: Expr, b: Expr): Expr => binary('*', a, b);
export const div = (a: Expr, b: Expr): Expr => binary('/', a, b);
export const lt = (a: Expr, b: Expr): Expr => binary('<', a, b);
export const gt = (a: Expr, b: Expr): Expr => binary('>', a, b);

export function unary(op: UnaryOp, operand: Expr): Expr {
  return freeze({ kind: 'unary', op, operand });
}

export const neg = (a: Expr): Expr => unary('-', a);

export function intrinsic(fn: Intrinsic, ...args: Expr[]): Expr {
  return freeze({ kind: 'intrinsic', fn, args: freeze(args) });
}

export function call(callee: string, ...args: Expr[]): Expr {
  return freeze({ kind: 'call', callee, args: freeze(args) });
}

export function construct(type: Type, ...args: Expr[]): Expr {
  return freeze({ kind: 'construct', type, args: freeze(args) });
}

export const vec2 = (...args: Expr[]): Expr => construct(types.vec2f, ...args);
export const vec3 = (...args: Expr[]): Expr => construct(types.vec3f, ...args);
export const vec4 = (...args: Expr[]): Expr => construct(types.vec4f, ...args);

export function member(target: Expr, name: string): Expr {
  return freeze({ kind: 'member', target, member: name });
}

export function index(target: Expr, at: Expr | number): Expr {
  return freeze({ kind: 'index', target, index: typeof at === 'number' ? int(at) : at });
}

/** Reinterprets the bits of `value` as `type`. */
export function bitcast(type: Type, value: Expr): Expr {
  return freeze({ kind: 'bitcast', type, value });
}

// ---------------------------------------------------------------- statements

export function let_(name: string, type: Type, init: Expr): Stmt {
  return freeze({ kind: 'let', name, type, init });
}

export function var_(name: string, type: Type, init: Expr): Stmt {
  return freeze({ kind: 'var', name, type, init });
}

export function assign(target: Expr, value: Expr): Stmt {
  return freeze({ kind: 'assign', target, value });
}

export function ret(value: Expr | null = null): Stmt {
  return freeze({ kind: 'return', value });
}

export function if_(cond: Expr, then: Stmt[], otherwise: Stmt[] = []): Stmt {
  return freeze({ kind: 'if', cond, then: freeze(then), else: freeze(otherwise) });
}

/** `for (counter = from; counter < to; counter++) { body }`. */
export function for_(counter: string, type: Type, from: Expr, to: Expr, body: Stmt[]): Stmt {
  return freeze({ kind: 'for', counter, type, from, to, body: freeze(body) });
}

export function exprStmt(expr: Expr): Stmt {
  return freeze({ kind: 'exprStmt', expr });
}

export function comment(text: string): Stmt {
  return freeze({ kind: 'comment', text });
}

// ---------------------------------------------------------------- declarations

export function param(name: string, type: Type): Param {
  return freeze({ name, type });
}

export function fnDecl(
  name: string,
  params: Param[],
  returnType: Type | null,
  body: Stmt[],
  doc: string | null = null,
): Decl {
  return freeze({ kind: 'fn', name, params: freeze(params), returnType, body: freeze(body), doc });
}

export function structDecl(name: string, fields: StructField[]): Decl {
  return freeze({ kind: 'struct', name, fields: freeze(fields.map((f) => freeze(f))) });
}

export function constDecl(name: string, type: Type, value: Expr, doc: string | null = null): Decl {
  return freeze({ kind: 'const', name, type, value, doc });
}

/** A 3D float texture and the function `name(uvw)` sampling it (see the `gridTexture` declaration). */
export function gridTextureDecl(name: string, group: number, binding: number, samplerBinding: number): Decl {
  return freeze({ kind: 'gridTexture', name, group, binding, samplerBinding });
}

/** A constant table of f32 and the function `name(i)` reading it (see the `table` declaration). */
export function tableDecl(name: string, data: readonly number[]): Decl {
  return freeze({ kind: 'table', name, data: freeze([...data]) });
}

export function bindingDecl(
  name: string, space: 'uniform' | 'storage', group: number, binding: number, type: Type,
): Decl {
  return freeze({ kind: 'binding', name, space, group, binding, type });
}

export function privateDecl(name: string, type: Type): Decl {
  return freeze({ kind: 'private', name, type });
}

export function declComment(text: string): Decl {
  return freeze({ kind: 'comment', text });
}

export function module(decls: Decl[]): Module {
  return freeze({ kind: 'module', decls: freeze(decls) });
}

/**
 * Returns `node` with `changes` applied, or `node` itself when every change is
 * already equal (by identity) to the current field: callers can compare by
 * reference to learn whether anything changed.
 */
export function update<T extends object>(node: T, changes: Partial<T>): T {
  const keys = Object.keys(changes) as (keyof T)[];
  if (keys.every((k) => node[k] === changes[k])) return node;
  return freeze({ ...node, ...changes });
}
