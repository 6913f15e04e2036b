import { iq, num, primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';

const helper = wgslHelper('Round cone along Y: radius r1 at the origin, r2 at height h (exact).', `
fn sdRoundCone(p: vec3f, r1: f32, r2: f32, h: f32) -> f32 {
  let b: f32 = clamp((r1 - r2) / h, -0.9999, 0.9999);
  let a: f32 = sqrt(1.0 - b * b);
  let q: vec2f = vec2f(length(p.xz), p.y);
  let k: f32 = dot(q, vec2f(-b, a));
  if (k < 0.0) {
    return length(q) - r1;
  }
  if (k > a * h) {
    return length(q - vec2f(0.0, h)) - r2;
  }
  return dot(q, vec2f(a, b)) - r1;
}`);

export const roundCone = primitive3d({
  kind: 'roundCone',
  label: 'Round cone',
  description: 'Two spheres on the Y axis joined by a cone that touches both.',
  params: [
    lengthParam('bottomRadius', 'Bottom radius', 0.35, 'Radius of the sphere at the origin.'),
    lengthParam('topRadius', 'Top radius', 0.15, 'Radius of the sphere at the top.'),
    sizeParam('height', 'Height', 0.7, 'From the bottom sphere\'s centre to the top one\'s.'),
  ],
  exactness: 'exact',
  citation: iq('sdRoundCone (vertical)'),
  helper,
  args: (ctx) => [ctx.param('bottomRadius'), ctx.param('topRadius'), ctx.param('height')],
  bounds: (p) => { const r1 = num(p, 'bottomRadius'), r2 = num(p, 'topRadius'), r = Math.max(r1, r2); const h = num(p, 'height'); return { min: [-r, Math.min(-r1, h - r2), -r], max: [r, Math.max(r1, h + r2), r] }; },
});
