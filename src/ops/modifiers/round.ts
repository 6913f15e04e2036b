import { lengthParam } from '../params.ts';
import { anyField, grow, modifier } from './define.ts';

export const round = modifier({
  kind: 'round',
  category: 'modifier',
  label: 'Round',
  description: 'Grows the shape by a radius, rounding every edge and corner.',
  params: [lengthParam('radius', 'Radius', 0.05, 'How far the surface moves outwards.', [0, 0.5])],
  exactness: 'exact',
  exactnessNote: 'outside, for an exact child',
  citation: 'Inigo Quilez, "distance functions", opRound — https://iquilezles.org/articles/distfunctions/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => `
    let s: Sample = ${ctx.inner}(p);
    return Sample(s.d - radius, s.color, s.id, s.finish);`,
  bounds: (p, b) => grow(b, p.radius as number),
});
