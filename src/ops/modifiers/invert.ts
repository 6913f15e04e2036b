import { anyField, modifier } from './define.ts';

export const invert = modifier({
  kind: 'invert',
  category: 'modifier',
  label: 'Invert',
  description: 'Swaps inside and outside: the complement of the shape (useful inside a subtraction or intersection).',
  params: [],
  exactness: 'exact',
  exactnessNote: 'for an exact child',
  citation: 'Complement of a signed distance field: -d',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => `
    let s: Sample = ${ctx.inner}(p);
    return Sample(-s.d, s.color, s.id, s.finish);`,
  bounds: () => null,
});
