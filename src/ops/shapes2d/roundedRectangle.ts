import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Rectangle with half-extents b and corner radius r (exact).', `
fn sdRoundedRectangle(p: vec2f, b: vec2f, r0: f32) -> f32 {
  let r: f32 = min(r0, min(b.x, b.y));
  let d: vec2f = abs(p) - b + r;
  return length(max(d, vec2f(0.0))) + min(max(d.x, d.y), 0.0) - r;
}`);

export const roundedRectangle = primitive2d({
  kind: 'roundedRectangle',
  label: 'Rounded rectangle',
  description: 'A rectangle with rounded corners.',
  params: [
    lengthParam('halfWidth', 'Half width', 0.4, 'Half the size along X, corners included.'),
    lengthParam('halfHeight', 'Half height', 0.25, 'Half the size along Y, corners included.'),
    lengthParam('radius', 'Corner radius', 0.08, 'Radius of the corners (at most the smaller half size).', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdRoundedBox', '2d'),
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('halfWidth'), ctx.param('halfHeight')), ctx.param('radius')],
  bounds: (p) => flatBox(num(p, 'halfWidth'), num(p, 'halfHeight')),
});
