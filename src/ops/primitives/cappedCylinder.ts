import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';

const helper = wgslHelper('Cylinder from a to b with radius r (exact).', `
fn sdCappedCylinder(p: vec3f, a: vec3f, b: vec3f, r: f32) -> f32 {
  let ba: vec3f = b - a;
  let pa: vec3f = p - a;
  let baba: f32 = max(dot(ba, ba), 1e-12);
  let paba: f32 = dot(pa, ba);
  let x: f32 = length(pa * baba - ba * paba) - r * baba;
  let y: f32 = abs(paba - baba * 0.5) - baba * 0.5;
  let x2: f32 = x * x;
  let y2: f32 = y * y * baba;
  var d: f32 = select(0.0, x2, x > 0.0) + select(0.0, y2, y > 0.0);
  if (max(x, y) < 0.0) {
    d = -min(x2, y2);
  }
  return sign(d) * sqrt(abs(d)) / baba;
}`);

export const cappedCylinder = primitive3d({
  kind: 'cappedCylinder',
  label: 'Capped cylinder (two points)',
  description: 'A cylinder between two points.',
  params: [
    pointParam('a', 'End A', [0, -0.4, 0], 'Centre of one end.'),
    pointParam('b', 'End B', [0.3, 0.4, 0], 'Centre of the other end.'),
    lengthParam('radius', 'Radius', 0.25, 'Radius of the cylinder.', [0, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdCappedCylinder (arbitrary)'),
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('radius')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b')], num(p, 'radius')),
});
