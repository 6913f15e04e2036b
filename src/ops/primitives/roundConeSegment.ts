import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';
import { dot2v3 } from './common.ts';

const helper = wgslHelper('Round cone from a (radius r1) to b (radius r2) (exact).', `
fn sdRoundConeSegment(p: vec3f, a: vec3f, b: vec3f, r1: f32, r2: f32) -> f32 {
  let ba: vec3f = b - a;
  let l2: f32 = max(dot(ba, ba), 1e-12);
  let rr: f32 = r1 - r2;
  if (rr * rr >= l2) {
    // One sphere holds the other: the shape is the larger sphere.
    return min(length(p - a) - r1, length(p - b) - r2);
  }
  let a2: f32 = l2 - rr * rr;
  let il2: f32 = 1.0 / l2;
  let pa: vec3f = p - a;
  let y: f32 = dot(pa, ba);
  let z: f32 = y - l2;
  let x2: f32 = dot2v3(pa * l2 - ba * y);
  let y2: f32 = y * y * l2;
  let z2: f32 = z * z * l2;
  let k: f32 = sign(rr) * rr * rr * x2;
  if (sign(z) * a2 * z2 > k) {
    return sqrt(x2 + z2) * il2 - r2;
  }
  if (sign(y) * a2 * y2 < k) {
    return sqrt(x2 + y2) * il2 - r1;
  }
  return (sqrt(max(x2 * a2 * il2, 0.0)) + y * rr) * il2 - r1;
}`, [dot2v3]);

export const roundConeSegment = primitive3d({
  kind: 'roundConeSegment',
  label: 'Round cone (two points)',
  description: 'Two spheres at any two points joined by a cone that touches both.',
  params: [
    pointParam('a', 'Centre A', [0, -0.3, 0], 'Centre of the first sphere.'),
    pointParam('b', 'Centre B', [0.3, 0.4, 0], 'Centre of the second sphere.'),
    lengthParam('radiusA', 'Radius at A', 0.3, 'Radius of the first sphere.'),
    lengthParam('radiusB', 'Radius at B', 0.12, 'Radius of the second sphere.'),
  ],
  exactness: 'exact',
  citation: iq('sdRoundCone (arbitrary)'),
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('radiusA'), ctx.param('radiusB')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b')], Math.max(num(p, 'radiusA'), num(p, 'radiusB'))),
});
