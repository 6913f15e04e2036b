import { call, intrinsic, neg, sub, type Expr } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp, EmitContext } from '../types.ts';

/*
 * The part's wall of thickness w (inward), or the lattice where it lies inside the part:
 * max(a, min(-a - w, b')). The wall keeps the part's colour, the lattice its own.
 *
 * Graded: the lattice is g thicker at the wall's inner face, less in proportion deeper in, and as it
 * was from gd below the face: b' = (b - e / 2) / (1 + k / 2), with e = g · clamp(1 - depth / gd, 0, 1),
 * depth = -a - w, and k = g / gd. e's slope is at most k (a is 1-Lipschitz), so b - e / 2 is at most
 * 1 + k / 2 Lipschitz, and dividing by that keeps it a bound.
 */
const infillLattice = wgslHelper('The graded lattice of an infill: b thickened by up to g at the wall\'s inner face (depth -a - w), fading over gd, kept a bound.', `
fn infillLattice(a: f32, b: f32, w: f32, g: f32, gd: f32) -> f32 {
  let reach: f32 = max(gd, 1e-6);
  let e: f32 = g * clamp(1.0 - (-a - w) / reach, 0.0, 1.0);
  return (b - 0.5 * e) / (1.0 + 0.5 * g / reach);
}`);

const opInfill = wgslHelper('Infill: the part a hollowed to a wall w thick, filled with the lattice b clipped to it, the lattice g thicker at the wall fading over gd (bound).', `
fn opInfill(a: Sample, b: Sample, w: f32, g: f32, gd: f32) -> Sample {
  var lat: Sample = b;
  lat.d = infillLattice(a.d, b.d, w, g, gd);
  var s: Sample = lat;
  if (-a.d - w < lat.d) {
    s = Sample(-a.d - w, a.color, a.id, a.finish);
  }
  if (a.d > s.d) {
    s = a;
  }
  return s;
}`, [sampleStruct, infillLattice]);

const lattice = (ctx: EmitContext, a: Expr, b: Expr): Expr => {
  ctx.require(infillLattice);
  return call('infillLattice', a, b, ctx.param('wall'), ctx.param('grade'), ctx.param('gradeDepth'));
};

export const infill: CombinerOp = {
  kind: 'infill',
  category: 'combiner',
  label: 'Infill',
  description: 'The first child (the part) as a wall of the given thickness, filled with the second (a lattice, or any shape) where it lies inside; graded, the lattice is thicker near the wall.',
  signature: { children: 'field-list', minChildren: 2, maxChildren: 2, output: 'same' },
  params: [
    lengthParam('wall', 'Wall', 0.05, 'Thickness of the part\'s outer wall, inward from its surface.', [0, 0.5]),
    lengthParam('grade', 'Grade', 0, 'How much thicker the lattice\'s walls are where they meet the part\'s wall (0: not graded).', [0, 0.2]),
    sizeParam('gradeDepth', 'Grade depth', 0.2, 'How far in from the wall the extra thickness fades to none.', [0.01, 1]),
  ],
  exactness: 'bound',
  citation: 'Shell and clipped lattice, max(a, min(-a - w, b)): min and max of bounds are bounds; the grade divided by its slope (see infill.ts)',
  combine: (ctx, acc, next) => {
    ctx.require(opInfill);
    ctx.require(infillLattice);
    return call('opInfill', acc, next, ctx.param('wall'), ctx.param('grade'), ctx.param('gradeDepth'));
  },
  combineDistance: (ctx, acc, next) => intrinsic('max', acc, intrinsic('min', sub(neg(acc), ctx.param('wall')), lattice(ctx, acc, next))),
  grouping: { kind: 'positional' },
  bounds: (_params, children) => children[0] ?? null,
};

