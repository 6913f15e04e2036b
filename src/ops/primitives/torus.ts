import { call, ident, intrinsic, let_, member, param, ret, sub, types as t, vec2 } from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { lengthParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';

const p = ident('p');
const sdTorus = helperFn('sdTorus', [], [param('p', t.vec3f), param('major', t.f32), param('minor', t.f32)], t.f32, [
  let_('q', t.vec2f, vec2(sub(intrinsic('length', member(p, 'xz')), ident('major')), member(p, 'y'))),
  ret(sub(intrinsic('length', ident('q')), ident('minor'))),
], 'Torus in the XZ plane: ring radius major, tube radius minor (exact).');

export const torus: PrimitiveOp = {
  kind: 'torus',
  category: 'primitive',
  label: 'Torus',
  description: 'A ring lying in the local XZ plane.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    lengthParam('majorRadius', 'Ring radius', 0.5, 'From the centre to the middle of the tube.'),
    lengthParam('minorRadius', 'Tube radius', 0.15, 'Radius of the tube.', [0, 1]),
  ],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdTorus — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdTorus);
    return call('sdTorus', ctx.p, ctx.param('majorRadius'), ctx.param('minorRadius'));
  },
  innerBall: (p) => ({ centre: [p.majorRadius as number, 0, 0], radius: p.minorRadius as number }),
  bounds: (params) => {
    const R = params.majorRadius as number;
    const r = params.minorRadius as number;
    return { min: [-R - r, -r, -R - r], max: [R + r, r, R + r] };
  },
};
