import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Rounded X of width w and stroke radius r (exact).', `
fn sdRoundedX(p0: vec2f, w: f32, r: f32) -> f32 {
  let p: vec2f = abs(p0);
  return length(p - min(p.x + p.y, w) * 0.5) - r;
}`);

export const roundedX = primitive2d({
  kind: 'roundedX',
  label: 'Rounded X',
  description: 'Two crossed strokes with round ends.',
  params: [
    lengthParam('size', 'Size', 0.7, 'Length of each stroke\'s projection on an axis.'),
    lengthParam('thickness', 'Thickness', 0.08, 'Half the width of the strokes.', [0, 0.5]),
  ],
  exactness: 'bound',
  exactnessNote: 'exact outside; inside, where the strokes cross, it underestimates the depth',
  citation: iq('sdRoundedX', '2d'),
  helper,
  args: (ctx) => [ctx.param('size'), ctx.param('thickness')],
  bounds: (p) => { const s = num(p, 'size') * 0.5 + num(p, 'thickness'); return flatBox(s, s); },
});
