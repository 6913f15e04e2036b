import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Vesica: circles of radius r with centres at (±d, 0) (exact).', `
fn sdVesica(p0: vec2f, r: f32, d0: f32) -> f32 {
  let p: vec2f = abs(p0);
  let d: f32 = clamp(d0, 0.0, r * 0.999);
  let b: f32 = sqrt(r * r - d * d);
  if ((p.y - b) * d > p.x * b) {
    return length(p - vec2f(0.0, b));
  }
  return length(p - vec2f(-d, 0.0)) - r;
}`);

export const vesica = primitive2d({
  kind: 'vesica',
  label: 'Vesica',
  description: 'A lens: the overlap of two equal circles, pointed along Y.',
  params: [
    lengthParam('radius', 'Arc radius', 0.5, 'Radius of the two circles.'),
    lengthParam('offset', 'Offset', 0.3, 'How far each circle centre sits from the middle (less than the radius).'),
  ],
  exactness: 'exact',
  citation: iq('sdVesica', '2d'),
  helper,
  args: (ctx) => [ctx.param('radius'), ctx.param('offset')],
  bounds: (p) => { const r = num(p, 'radius'), d = Math.min(num(p, 'offset'), r); return flatBox(Math.max(r - d, 0), Math.sqrt(Math.max(r * r - d * d, 0))); },
});
