/**
 * Builders that keep each primitive module to its declaration: the helper it
 * calls, the arguments it passes, its bounds. Expression helpers for the
 * conversions the UI's units need (degrees to radians, an angle to the
 * sin/cos pair Quilez's formulas take).
 */
import { call, construct, float, intrinsic, mul, types as t, type Expr, type Requirement } from '../ast/index.ts';
import type { Aabb, EmitContext, Exactness, ParamDecl, ParamValues, PrimitiveOp } from './types.ts';

/** Degrees to radians. */
export function radians(deg: Expr): Expr {
  return mul(deg, float(Math.PI / 180));
}

/** vec2f(sin(a), cos(a)) for an angle in degrees. */
export function sinCos(deg: Expr): Expr {
  const r = radians(deg);
  return construct(t.vec2f, intrinsic('sin', r), intrinsic('cos', r));
}

export const iq = (fn: string, article = 'distfunctions'): string =>
  `Inigo Quilez, "${article === 'distfunctions' ? 'distance functions' : '2D distance functions'}", ${fn} — https://iquilezles.org/articles/${article}/`;

interface PrimitiveSpec {
  readonly kind: string;
  readonly label: string;
  readonly description: string;
  readonly params: readonly ParamDecl[];
  readonly exactness: Exactness;
  readonly exactnessNote?: string;
  readonly citation: string;
  readonly helper: Requirement;
  /** Arguments after the point, in the helper's order. */
  readonly args: (ctx: EmitContext) => Expr[];
  readonly bounds: (params: ParamValues) => Aabb | null;
  /** The field does not change when the point turns about the node origin. */
  readonly isotropic?: boolean;
  /** See PrimitiveOp.outsideFactor. */
  readonly outsideFactor?: (params: ParamValues) => number;
  /** See PrimitiveOp.innerBall. */
  readonly innerBall?: PrimitiveOp['innerBall'];
}

function define(spec: PrimitiveSpec, dim: 2 | 3): PrimitiveOp {
  const { helper, args, ...rest } = spec;
  return {
    ...rest,
    category: dim === 3 ? 'primitive' : 'primitive2d',
    signature: { children: 'none', output: dim === 3 ? 'sdf3' : 'sdf2' },
    emit: (ctx) => {
      ctx.require(helper);
      return call(helper.name, ctx.p, ...args(ctx));
    },
  };
}

/** A 3D primitive that calls one helper `(p: vec3f, ...args) -> f32`. */
export const primitive3d = (spec: PrimitiveSpec): PrimitiveOp => define(spec, 3);
/** A 2D primitive that calls one helper `(p: vec2f, ...args) -> f32`. */
export const primitive2d = (spec: PrimitiveSpec): PrimitiveOp => define(spec, 2);

/** A box symmetric about the origin. */
export function symmetricBox(x: number, y: number, z: number): Aabb {
  return { min: [-x, -y, -z], max: [x, y, z] };
}

/** The box around points, grown by r. */
export function pointsBox(points: readonly (readonly number[])[], r: number): Aabb {
  const min = [0, 1, 2].map((i) => Math.min(...points.map((p) => p[i]!)) - r) as [number, number, number];
  const max = [0, 1, 2].map((i) => Math.max(...points.map((p) => p[i]!)) + r) as [number, number, number];
  return { min, max };
}

/** Reads a float parameter. */
export const num = (params: ParamValues, name: string): number => params[name] as number;
/** Reads a vec3 parameter. */
export const v3 = (params: ParamValues, name: string): readonly [number, number, number] =>
  params[name] as readonly [number, number, number];

/** The box of a 2D shape symmetric about the origin (z = 0). */
export function flatBox(x: number, y: number): Aabb {
  return { min: [-x, -y, 0], max: [x, y, 0] };
}
