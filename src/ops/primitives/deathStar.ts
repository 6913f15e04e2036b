import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';

const helper = wgslHelper('Sphere ra with a sphere rb at distance d along +X carved out (exact).', `
fn sdDeathStar(p2: vec3f, ra: f32, rb: f32, d: f32) -> f32 {
  let a: f32 = (ra * ra - rb * rb + d * d) / (2.0 * d);
  let b: f32 = sqrt(max(ra * ra - a * a, 0.0));
  let p: vec2f = vec2f(p2.x, length(p2.yz));
  if (p.x * b - p.y * a > d * max(b - p.y, 0.0)) {
    return length(p - vec2f(a, b));
  }
  return max(length(p) - ra, -(length(p - vec2f(d, 0.0)) - rb));
}`);

export const deathStar = primitive3d({
  kind: 'deathStar',
  label: 'Death star',
  description: 'A ball with a spherical bite taken out of its +X side.',
  params: [
    lengthParam('radius', 'Radius', 0.5, 'Radius of the ball.'),
    lengthParam('biteRadius', 'Bite radius', 0.35, 'Radius of the ball that is carved away.'),
    sizeParam('biteDistance', 'Bite distance', 0.6, 'From the centre to the centre of the bite, along +X.'),
  ],
  exactness: 'exact',
  citation: iq('sdDeathStar'),
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('biteRadius'), ctx.param('biteDistance')],
  bounds: (p) => { const r = num(p, 'radius'); return symmetricBox(r, r, r); },
});
