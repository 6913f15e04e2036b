import { call, intrinsic, neg } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp } from '../types.ts';
import { unionBounds } from './blend.ts';

const opXor = wgslHelper('Exclusive or: inside exactly one of a and b; the surface takes the nearer sample\'s colour.', `
fn opXor(a: Sample, b: Sample) -> Sample {
  let d: f32 = max(min(a.d, b.d), -max(a.d, b.d));
  if (abs(a.d) < abs(b.d)) {
    return Sample(d, a.color, a.id, a.finish);
  }
  return Sample(d, b.color, b.id, b.finish);
}`, [sampleStruct]);

export const xor: CombinerOp = {
  kind: 'xor',
  category: 'combiner',
  label: 'Exclusive or',
  description: 'Where exactly one of the children is: overlaps are cut away.',
  signature: { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' },
  params: [],
  exactness: 'bound',
  citation: 'Inigo Quilez, "distance functions", opXor — https://iquilezles.org/articles/distfunctions/',
  combine: (ctx, acc, next) => {
    ctx.require(opXor);
    return call('opXor', acc, next);
  },
  combineDistance: (_ctx, acc, next) => intrinsic('max', intrinsic('min', acc, next), neg(intrinsic('max', acc, next))),
  grouping: { kind: 'any', identity: 'outside', ordered: true },
  bounds: (_params, children) => unionBounds(children),
};
