/**
 * The Mechanical part example written out by hand: its distance, and the
 * distances to each of the smooth surfaces its faces lie on (cylinder walls
 * and caps, box faces, chamfer planes). Where two of those are zero at once
 * the part has a sharp edge, so a point's distance to the nearest true edge
 * is read from the two smallest.
 */
const SQRT_HALF = Math.SQRT1_2;

const withinReach = (d: number, m: number, r: number) => Math.max(d, m - SQRT_HALF * r * Math.max(0, 1 + m / Math.max(r, 1e-6)));
const chamferUnion = (a: number, b: number, r: number) => Math.min(Math.min(a, b), withinReach((a - r + b) * SQRT_HALF, Math.min(a, b), r));

/** A Y-axis cylinder's distance and its wall and cap surfaces. */
function cylinder(x: number, y: number, z: number, r: number, hh: number): { d: number; wall: number; cap: number } {
  const wall = Math.hypot(x, z) - r, cap = Math.abs(y) - hh;
  return { d: Math.min(Math.max(wall, cap), 0) + Math.hypot(Math.max(wall, 0), Math.max(cap, 0)), wall, cap };
}

export interface PartSample {
  readonly d: number;
  /** Distances (signed, near-Euclidean) to the surfaces the faces lie on. */
  readonly surfaces: readonly number[];
}

export function mechanicalPart(px: number, py: number, pz: number): PartSample {
  const surfaces: number[] = [];
  const ground = py;
  const x = px, y = py - 0.16, z = pz; // in the flange
  const plate = cylinder(x, y, z, 0.8, 0.1);
  const hub = cylinder(x, y - 0.25, z, 0.36, 0.25);
  surfaces.push(plate.wall, plate.cap, hub.wall, hub.cap, (plate.d - 0.08 + hub.d) * SQRT_HALF);
  let acc = chamferUnion(plate.d, hub.d, 0.08);
  // Subtractions in order, each with a 0.03 chamfer: bore, the six bolt holes, the keyway.
  const cut = (c: number) => {
    surfaces.push((-acc - 0.03 + c) * SQRT_HALF);
    acc = -chamferUnion(-acc, c, 0.03);
  };
  const bore = cylinder(x, y - 0.2, z, 0.2, 0.5);
  surfaces.push(bore.wall, bore.cap);
  cut(bore.d);
  let holes = Infinity;
  for (let k = 0; k < 6; k++) {
    const a = (k * Math.PI) / 3;
    const hole = cylinder(x - 0.6 * Math.cos(a), y, z - 0.6 * Math.sin(a), 0.075, 0.3);
    holes = Math.min(holes, hole.d);
    surfaces.push(hole.wall, hole.cap);
  }
  cut(holes);
  const qx = Math.abs(x - 0.2) - 0.06, qy = Math.abs(y - 0.25) - 0.4, qz = Math.abs(z) - 0.05;
  const key = Math.hypot(Math.max(qx, 0), Math.max(qy, 0), Math.max(qz, 0)) + Math.min(Math.max(qx, qy, qz), 0);
  surfaces.push(qx, qy, qz);
  cut(key);
  surfaces.push(ground);
  return { d: Math.min(ground, acc), surfaces };
}

/** How far a surface point is from the nearest sharp edge: the second nearest surface, over the sine of 45°. */
export function offEdge(s: PartSample): number {
  const sorted = s.surfaces.map(Math.abs).sort((a, b) => a - b);
  return sorted[1]! * Math.SQRT2;
}
