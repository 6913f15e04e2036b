import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Chain link: straight half-length le, ring radius r1, tube radius r2 (exact).', `
fn sdLink(p: vec3f, le: f32, r1: f32, r2: f32) -> f32 {
  let q: vec3f = vec3f(p.x, max(abs(p.y) - le, 0.0), p.z);
  return length(vec2f(length(q.xy) - r1, q.z)) - r2;
}`);

export const link = primitive3d({
  kind: 'link',
  label: 'Link',
  description: 'A chain link: a torus stretched along Y.',
  params: [
    lengthParam('halfLength', 'Half length', 0.25, 'Half the length of the straight sides.', [0, 1]),
    lengthParam('majorRadius', 'Ring radius', 0.3, 'Radius of the rounded ends, to the middle of the tube.'),
    lengthParam('minorRadius', 'Tube radius', 0.08, 'Radius of the tube.', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdLink'),
  helper,
  args: (ctx) => [ctx.param('halfLength'), ctx.param('majorRadius'), ctx.param('minorRadius')],
  bounds: (p) => { const r = num(p, 'majorRadius') + num(p, 'minorRadius'); return symmetricBox(r, num(p, 'halfLength') + r, num(p, 'minorRadius')); },
});
