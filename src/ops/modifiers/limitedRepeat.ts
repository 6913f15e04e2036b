import { opUnion } from '../combiners/blend.ts';
import { boolParam, extentsParam } from '../params.ts';
import { anyField, dimNames, grow, modifier } from './define.ts';

const axes = ['X', 'Y', 'Z'];

export const limitedRepeat = modifier({
  kind: 'limitedRepeat',
  category: 'modifier',
  label: 'Repeat (limited)',
  description: 'A block of copies: a count on each side of the original along each axis.',
  params: [
    { ...extentsParam('period', 'Period', [0.8, 0.8, 0.8], 'Spacing of the copies along each axis.'), min: 0 },
    { ...extentsParam('count', 'Copies each side', [2, 0, 1], 'Whole copies on each side of the original, per axis (0: none).'), unit: 'none' },
    boolParam('neighbours', 'Check neighbours', true, 'Also evaluate the next copy on each axis, so shapes that are not symmetric or overlap their cell stay correct (costs 2^dims evaluations).'),
  ],
  exactness: 'exact',
  exactnessNote: 'when each copy lies within one cell of its neighbours (neighbour checking on)',
  citation: 'Inigo Quilez, "domain repetition", limited repetition with neighbour checking — https://iquilezles.org/articles/sdfrepetition/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => {
    const { V, sw } = dimNames(ctx.dim);
    const lines = [
      `let s: ${V} = max(period${sw}, ${V}(1e-6));`,
      `let l: ${V} = floor(count${sw} + 0.5);`,
      `let id: ${V} = clamp(floor(p / s + 0.5), -l, l);`,
      `var best: Sample = ${ctx.inner}(p - s * id);`,
    ];
    if (ctx.option('neighbours')) {
      ctx.require(opUnion);
      lines.push(`let o: ${V} = sign(p - s * id);`);
      const n = ctx.dim === 3 ? 8 : 4;
      for (let i = 1; i < n; i++) {
        const bits = Array.from({ length: ctx.dim }, (_, k) => ((i >> k) & 1).toFixed(1));
        lines.push(`best = opUnion(best, ${ctx.inner}(p - s * clamp(id + ${V}(${bits.join(', ')}) * o, -l, l)));`);
      }
    }
    lines.push('return best;');
    return lines.join('\n');
  },
  bounds: (p, b) => {
    const period = p.period as readonly number[];
    const count = (p.count as readonly number[]).map((c) => Math.floor(c + 0.5));
    return grow(b, period.map((s, i) => s * count[i]!));
  },
  check: (p) => {
    const period = p.period as readonly number[];
    const count = p.count as readonly number[];
    const zero = axes.filter((_, i) => Math.floor(count[i]! + 0.5) > 0 && period[i]! <= 0);
    return zero.length > 0 ? `the period along ${zero.join(', ')} is 0, so the copies would sit on top of each other` : null;
  },
});
