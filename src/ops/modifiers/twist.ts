import { numberParam } from '../params.ts';
import { aroundY, modifier, only3d } from './define.ts';

export const twist = modifier({
  kind: 'twist',
  category: 'modifier',
  label: 'Twist',
  description: 'Twists the shape about its Y axis, more the higher up.',
  params: [{ ...numberParam('amount', 'Twist', 90, 'Degrees of turn per unit of height.', -720, 720, [-360, 360], 1), unit: 'degrees' }],
  // The twist's Jacobian at radius r is a rotation times [[1, k r], [0, 1]] (k in radians per unit), whose
  // largest stretch is L(r) = (k r + sqrt((k r)^2 + 4)) / 2. Along the way from p to the nearest surface the
  // radius stays below |p.xz| + |d|, so d / L(|p.xz| + |d|) is a distance bound: safe to march.
  exactness: 'bound',
  exactnessNote: 'the inner distance is divided by the twist\'s largest stretch between the point and the surface, so it is a bound; a strong twist marches in shorter steps',
  citation: 'Inigo Quilez, "distance functions", opTwist — https://iquilezles.org/articles/distfunctions/',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => `
    let a: f32 = amount * 0.01745329252 * p.y;
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    var res: Sample = ${ctx.inner}(vec3f(c * p.x - s * p.z, p.y, s * p.x + c * p.z));
    // On the way to the nearest surface the radius stays below |p.xz| + |d|, and below the larger of
    // |p.xz| and the radius the result reaches (its box): the stretch is taken at the smaller.
    let r: f32 = length(p.xz);
    let reach: f32 = length(max(abs(extentMin.xz), abs(extentMax.xz)));
    let g: f32 = abs(amount * 0.01745329252) * min(r + abs(res.d), max(r, reach));
    res.d = res.d * 2.0 / (g + sqrt(g * g + 4.0));
    // Outside its box the distance to the box is a bound too, and far from the axis the better one.
    let outside: vec3f = max(max(extentMin - p, p - extentMax), vec3f(0.0));
    let far: f32 = length(outside);
    res.d = select(res.d, max(res.d, far), far > 0.0);
    return res;`,
  bounds: (_p, b) => aroundY(b),
  readsExtent: true,
});
