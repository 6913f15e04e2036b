import { call, ident, intrinsic, let_, member, param, ret, sub, types as t, vec3 } from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { extentsParam, lengthParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';
import { sdBox } from './box.ts';

const b = ident('b');
const rr = ident('rr');

// The rounding is clamped to the smallest half-extent so the outer size stays b.
const sdRoundBox = helperFn('sdRoundBox', [sdBox], [param('p', t.vec3f), param('b', t.vec3f), param('r', t.f32)], t.f32, [
  let_('rr', t.f32, intrinsic('min', ident('r'), intrinsic('min', member(b, 'x'), intrinsic('min', member(b, 'y'), member(b, 'z'))))),
  ret(sub(call('sdBox', ident('p'), sub(b, vec3(rr))), rr)),
], 'Box with outer half-extents b whose edges are rounded by radius r (exact).');

export const roundBox: PrimitiveOp = {
  kind: 'roundBox',
  category: 'primitive',
  label: 'Round box',
  description: 'A box with rounded edges; the half-extents give its outer size.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    extentsParam('halfExtents', 'Half extents', [0.5, 0.5, 0.5], 'Half the outer size along each local axis.'),
    lengthParam('radius', 'Rounding', 0.1, 'Radius of the rounded edges (at most the smallest half-extent).', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdRoundBox — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdRoundBox);
    return call('sdRoundBox', ctx.p, ctx.param('halfExtents'), ctx.param('radius'));
  },
  innerBall: (p) => ({ centre: [0, 0, 0], radius: Math.min(...(p.halfExtents as number[])) }),
  bounds: (params) => {
    const [x, y, z] = params.halfExtents as readonly number[];
    return { min: [-x!, -y!, -z!], max: [x!, y!, z!] };
  },
};
