import { extentsParam } from '../params.ts';
import { anyField, dimNames, grow, modifier } from './define.ts';

export const elongate = modifier({
  kind: 'elongate',
  category: 'modifier',
  label: 'Elongate',
  description: 'Cuts the shape at its node origin and pulls the halves apart, filling the gap (any subtree).',
  params: [extentsParam('extent', 'Extent', [0.3, 0, 0], 'How far each half moves out along each axis (z is ignored in 2D).')],
  exactness: 'exact',
  exactnessNote: 'for an exact child symmetric about its node origin',
  citation: 'Inigo Quilez, "distance functions", opElongate (exact form) — https://iquilezles.org/articles/distfunctions/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => {
    const { V, sw } = dimNames(ctx.dim);
    const maxq = ctx.dim === 3 ? 'max(q.x, max(q.y, q.z))' : 'max(q.x, q.y)';
    return `
      let q: ${V} = abs(p) - extent${sw};
      let s: Sample = ${ctx.inner}(sign(p) * max(q, ${V}(0.0)));
      return Sample(s.d + min(${maxq}, 0.0), s.color, s.id, s.finish);`;
  },
  bounds: (p, b) => grow(b, p.extent as readonly number[]),
});
