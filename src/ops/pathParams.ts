/** The parameters a curve and a sweep share: their path (curvePath.ts). */
import { framePath, MAX_PATH_POINTS, PATH_MODES, pathSegments, pointsOf, type FramedPath, type PathMode, type PathSegment, type V3 } from './curvePath.ts';
import { pointsParam } from './params.ts';
import type { ParamDecl, ParamValues } from './types.ts';

export const pathPointsParam = (def: readonly V3[], help: string): ParamDecl => pointsParam('points', 'Points', def, help, MAX_PATH_POINTS);

export const pathModeParam: ParamDecl = {
  name: 'mode', label: 'Segments', type: 'enum', structural: false, default: 'smooth',
  options: [
    { value: 'smooth', label: 'Smooth (through the ends)' },
    { value: 'polyline', label: 'Straight lines' },
    { value: 'quadratic', label: 'Quadratic Béziers' },
    { value: 'cubic', label: 'Cubic Béziers' },
  ],
  help: 'How the points make the path: a smooth curve tangent to the lines between them; straight lines; or Bézier segments '
    + '(end, control, end… for quadratics; end, control, control, end… for cubics).',
};

export const pathClosedParam: ParamDecl = {
  name: 'closed', label: 'Closed', type: 'bool', structural: false, default: false,
  help: 'Join the last point back to the first.',
};

export const pathModeOf = (p: ParamValues): PathMode => (PATH_MODES.includes(p.mode as PathMode) ? p.mode as PathMode : 'smooth');

/** A node's or a modifier's path segments from its parameters (what its box needs). */
export const segmentsOf = (p: ParamValues): PathSegment[] => pathSegments(pointsOf(p.points), pathModeOf(p), p.closed === true);

/** A node's or a modifier's path from its parameters, framed from `up` (the normal nearest it at the start). */
export function pathOf(p: ParamValues, up: V3 = [0, 1, 0]): FramedPath {
  return framePath(segmentsOf(p), up, p.closed === true);
}
