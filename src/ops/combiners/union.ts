import { call, intrinsic } from '../../ast/index.ts';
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
  combineDistance: (_ctx, acc, next) => intrinsic('min', acc, next),
  grouping: { kind: 'any', identity: 'outside', ordered: false },
  // A child farther than the nearest surface so far cannot be the nearest.
  reach: () => 0,
  bounds: (_params, children) => unionBounds(children),
};
