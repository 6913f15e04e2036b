import { numberParam } from '../params.ts';
import { aroundZ, modifier, only3d } from './define.ts';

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
    // As for twist: the radius about Z on the way to the surface stays below the smaller of
    // |p.xy| + |d| and the larger of |p.xy| and the radius the result reaches (its box).
    let r: f32 = length(p.xy);
    let reach: f32 = length(max(abs(extentMin.xy), abs(extentMax.xy)));
    res.d = res.d / (1.0 + abs(amount * 0.01745329252) * min(r + abs(res.d), max(r, reach)));
    // Outside its box the distance to the box is a bound too, and far from the axis the better one.
    let outside: vec3f = max(max(extentMin - p, p - extentMax), vec3f(0.0));
    let far: f32 = length(outside);
    res.d = select(res.d, max(res.d, far), far > 0.0);
    return res;`,
  // The bend turns each point about Z, so it keeps the distance from the Z axis: the result lies
  // in the disc the input's XY extent sweeps, between the same Z planes.
  bounds: (_p, b) => aroundZ(b),
  readsExtent: true,
});
