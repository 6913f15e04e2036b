import { call } from '../../ast/index.ts';
import type { CombinerOp } from '../types.ts';
import { opSubtraction } from './blend.ts';

export const subtraction: CombinerOp = {
  kind: 'subtraction',
  category: 'combiner',
  label: 'Subtraction',
  description: 'The first child with every later child carved out of it.',
  signature: { children: 'sdf3-list', minChildren: 1, output: 'sdf3' },
  params: [],
  exactness: 'bound',
  citation: 'Inigo Quilez, "distance functions", opSubtraction — https://iquilezles.org/articles/distfunctions/',
  combine: (ctx, acc, next) => {
    ctx.require(opSubtraction);
    return call('opSubtraction', acc, next);
  },
  bounds: (_params, children) => children[0] ?? null,
};
