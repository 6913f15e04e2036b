import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { dot2v2 } from './common.ts';

const helper = wgslHelper('Capped cone along Y: half height h, radius r1 at the bottom and r2 at the top (exact).', `
fn sdCappedCone(p: vec3f, h: f32, r1: f32, r2: f32) -> f32 {
  let q: vec2f = vec2f(length(p.xz), p.y);
  let k1: vec2f = vec2f(r2, h);
  let k2: vec2f = vec2f(r2 - r1, 2.0 * h);
  let ca: vec2f = vec2f(q.x - min(q.x, select(r2, r1, q.y < 0.0)), abs(q.y) - h);
  let cb: vec2f = q - k1 + k2 * clamp(dot(k1 - q, k2) / max(dot2v2(k2), 1e-12), 0.0, 1.0);
  let s: f32 = select(1.0, -1.0, cb.x < 0.0 && ca.y < 0.0);
  return s * sqrt(min(dot2v2(ca), dot2v2(cb)));
}`, [dot2v2]);

export const cappedCone = primitive3d({
  kind: 'cappedCone',
  label: 'Capped cone',
  description: 'A cone along Y cut flat at both ends.',
  params: [
    lengthParam('halfHeight', 'Half height', 0.4, 'Half the height.'),
    lengthParam('bottomRadius', 'Bottom radius', 0.4, 'Radius at -half height.'),
    lengthParam('topRadius', 'Top radius', 0.15, 'Radius at +half height.'),
  ],
  exactness: 'exact',
  citation: iq('sdCappedCone (vertical)'),
  helper,
  args: (ctx) => [ctx.param('halfHeight'), ctx.param('bottomRadius'), ctx.param('topRadius')],
  bounds: (p) => { const r = Math.max(num(p, 'bottomRadius'), num(p, 'topRadius')); return symmetricBox(r, num(p, 'halfHeight'), r); },
});
