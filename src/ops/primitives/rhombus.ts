import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { ndot } from './common.ts';

const helper = wgslHelper('Rhombus slab: diagonals la (X) and lb (Z), half height h, side rounding ra (exact).', `
fn sdRhombus(p0: vec3f, la: f32, lb: f32, h: f32, ra: f32) -> f32 {
  let p: vec3f = abs(p0);
  let b: vec2f = vec2f(la, lb);
  let f: f32 = clamp(ndot(b, b - 2.0 * p.xz) / max(dot(b, b), 1e-12), -1.0, 1.0);
  let q: vec2f = vec2f(
    length(p.xz - 0.5 * b * vec2f(1.0 - f, 1.0 + f)) * sign(p.x * b.y + p.z * b.x - b.x * b.y) - ra,
    p.y - h);
  return min(max(q.x, q.y), 0.0) + length(max(q, vec2f(0.0)));
}`, [ndot]);

export const rhombus = primitive3d({
  kind: 'rhombus',
  label: 'Rhombus',
  description: 'A flat diamond slab in the XZ plane with rounded sides.',
  params: [
    lengthParam('halfWidth', 'Half width', 0.5, 'Half the diagonal along X.'),
    lengthParam('halfDepth', 'Half depth', 0.3, 'Half the diagonal along Z.'),
    lengthParam('halfHeight', 'Half height', 0.05, 'Half the thickness along Y.', [0, 1]),
    lengthParam('rounding', 'Rounding', 0.05, 'Radius added around the sides.', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdRhombus'),
  helper,
  args: (ctx) => [ctx.param('halfWidth'), ctx.param('halfDepth'), ctx.param('halfHeight'), ctx.param('rounding')],
  bounds: (p) => { const r = num(p, 'rounding'); return symmetricBox(num(p, 'halfWidth') + r, num(p, 'halfHeight'), num(p, 'halfDepth') + r); },
});
