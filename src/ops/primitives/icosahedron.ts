import { num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

// Face normals of an icosahedron: (±1, ±1, ±1) and (0, ±1/φ, ±φ) with its cyclic permutations, normalised.
const helper = wgslHelper('Regular icosahedron with inradius r: the farthest of its ten face-plane pairs (bound).', `
fn sdIcosahedron(p: vec3f, r: f32) -> f32 {
  let k: f32 = 0.5773502692;
  let a: f32 = 0.3568220898;
  let b: f32 = 0.9341723590;
  var d: f32 = max(abs(dot(p, vec3f(k, k, k))), abs(dot(p, vec3f(-k, k, k))));
  d = max(d, max(abs(dot(p, vec3f(k, -k, k))), abs(dot(p, vec3f(k, k, -k)))));
  d = max(d, max(abs(dot(p, vec3f(0.0, a, b))), abs(dot(p, vec3f(0.0, -a, b)))));
  d = max(d, max(abs(dot(p, vec3f(b, 0.0, a))), abs(dot(p, vec3f(-b, 0.0, a)))));
  d = max(d, max(abs(dot(p, vec3f(a, b, 0.0))), abs(dot(p, vec3f(-a, b, 0.0)))));
  return d - r;
}`);

export const icosahedron = primitive3d({
  kind: 'icosahedron',
  label: 'Icosahedron',
  description: 'A regular icosahedron centred on the origin.',
  params: [lengthParam('radius', 'Inradius', 0.45, 'From the centre to the middle of a face.', [0, 1])],
  exactness: 'bound',
  citation: 'Mercury, hg_sdf, fIcosahedron (fGDF) — https://mercury.sexy/hg_sdf/',
  helper,
  args: (ctx) => [ctx.param('radius')],
  // Circumradius / inradius of an icosahedron is about 1.2584.
  bounds: (p) => { const s = 1.26 * num(p, 'radius'); return symmetricBox(s, s, s); },
});
