import { intParam, lengthParam } from '../params.ts';
import { anyField, grow, modifier } from './define.ts';

export const onion = modifier({
  kind: 'onion',
  category: 'modifier',
  label: 'Onion',
  description: 'Hollows the shape into a shell; more layers split each shell in two, each half as thick.',
  params: [
    lengthParam('thickness', 'Thickness', 0.04, 'Half the thickness of the first shell; each further layer halves it.', [0, 0.3]),
    intParam('layers', 'Layers', 1, 1, 6, 'How many times to hollow: n layers give 2^(n-1) nested shells.'),
  ],
  exactness: 'exact',
  exactnessNote: 'for an exact child',
  citation: 'Inigo Quilez, "distance functions", opOnion — https://iquilezles.org/articles/distfunctions/',
  signature: { input: anyField, output: 'same' },
  emit: (ctx) => {
    const n = ctx.option('layers') as number;
    const lines = Array.from({ length: n }, (_, i) => `s.d = abs(s.d) - thickness${i > 0 ? ` * ${1 / 2 ** i}` : ''};`);
    return `var s: Sample = ${ctx.inner}(p);\n${lines.join('\n')}\nreturn s;`;
  },
  bounds: (p, b) => grow(b, 2 * (p.thickness as number)),
});
