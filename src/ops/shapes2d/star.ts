import { intrinsic } from '../../ast/index.ts';
import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, numberParam } from '../params.ts';

/**
 * Quilez's n-pointed star: radius r, n points, m in [2, n] sets how sharp the
 * points are (m = 2 is the regular n-gon, m = n the sharpest star). The
 * angular fold uses floor, not `%`, so it agrees with GLSL's mod everywhere.
 */
export const sdStar = wgslHelper('Star of radius r with n points and sharpness m in [2, n] (exact).', `
fn sdStar(p0: vec2f, r: f32, n: f32, m: f32) -> f32 {
  let an: f32 = 3.141592654 / n;
  let en: f32 = 3.141592654 / m;
  let acs: vec2f = vec2f(cos(an), sin(an));
  let ecs: vec2f = vec2f(cos(en), sin(en));
  let x: f32 = atan2(p0.x, p0.y);
  let bn: f32 = x - 2.0 * an * floor(x / (2.0 * an)) - an;
  var p: vec2f = length(p0) * vec2f(cos(bn), abs(sin(bn)));
  p = p - r * acs;
  p = p + ecs * clamp(-dot(p, ecs), 0.0, r * acs.y / ecs.y);
  return length(p) * sign(p.x);
}`);

export const star = primitive2d({
  kind: 'star',
  label: 'Star',
  description: 'A star with any number of points, first point up.',
  params: [
    lengthParam('radius', 'Radius', 0.45, 'From the centre to a point.'),
    numberParam('points', 'Points', 5, 'How many points (whole numbers give a closed star).', 3, 32, [3, 12], 1),
    numberParam('sharpness', 'Sharpness', 3, 'From 2 (a regular polygon) up to the number of points (the sharpest).', 2, 32, [2, 12], 0.1),
  ],
  exactness: 'exact',
  citation: iq('sdStar', '2d'),
  helper: sdStar,
  args: (ctx) => [ctx.param('radius'), ctx.param('points'), intrinsic('min', ctx.param('sharpness'), ctx.param('points'))],
  bounds: (p) => { const r = num(p, 'radius'); return flatBox(r, r); },
});
