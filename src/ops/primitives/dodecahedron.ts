import { num, primitive3d, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';

// Face normals of a dodecahedron: (0, ±1, φ) and its cyclic permutations, normalised.
const helper = wgslHelper('Regular dodecahedron with inradius r: the farthest of its six face-plane pairs (bound).', `
fn sdDodecahedron(p: vec3f, r: f32) -> f32 {
  let a: f32 = 0.5257311121;
  let b: f32 = 0.8506508084;
  var d: f32 = max(abs(dot(p, vec3f(0.0, a, b))), abs(dot(p, vec3f(0.0, -a, b))));
  d = max(d, max(abs(dot(p, vec3f(a, b, 0.0))), abs(dot(p, vec3f(-a, b, 0.0)))));
  d = max(d, max(abs(dot(p, vec3f(b, 0.0, a))), abs(dot(p, vec3f(-b, 0.0, a)))));
  return d - r;
}`);

export const dodecahedron = primitive3d({
  kind: 'dodecahedron',
  label: 'Dodecahedron',
  description: 'A regular dodecahedron centred on the origin.',
  params: [lengthParam('radius', 'Inradius', 0.45, 'From the centre to the middle of a face.', [0, 1])],
  exactness: 'bound',
  citation: 'Mercury, hg_sdf, fDodecahedron (fGDF) — https://mercury.sexy/hg_sdf/',
  helper,
  args: (ctx) => [ctx.param('radius')],
  // Circumradius / inradius of a dodecahedron is about 1.2585.
  bounds: (p) => { const s = 1.26 * num(p, 'radius'); return symmetricBox(s, s, s); },
});
