import { iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { sizeParam } from '../params.ts';
import { dot2v2 } from '../primitives/common.ts';

const helper = wgslHelper('Heart of size s, centred (exact).', `
fn sdHeart(p0: vec2f, s: f32) -> f32 {
  let q: vec2f = p0 / s + vec2f(0.0, 0.5);
  let p: vec2f = vec2f(abs(q.x), q.y);
  if (p.y + p.x > 1.0) {
    return (sqrt(dot2v2(p - vec2f(0.25, 0.75))) - 0.3535533906) * s;
  }
  return sqrt(min(dot2v2(p - vec2f(0.0, 1.0)), dot2v2(p - 0.5 * max(p.x + p.y, 0.0)))) * sign(p.x - p.y) * s;
}`, [dot2v2]);

export const heart = primitive2d({
  kind: 'heart',
  label: 'Heart',
  description: 'A heart, centred on the origin, point down.',
  params: [
    sizeParam('size', 'Size', 0.8, 'Overall height, roughly.'),
  ],
  exactness: 'exact',
  citation: iq('sdHeart', '2d') + ', scaled and centred',
  helper,
  args: (ctx) => [ctx.param('size')],
  bounds: (p) => { const s = num(p, 'size'); return { min: [-0.61 * s, -0.5 * s, 0], max: [0.61 * s, 0.61 * s, 0] }; },
});
