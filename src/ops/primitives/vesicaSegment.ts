import { iq, num, pointsBox, primitive3d, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, pointParam } from '../params.ts';

const helper = wgslHelper('Vesica from a to b with half width w at the middle (exact).', `
fn sdVesicaSegment(p: vec3f, a: vec3f, b: vec3f, w0: f32) -> f32 {
  let c: vec3f = (a + b) * 0.5;
  let l: f32 = max(length(b - a), 1e-6);
  let v: vec3f = (b - a) / l;
  let y: f32 = dot(p - c, v);
  let q: vec2f = vec2f(length(p - c - y * v), abs(y));
  let r: f32 = 0.5 * l;
  let w: f32 = clamp(w0, 1e-6, r * 0.999);
  let d: f32 = 0.5 * (r * r - w * w) / w;
  var h: vec3f = vec3f(-d, 0.0, d + w);
  if (r * q.x < d * (q.y - r)) {
    h = vec3f(0.0, r, 0.0);
  }
  return length(q - h.xy) - h.z;
}`);

export const vesicaSegment = primitive3d({
  kind: 'vesicaSegment',
  label: 'Vesica segment',
  description: 'A pointed lens shape between two points, revolved about the segment.',
  params: [
    pointParam('a', 'Tip A', [0, -0.5, 0], 'One tip.'),
    pointParam('b', 'Tip B', [0, 0.5, 0], 'The other tip.'),
    lengthParam('width', 'Half width', 0.25, 'Radius at the middle (less than half the length).', [0, 1]),
  ],
  exactness: 'exact',
  citation: iq('sdVesicaSegment'),
  helper,
  args: (ctx) => [ctx.param('a'), ctx.param('b'), ctx.param('width')],
  bounds: (p) => pointsBox([v3(p, 'a'), v3(p, 'b')], num(p, 'width')),
});
