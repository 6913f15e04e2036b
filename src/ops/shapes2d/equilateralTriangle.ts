import { iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Equilateral triangle with half side r, centred on its centroid (exact).', `
fn sdEquilateralTriangle(p0: vec2f, r: f32) -> f32 {
  let k: f32 = 1.7320508076;
  var p: vec2f = vec2f(abs(p0.x) - r, p0.y + r / k);
  if (p.x + k * p.y > 0.0) {
    p = vec2f(p.x - k * p.y, -k * p.x - p.y) / 2.0;
  }
  p.x = p.x - clamp(p.x, -2.0 * r, 0.0);
  return -length(p) * sign(p.y);
}`);

export const equilateralTriangle = primitive2d({
  kind: 'equilateralTriangle',
  label: 'Equilateral triangle',
  description: 'An equilateral triangle, apex up, centred on its centroid.',
  params: [
    lengthParam('size', 'Half side', 0.4, 'Half the length of a side.'),
  ],
  exactness: 'exact',
  citation: iq('sdEquilateralTriangle', '2d'),
  helper,
  args: (ctx) => [ctx.param('size')],
  bounds: (p) => { const r = num(p, 'size'); return { min: [-r, -r / Math.sqrt(3), 0], max: [r, (2 * r) / Math.sqrt(3), 0] }; },
});
