import { numberParam } from '../params.ts';
import { modifier, only3d } from './define.ts';

export const bend = modifier({
  kind: 'bend',
  category: 'modifier',
  label: 'Bend',
  description: 'Bends the shape in its XY plane, more the farther along X.',
  params: [{ ...numberParam('amount', 'Bend', 30, 'Degrees of turn per unit along X.', -720, 720, [-180, 180], 1), unit: 'degrees' }],
  // The bend's Jacobian is a rotation times I + k r u e_x^T (r = |p.xy|, u a unit vector, k in radians per
  // unit), which stretches by at most 1 + k r. Along the way to the nearest surface r stays below
  // |p.xy| + |d|, so d / (1 + k (|p.xy| + |d|)) is a distance bound: safe to march.
  exactness: 'bound',
  exactnessNote: 'the inner distance is divided by the bend\'s largest stretch between the point and the surface, so it is a bound; a strong bend marches in shorter steps',
  citation: 'Inigo Quilez, "distance functions", opCheapBend — https://iquilezles.org/articles/distfunctions/',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => `
    let a: f32 = amount * 0.01745329252 * p.x;
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    var res: Sample = ${ctx.inner}(vec3f(c * p.x - s * p.y, s * p.x + c * p.y, p.z));
    res.d = res.d / (1.0 + abs(amount * 0.01745329252) * (length(p.xy) + abs(res.d)));
    return res;`,
  bounds: () => null,
});
