/**
 * The shader AST: plain immutable data, a discriminated union on `kind`.
 *
 * Invariants: nodes are never mutated after construction (build them with the
 * functions in `factory.ts`), carry no parent pointers and nothing specific to
 * one target language. Printers turn them into text, one printer per target.
 */

/** Scalar element types. */
export type ScalarName = 'f32' | 'i32' | 'u32' | 'bool';

/** A type as written in declarations. Target spellings live in printer tables. */
export type Type =
  | { readonly kind: 'scalar'; readonly name: ScalarName }
  | { readonly kind: 'vec'; readonly size: 2 | 3 | 4; readonly elem: ScalarName }
  | { readonly kind: 'mat'; readonly cols: 2 | 3 | 4; readonly rows: 2 | 3 | 4 }
  | { readonly kind: 'struct'; readonly name: string }
  | { readonly kind: 'array'; readonly elem: Type; readonly length: number | null };

/** Binary operators, in target-neutral spelling. */
export type BinaryOp =
  | '+' | '-' | '*' | '/' | '%'
  | '==' | '!=' | '<' | '<=' | '>' | '>='
  | '&&' | '||';

export type UnaryOp = '-' | '!';

/**
 * Built-in functions every target provides in some spelling. Printers map each
 * to their own name through a table; a target lacking one polyfills it.
 */
export const intrinsicNames = [
  'abs', 'min', 'max', 'clamp', 'mix', 'step', 'smoothstep',
  'length', 'dot', 'cross', 'normalize', 'sqrt', 'inverseSqrt',
  'sin', 'cos', 'tan', 'atan2', 'acos', 'asin', 'exp', 'log', 'pow',
  'floor', 'ceil', 'fract', 'round', 'trunc', 'sign', 'select', 'all', 'any',
  // matrix * vector: an operator in WGSL and GLSL, mul() in HLSL (matrices are built from columns).
  'mulMatVec',
] as const;
export type Intrinsic = (typeof intrinsicNames)[number];

export type Expr =
  | { readonly kind: 'float'; readonly value: number }
  | { readonly kind: 'int'; readonly value: number; readonly unsigned: boolean }
  | { readonly kind: 'bool'; readonly value: boolean }
  | { readonly kind: 'ident'; readonly name: string }
  | { readonly kind: 'binary'; readonly op: BinaryOp; readonly left: Expr; readonly right: Expr }
  | { readonly kind: 'unary'; readonly op: UnaryOp; readonly operand: Expr }
  | { readonly kind: 'intrinsic'; readonly fn: Intrinsic; readonly args: readonly Expr[] }
  | { readonly kind: 'call'; readonly callee: string; readonly args: readonly Expr[] }
  | { readonly kind: 'construct'; readonly type: Type; readonly args: readonly Expr[] }
  | { readonly kind: 'member'; readonly target: Expr; readonly member: string }
  | { readonly kind: 'index'; readonly target: Expr; readonly index: Expr }
  /** The bits of `value` read as `type` (same size): a u32 stored in an f32 buffer slot. */
  | { readonly kind: 'bitcast'; readonly type: Type; readonly value: Expr };

export type Stmt =
  | { readonly kind: 'let'; readonly name: string; readonly type: Type; readonly init: Expr }
  | { readonly kind: 'var'; readonly name: string; readonly type: Type; readonly init: Expr }
  | { readonly kind: 'assign'; readonly target: Expr; readonly value: Expr }
  | { readonly kind: 'return'; readonly value: Expr | null }
  | { readonly kind: 'if'; readonly cond: Expr; readonly then: readonly Stmt[]; readonly else: readonly Stmt[] }
  | { readonly kind: 'exprStmt'; readonly expr: Expr }
  /** A counted loop: `counter` (of `type`, i32 or u32) runs from `from` while below `to`, by one. */
  | { readonly kind: 'for'; readonly counter: string; readonly type: Type; readonly from: Expr; readonly to: Expr; readonly body: readonly Stmt[] }
  | { readonly kind: 'comment'; readonly text: string };

export interface Param {
  readonly name: string;
  readonly type: Type;
}

export interface StructField {
  readonly name: string;
  readonly type: Type;
}

/**
 * Module-level declarations. `binding` is a resource the host provides
 * (uniform or read-only storage buffer) at a group/binding slot.
 */
export type Decl =
  | {
      readonly kind: 'fn';
      readonly name: string;
      readonly params: readonly Param[];
      readonly returnType: Type | null;
      readonly body: readonly Stmt[];
      readonly doc: string | null;
    }
  | { readonly kind: 'struct'; readonly name: string; readonly fields: readonly StructField[] }
  | { readonly kind: 'const'; readonly name: string; readonly type: Type; readonly value: Expr; readonly doc: string | null }
  | {
      readonly kind: 'binding';
      readonly name: string;
      readonly space: 'uniform' | 'storage';
      readonly group: number;
      readonly binding: number;
      readonly type: Type;
    }
  | { readonly kind: 'comment'; readonly text: string }
  /**
   * A 3D texture of floats the host provides (an imported mesh's distance grid, in an atlas),
   * and the function `name(uvw: vec3f) -> f32` that samples it: trilinear, clamped to the edge,
   * level 0. WGSL binds the texture at `binding` and a linear sampler at `samplerBinding`;
   * every other target declares it its own way (docs/import.md).
   */
  | { readonly kind: 'gridTexture'; readonly name: string; readonly group: number; readonly binding: number; readonly samplerBinding: number }
  /**
   * A constant table of f32 words and the function `name(i: u32) -> vec4f` that reads quad i,
   * words 4i..4i+3 (a text's outlines, exported). The live module reads its quads from the values
   * buffer instead (codegen replaces the declaration with a function of that name), so `data`
   * there is empty.
   */
  | { readonly kind: 'table'; readonly name: string; readonly data: readonly number[] }
  /** A module-level variable private to each invocation (a counter), starting at zero. */
  | { readonly kind: 'private'; readonly name: string; readonly type: Type };

export interface Module {
  readonly kind: 'module';
  readonly decls: readonly Decl[];
}

export type AnyNode = Expr | Stmt | Decl | Module;

/** Exhaustiveness guard for `switch (node.kind)`. */
export function assertNever(value: never): never {
  throw new Error(`unhandled AST node: ${JSON.stringify(value)}`);
}
