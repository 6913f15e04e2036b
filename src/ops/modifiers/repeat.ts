import { extentsParam } from '../params.ts';
import { anyField, dimNames, modifier } from './define.ts';

export const repeat = modifier({
  kind: 'repeat',
  category: 'modifier',
  label: 'Repeat',
  description: 'Repeats the shape without end on a grid; a period of 0 leaves that axis alone.',
  params: [extentsParam('period', 'Period', [1.5, 0, 1.5], 'Spacing of the copies along each axis (0: no repetition on that axis).')],
  exactness: 'exact',
  exactnessNote: 'when the child is symmetric and lies inside one cell',
  citation: 'Inigo Quilez, "domain repetition", opRepetition — https://iquilezles.org/articles/sdfrepetition/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => {
    const { V, sw } = dimNames(ctx.dim);
    return `
      let on: ${V} = step(${V}(1e-6), period${sw});
      let s: ${V} = max(period${sw}, ${V}(1e-6));
      return ${ctx.inner}(p - on * s * floor(p / s + 0.5));`;
  },
  bounds: (p, b) => ((p.period as readonly number[]).some((x) => x > 0) ? null : b),
});
