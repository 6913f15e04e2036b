import { call, intrinsic } from '../../ast/index.ts';
import type { CombinerOp } from '../types.ts';
import { intersectionBounds, opIntersection } from './blend.ts';

export const intersection: CombinerOp = {
  kind: 'intersection',
  category: 'combiner',
  label: 'Intersection',
  description: 'Only where all children overlap.',
  signature: { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' },
  params: [],
  exactness: 'bound',
  citation: 'Inigo Quilez, "distance functions", opIntersection — https://iquilezles.org/articles/distfunctions/',
  combine: (ctx, acc, next) => {
    ctx.require(opIntersection);
    return call('opIntersection', acc, next);
  },
  combineDistance: (_ctx, acc, next) => intrinsic('max', acc, next),
  grouping: { kind: 'any', identity: 'inside', ordered: false },
  bounds: (_params, children) => intersectionBounds(children),
};
