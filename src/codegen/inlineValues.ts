/**
 * The values of the export module: each a named constant, or where it
 * depends on a component's parameters, a local of the functions that read
 * it. A number the document gives by an expression prints as that
 * expression over the parameters' names (expressions.ts), so a person can
 * change a parameter in the exported code and everything that follows it
 * follows.
 */
import { constDecl, construct, let_, ident, types as t, type Decl, type Expr, type Stmt, type Type } from '../ast/index.ts';
import { expressionTextAst, tidy } from './expressions.ts';
import type { NodeNames } from './names.ts';
import type { SceneNode } from '../scene/index.ts';

export { tidy };

/**
 * Where names in an expression lead. `global`: the document's parameters, as
 * constants. `component`: a component's parameters, as arguments of every
 * function of its definition (`args`), in its declared order.
 */
export interface ValueScope {
  readonly kind: 'global' | 'component';
  /** The identifier a parameter's name stands for here. */
  readonly parameter: (name: string) => Expr;
  /** Extra function parameters every function in this scope takes (a component's), and the arguments passing them on. */
  readonly params: readonly { readonly name: string; readonly type: Type }[];
  readonly args: readonly Expr[];
}

type Exprs = Readonly<Record<string, string>> | undefined;

/** What one node's values become: module constants, and locals its functions start with. */
export class NodeValues {
  readonly consts: Decl[] = [];
  readonly locals: Stmt[] = [];

  constructor(private readonly n: SceneNode, private readonly names: NodeNames, private readonly scope: ValueScope) {}

  /** Whether any of these keys is an expression. */
  hasExpr(exprs: Exprs, ...keys: string[]): boolean {
    return keys.some((k) => exprs?.[k] !== undefined);
  }

  /** One number: its literal, or its expression. */
  number(exprs: Exprs, key: string, value: number): Expr {
    const text = exprs?.[key];
    return text === undefined ? tidy(value) : expressionTextAst(text, this.scope.parameter);
  }

  /** A vector's components, each a literal or an expression. */
  vector(exprs: Exprs, key: string, value: readonly number[]): Expr[] {
    return value.map((v, i) => this.number(exprs, `${key}[${i}]`, v));
  }

  /**
   * Names a value: a module constant, or in a component, where it depends on
   * the component's parameters, a local of the node's functions. Returns the
   * identifier to read it by.
   */
  named(field: string, type: Type, value: Expr, dependsOnParameters: boolean, doc: string | null = null): Expr {
    const name = this.names.constant(this.n, field);
    if (dependsOnParameters && this.scope.kind === 'component') this.locals.push(let_(name, type, value));
    else this.consts.push(constDecl(name, type, value, doc));
    return ident(name);
  }

  /** A parameter (of the node or a modifier; `key` its path in `exprs`) as a named value. */
  param(field: string, exprs: Exprs, key: string, type: 'vec3' | 'float', value: unknown): Expr {
    const keys = type === 'vec3' ? [0, 1, 2].map((i) => `${key}[${i}]`) : [key];
    const expr = type === 'vec3' ? construct(t.vec3f, ...this.vector(exprs, key, value as readonly number[])) : this.number(exprs, key, value as number);
    return this.named(field, type === 'vec3' ? t.vec3f : t.f32, expr, this.hasExpr(exprs, ...keys));
  }
}
