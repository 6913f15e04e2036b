import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, offsetParam } from '../params.ts';

const helper = wgslHelper('Hollow sphere of radius r, cut above height h, shell half-thickness t (exact).', `
fn sdCutHollowSphere(p: vec3f, r: f32, h0: f32, t: f32) -> f32 {
  let h: f32 = clamp(h0, -r, r);
  let w: f32 = sqrt(max(r * r - h * h, 0.0));
  let q: vec2f = vec2f(length(p.xz), p.y);
  if (h * q.x < w * q.y) {
    return length(q - vec2f(w, h)) - t;
  }
  return abs(length(q) - r) - t;
}`);

export const cutHollowSphere = primitive3d({
  kind: 'cutHollowSphere',
  label: 'Cut hollow sphere',
  description: 'A spherical shell with the part above a height cut off: a bowl.',
  params: [
    lengthParam('radius', 'Radius', 0.5, 'Radius of the shell (to its middle).'),
    offsetParam('cutHeight', 'Cut height', 0.2, 'Height of the cut (between -radius and radius).', [-1, 1]),
    lengthParam('thickness', 'Thickness', 0.03, 'Half the thickness of the shell.', [0, 0.2]),
  ],
  exactness: 'exact',
  citation: iq('sdCutHollowSphere'),
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('cutHeight'), ctx.param('thickness')],
  bounds: (p) => { const r = num(p, 'radius') + num(p, 'thickness'); return symmetricBox(r, r, r); },
});
