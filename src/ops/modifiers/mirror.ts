import { boolParam, lengthParam } from '../params.ts';
import type { Aabb } from '../types.ts';
import { anyField, dimNames, modifier } from './define.ts';

export const mirror = modifier({
  kind: 'mirror',
  category: 'modifier',
  label: 'Mirror',
  description: 'Reflects the positive side of the shape across the chosen planes through the node origin.',
  params: [
    boolParam('x', 'Across X', true, 'Mirror across the YZ plane (x -> -x).'),
    boolParam('y', 'Across Y', false, 'Mirror across the XZ plane.'),
    boolParam('z', 'Across Z', false, 'Mirror across the XY plane (3D only).'),
    lengthParam('smoothness', 'Smoothness', 0, 'Rounds the crease where the halves meet (0: sharp).', [0, 0.5]),
  ],
  exactness: 'exact',
  exactnessNote: 'for an exact child on the positive side of the planes, with smoothness 0',
  citation: 'Symmetry by folding, abs(p) (Quilez, "distance functions", opSymX); smooth fold sqrt(x² + k²)',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => {
    const { V } = dimNames(ctx.dim);
    const axes = (ctx.dim === 3 ? ['x', 'y', 'z'] : ['x', 'y']).filter((a) => ctx.option(a));
    const folds = axes.map((a) => `q.${a} = sqrt(q.${a} * q.${a} + smoothness * smoothness);`);
    return `var q: ${V} = p;\n${folds.join('\n')}\nreturn ${ctx.inner}(q);`;
  },
  bounds: (p, b) => {
    if (!b) return null;
    const min = [...b.min] as [number, number, number];
    const max = [...b.max] as [number, number, number];
    ['x', 'y', 'z'].forEach((a, i) => {
      if (p[a]) { const m = Math.max(Math.abs(min[i]!), Math.abs(max[i]!)); min[i] = -m; max[i] = m; }
    });
    return { min, max } as Aabb;
  },
});
