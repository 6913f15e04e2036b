import { primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';

// g(q) = sin x cos y + sin y cos z + sin z cos x has |∇g| <= √3, so with
// q = p * 2π / period the shell |g| / (√3 · 2π / period) - t never overestimates.
const helper = wgslHelper('Gyroid shell: cell size period, half-thickness t; g scaled by its Lipschitz constant (bound).', `
fn sdGyroid(p: vec3f, period: f32, t: f32) -> f32 {
  let w: f32 = 6.283185307 / period;
  let q: vec3f = p * w;
  let g: f32 = dot(sin(q), cos(q.yzx));
  return abs(g) / (1.732050808 * w) - t;
}`);

export const gyroid = primitive3d({
  kind: 'gyroid',
  label: 'Gyroid',
  description: 'A triply periodic minimal surface filling space; intersect it with a shape to bound it.',
  params: [
    sizeParam('period', 'Cell size', 1, 'Length of one repeating cell.', [0.1, 4]),
    lengthParam('thickness', 'Thickness', 0.03, 'Half the thickness of the wall.', [0, 0.5]),
  ],
  exactness: 'bound',
  citation: 'Schoen gyroid, g = sin x cos y + sin y cos z + sin z cos x, normalised by its gradient bound √3',
  helper,
  args: (ctx) => [ctx.param('period'), ctx.param('thickness')],
  bounds: () => null,
});
