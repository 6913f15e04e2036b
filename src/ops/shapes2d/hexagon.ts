import { flatBox, iq, num, primitive2d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Regular hexagon with apothem r (exact).', `
fn sdHexagon(p0: vec2f, r: f32) -> f32 {
  let k: vec3f = vec3f(-0.8660254038, 0.5, 0.5773502692);
  let a: vec2f = abs(p0);
  let b: vec2f = a - 2.0 * min(dot(k.xy, a), 0.0) * k.xy;
  let c: vec2f = b - vec2f(clamp(b.x, -k.z * r, k.z * r), r);
  return length(c) * sign(c.y);
}`);

export const hexagon = primitive2d({
  kind: 'hexagon',
  label: 'Hexagon',
  description: 'A regular hexagon with flat top and bottom.',
  params: [
    lengthParam('radius', 'Apothem', 0.4, 'From the centre to the middle of a side.'),
  ],
  exactness: 'exact',
  citation: iq('sdHexagon', '2d'),
  helper,
  args: (ctx) => [ctx.param('radius')],
  bounds: (p) => { const r = num(p, 'radius'); return flatBox(r / Math.cos(Math.PI / 6), r); },
});
