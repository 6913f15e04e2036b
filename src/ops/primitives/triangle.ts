import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';
import { dot2v3 } from './common.ts';

const helper = wgslHelper('Distance to the triangle abc minus a half-thickness t (exact).', `
fn sdTriangle(p: vec3f, a: vec3f, b: vec3f, c: vec3f, t: f32) -> f32 {
  let ba: vec3f = b - a;
  let pa: vec3f = p - a;
  let cb: vec3f = c - b;
  let pb: vec3f = p - b;
  let ac: vec3f = a - c;
  let pc: vec3f = p - c;
  let nor: vec3f = cross(ba, ac);
  let inside: f32 = sign(dot(cross(ba, nor), pa)) + sign(dot(cross(cb, nor), pb)) + sign(dot(cross(ac, nor), pc));
  var d2: f32 = dot(nor, pa) * dot(nor, pa) / max(dot2v3(nor), 1e-12);
  if (inside < 2.0) {
    d2 = min(min(
      dot2v3(ba * clamp(dot(ba, pa) / max(dot2v3(ba), 1e-12), 0.0, 1.0) - pa),
      dot2v3(cb * clamp(dot(cb, pb) / max(dot2v3(cb), 1e-12), 0.0, 1.0) - pb)),
      dot2v3(ac * clamp(dot(ac, pc) / max(dot2v3(ac), 1e-12), 0.0, 1.0) - pc));
  }
  return sqrt(d2) - t;
}`, [dot2v3]);

export const triangle = primitive3d({
  kind: 'triangle',
  label: 'Triangle',
  description: 'A flat triangle between three points, thickened into a thin plate.',
  params: [
    pointParam('a', 'Corner A', [-0.5, 0, -0.3], 'First corner.'),
    pointParam('b', 'Corner B', [0.5, 0, -0.3], 'Second corner.'),
    pointParam('c', 'Corner C', [0, 0.1, 0.5], 'Third corner.'),
    lengthParam('thickness', 'Thickness', 0.02, 'Half the thickness of the plate (0: an infinitely thin triangle).', [0, 0.2]),
  ],
  exactness: 'exact',
  citation: iq('udTriangle') + ', minus a thickness',
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('c'), ctx.param('thickness')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b'), v3(p, 'c')], num(p, 'thickness')),
});
