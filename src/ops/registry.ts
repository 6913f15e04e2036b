/**
 * The op registry: every op Isoform knows, by kind. Each entry's `kind` must
 * equal its key, and each must be a complete declaration, or this file fails
 * to compile.
 */
import { box } from './primitives/box.ts';
import { capsule } from './primitives/capsule.ts';
import { cylinder } from './primitives/cylinder.ts';
import { plane } from './primitives/plane.ts';
import { roundBox } from './primitives/roundBox.ts';
import { sphere } from './primitives/sphere.ts';
import { torus } from './primitives/torus.ts';
import { intersection } from './combiners/intersection.ts';
import { smoothIntersection, smoothSubtraction, smoothUnion } from './combiners/smooth.ts';
import { subtraction } from './combiners/subtraction.ts';
import { union } from './combiners/union.ts';
import type { OpCategory, OpDecl, ParamDecl, ParamValue } from './types.ts';

const declarations = {
  sphere, box, roundBox, torus, capsule, cylinder, plane,
  union, intersection, subtraction, smoothUnion, smoothIntersection, smoothSubtraction,
} as const;

export type OpKind = keyof typeof declarations;

type KindsMatchKeys = { [K in OpKind]: OpDecl & { kind: K } };

/** All ops by kind. */
export const ops: Readonly<KindsMatchKeys> = declarations as unknown as KindsMatchKeys;

for (const [key, op] of Object.entries(declarations)) {
  if (op.kind !== key) throw new Error(`op registered as "${key}" declares kind "${op.kind}"`);
}

export const opKinds = Object.keys(declarations) as OpKind[];

export function isOpKind(kind: string): kind is OpKind {
  return Object.prototype.hasOwnProperty.call(declarations, kind);
}

/** The declaration of a kind; throws for unknown kinds (validate documents first). */
export function getOp(kind: string): OpDecl {
  if (!isOpKind(kind)) throw new Error(`unknown op kind "${kind}"`);
  return ops[kind];
}

export const categoryLabels: Readonly<Record<OpCategory, string>> = {
  primitive: 'Primitives',
  combiner: 'Combiners',
};

/** Ops of one category, in registry order (for menus). */
export function opsInCategory(category: OpCategory): OpDecl[] {
  return opKinds.map((k) => ops[k] as OpDecl).filter((op) => op.category === category);
}

/** Default values for every parameter of an op. */
export function defaultParams(op: OpDecl): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const p of op.params) out[p.name] = p.default;
  return out;
}

export function findParam(op: OpDecl, name: string): ParamDecl | undefined {
  return op.params.find((p) => p.name === name);
}
