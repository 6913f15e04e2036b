import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Cross with arm half span b.x and half width b.y, grown by r (exact).', `
fn sdCross(p0: vec2f, b: vec2f, r: f32) -> f32 {
  let a: vec2f = abs(p0);
  let p: vec2f = select(a, a.yx, a.y > a.x);
  let q: vec2f = p - b;
  let k: f32 = max(q.y, q.x);
  let w: vec2f = select(vec2f(b.y - p.x, -k), q, k > 0.0);
  return sign(k) * length(max(w, vec2f(0.0))) - r;
}`);

export const cross = primitive2d({
  kind: 'cross',
  label: 'Cross',
  description: 'A plus sign with square arms, optionally rounded.',
  params: [
    lengthParam('armLength', 'Half span', 0.45, 'From the centre to the end of an arm.'),
    lengthParam('armWidth', 'Arm half width', 0.12, 'Half the width of an arm (less than the half span).'),
    lengthParam('rounding', 'Rounding', 0, 'Radius added around the outline.', [0, 0.3]),
  ],
  exactness: 'exact',
  citation: iq('sdCross', '2d'),
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('armLength'), ctx.param('armWidth')), ctx.param('rounding')],
  bounds: (p) => { const s = num(p, 'armLength') + num(p, 'rounding'); return flatBox(s, s); },
});
