import { iq, num, primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { sizeParam } from '../params.ts';

const helper = wgslHelper('Pyramid with base side w on y = 0 and apex at height h (exact).', `
fn sdPyramid(p0: vec3f, w: f32, h0: f32) -> f32 {
  let p: vec3f = p0 / w;
  let h: f32 = h0 / w;
  let m2: f32 = h * h + 0.25;
  let a: vec2f = abs(p.xz);
  let xz: vec2f = select(a, a.yx, a.y > a.x) - 0.5;
  let q: vec3f = vec3f(xz.y, h * p.y - 0.5 * xz.x, h * xz.x + 0.5 * p.y);
  let s: f32 = max(-q.x, 0.0);
  let t: f32 = clamp((q.y - 0.5 * xz.y) / (m2 + 0.25), 0.0, 1.0);
  let da: f32 = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
  let db: f32 = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
  let d2: f32 = select(min(da, db), 0.0, min(q.y, -q.x * m2 - q.y * 0.5) > 0.0);
  // Quilez's form measures the four sides only; the base square is nearer below it and just inside it.
  let sides: f32 = sqrt((d2 + q.z * q.z) / m2);
  let base: f32 = length(vec3f(max(a.x - 0.5, 0.0), p.y, max(a.y - 0.5, 0.0)));
  return min(sides, base) * sign(max(q.z, -p.y)) * w;
}`);

export const pyramid = primitive3d({
  kind: 'pyramid',
  label: 'Pyramid',
  description: 'A square pyramid standing on the XZ plane, apex up.',
  params: [
    sizeParam('base', 'Base width', 1, 'Side of the square base.'),
    sizeParam('height', 'Height', 0.8, 'From the base to the apex.'),
  ],
  exactness: 'exact',
  citation: iq('sdPyramid') + ', scaled to a base of any width, with the base counted inside',
  helper,
  args: (ctx) => [ctx.param('base'), ctx.param('height')],
  bounds: (p) => { const w = num(p, 'base') / 2; return { min: [-w, 0, -w], max: [w, num(p, 'height'), w] }; },
});
