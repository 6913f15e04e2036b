import { iq, primitive3d, symmetricBox, v3 } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { extentsParam } from '../params.ts';

const helper = wgslHelper('Ellipsoid with radii r: the k0 (k0 - 1) / k1 estimate (approximate).', `
fn sdEllipsoid(p: vec3f, r: vec3f) -> f32 {
  let k0: f32 = length(p / r);
  let k1: f32 = length(p / (r * r));
  if (k1 < 1e-12) {
    return -min(r.x, min(r.y, r.z));
  }
  return k0 * (k0 - 1.0) / k1;
}`);

export const ellipsoid = primitive3d({
  kind: 'ellipsoid',
  label: 'Ellipsoid',
  description: 'A sphere stretched to a radius along each axis.',
  params: [
    { ...extentsParam('radii', 'Radii', [0.6, 0.35, 0.4], 'Radius along each local axis.'), min: 0.001 },
  ],
  exactness: 'approximate',
  exactnessNote: 'Quilez calls it a bound; measured, it overestimates the depth inside and is not 1-Lipschitz there',
  citation: iq('sdEllipsoid (bound)'),
  helper,
  args: (ctx) => [ctx.param('radii')],
  innerBall: (p) => ({ centre: [0, 0, 0], radius: Math.min(...(p.radii as number[])) }),
  bounds: (p) => { const [x, y, z] = v3(p, 'radii'); return symmetricBox(x, y, z); },
  // Far off the axes the estimate falls short of the distance, by as much as the radii differ.
  outsideFactor: (p) => { const r = v3(p, 'radii'); return Math.min(...r) / Math.max(...r); },
});
