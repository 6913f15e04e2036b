import {
  add, call, float, ident, intrinsic, let_, member, param, ret, sub, types as t, vec3,
} from '../../ast/index.ts';
import { helperFn } from '../helper.ts';
import { extentsParam } from '../params.ts';
import type { PrimitiveOp } from '../types.ts';

const q = ident('q');
const maxComponent = intrinsic('max', member(q, 'x'), intrinsic('max', member(q, 'y'), member(q, 'z')));

/** Box with half-extents b (exact). */
export const sdBox = helperFn('sdBox', [], [param('p', t.vec3f), param('b', t.vec3f)], t.f32, [
  let_('q', t.vec3f, sub(intrinsic('abs', ident('p')), ident('b'))),
  ret(add(intrinsic('length', intrinsic('max', q, vec3(float(0)))), intrinsic('min', maxComponent, float(0)))),
], 'Box with half-extents b at the origin (exact).');

export const box: PrimitiveOp = {
  kind: 'box',
  category: 'primitive',
  label: 'Box',
  description: 'An axis-aligned box in the node frame, given by its half-extents.',
  signature: { children: 'none', output: 'sdf3' },
  params: [extentsParam('halfExtents', 'Half extents', [0.5, 0.5, 0.5], 'Half the size along each local axis.')],
  exactness: 'exact',
  citation: 'Inigo Quilez, "distance functions", sdBox — https://iquilezles.org/articles/distfunctions/',
  emit: (ctx) => {
    ctx.require(sdBox);
    return call('sdBox', ctx.p, ctx.param('halfExtents'));
  },
  innerBall: (p) => ({ centre: [0, 0, 0], radius: Math.min(...(p.halfExtents as number[])) }),
  bounds: (params) => {
    const [x, y, z] = params.halfExtents as readonly number[];
    return { min: [-x!, -y!, -z!], max: [x!, y!, z!] };
  },
};
