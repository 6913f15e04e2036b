import { call, intrinsic, neg, sub } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam } from '../params.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp } from '../types.ts';

// The part's wall of thickness w (inward), or the lattice where it lies inside the part:
// max(a, min(-a - w, b)). The wall keeps the part's colour, the lattice its own.
const opInfill = wgslHelper('Infill: the part a hollowed to a wall w thick, filled with the lattice b clipped to it (bound).', `
fn opInfill(a: Sample, b: Sample, w: f32) -> Sample {
  var s: Sample = b;
  if (-a.d - w < b.d) {
    s = Sample(-a.d - w, a.color, a.id, a.finish);
  }
  if (a.d > s.d) {
    s = a;
  }
  return s;
}`, [sampleStruct]);

export const infill: CombinerOp = {
  kind: 'infill',
  category: 'combiner',
  label: 'Infill',
  description: 'The first child (the part) as a wall of the given thickness, filled with the second (a lattice, or any shape) where it lies inside.',
  signature: { children: 'field-list', minChildren: 2, maxChildren: 2, output: 'same' },
  params: [lengthParam('wall', 'Wall', 0.05, 'Thickness of the part\'s outer wall, inward from its surface.', [0, 0.5])],
  exactness: 'bound',
  citation: 'Shell and clipped lattice, max(a, min(-a - w, b)): min and max of bounds are bounds',
  combine: (ctx, acc, next) => {
    ctx.require(opInfill);
    return call('opInfill', acc, next, ctx.param('wall'));
  },
  combineDistance: (ctx, acc, next) => intrinsic('max', acc, intrinsic('min', sub(neg(acc), ctx.param('wall')), next)),
  grouping: { kind: 'positional' },
  bounds: (_params, children) => children[0] ?? null,
};
