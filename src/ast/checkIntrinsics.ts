/**
 * The types the checker (check.ts) reasons with, and the intrinsics a code
 * node may call: their arity, and the type each gives for its arguments'
 * types (spreading a scalar beside a vector where the rule says so).
 */
import { construct, intrinsic, types as T } from './factory.ts';
import type { Expr, Intrinsic, ScalarName, Type } from './nodes.ts';
import { printWgslType } from './printWgsl.ts';

/** An expression with its type. */
export type Typed = { e: Expr; t: Type };

/** A type as WGSL spells it, for messages. */
export const show = printWgslType;
export const same = (a: Type, b: Type): boolean => show(a) === show(b);
export const scalarOf = (name: ScalarName): Type => ({ kind: 'scalar', name });
export const elemOf = (t: Type): ScalarName | null => (t.kind === 'scalar' ? t.name : t.kind === 'vec' ? t.elem : t.kind === 'mat' ? 'f32' : null);
export const isNumeric = (t: Type): boolean => (t.kind === 'scalar' || t.kind === 'vec') && elemOf(t) !== 'bool';
export const isFloat = (t: Type): boolean => (t.kind === 'scalar' || t.kind === 'vec') && elemOf(t) === 'f32';
export const isInt = (t: Type): boolean => t.kind === 'scalar' && (t.name === 'i32' || t.name === 'u32');
export const withSize = (elem: ScalarName, size: number): Type => (size === 1 ? scalarOf(elem) : { kind: 'vec', size: size as 2 | 3 | 4, elem });
export const sizeOf = (t: Type): number => (t.kind === 'vec' ? t.size : 1);

/** The scalar type a whole-number literal beside a value of type t takes. */
export function scalarPart(t: Type): Type | null {
  const e = elemOf(t);
  return e === null || e === 'bool' ? null : scalarOf(e);
}

/** Arity and typing of the intrinsics a person may call. `splat`: scalars beside a vector are spread to it. */
export type Rule = { readonly arity: number; readonly kind: 'sameF' | 'sameN' | 'mix' | 'length' | 'dot' | 'cross' | 'normalize' | 'select'; readonly splat?: boolean };
export const rules: Partial<Record<Intrinsic, Rule>> = {
  ...Object.fromEntries(['sqrt', 'inverseSqrt', 'sin', 'cos', 'tan', 'asin', 'acos', 'exp', 'log', 'floor', 'ceil', 'fract', 'round', 'trunc', 'sign']
    .map((f) => [f, { arity: 1, kind: 'sameF' }])),
  abs: { arity: 1, kind: 'sameN' },
  min: { arity: 2, kind: 'sameN', splat: true }, max: { arity: 2, kind: 'sameN', splat: true }, clamp: { arity: 3, kind: 'sameN', splat: true },
  step: { arity: 2, kind: 'sameF', splat: true }, smoothstep: { arity: 3, kind: 'sameF', splat: true },
  pow: { arity: 2, kind: 'sameF', splat: true }, atan2: { arity: 2, kind: 'sameF', splat: true },
  mix: { arity: 3, kind: 'mix' },
  length: { arity: 1, kind: 'length' }, dot: { arity: 2, kind: 'dot' }, cross: { arity: 2, kind: 'cross' }, normalize: { arity: 1, kind: 'normalize' },
  select: { arity: 3, kind: 'select' },
};

/** The typed call of an intrinsic whose arguments are typed (`fail` says what is wrong, at the call). */
export function typeIntrinsic(fn: Intrinsic, rule: Rule, args: readonly Typed[], fail: (message: string) => never): Typed {
  const name = fn;
  const wantF = (t: Type) => { if (!isFloat(t)) fail(`${name} takes floats (f32 or vecNf), not a ${show(t)}`); };
  switch (rule.kind) {
    case 'sameF':
    case 'sameN': {
      const widest = args.reduce((w, a) => (sizeOf(a.t) > sizeOf(w.t) ? a : w)).t;
      const spread = args.map((a) => (rule.splat && a.t.kind === 'scalar' && widest.kind === 'vec' && a.t.name === widest.elem ? { e: construct(widest, a.e), t: widest } : a));
      for (const a of spread) {
        if (rule.kind === 'sameF') wantF(a.t);
        else if (!isNumeric(a.t)) fail(`${name} takes numbers, not a ${show(a.t)}`);
        if (!same(a.t, widest)) fail(`the arguments of ${name} must have one type; got ${args.map((x) => show(x.t)).join(', ')}`);
      }
      return { e: intrinsic(fn, ...spread.map((a) => a.e)), t: widest };
    }
    case 'mix': {
      const [a, b, t] = args as [Typed, Typed, Typed];
      const widest = sizeOf(a.t) >= sizeOf(b.t) ? a.t : b.t;
      const spread = [a, b].map((x) => (x.t.kind === 'scalar' && widest.kind === 'vec' ? { e: construct(widest, x.e), t: widest } : x));
      for (const x of spread) { wantF(x.t); if (!same(x.t, widest)) fail(`mix blends two values of one type; got ${show(a.t)} and ${show(b.t)}`); }
      wantF(t.t);
      if (!same(t.t, widest) && !same(t.t, T.f32)) fail(`mix's third argument is an f32 or a ${show(widest)}`);
      return { e: intrinsic('mix', spread[0]!.e, spread[1]!.e, t.e), t: widest };
    }
    case 'length':
      wantF(args[0]!.t);
      return { e: intrinsic('length', args[0]!.e), t: T.f32 };
    case 'normalize':
      if (args[0]!.t.kind !== 'vec' || args[0]!.t.elem !== 'f32') fail(`normalize takes a float vector, not a ${show(args[0]!.t)}`);
      return { e: intrinsic('normalize', args[0]!.e), t: args[0]!.t };
    case 'dot':
    case 'cross': {
      const [a, b] = args as [Typed, Typed];
      if (a.t.kind !== 'vec' || a.t.elem !== 'f32' || !same(a.t, b.t)) fail(`${name} takes two float vectors of one size; got ${show(a.t)} and ${show(b.t)}`);
      if (rule.kind === 'cross' && sizeOf(a.t) !== 3) fail('cross takes two vec3f');
      return { e: intrinsic(fn, a.e, b.e), t: rule.kind === 'dot' ? T.f32 : a.t };
    }
    case 'select': {
      // The parser put WGSL's (ifFalse, ifTrue, cond) into the AST's (cond, ifTrue, ifFalse).
      const [c, yes, no] = args as [Typed, Typed, Typed];
      if (!same(c.t, T.bool)) fail(`select's condition (its third argument) is a bool, not a ${show(c.t)}`);
      if (!same(yes.t, no.t)) fail(`select chooses between two values of one type; got ${show(no.t)} and ${show(yes.t)}`);
      return { e: intrinsic('select', c.e, yes.e, no.e), t: yes.t };
    }
  }
}
