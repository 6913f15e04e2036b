import { call, member } from '../../ast/index.ts';
import type { CombinerOp } from '../types.ts';
import { opUnion, unionBounds } from './blend.ts';

export const union: CombinerOp = {
  kind: 'union',
  category: 'combiner',
  label: 'Union',
  description: 'All children together: the nearest surface wins.',
  signature: { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' },
  params: [],
  exactness: 'bound',
  citation: 'Inigo Quilez, "distance functions", opUnion — https://iquilezles.org/articles/distfunctions/',
  combine: (ctx, acc, next) => {
    ctx.require(opUnion);
    return call('opUnion', acc, next);
  },
  bounds: (_params, children) => unionBounds(children),
  // A child farther than the nearest surface so far cannot be the nearest.
  cullBeyond: (_ctx, acc) => member(acc, 'd'),
};
