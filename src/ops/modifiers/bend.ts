import { numberParam } from '../params.ts';
import { modifier, only3d } from './define.ts';

export const bend = modifier({
  kind: 'bend',
  category: 'modifier',
  label: 'Bend',
  description: 'Bends the shape in its XY plane, more the farther along X.',
  params: [{ ...numberParam('amount', 'Bend', 30, 'Degrees of turn per unit along X.', -720, 720, [-180, 180], 1), unit: 'degrees' }],
  exactness: 'approximate',
  citation: 'Inigo Quilez, "distance functions", opCheapBend — https://iquilezles.org/articles/distfunctions/',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => `
    let a: f32 = amount * 0.01745329252 * p.x;
    let c: f32 = cos(a);
    let s: f32 = sin(a);
    return ${ctx.inner}(vec3f(c * p.x - s * p.y, s * p.x + c * p.y, p.z));`,
  bounds: () => null,
});
