import { sizeParam } from '../params.ts';
import { anyField, modifier } from './define.ts';

export const scale = modifier({
  kind: 'scale',
  category: 'modifier',
  label: 'Scale',
  description: 'Scales the shape uniformly, with the distance scaled back so it stays a distance.',
  params: [{ ...sizeParam('factor', 'Factor', 1.5, 'How many times larger.', [0.1, 4]), unit: 'none' }],
  exactness: 'exact',
  exactnessNote: 'for an exact child',
  citation: 'Inigo Quilez, "distance functions", opScale — https://iquilezles.org/articles/distfunctions/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => `
    let s: Sample = ${ctx.inner}(p / factor);
    return Sample(s.d * factor, s.color, s.id, s.finish);`,
  bounds: (p, b) => {
    if (!b) return null;
    const f = p.factor as number;
    return { min: [b.min[0] * f, b.min[1] * f, b.min[2] * f], max: [b.max[0] * f, b.max[1] * f, b.max[2] * f] };
  },
});
