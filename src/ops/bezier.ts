/**
 * The closed form both quadratic Bézier fields share (text's 2D outlines,
 * curves' 3D paths): where p - B(t) is at right angles to the curve is the
 * root of a cubic in t, solved after Inigo Quilez's sdBezier. Written once
 * as WGSL statements over p, a, b, c of one vector type, for helpers to
 * include: they leave `hh` (the discriminant: one real root where >= 0),
 * `t0` (that root) and `t1`, `t2` (two of the three otherwise), each clamped
 * to [0, 1], and `dd` (a - p), `cc` (2 (b - a)), `bb` (a - 2 b + c), with
 * which the point at t is p + dd + (cc + bb t) t.
 */
export function bezierRoots(V: 'vec2f' | 'vec3f'): string {
  return `
  let ab: ${V} = b - a;
  let bb: ${V} = a - 2.0 * b + c;
  let cc: ${V} = ab * 2.0;
  let dd: ${V} = a - p;
  let kk: f32 = 1.0 / max(dot(bb, bb), 1e-30);
  let kx: f32 = kk * dot(ab, bb);
  let ky: f32 = kk * (2.0 * dot(ab, ab) + dot(dd, bb)) / 3.0;
  let kz: f32 = kk * dot(dd, ab);
  let pp: f32 = ky - kx * kx;
  let q: f32 = kx * (2.0 * kx * kx - 3.0 * ky) + kz;
  let hh: f32 = q * q + 4.0 * pp * pp * pp;
  let sq: f32 = sqrt(abs(hh));
  let xs: vec2f = (vec2f(sq, -sq) - q) * 0.5;
  let uv: vec2f = sign(xs) * pow(max(abs(xs), vec2f(1e-30)), vec2f(0.3333333333));
  let t0: f32 = clamp(uv.x + uv.y - kx, 0.0, 1.0);
  let z: f32 = sqrt(max(-pp, 0.0));
  let v: f32 = acos(clamp(q / min(pp * z * 2.0, -1e-30), -1.0, 1.0)) / 3.0;
  let m: f32 = cos(v);
  let n: f32 = sin(v) * 1.732050808;
  let t1: f32 = clamp((m + m) * z - kx, 0.0, 1.0);
  let t2: f32 = clamp((-n - m) * z - kx, 0.0, 1.0);`;
}
