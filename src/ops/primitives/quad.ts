import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';
import { dot2v3 } from './common.ts';

const helper = wgslHelper('Distance to the planar quad abcd minus a half-thickness t (exact for planar convex quads).', `
fn sdQuad(p: vec3f, a: vec3f, b: vec3f, c: vec3f, d: vec3f, t: f32) -> f32 {
  let ba: vec3f = b - a;
  let pa: vec3f = p - a;
  let cb: vec3f = c - b;
  let pb: vec3f = p - b;
  let dc: vec3f = d - c;
  let pc: vec3f = p - c;
  let ad: vec3f = a - d;
  let pd: vec3f = p - d;
  let nor: vec3f = cross(ba, ad);
  let inside: f32 = sign(dot(cross(ba, nor), pa)) + sign(dot(cross(cb, nor), pb))
    + sign(dot(cross(dc, nor), pc)) + sign(dot(cross(ad, nor), pd));
  var d2: f32 = dot(nor, pa) * dot(nor, pa) / max(dot2v3(nor), 1e-12);
  if (inside < 3.0) {
    d2 = min(min(min(
      dot2v3(ba * clamp(dot(ba, pa) / max(dot2v3(ba), 1e-12), 0.0, 1.0) - pa),
      dot2v3(cb * clamp(dot(cb, pb) / max(dot2v3(cb), 1e-12), 0.0, 1.0) - pb)),
      dot2v3(dc * clamp(dot(dc, pc) / max(dot2v3(dc), 1e-12), 0.0, 1.0) - pc)),
      dot2v3(ad * clamp(dot(ad, pd) / max(dot2v3(ad), 1e-12), 0.0, 1.0) - pd));
  }
  return sqrt(d2) - t;
}`, [dot2v3]);

export const quad = primitive3d({
  kind: 'quad',
  label: 'Quad',
  description: 'A flat four-sided plate between four points (keep them in one plane).',
  params: [
    pointParam('a', 'Corner A', [-0.5, 0, -0.5], 'First corner.'),
    pointParam('b', 'Corner B', [0.5, 0, -0.5], 'Second corner.'),
    pointParam('c', 'Corner C', [0.5, 0, 0.5], 'Third corner.'),
    pointParam('d', 'Corner D', [-0.5, 0, 0.5], 'Fourth corner.'),
    lengthParam('thickness', 'Thickness', 0.02, 'Half the thickness of the plate (0: an infinitely thin quad).', [0, 0.2]),
  ],
  exactness: 'exact',
  exactnessNote: 'for a planar, convex quad',
  citation: iq('udQuad') + ', minus a thickness',
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('c'), ctx.param('d'), ctx.param('thickness')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b'), v3(p, 'c'), v3(p, 'd')], num(p, 'thickness')),
});
