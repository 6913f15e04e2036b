import {
  call, div, float, ident, intrinsic, let_, mul, param, ret, sub, types as t,
} from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';

const pa = ident('pa');
const ba = ident('ba');
// max(dot(ba, ba), tiny) keeps a capsule whose ends coincide a sphere instead of NaN.
const sdCapsule = helperFn('sdCapsule', [], [param('p', t.vec3f), param('a', t.vec3f), param('b', t.vec3f), param('r', t.f32)], t.f32, [
  let_('pa', t.vec3f, sub(ident('p'), ident('a'))),
  let_('ba', t.vec3f, sub(ident('b'), ident('a'))),
  let_('h', t.f32, intrinsic('clamp', div(intrinsic('dot', pa, ba), intrinsic('max', intrinsic('dot', ba, ba), float(1e-12))), float(0), float(1))),
  ret(sub(intrinsic('length', sub(pa, mul(ba, ident('h')))), ident('r'))),
], 'Capsule: the segment a-b swept by a sphere of radius r (exact).');

export const capsule: PrimitiveOp = {
  kind: 'capsule',
  category: 'primitive',
  label: 'Capsule',
  description: 'A segment between two points, thickened by a radius.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    pointParam('a', 'End A', [0, -0.5, 0], 'First end of the segment, in the node frame.'),
    pointParam('b', 'End B', [0, 0.5, 0], 'Second end of the segment, in the node frame.'),
    lengthParam('radius', 'Radius', 0.25, 'Thickness around the segment.', [0, 1]),
  ],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdCapsule — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdCapsule);
    return call('sdCapsule', ctx.p, ctx.param('a'), ctx.param('b'), ctx.param('radius'));
  },
  innerBall: (p) => ({ centre: [...(p.a as [number, number, number])], radius: p.radius as number }),
  bounds: (params) => {
    const a = params.a as readonly number[];
    const b = params.b as readonly number[];
    const r = params.radius as number;
    const lo = [0, 1, 2].map((i) => Math.min(a[i]!, b[i]!) - r) as [number, number, number];
    const hi = [0, 1, 2].map((i) => Math.max(a[i]!, b[i]!) + r) as [number, number, number];
    return { min: lo, max: hi };
  },
};
