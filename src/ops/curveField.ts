/**
 * The shader side of paths (curvePath.ts holds the CPU side and the block's
 * layout): the nearest point of a block's segments to p, for the `curve`
 * primitive's tube and the `sweep` modifier's frame. Segments are lines and
 * quadratic Béziers, whose nearest point has a closed form (the roots of a
 * cubic, after Inigo Quilez's sdBezier, here in 3D); a ball around each
 * segment skips it where it cannot be nearer than one found already.
 */
import {
  add, assign, binary, call, construct, float, fnDecl, for_, ident, if_, int, intrinsic, let_, member, mul, param, requirement, ret, sub, types, var_,
  type Expr, type Requirement,
} from '../ast/index.ts';
import { DATA_QUAD, dataQuadRequirement } from './dataTable.ts';
import { bezierRoots } from './bezier.ts';
import { wgslHelper } from './helper.ts';
import { PATH_HEADER_QUADS, PATH_SEGMENT_QUADS } from './curvePath.ts';

const nearestT = wgslHelper(
  'The parameter of the point of the quadratic Bézier a-b-c nearest p (kind 1), or of the line a-c (kind 0): the closed form '
  + 'of the cubic whose roots are where p - B(t) is at right angles to the curve, with both ends as candidates.',
  `
fn curveNearestT(p: vec3f, a: vec3f, b: vec3f, c: vec3f, kind: f32) -> f32 {
  let ca: vec3f = c - a;
  let lineT: f32 = clamp(dot(p - a, ca) / max(dot(ca, ca), 1e-30), 0.0, 1.0);${bezierRoots('vec3f')}
  let e0: vec3f = dd + (cc + bb * t0) * t0;
  let e1: vec3f = dd + (cc + bb * t1) * t1;
  let e2: vec3f = dd + (cc + bb * t2) * t2;
  let pick12: f32 = select(t1, t2, dot(e2, e2) < dot(e1, e1));
  var best: f32 = select(pick12, t0, hh >= 0.0);
  let eb: vec3f = dd + (cc + bb * best) * best;
  var bd: f32 = dot(eb, eb);
  let endC: vec3f = c - p;
  if (dot(dd, dd) < bd) {
    best = 0.0;
    bd = dot(dd, dd);
  }
  if (dot(endC, endC) < bd) {
    best = 1.0;
  }
  return select(lineT, best, kind > 0.5);
}`,
);

const pointAt = wgslHelper(
  'The point of the quadratic Bézier a-b-c at t (a line where b is the middle of a-c).',
  `
fn curvePointAt(a: vec3f, b: vec3f, c: vec3f, t: f32) -> vec3f {
  let s: f32 = 1.0 - t;
  return a * (s * s) + b * (2.0 * s * t) + c * (t * t);
}`,
);

const segmentNearest = wgslHelper(
  'The distance from p to the path segment whose quads start at k, less the most it lies from what it stands for (a piece of a '
  + 'cubic: so a bound), and its parameter there.',
  `
fn curveSegmentNearest(p: vec3f, k: u32) -> vec2f {
  let q0: vec4f = ${DATA_QUAD}(k);
  let q1: vec4f = ${DATA_QUAD}(k + 1u);
  let q2: vec4f = ${DATA_QUAD}(k + 2u);
  let t: f32 = curveNearestT(p, q0.xyz, q1.xyz, q2.xyz, q0.w);
  return vec2f(length(p - curvePointAt(q0.xyz, q1.xyz, q2.xyz, t)) - q1.w, t);
}`,
  [dataQuadRequirement, nearestT, pointAt],
);

const { u32, f32, vec3f, vec4f } = types;
const u = (n: number): Expr => int(n, true);
const id = ident;
const Q = (i: Expr): Expr => call(DATA_QUAD, i);
const segmentAt = (): Expr => add(add(id('at'), u(PATH_HEADER_QUADS)), mul(u(PATH_SEGMENT_QUADS), id('i')));
/** Whether the ball around segment k can hold a point nearer than `best`. */
const ballCloser = (best: string): Expr => {
  return binary('<', sub(intrinsic('length', sub(id('p'), member(id('ball'), 'xyz'))), member(id('ball'), 'w')), id(best));
};

/** pathDistance(p, at): the least distance from p to the path whose block starts at quad `at` (a bound where it follows a cubic). */
export const pathDistance: Requirement = requirement('pathDistance', [dataQuadRequirement, segmentNearest], () => [
  fnDecl('pathDistance', [param('p', vec3f), param('at', u32)], f32, [
    let_('count', u32, construct(u32, member(Q(id('at')), 'x'))),
    var_('best', f32, float(1e20)),
    for_('i', u32, u(0), id('count'), [
      let_('k', u32, segmentAt()),
      let_('ball', vec4f, Q(add(id('k'), u(3)))),
      if_(ballCloser('best'), [assign(id('best'), intrinsic('min', id('best'), member(call('curveSegmentNearest', id('p'), id('k')), 'x')))]),
    ]),
    ret(id('best')),
  ], 'The distance from p to a path (its block of words starts at `at`): the least over its segments, each skipped where its ball is farther than the best so far.'),
]);

const frameAt = wgslHelper(
  'Where p is in the frame of the path segment whose quads start at k, at its parameter t: (across, up, beyond the end, twist stretch '
  + 'per unit of radius). Across and up are in the plane at right angles to the path, turned by the twist; up is the kept direction '
  + 'there (keep.w = 1) unless the path runs along it, else the carried one; beyond is how far past an open end p lies (-1e20 '
  + 'elsewhere); the stretch is the twist rate over 1 - curvature × radius.',
  `
fn pathFrameAt(p: vec3f, k: u32, t: f32, header: vec4f, keep: vec4f, first: bool, last: bool) -> vec4f {
  let q0: vec4f = ${DATA_QUAD}(k);
  let q1: vec4f = ${DATA_QUAD}(k + 1u);
  let q2: vec4f = ${DATA_QUAD}(k + 2u);
  let q4: vec4f = ${DATA_QUAD}(k + 4u);
  let q5: vec4f = ${DATA_QUAD}(k + 5u);
  let a: vec3f = q0.xyz;
  let b: vec3f = q1.xyz;
  let c: vec3f = q2.xyz;
  let d1: vec3f = (b - a) * (2.0 * (1.0 - t)) + (c - b) * (2.0 * t);
  let chord: vec3f = c - a;
  let dir: vec3f = select(chord, d1, dot(d1, d1) > 1e-20);
  let tangent: vec3f = dir / max(length(dir), 1e-20);
  let carried: vec3f = q4.xyz + (q5.xyz - q4.xyz) * t;
  let kept: vec3f = keep.xyz - tangent * dot(keep.xyz, tangent);
  let keeps: bool = keep.w > 0.5 && dot(kept, kept) > 1e-6;
  let toward: vec3f = select(carried, keep.xyz, keeps);
  let square: vec3f = toward - tangent * dot(toward, tangent);
  let up: vec3f = square / max(length(square), 1e-20);
  let across: vec3f = cross(tangent, up);
  let d: vec3f = p - curvePointAt(a, b, c, t);
  let angle: f32 = header.z * (q4.w + t * q5.w);
  let x0: f32 = dot(d, across);
  let y0: f32 = dot(d, up);
  let cs: f32 = cos(angle);
  let sn: f32 = sin(angle);
  let open: bool = header.w > 0.5;
  let along: f32 = dot(d, tangent);
  var beyond: f32 = -1e20;
  if (open && first && t <= 0.0) {
    beyond = -along;
  }
  if (open && last && t >= 1.0) {
    beyond = along;
  }
  let d2: vec3f = (a - 2.0 * b + c) * 2.0;
  let speed: f32 = max(length(d1), 1e-20);
  let curvature: f32 = select(0.0, length(cross(d1, d2)) / (speed * speed * speed), q0.w > 0.5);
  let rho: f32 = length(vec2f(x0, y0));
  let stretch: f32 = abs(header.z) / max(1.0 - curvature * rho, 0.1);
  return vec4f(cs * x0 + sn * y0, -sn * x0 + cs * y0, beyond, stretch);
}`,
  [dataQuadRequirement, pointAt],
);

/**
 * pathFrame(p, at): p in the frame of its nearest point on the path whose
 * block starts at `at` (see pathFrameAt): what the sweep evaluates its
 * profile at.
 */
export const pathFrame: Requirement = requirement('pathFrame', [dataQuadRequirement, segmentNearest, frameAt], () => [
  fnDecl('pathFrame', [param('p', vec3f), param('at', u32)], vec4f, [
    let_('header', vec4f, Q(id('at'))),
    let_('count', u32, construct(u32, member(id('header'), 'x'))),
    var_('best', f32, float(1e20)),
    var_('bestI', u32, u(0)),
    var_('bestT', f32, float(0)),
    for_('i', u32, u(0), id('count'), [
      let_('k', u32, segmentAt()),
      let_('ball', vec4f, Q(add(id('k'), u(3)))),
      if_(ballCloser('best'), [
        let_('hit', types.vec2f, call('curveSegmentNearest', id('p'), id('k'))),
        if_(binary('<', member(id('hit'), 'x'), id('best')), [
          assign(id('best'), member(id('hit'), 'x')),
          assign(id('bestI'), id('i')),
          assign(id('bestT'), member(id('hit'), 'y')),
        ]),
      ]),
    ]),
    ret(call('pathFrameAt', id('p'), add(add(id('at'), u(PATH_HEADER_QUADS)), mul(u(PATH_SEGMENT_QUADS), id('bestI'))), id('bestT'), id('header'), Q(add(id('at'), u(1))),
      binary('==', id('bestI'), u(0)), binary('==', add(id('bestI'), u(1)), id('count')))),
  ], 'Where p is in the frame of the nearest point of a path (its block of words starts at `at`): across, up, beyond an open end, twist stretch.'),
]);
