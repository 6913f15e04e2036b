import { iq, num, primitive3d, sinCos, symmetricBox } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam, lengthParam } from '../params.ts';

const helper = wgslHelper('Capped torus: arc of half-angle with sin/cos sc around +Y, ring ra, tube rb (exact).', `
fn sdCappedTorus(p0: vec3f, sc: vec2f, ra: f32, rb: f32) -> f32 {
  let p: vec3f = vec3f(abs(p0.x), p0.y, p0.z);
  var k: f32 = length(p.xy);
  if (sc.y * p.x > sc.x * p.y) {
    k = dot(p.xy, sc);
  }
  return sqrt(max(dot(p, p) + ra * ra - 2.0 * ra * k, 0.0)) - rb;
}`);

export const cappedTorus = primitive3d({
  kind: 'cappedTorus',
  label: 'Capped torus',
  description: 'A torus arc in the XY plane, open towards -Y, with round caps.',
  params: [
    angleParam('aperture', 'Aperture', 120, 'Half the arc angle, measured from +Y.'),
    lengthParam('majorRadius', 'Ring radius', 0.5, 'From the centre to the middle of the tube.'),
    lengthParam('minorRadius', 'Tube radius', 0.12, 'Radius of the tube.', [0, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdCappedTorus'),
  helper,
  args: (ctx) => [sinCos(ctx.param('aperture')), ctx.param('majorRadius'), ctx.param('minorRadius')],
  bounds: (p) => { const r = num(p, 'majorRadius') + num(p, 'minorRadius'); return symmetricBox(r, r, num(p, 'minorRadius')); },
});
