import { flatBox, iq, num, primitive2d, sinCos } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Pie: sin/cos of the half aperture c, radius r (exact).', `
fn sdPie(p0: vec2f, c: vec2f, r: f32) -> f32 {
  let p: vec2f = vec2f(abs(p0.x), p0.y);
  let l: f32 = length(p) - r;
  let m: f32 = length(p - c * clamp(dot(p, c), 0.0, r));
  return max(l, m * sign(c.y * p.x - c.x * p.y));
}`);

export const pie = primitive2d({
  kind: 'pie',
  label: 'Pie',
  description: 'A circular sector opening around +Y.',
  params: [
    angleParam('aperture', 'Aperture', 60, 'Half the opening angle, from +Y.'),
    lengthParam('radius', 'Radius', 0.45, 'Radius of the circle.'),
  ],
  exactness: 'exact',
  citation: iq('sdPie', '2d'),
  helper,
  args: (ctx) => [sinCos(ctx.param('aperture')), ctx.param('radius')],
  bounds: (p) => { const r = num(p, 'radius'); return flatBox(r, r); },
});
