/**
 * The op registry: every op Isoform knows, by kind. Each entry's `kind` must
 * equal its key, and each must be a complete declaration, or this file fails
 * to compile. Node ops (primitives, 2D shapes, combiners) and modifiers are
 * separate tables: a node's kind is one, the entries of its modifier stack the other.
 */
import { sphere } from './primitives/sphere.ts';
import { box } from './primitives/box.ts';
import { roundBox } from './primitives/roundBox.ts';
import { boxFrame } from './primitives/boxFrame.ts';
import { torus } from './primitives/torus.ts';
import { cappedTorus } from './primitives/cappedTorus.ts';
import { link } from './primitives/link.ts';
import { infiniteCylinder } from './primitives/infiniteCylinder.ts';
import { cone } from './primitives/cone.ts';
import { infiniteCone } from './primitives/infiniteCone.ts';
import { plane } from './primitives/plane.ts';
import { hexPrism } from './primitives/hexPrism.ts';
import { triPrism } from './primitives/triPrism.ts';
import { capsule } from './primitives/capsule.ts';
import { verticalCapsule } from './primitives/verticalCapsule.ts';
import { cylinder } from './primitives/cylinder.ts';
import { cappedCylinder } from './primitives/cappedCylinder.ts';
import { roundedCylinder } from './primitives/roundedCylinder.ts';
import { cappedCone } from './primitives/cappedCone.ts';
import { cappedConeSegment } from './primitives/cappedConeSegment.ts';
import { solidAngle } from './primitives/solidAngle.ts';
import { cutSphere } from './primitives/cutSphere.ts';
import { cutHollowSphere } from './primitives/cutHollowSphere.ts';
import { deathStar } from './primitives/deathStar.ts';
import { roundCone } from './primitives/roundCone.ts';
import { roundConeSegment } from './primitives/roundConeSegment.ts';
import { ellipsoid } from './primitives/ellipsoid.ts';
import { vesicaSegment } from './primitives/vesicaSegment.ts';
import { rhombus } from './primitives/rhombus.ts';
import { octahedron } from './primitives/octahedron.ts';
import { pyramid } from './primitives/pyramid.ts';
import { triangle } from './primitives/triangle.ts';
import { quad } from './primitives/quad.ts';
import { tetrahedron } from './primitives/tetrahedron.ts';
import { dodecahedron } from './primitives/dodecahedron.ts';
import { icosahedron } from './primitives/icosahedron.ts';
import { gyroid, lidinoid, neovius, schwarzD, schwarzP } from './primitives/tpms.ts';
import { code } from './code.ts';
import { mesh } from './primitives/mesh.ts';
import { instance } from './instance.ts';
import { infill } from './combiners/infill.ts';
import { circle } from './shapes2d/circle.ts';
import { rectangle } from './shapes2d/rectangle.ts';
import { roundedRectangle } from './shapes2d/roundedRectangle.ts';
import { equilateralTriangle } from './shapes2d/equilateralTriangle.ts';
import { isoscelesTriangle } from './shapes2d/isoscelesTriangle.ts';
import { hexagon } from './shapes2d/hexagon.ts';
import { regularPolygon } from './shapes2d/regularPolygon.ts';
import { star } from './shapes2d/star.ts';
import { pie } from './shapes2d/pie.ts';
import { arc } from './shapes2d/arc.ts';
import { ring } from './shapes2d/ring.ts';
import { vesica } from './shapes2d/vesica.ts';
import { roundedX } from './shapes2d/roundedX.ts';
import { trapezoid } from './shapes2d/trapezoid.ts';
import { parallelogram } from './shapes2d/parallelogram.ts';
import { heart } from './shapes2d/heart.ts';
import { cross } from './shapes2d/cross.ts';
import { intersection } from './combiners/intersection.ts';
import { smoothIntersection, smoothSubtraction, smoothUnion } from './combiners/smooth.ts';
import { subtraction } from './combiners/subtraction.ts';
import { union } from './combiners/union.ts';
import { xor } from './combiners/xor.ts';
import { morph } from './combiners/morph.ts';
import {
  chamferIntersection, chamferSubtraction, chamferUnion, columnsIntersection, columnsSubtraction, columnsUnion,
  stairsIntersection, stairsSubtraction, stairsUnion,
} from './combiners/hgCombiners.ts';
import { round } from './modifiers/round.ts';
import { onion } from './modifiers/onion.ts';
import { elongate } from './modifiers/elongate.ts';
import { twist } from './modifiers/twist.ts';
import { bend } from './modifiers/bend.ts';
import { repeat } from './modifiers/repeat.ts';
import { limitedRepeat } from './modifiers/limitedRepeat.ts';
import { polarRepeat } from './modifiers/polarRepeat.ts';
import { mirror } from './modifiers/mirror.ts';
import { scale } from './modifiers/scale.ts';
import { invert } from './modifiers/invert.ts';
import { displace } from './modifiers/displace.ts';
import { shell } from './modifiers/shell.ts';
import { extrude } from './modifiers/extrude.ts';
import { text } from './shapes2d/text.ts';
import { curve } from './primitives/curve.ts';
import { sweep } from './modifiers/sweep.ts';
import { revolve } from './modifiers/revolve.ts';
import type { AnyOpDecl, ModifierOp, OpCategory, OpDecl, ParamDecl, ParamValue, PrimitiveOp } from './types.ts';

const declarations = {
  sphere, box, roundBox, boxFrame, torus, cappedTorus, link, infiniteCylinder, cone, infiniteCone, plane,
  hexPrism, triPrism, capsule, verticalCapsule, cylinder, cappedCylinder, roundedCylinder, cappedCone,
  cappedConeSegment, solidAngle, cutSphere, cutHollowSphere, deathStar, roundCone, roundConeSegment,
  ellipsoid, vesicaSegment, rhombus, octahedron, pyramid, triangle, quad, tetrahedron, dodecahedron,
  icosahedron, gyroid, schwarzP, schwarzD, neovius, lidinoid, curve, code, mesh,
  circle, rectangle, roundedRectangle, equilateralTriangle, isoscelesTriangle, hexagon, regularPolygon, star,
  pie, arc, ring, vesica, roundedX, trapezoid, parallelogram, heart, cross, text,
  union, intersection, subtraction, xor, smoothUnion, smoothIntersection, smoothSubtraction, chamferUnion,
  chamferIntersection, chamferSubtraction, stairsUnion, stairsIntersection, stairsSubtraction, columnsUnion,
  columnsIntersection, columnsSubtraction, morph, infill, instance,
} as const;

const modifierDeclarations = {
  round, onion, shell, elongate, twist, bend, repeat, limitedRepeat, polarRepeat, mirror, scale, invert, displace,
  extrude, revolve, sweep,
} as const;

export type OpKind = keyof typeof declarations;
export type ModifierKind = keyof typeof modifierDeclarations;

type KindsMatchKeys = { [K in OpKind]: OpDecl & { kind: K } };
type ModifierKindsMatchKeys = { [K in ModifierKind]: ModifierOp & { kind: K } };

/** All node ops by kind. */
export const ops: Readonly<KindsMatchKeys> = declarations as unknown as KindsMatchKeys;
/** All modifiers by kind. */
export const modifiers: Readonly<ModifierKindsMatchKeys> = modifierDeclarations as unknown as ModifierKindsMatchKeys;

for (const [key, op] of [...Object.entries(declarations), ...Object.entries(modifierDeclarations)]) {
  if (op.kind !== key) throw new Error(`op registered as "${key}" declares kind "${op.kind}"`);
}

export const opKinds = Object.keys(declarations) as OpKind[];
export const modifierKinds = Object.keys(modifierDeclarations) as ModifierKind[];

export function isOpKind(kind: string): kind is OpKind {
  return Object.prototype.hasOwnProperty.call(declarations, kind);
}

export function isModifierKind(kind: string): kind is ModifierKind {
  return Object.prototype.hasOwnProperty.call(modifierDeclarations, kind);
}

/** The declaration of a node kind; throws for unknown kinds (validate documents first). */
export function getOp(kind: string): OpDecl {
  if (!isOpKind(kind)) throw new Error(`unknown op kind "${kind}"`);
  return ops[kind];
}

/** The declaration of a modifier kind; throws for unknown kinds. */
export function getModifier(kind: string): ModifierOp {
  if (!isModifierKind(kind)) throw new Error(`unknown modifier kind "${kind}"`);
  return modifiers[kind];
}

export const categoryLabels: Readonly<Record<OpCategory | 'modifier', string>> = {
  primitive: 'Primitives',
  primitive2d: '2D shapes',
  combiner: 'Combiners',
  instance: 'Components',
  modifier: 'Modifiers',
};

/** Ops of one category, in registry order (for menus). */
export function opsInCategory(category: OpCategory): OpDecl[] {
  return opKinds.map((k) => ops[k] as OpDecl).filter((op) => op.category === category);
}

/** Every declaration, node ops first, then modifiers (for docs and the CLI). */
export function allDeclarations(): AnyOpDecl[] {
  return [...opKinds.map((k) => ops[k] as AnyOpDecl), ...modifierKinds.map((k) => modifiers[k] as AnyOpDecl)];
}

/**
 * The CPU layout of an op or modifier whose parameters become a block of
 * words its field reads (a text, a curve, a sweep: `dataBlock`), or undefined
 * for every other one.
 */
export function dataBlockOf(op: OpDecl | ModifierOp): PrimitiveOp['dataBlock'] {
  return op.category === 'primitive' || op.category === 'primitive2d' || op.category === 'modifier' ? op.dataBlock : undefined;
}

/** Default values for every parameter of an op or modifier. */
export function defaultParams(op: { readonly params: readonly ParamDecl[] }): Record<string, ParamValue> {
  const out: Record<string, ParamValue> = {};
  for (const p of op.params) out[p.name] = p.default;
  return out;
}

export function findParam(op: { readonly params: readonly ParamDecl[] }, name: string): ParamDecl | undefined {
  return op.params.find((p) => p.name === name);
}
