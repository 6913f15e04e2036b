import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Hexagonal prism along Z: apothem h.x, half length h.y (exact).', `
fn sdHexPrism(p0: vec3f, h: vec2f) -> f32 {
  let k: vec3f = vec3f(-0.8660254038, 0.5, 0.5773502692);
  let a: vec3f = abs(p0);
  let xy: vec2f = a.xy - 2.0 * min(dot(k.xy, a.xy), 0.0) * k.xy;
  let d: vec2f = vec2f(
    length(xy - vec2f(clamp(xy.x, -k.z * h.x, k.z * h.x), h.x)) * sign(xy.y - h.x),
    a.z - h.y);
  return min(max(d.x, d.y), 0.0) + length(max(d, vec2f(0.0)));
}`);

export const hexPrism = primitive3d({
  kind: 'hexPrism',
  label: 'Hexagonal prism',
  description: 'A hexagonal prism along Z.',
  params: [
    lengthParam('radius', 'Apothem', 0.4, 'From the axis to the middle of a side.'),
    lengthParam('halfLength', 'Half length', 0.3, 'Half the length along Z.'),
  ],
  exactness: 'exact',
  citation: iq('sdHexPrism'),
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('radius'), ctx.param('halfLength'))],
  bounds: (p) => { const r = num(p, 'radius'); return symmetricBox(r / Math.cos(Math.PI / 6), r, num(p, 'halfLength')); },
});
