import { call, ident, intrinsic, param, ret, sub, types as t } from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import type { PrimitiveOp } from '../types.ts';

const sdPlane = helperFn('sdPlane', [], [param('p', t.vec3f), param('n', t.vec3f), param('h', t.f32)], t.f32, [
  ret(sub(intrinsic('dot', ident('p'), intrinsic('normalize', ident('n'))), ident('h'))),
], 'Infinite plane with normal n at signed height h along it (exact).');

export const plane: PrimitiveOp = {
  kind: 'plane',
  category: 'primitive',
  label: 'Plane',
  description: 'An infinite plane; everything on the far side of the normal is inside.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    {
      name: 'normal', label: 'Normal', type: 'vec3', structural: false, default: [0, 1, 0], nonZero: true, unit: 'none',
      help: 'Direction the plane faces (normalised in the shader).',
    },
    {
      name: 'height', label: 'Height', type: 'float', structural: false, default: 0, range: [-2, 2], step: 0.01, unit: 'length',
      help: 'Signed distance of the plane from the node origin, along the normal.',
    },
  ],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdPlane — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdPlane);
    return call('sdPlane', ctx.p, ctx.param('normal'), ctx.param('height'));
  },
  bounds: () => null,
  linearField: (params, p) => {
    const n = params.normal as readonly number[];
    const len = Math.hypot(n[0]!, n[1]!, n[2]!) || 1;
    return (p[0] * n[0]! + p[1] * n[1]! + p[2] * n[2]!) / len - (params.height as number);
  },
};
