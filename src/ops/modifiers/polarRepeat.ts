import { numberParam } from '../params.ts';
import { aroundY, modifier, only3d } from './define.ts';

export const polarRepeat = modifier({
  kind: 'polarRepeat',
  category: 'modifier',
  label: 'Repeat around',
  description: 'Copies of the shape spaced evenly around the Y axis; place the child off the axis, along +X.',
  params: [numberParam('count', 'Copies', 6, 'How many copies around the circle.', 1, 128, [1, 24], 1)],
  exactness: 'approximate',
  exactnessNote: 'exact when the child is symmetric about its XY plane and fits inside its sector',
  citation: 'Mercury, hg_sdf, pModPolar — https://mercury.sexy/hg_sdf/',
  signature: { input: only3d, output: 'same' },
  emit: (ctx) => `
    let n: f32 = max(floor(count + 0.5), 1.0);
    let an: f32 = 6.283185307 / n;
    let a: f32 = atan2(p.z, p.x) + an * 0.5;
    let b: f32 = a - an * floor(a / an) - an * 0.5;
    let r: f32 = length(p.xz);
    return ${ctx.inner}(vec3f(r * cos(b), p.y, r * sin(b)));`,
  bounds: (_p, b) => aroundY(b),
});
