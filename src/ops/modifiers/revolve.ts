import { offsetParam } from '../params.ts';
import { modifier } from './define.ts';

export const revolve = modifier({
  kind: 'revolve',
  category: 'modifier',
  label: 'Revolve',
  description: 'Spins a 2D shape about the Y axis: its X becomes the distance from the axis (plus an offset).',
  params: [offsetParam('offset', 'Offset', 0.4, 'How far from the axis the shape\'s origin travels.', [0, 2])],
  exactness: 'exact',
  exactnessNote: 'for an exact 2D child',
  citation: 'Inigo Quilez, "distance functions", opRevolution — https://iquilezles.org/articles/distfunctions/',
  signature: { input: ['sdf2'], output: 'sdf3' },
  emit: (ctx) => `return ${ctx.inner}(vec2f(length(p.xz) - offset, p.y));`,
  bounds: (p, b) => {
    if (!b) return null;
    const o = p.offset as number;
    const r = Math.max(Math.abs(b.min[0] + o), Math.abs(b.max[0] + o));
    return { min: [-r, b.min[1], -r], max: [r, b.max[1], r] };
  },
});
