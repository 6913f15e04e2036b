import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Rectangle with half-extents b (exact).', `
fn sdRectangle(p: vec2f, b: vec2f) -> f32 {
  let d: vec2f = abs(p) - b;
  return length(max(d, vec2f(0.0))) + min(max(d.x, d.y), 0.0);
}`);

export const rectangle = primitive2d({
  kind: 'rectangle',
  label: 'Rectangle',
  description: 'An axis-aligned rectangle.',
  params: [
    lengthParam('halfWidth', 'Half width', 0.4, 'Half the size along X.'),
    lengthParam('halfHeight', 'Half height', 0.25, 'Half the size along Y.'),
  ],
  exactness: 'exact',
  citation: iq('sdBox', '2d'),
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('halfWidth'), ctx.param('halfHeight'))],
  bounds: (p) => flatBox(num(p, 'halfWidth'), num(p, 'halfHeight')),
});
