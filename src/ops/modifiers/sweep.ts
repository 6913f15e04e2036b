/**
 * The `sweep` modifier: a 2D profile carried along a path (docs/curves.md),
 * for springs, pipes and mouldings. At each point the profile is evaluated
 * in the plane at right angles to the path at the nearest point of it, its Y
 * axis toward the Up direction (or, Carried, in a rotation-minimising frame,
 * which does not spin about the path unless asked), turned by the twist; an
 * open path's ends are capped flat.
 * The path's points, its mode, the twist and the up direction are laid out
 * on the CPU (`dataBlock`, curvePath.ts), so all of them are values edits.
 */
import { pathBlock, pathBox, type V3 } from '../curvePath.ts';
import { pathFrame } from '../curveField.ts';
import { DATA_QUAD, dataQuadRequirement } from '../dataTable.ts';
import { pathClosedParam, pathModeParam, pathOf, pathPointsParam, segmentsOf } from '../pathParams.ts';
import { modifier } from './define.ts';

const DEG = Math.PI / 180;
const upOf = (v: unknown): V3 => (Array.isArray(v) && v.length === 3 ? [Number(v[0]), Number(v[1]), Number(v[2])] : [0, 1, 0]);

export const sweep = modifier({
  kind: 'sweep',
  category: 'modifier',
  label: 'Sweep',
  description: 'Carries a 2D profile along a path of control points, with an optional twist: springs, pipes, frames and mouldings.',
  params: [
    pathPointsParam([[-1, 0, 0], [-0.35, 0, -0.6], [0.35, 0, 0.6], [1, 0, 0]], 'The path\'s control points, in the node\'s frame (2 to 256).'),
    pathModeParam,
    pathClosedParam,
    { name: 'twist', label: 'Twist', type: 'float', structural: false, default: 0, range: [-720, 720], step: 1, unit: 'degrees',
      help: 'How far the profile turns about the path from its start to its end (a closed path: a whole number of turns meets itself).' },
    { name: 'up', label: 'Up', type: 'vec3', structural: false, default: [0, 1, 0], nonZero: true, unit: 'none',
      help: 'The direction the profile\'s Y axis points: everywhere (Keep up), or at the path\'s start (Carried).' },
    { name: 'frame', label: 'Frame', type: 'enum', structural: false, default: 'up',
      options: [{ value: 'up', label: 'Keep up' }, { value: 'carried', label: 'Carried (rotation-minimising)' }],
      help: 'Keep up: the profile\'s Y axis leans toward Up all along (springs, frames, mouldings: parts of the path side by side '
        + 'meet alike). Carried: it turns as little as it can along the path, for paths that run along Up somewhere.' },
  ],
  exactness: 'bound',
  exactnessNote: 'for a profile centred on the path (about its own origin) and smaller than the path\'s radius of curvature: the profile\'s '
    + 'distance in the plane across the path at its nearest point, capped at open ends, and divided by the twist\'s largest stretch '
    + 'between the point and the surface. An off-centre profile can be over by up to twice its offset where two parts of the path are '
    + 'equally near: there it is approximate',
  citation: 'Rotation-minimising frames by double reflection: Wang, Jüttler, Zheng and Liu, "Computation of Rotation Minimizing Frames", ACM TOG 2008',
  signature: { input: ['sdf2'], output: 'sdf3' },
  // The header's free word: the path's own box's largest x, so that the shader can tell the profile's reach from the result's box.
  dataBlock: (p) => {
    const path = pathOf(p, upOf(p.up));
    return pathBlock(path, pathBox(path.segments, 0)?.max[0] ?? 0, Number(p.twist ?? 0) * DEG, p.closed === true, p.frame === 'carried' ? null : upOf(p.up));
  },
  emit: (ctx) => {
    ctx.require(pathFrame);
    ctx.require(dataQuadRequirement);
    return `
    let at: u32 = u32(dataAt);
    let f: vec4f = pathFrame(p, at);
    var s: Sample = ${ctx.inner}(f.xy);
    let w: vec2f = vec2f(s.d, f.z);
    let capped: f32 = min(max(w.x, w.y), 0.0) + length(max(w, vec2f(0.0)));
    // The twist's stretch at the largest radius from the path on the way to the surface: below the radius here plus
    // the distance, and below the larger of the radius here and the profile's reach (as the twist modifier takes it).
    let r: f32 = length(f.xy);
    let reach: f32 = max(extentMax.x - ${DATA_QUAD}(at).y, 0.0);
    let g: f32 = f.w * min(r + abs(capped), max(r, reach));
    s.d = capped * 2.0 / (g + sqrt(g * g + 4.0));
    // Outside its box the distance to the box is a bound too, and far from the path the better one.
    let outside: vec3f = max(max(extentMin - p, p - extentMax), vec3f(0.0));
    let far: f32 = length(outside);
    s.d = select(s.d, max(s.d, far), far > 0.0);
    return s;`;
  },
  readsExtent: true,
  bounds: (p, b) => {
    if (!b) return null;
    const reach = Math.hypot(Math.max(Math.abs(b.min[0]), Math.abs(b.max[0])), Math.max(Math.abs(b.min[1]), Math.abs(b.max[1])));
    const box = pathBox(segmentsOf(p), reach);
    return box ? { min: [...box.min], max: [...box.max] } : null;
  },
});
