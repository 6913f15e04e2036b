import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { dot2v2 } from '../primitives/common.ts';

const helper = wgslHelper('Trapezoid: half widths r1 (bottom) and r2 (top), half height he (exact).', `
fn sdTrapezoid(p0: vec2f, r1: f32, r2: f32, he: f32) -> f32 {
  let k1: vec2f = vec2f(r2, he);
  let k2: vec2f = vec2f(r2 - r1, 2.0 * he);
  let p: vec2f = vec2f(abs(p0.x), p0.y);
  let ca: vec2f = vec2f(p.x - min(p.x, select(r2, r1, p.y < 0.0)), abs(p.y) - he);
  let cb: vec2f = p - k1 + k2 * clamp(dot(k1 - p, k2) / max(dot2v2(k2), 1e-12), 0.0, 1.0);
  let s: f32 = select(1.0, -1.0, cb.x < 0.0 && ca.y < 0.0);
  return s * sqrt(min(dot2v2(ca), dot2v2(cb)));
}`, [dot2v2]);

export const trapezoid = primitive2d({
  kind: 'trapezoid',
  label: 'Trapezoid',
  description: 'An isosceles trapezoid with horizontal top and bottom.',
  params: [
    lengthParam('bottomHalfWidth', 'Bottom half width', 0.4, 'Half the width at the bottom.'),
    lengthParam('topHalfWidth', 'Top half width', 0.2, 'Half the width at the top.'),
    lengthParam('halfHeight', 'Half height', 0.3, 'Half the height.'),
  ],
  exactness: 'exact',
  citation: iq('sdTrapezoid', '2d'),
  helper,
  args: (ctx) => [ctx.param('bottomHalfWidth'), ctx.param('topHalfWidth'), ctx.param('halfHeight')],
  bounds: (p) => flatBox(Math.max(num(p, 'bottomHalfWidth'), num(p, 'topHalfWidth')), num(p, 'halfHeight')),
});
