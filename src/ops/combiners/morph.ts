import { call, intrinsic } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { numberParam } from '../params.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp } from '../types.ts';
import { unionBounds } from './blend.ts';

const opMorph = wgslHelper('Linear morph from a (t = 0) to b (t = 1); colour and finish mix with the same t.', `
fn opMorph(a: Sample, b: Sample, t: f32) -> Sample {
  return Sample(mix(a.d, b.d, t), mix(a.color, b.color, t), select(a.id, b.id, t > 0.5), mix(a.finish, b.finish, t));
}`, [sampleStruct]);

export const morph: CombinerOp = {
  kind: 'morph',
  category: 'combiner',
  label: 'Morph',
  description: 'A shape part way between its two children.',
  signature: { children: 'field-list', minChildren: 2, maxChildren: 2, output: 'same' },
  params: [numberParam('t', 'Amount', 0.5, 'How far from the first child (0) to the second (1).', 0, 1, [0, 1])],
  exactness: 'bound',
  citation: 'Linear interpolation of distance fields (a convex combination of 1-Lipschitz fields is 1-Lipschitz)',
  combine: (ctx, acc, next) => {
    ctx.require(opMorph);
    return call('opMorph', acc, next, ctx.param('t'));
  },
  combineDistance: (ctx, acc, next) => intrinsic('mix', acc, next, ctx.param('t')),
  grouping: { kind: 'positional' },
  bounds: (_params, children) => unionBounds(children),
};
