import { iq, num, primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { construct, types as t } from '../../ast/index.ts';

const helper = wgslHelper('Triangular prism along Z: size h.x, half length h.y (bound).', `
fn sdTriPrism(p: vec3f, h: vec2f) -> f32 {
  let q: vec3f = abs(p);
  return max(q.z - h.y, max(q.x * 0.8660254038 + p.y * 0.5, -p.y) - h.x * 0.5);
}`);

export const triPrism = primitive3d({
  kind: 'triPrism',
  label: 'Triangular prism',
  description: 'An equilateral triangular prism along Z, apex up.',
  params: [
    lengthParam('size', 'Size', 0.5, 'Twice the distance from the centre to a side.'),
    lengthParam('halfLength', 'Half length', 0.3, 'Half the length along Z.'),
  ],
  exactness: 'bound',
  citation: iq('sdTriPrism'),
  helper,
  args: (ctx) => [construct(t.vec2f, ctx.param('size'), ctx.param('halfLength'))],
  bounds: (p) => { const s = num(p, 'size'); const z = num(p, 'halfLength'); return { min: [-0.8661 * s, -0.5 * s, -z], max: [0.8661 * s, s, z] }; },
});
