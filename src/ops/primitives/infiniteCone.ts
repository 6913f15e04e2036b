import { iq, primitive3d, sinCos } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { angleParam } from '../params.ts';

const helper = wgslHelper('Infinite cone: tip at the origin opening towards -Y, sin/cos of the half angle c (exact).', `
fn sdInfiniteCone(p: vec3f, c: vec2f) -> f32 {
  let q: vec2f = vec2f(length(p.xz), -p.y);
  let d: f32 = length(q - c * max(dot(q, c), 0.0));
  return d * select(1.0, -1.0, q.x * c.y - q.y * c.x < 0.0);
}`);

export const infiniteCone = primitive3d({
  kind: 'infiniteCone',
  label: 'Infinite cone',
  description: 'A cone with its tip at the origin, opening downwards without end.',
  params: [
    angleParam('angle', 'Half angle', 30, 'Angle between the axis and the side.', 1, 89),
  ],
  exactness: 'exact',
  citation: iq('sdCone (infinite)'),
  helper,
  args: (ctx) => [sinCos(ctx.param('angle'))],
  bounds: (p) => null,
});
