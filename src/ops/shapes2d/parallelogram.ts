import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, offsetParam } from '../params.ts';

const helper = wgslHelper('Parallelogram: half width wi, half height he, skew sk (exact).', `
fn sdParallelogram(p0: vec2f, wi: f32, he: f32, sk: f32) -> f32 {
  let e: vec2f = vec2f(sk, he);
  var p: vec2f = select(p0, -p0, p0.y < 0.0);
  var w: vec2f = p - e;
  w.x = w.x - clamp(w.x, -wi, wi);
  var d: vec2f = vec2f(dot(w, w), -w.y);
  let s: f32 = p.x * e.y - p.y * e.x;
  p = select(p, -p, s < 0.0);
  var v: vec2f = p - vec2f(wi, 0.0);
  v = v - e * clamp(dot(v, e) / max(dot(e, e), 1e-12), -1.0, 1.0);
  d = min(d, vec2f(dot(v, v), wi * he - abs(s)));
  return sqrt(d.x) * sign(-d.y);
}`);

export const parallelogram = primitive2d({
  kind: 'parallelogram',
  label: 'Parallelogram',
  description: 'A parallelogram with horizontal top and bottom, leaning by a skew.',
  params: [
    lengthParam('halfWidth', 'Half width', 0.3, 'Half the width of the top and bottom sides.'),
    lengthParam('halfHeight', 'Half height', 0.25, 'Half the height.'),
    offsetParam('skew', 'Skew', 0.15, 'How far the top side shifts right of the bottom one, halved.', [-1, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdParallelogram', '2d'),
  helper,
  args: (ctx) => [ctx.param('halfWidth'), ctx.param('halfHeight'), ctx.param('skew')],
  bounds: (p) => flatBox(num(p, 'halfWidth') + Math.abs(num(p, 'skew')), num(p, 'halfHeight')),
});
