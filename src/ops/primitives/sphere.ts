import { call, ident, intrinsic, param, ret, sub, types as t } from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { lengthParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';

const sdSphere = helperFn('sdSphere', [], [param('p', t.vec3f), param('r', t.f32)], t.f32, [
  ret(sub(intrinsic('length', ident('p')), ident('r'))),
], 'Sphere of radius r at the origin (exact).');

export const sphere: PrimitiveOp = {
  kind: 'sphere',
  category: 'primitive',
  label: 'Sphere',
  description: 'A sphere centred on the node origin.',
  signature: { children: 'none', output: 'sdf3' },
  params: [lengthParam('radius', 'Radius', 0.5, 'Distance from the centre to the surface.')],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdSphere — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdSphere);
    return call('sdSphere', ctx.p, ctx.param('radius'));
  },
  isotropic: true,
  innerBall: (p) => ({ centre: [0, 0, 0], radius: p.radius as number }),
  bounds: (params) => {
    const r = params.radius as number;
    return { min: [-r, -r, -r], max: [r, r, r] };
  },
};
