import { flatBox, iq, num, primitive2d, sinCos } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Arc: sin/cos of the half aperture sc, radius ra, stroke half width rb (exact).', `
fn sdArc(p0: vec2f, sc: vec2f, ra: f32, rb: f32) -> f32 {
  let p: vec2f = vec2f(abs(p0.x), p0.y);
  if (sc.y * p.x > sc.x * p.y) {
    return length(p - sc * ra) - rb;
  }
  return abs(length(p) - ra) - rb;
}`);

export const arc = primitive2d({
  kind: 'arc',
  label: 'Arc',
  description: 'A circular arc around +Y with round ends.',
  params: [
    angleParam('aperture', 'Aperture', 110, 'Half the arc angle, from +Y.'),
    lengthParam('radius', 'Radius', 0.4, 'Radius of the arc, to the middle of the stroke.'),
    lengthParam('thickness', 'Thickness', 0.06, 'Half the width of the stroke.', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdArc', '2d'),
  helper,
  args: (ctx) => [sinCos(ctx.param('aperture')), ctx.param('radius'), ctx.param('thickness')],
  bounds: (p) => { const r = num(p, 'radius') + num(p, 'thickness'); return flatBox(r, r); },
});
