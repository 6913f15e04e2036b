import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Annulus of middle radius r and half width t (exact).', `
fn sdRing(p: vec2f, r: f32, t: f32) -> f32 {
  return abs(length(p) - r) - t;
}`);

export const ring = primitive2d({
  kind: 'ring',
  label: 'Ring',
  description: 'An annulus: the band between two circles.',
  params: [
    lengthParam('radius', 'Radius', 0.35, 'Radius to the middle of the band.'),
    lengthParam('thickness', 'Thickness', 0.08, 'Half the width of the band.', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdCircle', '2d') + ', onion',
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('thickness')],
  bounds: (p) => { const r = num(p, 'radius') + num(p, 'thickness'); return flatBox(r, r); },
});
