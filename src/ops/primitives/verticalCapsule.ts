import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Capsule along Y from -h to h with radius r (exact).', `
fn sdVerticalCapsule(p: vec3f, h: f32, r: f32) -> f32 {
  return length(vec3f(p.x, p.y - clamp(p.y, -h, h), p.z)) - r;
}`);

export const verticalCapsule = primitive3d({
  kind: 'verticalCapsule',
  label: 'Vertical capsule',
  description: 'A capsule along Y, centred on the origin.',
  params: [
    lengthParam('halfHeight', 'Half height', 0.4, 'Half the length of the straight part.'),
    lengthParam('radius', 'Radius', 0.2, 'Radius of the capsule.', [0, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdVerticalCapsule'),
  helper,
  args: (ctx) => [ctx.param('halfHeight'), ctx.param('radius')],
  bounds: (p) => { const r = num(p, 'radius'); return symmetricBox(r, num(p, 'halfHeight') + r, r); },
});
