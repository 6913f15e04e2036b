import { iq, num, primitive3d, sinCos, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Solid angle: sin/cos of the half angle c, radius ra (exact).', `
fn sdSolidAngle(p: vec3f, c: vec2f, ra: f32) -> f32 {
  let q: vec2f = vec2f(length(p.xz), p.y);
  let l: f32 = length(q) - ra;
  let m: f32 = length(q - c * clamp(dot(q, c), 0.0, ra));
  return max(l, m * sign(c.y * q.x - c.x * q.y));
}`);

export const solidAngle = primitive3d({
  kind: 'solidAngle',
  label: 'Solid angle',
  description: 'A spherical sector: the part of a ball inside a cone from its centre, around +Y.',
  params: [
    angleParam('angle', 'Half angle', 35, 'Angle between +Y and the side of the cone.'),
    lengthParam('radius', 'Radius', 0.6, 'Radius of the ball.'),
  ],
  exactness: 'exact',
  citation: iq('sdSolidAngle'),
  helper,
  args: (ctx) => [sinCos(ctx.param('angle')), ctx.param('radius')],
  bounds: (p) => { const r = num(p, 'radius'); return symmetricBox(r, r, r); },
});
