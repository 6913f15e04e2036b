import { iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Isosceles triangle: half base q.x, height q.y, apex at (0, q.y), base on y = 0 (exact).', `
fn sdIsoscelesTriangle(p0: vec2f, q: vec2f) -> f32 {
  let p: vec2f = vec2f(abs(p0.x), q.y - p0.y);
  let a: vec2f = p - q * clamp(dot(p, q) / dot(q, q), 0.0, 1.0);
  let b: vec2f = p - q * vec2f(clamp(p.x / max(q.x, 1e-12), 0.0, 1.0), 1.0);
  let s: f32 = -sign(q.y);
  let d: vec2f = min(vec2f(dot(a, a), s * (p.x * q.y - p.y * q.x)), vec2f(dot(b, b), s * (p.y - q.y)));
  return -sqrt(d.x) * sign(d.y);
}`);

export const isoscelesTriangle = primitive2d({
  kind: 'isoscelesTriangle',
  label: 'Isosceles triangle',
  description: 'An isosceles triangle with its base on y = 0 and its apex up.',
  params: [
    lengthParam('halfWidth', 'Half base', 0.3, 'Half the width of the base.'),
    sizeParam('height', 'Height', 0.6, 'From the base to the apex.'),
  ],
  exactness: 'exact',
  citation: iq('sdTriangleIsosceles', '2d') + ', flipped so the apex is up',
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('halfWidth'), ctx.param('height'))],
  bounds: (p) => { const w = num(p, 'halfWidth'); return { min: [-w, 0, 0], max: [w, num(p, 'height'), 0] }; },
});
