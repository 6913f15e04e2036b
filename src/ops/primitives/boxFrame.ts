import { iq, primitive3d, symmetricBox, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { extentsParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Box frame with half-extents b and bar half-width e (exact).', `
fn sdBoxFrame(p0: vec3f, b: vec3f, e0: f32) -> f32 {
  let e: f32 = min(e0, 0.5 * min(b.x, min(b.y, b.z)));
  let p: vec3f = abs(p0) - b;
  let q: vec3f = abs(p + e) - e;
  return min(min(
    length(max(vec3f(p.x, q.y, q.z), vec3f(0.0))) + min(max(p.x, max(q.y, q.z)), 0.0),
    length(max(vec3f(q.x, p.y, q.z), vec3f(0.0))) + min(max(q.x, max(p.y, q.z)), 0.0)),
    length(max(vec3f(q.x, q.y, p.z), vec3f(0.0))) + min(max(q.x, max(q.y, p.z)), 0.0));
}`);

export const boxFrame = primitive3d({
  kind: 'boxFrame',
  label: 'Box frame',
  description: 'The edges of a box: twelve square bars.',
  params: [
    extentsParam('halfExtents', 'Half extents', [0.5, 0.4, 0.5], 'Half the size of the frame along each axis.'),
    lengthParam('thickness', 'Bar thickness', 0.05, 'Half the width of each bar (at most half the smallest half extent, where the bars meet).', [0, 0.5]),
  ],
  exactness: 'exact',
  citation: iq('sdBoxFrame'),
  helper,
  args: (ctx) => [ctx.param('halfExtents'), ctx.param('thickness')],
  bounds: (p) => { const [x, y, z] = v3(p, 'halfExtents'); return symmetricBox(x, y, z); },
});
