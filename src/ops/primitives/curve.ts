/**
 * The `curve` primitive: a tube of a radius around a path through control
 * points (docs/curves.md). The path is laid out on the CPU (curvePath.ts)
 * into a block of words that the field reads from the values buffer, so
 * moving, adding or deleting a point, or changing the radius, is a values
 * edit. The distance to lines and quadratic Béziers is exact; a cubic is
 * followed by quadratics within 1e-4, whose error is subtracted: a bound.
 */
import { call, construct, member, sub, types } from '../../ast/index.ts';
import { DATA_QUAD, dataQuadRequirement } from '../dataTable.ts';
import { pathBlock, pathBox } from '../curvePath.ts';
import { pathDistance } from '../curveField.ts';
import { lengthParam } from '../params.ts';
import { pathClosedParam, pathModeOf, pathModeParam, pathOf, pathPointsParam, segmentsOf } from '../pathParams.ts';
import type { PrimitiveOp } from '../types.ts';

export const curve: PrimitiveOp = {
  kind: 'curve',
  category: 'primitive',
  label: 'Curve',
  description: 'A tube around a path through control points: smooth, straight, or Bézier segments. Drag the points in the viewport; Alt+click the curve to add one.',
  signature: { children: 'none', output: 'sdf3' },
  params: [
    pathPointsParam([[-0.75, -0.25, 0], [-0.25, 0.5, 0], [0.25, -0.5, 0], [0.75, 0.25, 0]], 'The control points, in the node\'s frame (2 to 256).'),
    pathModeParam,
    pathClosedParam,
    lengthParam('radius', 'Radius', 0.08, 'The tube\'s radius.', [0, 0.5]),
  ],
  exactness: 'exact',
  exactnessNote: 'exact for straight, smooth and quadratic paths; a cubic path is followed by quadratics within 1e-4 of it, whose error is subtracted, so there it is a bound',
  exactnessFor: (p) => (pathModeOf(p) === 'cubic' ? 'bound' : 'exact'),
  citation: 'Quadratic Bézier distance after Inigo Quilez, "2D distance functions", sdBezier (in 3D) — https://iquilezles.org/articles/distfunctions2d/',
  derivedParams: [{ name: 'dataAt', label: 'Data', type: 'float', structural: false, default: 0, unit: 'none', help: 'Where the path\'s words start (computed, not set by hand).' }],
  dataBlock: (p) => pathBlock(pathOf(p), Number(p.radius ?? 0), 0, p.closed === true),
  // Its box holds the tube, each cubic's error too, so outside it the field is at least the distance to it.
  outsideFactor: () => 1,
  emit: (ctx) => {
    ctx.require(pathDistance);
    ctx.require(dataQuadRequirement);
    const at = construct(types.u32, ctx.param('dataAt'));
    // The block's header holds the radius in its second word.
    return sub(call('pathDistance', ctx.p, at), member(call(DATA_QUAD, at), 'y'));
  },
  bounds: (p) => {
    const box = pathBox(segmentsOf(p), Number(p.radius ?? 0));
    return box ? { min: [...box.min], max: [...box.max] } : { min: [0, 0, 0], max: [0, 0, 0] };
  },
};
