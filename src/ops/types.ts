/**
 * The op declaration: everything Isoform knows about one primitive or
 * operator. The inspector, the document validator, the docs catalogue and the
 * CLI are all generated from these declarations.
 */
import type { Expr, Requirement } from '../ast/index.ts';
import type { CodeProgram } from './code.ts';

/** Parameter values as stored in a document. */
export type ParamValue = number | readonly number[] | readonly (readonly number[])[] | string | boolean;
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
  /** True for every op but one whose parameters are laid out on the CPU (`dataBlock`: a text's font and alignment). */
  readonly structural: boolean;
  readonly default: string;
  readonly options: readonly { readonly value: string; readonly label: string }[];
}

export interface BoolParam extends ParamBase {
  readonly type: 'bool';
  /** True for every op but one whose parameters are laid out on the CPU (`dataBlock`: whether a curve is closed). */
  readonly structural: boolean;
  readonly default: boolean;
}

/** A whole number that changes the generated code (a layer or octave count). */
export interface IntParam extends ParamBase {
  readonly type: 'int';
  readonly structural: true;
  readonly default: number;
  readonly min: number;
  readonly max: number;
}

/**
 * A string (format version 9): a text's characters. Never read by a shader
 * and never printed into code: an op with one lays it out on the CPU
 * (`PrimitiveOp.dataBlock`).
 */
export interface StringParam extends ParamBase {
  readonly type: 'string';
  readonly structural: false;
  readonly default: string;
  /** Most characters (code points). */
  readonly maxLength: number;
  /** Line breaks allowed (the inspector gives a text area). */
  readonly multiline: boolean;
}

/**
 * A list of points (format version 10): a curve's or a sweep's control
 * points, each [x, y, z] in the node's frame. Like a string, it is laid out
 * on the CPU (`dataBlock`), so adding, moving or deleting a point is a values
 * edit.
 */
export interface PointsParam extends ParamBase {
  readonly type: 'points';
  readonly structural: false;
  readonly default: readonly (readonly [number, number, number])[];
  readonly minPoints: number;
  readonly maxPoints: number;
  readonly unit: 'length';
}

export type ParamDecl = FloatParam | Vec3Param | EnumParam | BoolParam | IntParam | StringParam | PointsParam;

/** The type of a field: a 3D or a 2D signed distance field. */
export type FieldType = 'sdf3' | 'sdf2';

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
  option(name: string): string | boolean | number;
  /** Declares a helper the emitted code calls; it is emitted once per module. */
  require(req: Requirement): void;
}

export interface PrimitiveEmitContext extends EmitContext {
  /** The sample point in the node's local frame (vec3f, or vec2f for a 2D primitive). */
  readonly p: Expr;
  /** A code node's checked source (ops/code.ts); absent for every other op. */
  readonly code?: CodeProgram;
}

/**
 * What an imported mesh node's grid declares about itself (scene/meshGrid.ts
 * holds the samples): `size` samples per axis spanning the box `min`..`max`
 * (sample i at min + i (max - min) / (size - 1)), each value clamped to
 * ±`band`.
 */
export interface GridInfo {
  readonly size: readonly [number, number, number];
  readonly min: readonly [number, number, number];
  readonly max: readonly [number, number, number];
  readonly band: number;
}

/** What a node carries for an op whose field comes from the document (a code node, an imported mesh). */
export interface NodeCode {
  readonly source?: string;
  readonly params: ParamValues;
  readonly grid?: GridInfo;
}

/**
 * What a modifier's emitter works with. It returns the body of a wrapper
 * function in the WGSL subset of `ast/parse.ts`: the point `p` (at the
 * modifier's output, vec3f or vec2f), its runtime parameters as locals named
 * after them, and a call to `inner` (the wrapped field, taking the input
 * dimension's point and giving a `Sample`).
 */
export interface ModifierEmitContext {
  /** Dimension of the modifier's input field. */
  readonly dim: 2 | 3;
  /** Name of the wrapped field's function. */
  readonly inner: string;
  /** A structural parameter's value. */
  option(name: string): string | boolean | number;
  /** Declares a helper the body calls. */
  require(req: Requirement): void;
}

interface OpBase {
  readonly kind: string;
  readonly label: string;
  readonly description: string;
  readonly params: readonly ParamDecl[];
  readonly exactness: Exactness;
  /** Where the formula comes from. */
  readonly citation: string;
  /** When the declared exactness holds, if it needs conditions (shown in docs). */
  readonly exactnessNote?: string;
  /** Exactness for particular structural options, where it depends on them (a smooth kernel). */
  readonly exactnessFor?: (params: ParamValues) => Exactness;
}

/** A primitive: parameters in, a 3D or 2D distance field out. */
/** A ball: centre and radius. */
export interface Ball {
  readonly centre: readonly [number, number, number];
  readonly radius: number;
}

export interface PrimitiveOp extends OpBase {
  readonly category: 'primitive' | 'primitive2d';
  readonly signature: { readonly children: 'none'; readonly output: FieldType };
  /** Returns the distance expression (f32) at `ctx.p`. */
  readonly emit: (ctx: PrimitiveEmitContext) => Expr;
  /** Local-frame bounds (z = 0 for 2D), or null when unbounded (a plane). */
  readonly bounds: (params: ParamValues) => Aabb | null;
  /**
   * The field does not change when the point turns about the node origin (a
   * sphere, a circle), so codegen applies no rotation.
   */
  readonly isotropic?: boolean;
  /**
   * For an unbounded field that is linear in the point (a plane): its value at
   * a local point, so the field's range over a box is its range over the corners.
   * Region pruning uses it; other unbounded fields are never pruned.
   */
  readonly linearField?: (params: ParamValues, p: readonly [number, number, number]) => number;
  /**
   * Outside its bounds the field is at least this many times the distance to
   * them (claimed for a field that is not exact, checked in
   * tests/ops/claims.test.ts; an exact field is 1, one without this 0:
   * unknown). Pruning a smooth blend needs it: there a child changes the
   * result wherever its value, not its shape, comes within the blend's reach.
   */
  readonly outsideFactor?: (params: ParamValues) => number;
  /**
   * A ball inside the shape (local frame), so that near it the field is at
   * most the distance to the ball: region pruning bounds a child by it where
   * its box alone would say only "somewhere in here". Absent: not known.
   */
  readonly innerBall?: (params: ParamValues) => Ball;
  /** The field type a node gives where it depends on the node (a code node's source), not on the op alone. */
  readonly outputOf?: (node: NodeCode) => FieldType;
  /**
   * Its parameters are named by the document (a code node's inputs), not
   * declared here: codegen binds them to locals named `in_<name>`, so that no
   * name can meet one of its own, and cannot fold a scale into them (it
   * scales the point instead).
   */
  readonly documentParams?: true;
  /** Bounds that come from the node rather than its parameters (an imported mesh's grid box). */
  readonly nodeBounds?: (node: NodeCode) => Aabb | null;
  /**
   * Values its field reads that codegen computes from the node and the
   * document (an imported mesh's place in the grid atlas, codegen/atlas.ts),
   * never set by a person: packed like parameters, inlined in exports.
   */
  readonly derivedParams?: readonly ParamDecl[];
  /** Nodes of this kind come from a file (Import mesh…), not from the Add menu. */
  readonly fromFile?: true;
  /**
   * Its parameters are read on the CPU only and turned into words its field
   * reads (a text's string, font and layout: the glyph outlines and their
   * grid, text/block.ts). No parameter of it is in the node's signature or
   * its record: codegen packs this block into the values buffer (an export,
   * into the module's data table) and passes the word where it starts
   * as the derived parameter `dataAt`, so every change of them is a values
   * edit while the block fits the buffer.
   */
  readonly dataBlock?: (params: ParamValues) => Float32Array;
  /** Something a person should know about these values that does not stop the field (a character the font lacks): a warning. */
  readonly notice?: (params: ParamValues) => string | null;
}

/**
 * An instance of a component (scene/components/components.ts): a node that stands for
 * the component's definition with its own values for the component's
 * parameters. Codegen never sees one: instances are expanded first
 * (`expandedScene`), or in exports called as the component's function.
 */
export interface InstanceOp extends OpBase {
  readonly category: 'instance';
  readonly signature: { readonly children: 'none'; readonly output: 'component' };
}

/**
 * How a combiner's children may be gathered into loops, one loop per group of
 * children that share a structure (codegen/plan.ts):
 *  - `any`: every child folds into an accumulator that starts at `identity`
 *    (`outside`: nothing there, +far; `inside`: everything, -far).
 *  - `afterFirst`: the first child is the base, the rest fold onto it (the subtractions).
 *  - `positional`: each child has its own place (morph's two children).
 * `ordered`: the fold's result depends on the children's order (a smooth
 * blend of three is not the same in every order), so only consecutive
 * children of one signature group, and the fold keeps document order exactly.
 * Otherwise (min, max: union, intersection, a subtraction's cuts) children of
 * one signature group wherever they are.
 */
export type ChildGrouping =
  | { readonly kind: 'any'; readonly identity: 'outside' | 'inside'; readonly ordered: boolean }
  | { readonly kind: 'afterFirst'; readonly ordered: boolean }
  | { readonly kind: 'positional' };

/** A combiner folds its children's samples, group by group (see `ChildGrouping`). */
export interface CombinerOp extends OpBase {
  readonly category: 'combiner';
  /** Children and result share one field type, 3D or 2D (`same`). */
  readonly signature: {
    readonly children: 'field-list'; readonly minChildren: number; readonly maxChildren: number | null; readonly output: 'same';
  };
  /** Combines the accumulated sample with the next child's (both `Sample`). */
  readonly combine: (ctx: EmitContext, acc: Expr, next: Expr) => Expr;
  /**
   * The same fold step on distances alone (both f32): what `combine` gives as
   * `.d`, with no colour, id or finish work, for distance queries.
   */
  readonly combineDistance: (ctx: EmitContext, acc: Expr, next: Expr) => Expr;
  readonly grouping: ChildGrouping;
  /**
   * How far above the accumulated distance a child can still change the fold
   * (0 for min: a farther child never matters; null: everywhere, as for the
   * exponential blend). Absent: unknown, so nothing is pruned below this combiner.
   */
  readonly reach?: (params: ParamValues) => number | null;
  /** Bounds of the result from the children's bounds (null = unbounded). */
  readonly bounds: (params: ParamValues, children: readonly (Aabb | null)[]) => Aabb | null;
}

/**
 * A modifier turns one field into another. Stacked on a node, modifiers apply
 * in order to the node's own field (its primitive, or its combined children),
 * so a modifier wraps a whole subtree.
 */
export interface ModifierOp {
  readonly kind: string;
  readonly category: 'modifier';
  readonly label: string;
  readonly description: string;
  readonly params: readonly ParamDecl[];
  readonly exactness: Exactness;
  readonly exactnessNote?: string;
  readonly citation: string;
  /** Field types it accepts, and what it gives (`same` keeps the input type). */
  readonly signature: { readonly input: readonly FieldType[]; readonly output: FieldType | 'same' };
  /** The wrapper function's body (see `ModifierEmitContext`), ending in a return of a `Sample`. */
  readonly emit: (ctx: ModifierEmitContext) => string;
  /** Bounds of the result from the input's bounds (null = unbounded). */
  readonly bounds: (params: ParamValues, inner: Aabb | null) => Aabb | null;
  /**
   * The wrapper reads `extentMin` and `extentMax` (vec3f): the box `bounds` gives its result, in
   * its own frame, computed from the document's values like a parameter (±EXTENT_UNBOUNDED where
   * there is none). Distance bounds use it far from the shape, where the box is the nearer bound.
   */
  readonly readsExtent?: true;
  /** Problems with runtime values that make the result meaningless (a zero period). */
  readonly check?: (params: ParamValues) => string | null;
  /**
   * As for a primitive (`PrimitiveOp.dataBlock`): its parameters are laid
   * out on the CPU into words (a sweep's path), none of them is a local of
   * its body, which reads the block through the data table from the local
   * `dataAt` (f32, the quad where it starts).
   */
  readonly dataBlock?: (params: ParamValues) => Float32Array;
}

export type OpDecl = PrimitiveOp | CombinerOp | InstanceOp;
export type AnyOpDecl = OpDecl | ModifierOp;
export type OpCategory = OpDecl['category'];
