/**
 * Parameter handles: points a person drags in the viewport, each writing one
 * parameter of a node or of one of its modifiers. A handle is declared here,
 * once per op, by where it sits in the node's local frame as a function of the
 * parameters, and how a dragged point turns back into the parameter's value:
 *
 * - `linear`: slides on a line, `origin + direction * value * per`; the value
 *   is the dragged point's distance along the line over `per`.
 * - `angle`: turns on a circle about `origin` in the plane of `from` and
 *   `toward`; the angle from `from` (radians) is `value * per` in degrees.
 * - `point`: a vec3 parameter that is itself a point (a capsule's ends), or
 *   one point (`item`) of a list of points.
 * - `points`: one `point` handle per point of a list (a curve's path),
 *   expanded for the values by `expandHandles`.
 *
 * Handles marked `onSurface` (the default for node ops) sit on the surface
 * they move at any parameter values, which tests/ops/handles.test.ts checks
 * against the CPU references; the editor's drag math lives in src/ui.
 */
import { latticeKinds } from './primitives/tpms.ts';
import type { ParamValues } from './types.ts';

export type HandleVec = readonly [number, number, number];
type At<T> = T | ((p: ParamValues) => T);

interface HandleBase {
  /** The parameter it writes (a float, or one component of a vec3 with `component`). */
  readonly param: string;
  /** Whether the handle lies on the node's own surface (default: true for node ops, false for modifiers). */
  readonly onSurface?: boolean;
  /** Whether the handle shows for these values (a repeat axis with period 0 has none). */
  readonly visible?: (p: ParamValues) => boolean;
}

export interface LinearHandle extends HandleBase {
  readonly type: 'linear';
  readonly component?: 0 | 1 | 2;
  readonly origin?: At<HandleVec>;
  readonly direction: At<HandleVec>;
  /** Local length per unit of the value (default 1): 0.5 where the parameter is a full width. */
  readonly per?: number;
}

export interface AngleHandle extends HandleBase {
  readonly type: 'angle';
  readonly origin?: At<HandleVec>;
  /** Where the angle is zero, and the way it grows (unit vectors at right angles). */
  readonly from: HandleVec;
  readonly toward: HandleVec;
  readonly radius: At<number>;
  /** Turn per degree of value (default 1). */
  readonly per?: number;
}

export interface PointHandle extends HandleBase {
  readonly type: 'point';
  /** Which point of a list of points it moves (absent: the parameter is one vec3). */
  readonly item?: number;
}

/** One point handle per point of a list parameter. */
export interface PointsHandle extends HandleBase {
  readonly type: 'points';
}

export type HandleDecl = LinearHandle | AngleHandle | PointHandle;

/** A handle as an op declares it: `points` stands for as many point handles as its list has points. */
export type DeclaredHandle = HandleDecl | PointsHandle;

/** The handles a node or modifier shows for its values: each `points` handle as one point handle per point. */
export function expandHandles(decls: readonly DeclaredHandle[], p: ParamValues): HandleDecl[] {
  return decls.flatMap((d): HandleDecl[] => {
    if (d.type !== 'points') return [d];
    const list = p[d.param];
    const n = Array.isArray(list) ? list.length : 0;
    return Array.from({ length: n }, (_, item) => ({ type: 'point', param: d.param, item, onSurface: d.onSurface ?? false, ...(d.visible ? { visible: d.visible } : {}) }));
  });
}

const DEG = Math.PI / 180;
const at = <T>(v: At<T> | undefined, p: ParamValues, fallback: T): T =>
  v === undefined ? fallback : typeof v === 'function' ? (v as (p: ParamValues) => T)(p) : v;
const ZERO: HandleVec = [0, 0, 0];

const add = (a: HandleVec, b: HandleVec): HandleVec => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub = (a: HandleVec, b: HandleVec): HandleVec => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale = (a: HandleVec, s: number): HandleVec => [a[0] * s, a[1] * s, a[2] * s];
const dot = (a: HandleVec, b: HandleVec): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: HandleVec): HandleVec => {
  const l = Math.hypot(...a);
  return l > 1e-12 ? scale(a, 1 / l) : [1, 0, 0];
};
const cross = (a: HandleVec, b: HandleVec): HandleVec => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** The handle's current value: a float, or the vec3 of a point handle. */
export function handleCurrent(h: HandleDecl, p: ParamValues): number | HandleVec {
  const v = p[h.param];
  if (h.type === 'point') return (h.item === undefined ? v : (v as readonly (readonly number[])[])[h.item]) as unknown as HandleVec;
  if (h.type === 'linear' && h.component !== undefined) return (v as readonly number[])[h.component]!;
  return v as number;
}

/** The line a linear handle slides on: its origin and unit direction, in the node's frame. */
export function handleLine(h: LinearHandle, p: ParamValues): { origin: HandleVec; direction: HandleVec } {
  return { origin: at(h.origin, p, ZERO), direction: normalize(at(h.direction, p, [1, 0, 0] as HandleVec)) };
}

/** The plane an angle handle turns in: centre, the zero direction, the direction it grows, and its radius. */
export function handleCircle(h: AngleHandle, p: ParamValues): { origin: HandleVec; from: HandleVec; toward: HandleVec; normal: HandleVec; radius: number } {
  return { origin: at(h.origin, p, ZERO), from: h.from, toward: h.toward, normal: cross(h.from, h.toward), radius: at(h.radius, p, 1) };
}

/** Where a handle sits in the node's local frame. */
export function handlePoint(h: HandleDecl, p: ParamValues): HandleVec {
  const v = handleCurrent(h, p);
  if (h.type === 'point') return v as HandleVec;
  if (h.type === 'linear') {
    const { origin, direction } = handleLine(h, p);
    return add(origin, scale(direction, (v as number) * (h.per ?? 1)));
  }
  const c = handleCircle(h, p);
  const a = (v as number) * (h.per ?? 1) * DEG;
  return add(c.origin, add(scale(c.from, c.radius * Math.cos(a)), scale(c.toward, c.radius * Math.sin(a))));
}

/**
 * The value a handle takes when dragged to `q` (a point already on its line,
 * plane or wherever the drag put it, in the node's frame). Angles come out in
 * (-180, 180] / per degrees; the editor unwraps them across a drag.
 */
export function handleValue(h: HandleDecl, p: ParamValues, q: HandleVec): number | HandleVec {
  if (h.type === 'point') return q;
  if (h.type === 'linear') {
    const { origin, direction } = handleLine(h, p);
    return dot(sub(q, origin), direction) / (h.per ?? 1);
  }
  const c = handleCircle(h, p);
  const d = sub(q, c.origin);
  return Math.atan2(dot(d, c.toward), dot(d, c.from)) / DEG / (h.per ?? 1);
}

// --- builders for the table below

type Opt = Partial<Omit<LinearHandle, 'type' | 'param' | 'direction'>>;
const X: HandleVec = [1, 0, 0], Y: HandleVec = [0, 1, 0], Z: HandleVec = [0, 0, 1];
const NX: HandleVec = [-1, 0, 0], NY: HandleVec = [0, -1, 0];
const along = (param: string, direction: At<HandleVec>, opt: Opt = {}): LinearHandle => ({ type: 'linear', param, direction, ...opt });
const extents = (param: string): LinearHandle[] => [X, Y, Z].map((d, i) => along(param, d, { component: i as 0 | 1 | 2 }));
const point = (param: string, onSurface = true): PointHandle => ({ type: 'point', param, onSurface });
const n = (p: ParamValues, k: string) => p[k] as number;
const v = (p: ParamValues, k: string) => p[k] as unknown as HandleVec;
/** A unit vector at right angles to b - a (in the plane with X or Z, whichever is less parallel). */
const perpendicular = (a: HandleVec, b: HandleVec): HandleVec => {
  const axis = normalize(sub(b, a));
  return normalize(cross(axis, Math.abs(axis[2]) < 0.9 ? Z : X));
};
/** A radius handle at the middle of a segment's side. */
const segmentRadius = (param: string, a = 'a', b = 'b'): LinearHandle =>
  along(param, (p) => perpendicular(v(p, a), v(p, b)), { origin: (p) => scale(add(v(p, a), v(p, b)), 0.5) });
const S2 = Math.SQRT1_2;
/** Point i of a list of points (the origin where there is none). */
const listPoint = (p: ParamValues, i: number, k = 'points'): HandleVec => ((p[k] as readonly HandleVec[] | undefined)?.[i] ?? ZERO);

/**
 * Handles by node op kind. Every primitive with a size parameter has at least
 * one (tests/ops/handles.test.ts checks it).
 */
export const opHandles: Readonly<Record<string, readonly DeclaredHandle[]>> = {
  // Up, right and back from the default view: clear of the gizmo's arrows, and across the view rather than at it.
  sphere: [along('radius', [1, 1, -1])],
  box: extents('halfExtents'),
  roundBox: [...extents('halfExtents'),
    // On the rounded edge between +X and +Y: the edge's corner moved in by r (1 - 1/sqrt 2) on both axes.
    along('radius', [-S2, -S2, 0], { origin: (p) => [v(p, 'halfExtents')[0], v(p, 'halfExtents')[1], 0], per: Math.SQRT2 - 1 })],
  boxFrame: [
    along('halfExtents', X, { component: 0, origin: (p) => [0, v(p, 'halfExtents')[1], 0] }),
    along('halfExtents', Y, { component: 1, origin: (p) => [0, 0, v(p, 'halfExtents')[2]] }),
    along('halfExtents', Z, { component: 2, origin: (p) => [v(p, 'halfExtents')[0], 0, 0] }),
  ],
  torus: [along('majorRadius', X, { origin: (p) => [0, n(p, 'minorRadius'), 0] }), along('minorRadius', X, { origin: (p) => [n(p, 'majorRadius'), 0, 0] })],
  cappedTorus: [
    along('majorRadius', Y, { origin: (p) => [0, 0, n(p, 'minorRadius')] }),
    along('minorRadius', Y, { origin: (p) => [0, n(p, 'majorRadius'), 0] }),
    { type: 'angle', param: 'aperture', origin: (p) => [0, 0, n(p, 'minorRadius')], from: Y, toward: X, radius: (p) => n(p, 'majorRadius') },
  ],
  link: [
    along('majorRadius', X, { origin: (p) => [n(p, 'minorRadius'), 0, 0] }),
    along('minorRadius', Z, { origin: (p) => [n(p, 'majorRadius'), 0, 0] }),
    along('halfLength', Y, { origin: (p) => [0, n(p, 'majorRadius') + n(p, 'minorRadius'), 0] }),
  ],
  infiniteCylinder: [along('radius', X)],
  cone: [
    along('height', NY),
    // Halfway down the side, at the cone's half-angle from -Y.
    { type: 'angle', param: 'angle', from: NY, toward: X, radius: (p) => n(p, 'height') / 2 / Math.cos(n(p, 'angle') * DEG) },
  ],
  infiniteCone: [{ type: 'angle', param: 'angle', from: NY, toward: X, radius: 0.5 }],
  plane: [along('height', (p) => v(p, 'normal'))],
  hexPrism: [along('radius', Y), along('halfLength', Z)],
  triPrism: [along('size', NY, { per: 0.5 }), along('halfLength', Z)],
  capsule: [point('a', false), point('b', false), segmentRadius('radius')],
  verticalCapsule: [along('halfHeight', Y, { origin: (p) => [0, n(p, 'radius'), 0] }), along('radius', X)],
  cylinder: [along('radius', X), along('halfHeight', Y)],
  cappedCylinder: [point('a'), point('b'), segmentRadius('radius')],
  roundedCylinder: [
    along('radius', X), along('halfHeight', Y),
    // On the rim's round: its corner (radius, half height) moved in by rb (1 - 1/sqrt 2) on both axes.
    along('rounding', [-S2, -S2, 0], { origin: (p) => [n(p, 'radius'), n(p, 'halfHeight'), 0], per: Math.SQRT2 - 1 }),
  ],
  cappedCone: [along('halfHeight', Y), along('bottomRadius', X, { origin: (p) => [0, -n(p, 'halfHeight'), 0] }), along('topRadius', Z, { origin: (p) => [0, n(p, 'halfHeight'), 0] })],
  cappedConeSegment: [
    point('a'), point('b'),
    along('radiusA', (p) => perpendicular(v(p, 'a'), v(p, 'b')), { origin: (p) => v(p, 'a') }),
    along('radiusB', (p) => perpendicular(v(p, 'a'), v(p, 'b')), { origin: (p) => v(p, 'b') }),
  ],
  solidAngle: [along('radius', Y), { type: 'angle', param: 'angle', from: Y, toward: X, radius: (p) => n(p, 'radius') / 2 }],
  cutSphere: [along('radius', Y), along('cutHeight', Y)],
  cutHollowSphere: [
    along('radius', NY, { origin: (p) => [0, -n(p, 'thickness'), 0] }),
    along('thickness', Y, { origin: (p) => [0, -n(p, 'radius'), 0] }),
  ],
  deathStar: [
    along('radius', NX),
    along('biteDistance', X, { origin: (p) => [-n(p, 'biteRadius'), 0, 0] }),
    along('biteRadius', [-Math.cos(30 * DEG), Math.sin(30 * DEG), 0], { origin: (p) => [n(p, 'biteDistance'), 0, 0] }),
  ],
  roundCone: [along('bottomRadius', NY),
    // Up and out at 45 degrees: above where the side touches the top sphere while the cone is less than 45 degrees steep.
    along('topRadius', [S2, S2, 0], { origin: (p) => [0, n(p, 'height'), 0] }), along('height', Y, { origin: (p) => [0, n(p, 'topRadius'), 0] })],
  roundConeSegment: [
    point('a', false), point('b', false),
    along('radiusA', (p) => normalize(sub(v(p, 'a'), v(p, 'b'))), { origin: (p) => v(p, 'a') }),
    along('radiusB', (p) => normalize(sub(v(p, 'b'), v(p, 'a'))), { origin: (p) => v(p, 'b') }),
  ],
  ellipsoid: extents('radii'),
  vesicaSegment: [point('a'), point('b'), segmentRadius('width')],
  rhombus: [
    along('halfWidth', X, { origin: (p) => [n(p, 'rounding'), 0, 0] }),
    along('halfDepth', Z, { origin: (p) => [0, 0, n(p, 'rounding')] }),
    along('halfHeight', Y),
  ],
  octahedron: [along('size', X)],
  pyramid: [along('height', Y), along('base', X, { per: 0.5 })],
  triangle: [point('a', false), point('b', false), point('c', false)],
  quad: [point('a', false), point('b', false), point('c', false), point('d', false)],
  tetrahedron: [along('radius', [1, 1, 1])],
  dodecahedron: [along('radius', [0, 0.5257311121, 0.8506508084])],
  icosahedron: [along('radius', [1, 1, 1])],
  // Lattices: the cell along x, the wall thickness as a bar up from half a cell along.
  ...Object.fromEntries(latticeKinds.map((k) => [k, [
    along('cell', X, { onSurface: false }),
    along('thickness', Y, { onSurface: false, origin: (p) => [n(p, 'cell') / 2, 0, 0] }),
  ]])),
  // 2D shapes, in their XY plane.
  circle: [along('radius', X)],
  rectangle: [along('halfWidth', X), along('halfHeight', Y)],
  roundedRectangle: [along('halfWidth', X), along('halfHeight', Y),
    along('radius', [-S2, -S2, 0], { origin: (p) => [n(p, 'halfWidth'), n(p, 'halfHeight'), 0], per: Math.SQRT2 - 1 })],
  equilateralTriangle: [along('size', X, { origin: (p) => [0, -n(p, 'size') / Math.sqrt(3), 0] })],
  isoscelesTriangle: [along('halfWidth', X), along('height', Y)],
  hexagon: [along('radius', Y)],
  regularPolygon: [along('radius', Y)],
  star: [along('radius', Y)],
  pie: [along('radius', Y), { type: 'angle', param: 'aperture', from: Y, toward: X, radius: (p) => n(p, 'radius') / 2 }],
  arc: [
    along('radius', Y, { origin: (p) => [0, n(p, 'thickness'), 0] }),
    along('thickness', NY, { origin: (p) => [0, n(p, 'radius'), 0] }),
    { type: 'angle', param: 'aperture', from: Y, toward: X, radius: (p) => n(p, 'radius') + n(p, 'thickness') },
  ],
  ring: [along('radius', X, { origin: (p) => [n(p, 'thickness'), 0, 0] }), along('thickness', NX, { origin: (p) => [n(p, 'radius'), 0, 0] })],
  vesica: [along('radius', X, { origin: (p) => [-n(p, 'offset'), 0, 0] })],
  roundedX: [along('size', [S2, S2, 0], { per: S2, origin: (p) => [n(p, 'thickness') * S2, n(p, 'thickness') * S2, 0] })],
  trapezoid: [
    along('bottomHalfWidth', X, { origin: (p) => [0, -n(p, 'halfHeight'), 0] }),
    along('topHalfWidth', X, { origin: (p) => [0, n(p, 'halfHeight'), 0] }),
    along('halfHeight', Y),
  ],
  parallelogram: [along('halfWidth', X), along('halfHeight', Y)],
  heart: [along('size', NY, { per: 0.5 })],
  cross: [along('armLength', X), along('armWidth', Y, { origin: (p) => [n(p, 'armLength'), 0, 0] })],
  // One em above the last line's baseline: dragging it up and down sizes the text (it is not on the outline).
  text: [along('size', Y, { onSurface: false })],
  // Each control point (on the path, not the tube's surface) and the radius at the first point, across the path.
  curve: [{ type: 'points', param: 'points', onSurface: false },
    along('radius', (p) => perpendicular(listPoint(p, 0), listPoint(p, 1)), { origin: (p) => listPoint(p, 0) })],
  // Combiners: the blend width as a bar up from the combiner's origin.
  ...Object.fromEntries(['smoothUnion', 'smoothIntersection', 'smoothSubtraction'].map((k) => [k, [along('k', Y, { onSurface: false })]])),
  infill: [along('wall', Y, { onSurface: false })],
  ...Object.fromEntries(['chamfer', 'stairs', 'columns'].flatMap((f) => ['Union', 'Intersection', 'Subtraction'].map((m) => [`${f}${m}`, [along('r', Y, { onSurface: false })]]))),
};

const positive = (param: string, i: number) => (p: ParamValues) => (p[param] as readonly number[])[i]! > 0;
const periodAxes = (param: string): LinearHandle[] =>
  [X, Y, Z].map((d, i) => along(param, d, { component: i as 0 | 1 | 2, visible: positive(param, i) }));

/** Handles by modifier kind; they sit in the frame of the node the modifier belongs to. */
export const modifierHandles: Readonly<Record<string, readonly DeclaredHandle[]>> = {
  elongate: [X, Y, Z].map((d, i) => along('extent', d, { component: i as 0 | 1 | 2 })),
  // A full turn of the dial is `amount` degrees: the twist one unit up, the bend one unit along.
  twist: [{ type: 'angle', param: 'amount', origin: [0, 1, 0], from: X, toward: [0, 0, -1], radius: 0.5 }],
  bend: [{ type: 'angle', param: 'amount', origin: [1, 0, 0], from: Y, toward: NX, radius: 0.5 }],
  repeat: periodAxes('period'),
  limitedRepeat: [X, Y, Z].map((d, i) => along('period', d, { component: i as 0 | 1 | 2 })),
  extrude: [along('halfHeight', Z)],
  // The wall as a bar up from the node origin (the surface is wherever the child puts it).
  shell: [along('thickness', Y)],
  revolve: [along('offset', X)],
  sweep: [{ type: 'points', param: 'points' }],
};
