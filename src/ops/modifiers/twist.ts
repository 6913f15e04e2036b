import { numberParam } from '../params.ts';
import { aroundY, modifier, only3d } from './define.ts';

export const twist = modifier({
  kind: 'twist',
  category: 'modifier',
  label: 'Twist',
  description: 'Twists the shape about its Y axis, more the higher up.',
  params: [{ ...numberParam('amount', 'Twist', 90, 'Degrees of turn per unit of height.', -720, 720, [-360, 360], 1), unit: 'degrees' }],
  exactness: 'approximate',
  exactnessNote: 'stretches distances by up to sqrt(1 + (k r)^2) at radius r; lower the step size for strong twists',
  citation: 'Inigo Quilez, "distance functions", opTwist — https://iquilezles.org/articles/distfunctions/',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => `
    let a: f32 = amount * 0.01745329252 * p.y;
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    return ${ctx.inner}(vec3f(c * p.x - s * p.z, p.y, s * p.x + c * p.z));`,
  bounds: (_p, b) => aroundY(b),
});
