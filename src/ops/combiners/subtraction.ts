import { call, intrinsic, neg } from '../../ast/index.ts';
import type { CombinerOp } from '../types.ts';
import { opSubtraction } from './blend.ts';

export const subtraction: CombinerOp = {
  kind: 'subtraction',
  category: 'combiner',
  label: 'Subtraction',
  description: 'The first child with every later child carved out of it.',
  signature: { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' },
  params: [],
  exactness: 'bound',
  citation: 'Inigo Quilez, "distance functions", opSubtraction — https://iquilezles.org/articles/distfunctions/',
  combine: (ctx, acc, next) => {
    ctx.require(opSubtraction);
    return call('opSubtraction', acc, next);
  },
  combineDistance: (_ctx, acc, next) => intrinsic('max', acc, neg(next)),
  grouping: { kind: 'afterFirst', ordered: false },
  bounds: (_params, children) => children[0] ?? null,
};
