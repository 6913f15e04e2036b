import { iq, num, primitive3d, sinCos } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Cone: tip at the origin, sin/cos of the half angle c, height h below the tip (exact).', `
fn sdCone(p: vec3f, c: vec2f, h: f32) -> f32 {
  // Height 0 is the tip alone (a cone of height 1e-6), not 0 / 0.
  let q: vec2f = max(h, 1e-6) * vec2f(c.x / c.y, -1.0);
  let w: vec2f = vec2f(length(p.xz), p.y);
  let a: vec2f = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);
  let b: vec2f = w - q * vec2f(clamp(w.x / q.x, 0.0, 1.0), 1.0);
  let k: f32 = sign(q.y);
  let d: f32 = min(dot(a, a), dot(b, b));
  let s: f32 = max(k * (w.x * q.y - w.y * q.x), k * (w.y - q.y));
  return sqrt(d) * sign(s);
}`);

export const cone = primitive3d({
  kind: 'cone',
  label: 'Cone',
  description: 'A capped cone with its tip at the origin, opening downwards to its base at -height.',
  params: [
    angleParam('angle', 'Half angle', 30, 'Angle between the axis and the side, at the tip.', 1, 89),
    lengthParam('height', 'Height', 1, 'From the tip to the base.'),
  ],
  exactness: 'exact',
  citation: iq('sdCone (exact)'),
  helper,
  args: (ctx) => [sinCos(ctx.param('angle')), ctx.param('height')],
  bounds: (p) => { const h = num(p, 'height'); const r = h * Math.tan(num(p, 'angle') * Math.PI / 180); return { min: [-r, -h, -r], max: [r, 0, r] }; },
});
