import { iq, primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Infinite cylinder along Y with radius r (exact).', `
fn sdInfiniteCylinder(p: vec3f, r: f32) -> f32 {
  return length(p.xz) - r;
}`);

export const infiniteCylinder = primitive3d({
  kind: 'infiniteCylinder',
  label: 'Infinite cylinder',
  description: 'A cylinder along Y without end.',
  params: [
    lengthParam('radius', 'Radius', 0.3, 'Radius of the cylinder.'),
  ],
  exactness: 'exact',
  citation: iq('sdCylinder (infinite)'),
  helper,
  args: (ctx) => [ctx.param('radius')],
  bounds: (p) => null,
});
