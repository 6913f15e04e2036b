import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Circle of radius r (exact).', `
fn sdCircle(p: vec2f, r: f32) -> f32 {
  return length(p) - r;
}`);

export const circle = primitive2d({
  kind: 'circle',
  label: 'Circle',
  description: 'A disc in the XY plane.',
  params: [
    lengthParam('radius', 'Radius', 0.4, 'Radius of the disc.'),
  ],
  exactness: 'exact',
  citation: iq('sdCircle', '2d'),
  helper,
  args: (ctx) => [ctx.param('radius')],
  isotropic: true,
  bounds: (p) => { const r = num(p, 'radius'); return flatBox(r, r); },
});
