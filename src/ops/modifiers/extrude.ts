import { lengthParam } from '../params.ts';
import { modifier } from './define.ts';

export const extrude = modifier({
  kind: 'extrude',
  category: 'modifier',
  label: 'Extrude',
  description: 'Turns a 2D shape in the XY plane into a 3D slab along Z.',
  params: [lengthParam('halfHeight', 'Half depth', 0.15, 'Half the depth of the slab along Z.', [0, 1])],
  exactness: 'exact',
  exactnessNote: 'for an exact 2D child',
  citation: 'Inigo Quilez, "distance functions", opExtrusion — https://iquilezles.org/articles/distfunctions/',
  signature: { input: ['sdf2'], output: 'sdf3' },
  emit: (ctx) => `
    let s: Sample = ${ctx.inner}(p.xy);
    let w: vec2f = vec2f(s.d, abs(p.z) - halfHeight);
    return Sample(min(max(w.x, w.y), 0.0) + length(max(w, vec2f(0.0))), s.color, s.id, s.finish);`,
  bounds: (p, b) => (b ? { min: [b.min[0], b.min[1], -(p.halfHeight as number)], max: [b.max[0], b.max[1], p.halfHeight as number] } : null),
});
