import { iq, num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Octahedron with vertices at distance s on each axis (exact).', `
fn sdOctahedron(p0: vec3f, s: f32) -> f32 {
  let p: vec3f = abs(p0);
  let m: f32 = p.x + p.y + p.z - s;
  var q: vec3f = p;
  if (3.0 * p.x < m) {
    q = p;
  } else if (3.0 * p.y < m) {
    q = p.yzx;
  } else if (3.0 * p.z < m) {
    q = p.zxy;
  } else {
    return m * 0.57735027;
  }
  let k: f32 = clamp(0.5 * (q.z - q.y + s), 0.0, s);
  return length(vec3f(q.x, q.y - s + k, q.z - k));
}`);

export const octahedron = primitive3d({
  kind: 'octahedron',
  label: 'Octahedron',
  description: 'A regular octahedron with its vertices on the axes.',
  params: [
    lengthParam('size', 'Size', 0.6, 'From the centre to a vertex.'),
  ],
  exactness: 'exact',
  citation: iq('sdOctahedron (exact)'),
  helper,
  args: (ctx) => [ctx.param('size')],
  bounds: (p) => { const s = num(p, 'size'); return symmetricBox(s, s, s); },
});
