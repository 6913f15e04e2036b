import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

// Quilez's sdCross measures the inside from the inner corners only, which is
// wrong where an arm's end is nearer (short, wide arms); this version takes
// the nearer of the two and is exact inside and out. (A rounding radius would
// make the inside inexact at the inner corners; the Round modifier gives it.)
const helper = wgslHelper('Cross with arm half span b.x and half width b.y, at most b.x (exact).', `
fn sdCross(p0: vec2f, b0: vec2f) -> f32 {
  let a: vec2f = abs(p0);
  let p: vec2f = select(a, a.yx, a.y > a.x);
  let b: vec2f = vec2f(b0.x, min(b0.y, b0.x));
  let q: vec2f = p - b;
  if (max(q.x, q.y) > 0.0) {
    return length(max(q, vec2f(0.0)));
  }
  var side: f32 = b.y - p.y;
  if (p.x < b.y) {
    side = length(b.y - p);
  }
  return -min(b.x - p.x, side);
}`);

export const cross = primitive2d({
  kind: 'cross',
  label: 'Cross',
  description: 'A plus sign with square arms (add Round for soft corners).',
  params: [
    lengthParam('armLength', 'Half span', 0.45, 'From the centre to the end of an arm.'),
    lengthParam('armWidth', 'Arm half width', 0.12, 'Half the width of an arm (less than the half span).'),
  ],
  exactness: 'exact',
  citation: `${iq('sdCross', '2d')}, with the inside measured to the arm ends as well`,
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('armLength'), ctx.param('armWidth'))],
  bounds: (p) => { const s = num(p, 'armLength'); return flatBox(s, s); },
});
