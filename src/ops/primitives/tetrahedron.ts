import { num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

const helper = wgslHelper('Regular tetrahedron with inradius r: the farthest of its four face planes (bound).', `
fn sdTetrahedron(p: vec3f, r: f32) -> f32 {
  let k: f32 = 0.5773502692;
  let a: f32 = max(dot(p, vec3f(k, k, k)), dot(p, vec3f(-k, -k, k)));
  let b: f32 = max(dot(p, vec3f(k, -k, -k)), dot(p, vec3f(-k, k, -k)));
  return max(a, b) - r;
}`);

export const tetrahedron = primitive3d({
  kind: 'tetrahedron',
  label: 'Tetrahedron',
  description: 'A regular tetrahedron centred on the origin.',
  params: [lengthParam('radius', 'Inradius', 0.25, 'From the centre to the middle of a face (a third of the centre-to-vertex distance).', [0, 1])],
  exactness: 'bound',
  citation: 'Mercury, hg_sdf, fGDF with the tetrahedron face normals — https://mercury.sexy/hg_sdf/',
  helper,
  args: (ctx) => [ctx.param('radius')],
  // Vertices are at 3r along the (±1, ±1, ±1) diagonals: |x| <= 3r / sqrt(3).
  bounds: (p) => { const s = (3 * num(p, 'radius')) / Math.sqrt(3) + 1e-6; return symmetricBox(s, s, s); },
});
