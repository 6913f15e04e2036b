import { float } from '../../ast/index.ts';
import { flatBox, iq, num, primitive2d } from '../define.ts';
import { lengthParam, numberParam } from '../params.ts';
import { sdStar } from './star.ts';

/** A regular polygon is Quilez's star with sharpness 2 (straight sides). */
export const regularPolygon = primitive2d({
  kind: 'regularPolygon',
  label: 'Regular polygon',
  description: 'A regular polygon with any number of sides, a vertex up.',
  params: [
    lengthParam('radius', 'Radius', 0.45, 'From the centre to a vertex.'),
    numberParam('sides', 'Sides', 6, 'How many sides (whole numbers give a closed polygon).', 3, 64, [3, 12], 1),
  ],
  exactness: 'exact',
  citation: `${iq('sdStar', '2d')} with m = 2`,
  helper: sdStar,
  args: (ctx) => [ctx.param('radius'), ctx.param('sides'), float(2)],
  bounds: (p) => { const r = num(p, 'radius'); return flatBox(r, r); },
});
