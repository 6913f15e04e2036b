import {
  add, call, float, ident, intrinsic, let_, member, param, ret, sub, types as t, vec2,
} from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { lengthParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';

const p = ident('p');
const d = ident('d');
const sdCylinder = helperFn('sdCylinder', [], [param('p', t.vec3f), param('r', t.f32), param('h', t.f32)], t.f32, [
  let_('d', t.vec2f, sub(intrinsic('abs', vec2(intrinsic('length', member(p, 'xz')), member(p, 'y'))), vec2(ident('r'), ident('h')))),
  ret(add(
    intrinsic('min', intrinsic('max', member(d, 'x'), member(d, 'y')), float(0)),
    intrinsic('length', intrinsic('max', d, vec2(float(0)))),
  )),
], 'Capped cylinder along Y: radius r, half-height h (exact).');

export const cylinder: PrimitiveOp = {
  kind: 'cylinder',
  category: 'primitive',
  label: 'Cylinder',
  description: 'A capped cylinder standing on the local Y axis.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    lengthParam('radius', 'Radius', 0.4, 'Radius of the cylinder.'),
    lengthParam('halfHeight', 'Half height', 0.5, 'Half the height, from the centre to each cap.'),
  ],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdCappedCylinder — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdCylinder);
    return call('sdCylinder', ctx.p, ctx.param('radius'), ctx.param('halfHeight'));
  },
  innerBall: (p) => ({ centre: [0, 0, 0], radius: Math.min(p.radius as number, p.halfHeight as number) }),
  bounds: (params) => {
    const r = params.radius as number;
    const h = params.halfHeight as number;
    return { min: [-r, -h, -r], max: [r, h, r] };
  },
};
