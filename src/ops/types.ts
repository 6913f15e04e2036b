/**
 * The op declaration: everything Isoform knows about one primitive or
 * operator. The inspector, the document validator, the docs catalogue and the
 * CLI are all generated from these declarations.
 */
import type { Expr, Requirement } from '../ast/index.ts';

/** Parameter values as stored in a document. */
export type ParamValue = number | readonly number[] | string | boolean;
export type ParamValues = Readonly<Record<string, ParamValue>>;

interface ParamBase {
  readonly name: string;
  readonly label: string;
  readonly help: string;
  /**
   * Structural parameters change the generated code (and so rebuild the
   * pipeline); runtime ones are read from the values buffer.
   */
  readonly structural: boolean;
}

export interface FloatParam extends ParamBase {
  readonly type: 'float';
  readonly structural: false;
  readonly default: number;
  /** Hard limits: values outside are refused. */
  readonly min?: number;
  readonly max?: number;
  /** The slider range shown in the inspector (values outside are still allowed). */
  readonly range?: readonly [number, number];
  readonly step?: number;
  readonly unit: 'length' | 'degrees' | 'none';
}

export interface Vec3Param extends ParamBase {
  readonly type: 'vec3';
  readonly structural: false;
  readonly default: readonly [number, number, number];
  readonly min?: number;
  readonly max?: number;
  /** Refuse the zero vector (directions). */
  readonly nonZero?: boolean;
  readonly unit: 'length' | 'none';
}

export interface EnumParam extends ParamBase {
  readonly type: 'enum';
  readonly structural: true;
  readonly default: string;
  readonly options: readonly { readonly value: string; readonly label: string }[];
}

export interface BoolParam extends ParamBase {
  readonly type: 'bool';
  readonly structural: true;
  readonly default: boolean;
}

export type ParamDecl = FloatParam | Vec3Param | EnumParam | BoolParam;

/** An axis-aligned box in a node's local frame. */
export interface Aabb {
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
}

/** How faithfully an op's result is a Euclidean distance (Quilez's terms). */
export type Exactness = 'exact' | 'bound' | 'approximate';

/** What code an emitter may ask of its surroundings. */
export interface EmitContext {
  /** A runtime parameter's value, as an expression (a buffer read or a constant). */
  param(name: string): Expr;
  /** A structural parameter's value, known at code-generation time. */
  option(name: string): string | boolean;
  /** Declares a helper the emitted code calls; it is emitted once per module. */
  require(req: Requirement): void;
}

export interface PrimitiveEmitContext extends EmitContext {
  /** The sample point in the node's local frame (type vec3f). */
  readonly p: Expr;
}

interface OpBase {
  readonly kind: string;
  readonly label: string;
  readonly description: string;
  readonly params: readonly ParamDecl[];
  readonly exactness: Exactness;
  /** Where the formula comes from. */
  readonly citation: string;
}

/** A 3D primitive: parameters in, a distance field out. */
export interface PrimitiveOp extends OpBase {
  readonly category: 'primitive';
  readonly signature: { readonly children: 'none'; readonly output: 'sdf3' };
  /** Returns the distance expression (f32) at `ctx.p`. */
  readonly emit: (ctx: PrimitiveEmitContext) => Expr;
  /** Local-frame bounds, or null when unbounded (a plane). */
  readonly bounds: (params: ParamValues) => Aabb | null;
}

/** A combiner folds its children's samples left to right. */
export interface CombinerOp extends OpBase {
  readonly category: 'combiner';
  readonly signature: { readonly children: 'sdf3-list'; readonly minChildren: number; readonly output: 'sdf3' };
  /** Combines the accumulated sample with the next child's (both `Sample`). */
  readonly combine: (ctx: EmitContext, acc: Expr, next: Expr) => Expr;
  /** Bounds of the result from the children's bounds (null = unbounded). */
  readonly bounds: (params: ParamValues, children: readonly (Aabb | null)[]) => Aabb | null;
}

export type OpDecl = PrimitiveOp | CombinerOp;
export type OpCategory = OpDecl['category'];
