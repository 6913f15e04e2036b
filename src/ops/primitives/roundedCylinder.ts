import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Rounded cylinder along Y: outer radius ra, half height h, rim radius rb (exact).', `
fn sdRoundedCylinder(p: vec3f, ra: f32, h: f32, rb0: f32) -> f32 {
  let rb: f32 = min(rb0, min(ra, h));
  let d: vec2f = vec2f(length(p.xz) - ra + rb, abs(p.y) - h + rb);
  return min(max(d.x, d.y), 0.0) + length(max(d, vec2f(0.0))) - rb;
}`);

export const roundedCylinder = primitive3d({
  kind: 'roundedCylinder',
  label: 'Rounded cylinder',
  description: 'A cylinder along Y with rounded rims.',
  params: [
    lengthParam('radius', 'Radius', 0.4, 'Outer radius.'),
    lengthParam('halfHeight', 'Half height', 0.4, 'Half the height, rims included.'),
    lengthParam('rounding', 'Rim radius', 0.1, 'Radius of the rounded rims (at most the radius and half height).', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdRoundedCylinder') + ', sized by its outer radius and half height',
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('halfHeight'), ctx.param('rounding')],
  bounds: (p) => { const r = num(p, 'radius'); return symmetricBox(r, num(p, 'halfHeight'), r); },
});
