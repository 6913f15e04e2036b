/**
 * The viewer's camera without three.js: an orbit (azimuth, elevation,
 * distance) about a target, and the inverse view-projection matrix the
 * raymarcher takes, in the convention the editor's three.js camera uses
 * (column-major, OpenGL clip range: z = -1 at the near plane).
 */
export type Vec3 = readonly [number, number, number];

export interface Orbit {
  /** Degrees about +Y, 0 looking from +Z towards -Z, growing towards +X. */
  readonly azimuth: number;
  /** Degrees above the horizontal plane through the target (-89..89). */
  readonly elevation: number;
  /** From the target to the eye. */
  readonly distance: number;
}

const DEG = Math.PI / 180;

/** Where the eye is for an orbit about `target`. */
export function orbitPosition(o: Orbit, target: Vec3): [number, number, number] {
  const az = o.azimuth * DEG, el = o.elevation * DEG;
  return [
    target[0] + o.distance * Math.cos(el) * Math.sin(az),
    target[1] + o.distance * Math.sin(el),
    target[2] + o.distance * Math.cos(el) * Math.cos(az),
  ];
}

/** The orbit that puts the eye at `position` looking at `target`. */
export function orbitFrom(position: Vec3, target: Vec3): Orbit {
  const d = [position[0] - target[0], position[1] - target[1], position[2] - target[2]];
  const distance = Math.hypot(d[0]!, d[1]!, d[2]!) || 1;
  return {
    azimuth: Math.atan2(d[0]!, d[2]!) / DEG,
    elevation: Math.asin(Math.max(-1, Math.min(1, d[1]! / distance))) / DEG,
    distance,
  };
}

/**
 * Parses a `camera-orbit` attribute: "azimuth elevation distance", each a
 * number with an optional unit (deg, rad; m), or `auto` to keep that part.
 * Returns null with nothing usable.
 */
export function parseOrbit(text: string, fallback: Orbit): Orbit | null {
  const parts = text.trim().split(/[\s,]+/).filter(Boolean);
  if (parts.length === 0 || parts.length > 3) return null;
  const angle = (s: string | undefined, keep: number): number | null => {
    if (s === undefined || s === 'auto') return keep;
    const m = /^(-?\d*\.?\d+(?:e-?\d+)?)(deg|rad)?$/i.exec(s);
    if (!m) return null;
    return m[2]?.toLowerCase() === 'rad' ? Number(m[1]) / DEG : Number(m[1]);
  };
  const length = (s: string | undefined, keep: number): number | null => {
    if (s === undefined || s === 'auto') return keep;
    const m = /^(\d*\.?\d+(?:e-?\d+)?)m?$/i.exec(s);
    return m && Number(m[1]) > 0 ? Number(m[1]) : null;
  };
  const azimuth = angle(parts[0], fallback.azimuth);
  const elevation = angle(parts[1], fallback.elevation);
  const distance = length(parts[2], fallback.distance);
  if (azimuth === null || elevation === null || distance === null) return null;
  return { azimuth, elevation: clampElevation(elevation), distance };
}

export const clampElevation = (e: number): number => Math.max(-89, Math.min(89, e));

/** The orbit as an attribute value. */
export function formatOrbit(o: Orbit): string {
  const r = (x: number, d: number) => Number(x.toFixed(d));
  return `${r(o.azimuth, 2)}deg ${r(o.elevation, 2)}deg ${r(o.distance, 3)}m`;
}

/**
 * Inverse of projection * view for a camera at `eye` looking at `target` (up
 * +Y), vertical field of view `fov` degrees, aspect w / h, near and far as
 * the editor's camera (0.05, 500). Column-major 4x4. Orthographic: the view
 * is as tall as the perspective one is at the target (as the editor frames it).
 */
export function inverseViewProjection(
  eye: Vec3, target: Vec3, fov: number, aspect: number, projection: 'perspective' | 'orthographic' = 'perspective', near = 0.05, far = 500,
): Float32Array {
  // Camera basis (three.js lookAt): z back from the target, x right, y up.
  let z = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
  const zl = Math.hypot(z[0]!, z[1]!, z[2]!) || 1;
  z = z.map((v) => v / zl);
  let x = [1 * z[2]! - 0 * z[1]!, 0 * z[0]! - 0 * z[2]!, 0 * z[1]! - 1 * z[0]!]; // up x z with up = (0, 1, 0)
  let xl = Math.hypot(x[0]!, x[1]!, x[2]!);
  if (xl < 1e-9) {
    // Looking straight up or down: any horizontal right vector will do.
    x = [1, 0, 0];
    xl = 1;
  }
  x = x.map((v) => v / xl);
  const y = [z[1]! * x[2]! - z[2]! * x[1]!, z[2]! * x[0]! - z[0]! * x[2]!, z[0]! * x[1]! - z[1]! * x[0]!];
  // The camera's world matrix (view inverse), column-major.
  const world = [x[0]!, x[1]!, x[2]!, 0, y[0]!, y[1]!, y[2]!, 0, z[0]!, z[1]!, z[2]!, 0, eye[0], eye[1], eye[2], 1];
  // The inverse of the OpenGL perspective (or orthographic) matrix, in closed form.
  const f = 1 / Math.tan((fov * DEG) / 2);
  const a = -(far + near) / (far - near), b = (-2 * far * near) / (far - near);
  const half = zl / f;
  const projInv = projection === 'orthographic'
    ? [half * aspect, 0, 0, 0, 0, half, 0, 0, 0, 0, -(far - near) / 2, 0, 0, 0, -(far + near) / 2, 1]
    : [aspect / f, 0, 0, 0, 0, 1 / f, 0, 0, 0, 0, 0, 1 / b, 0, 0, -1, a / b];
  const out = new Float32Array(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += world[k * 4 + r]! * projInv[c * 4 + k]!;
      out[c * 4 + r] = s;
    }
  }
  return out;
}
