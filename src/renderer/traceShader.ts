/**
 * What one pixel asks of the scene's field, the part of the raymarcher that
 * calls `sceneDistance` (raymarchShader.ts puts it between the Frame
 * uniforms and the shading): the march, and the three loops of `trace`.
 * Drivers inline the scene at every call site, so there are three.
 */

/** Shadow steps and occlusion taps a pixel can take at most. */
export const SHADOW_STEPS = 64;
export const AO_TAPS = 5;

export const traceWgsl = /* wgsl */ `
struct Hit {
  t: f32,
  steps: f32,
  hit: bool,
  // A sample came out inside the surface: a step went past it (the field overestimates there).
  overstep: bool,
  // The steps ran out before the ray hit or left.
  exhausted: bool,
}

fn march(ro: vec3f, rd: vec3f) -> Hit {
  let maxSteps = i32(frame.march.x);
  let maxDistance = frame.march.y;
  let epsilon = frame.march.z;
  // Steps shorten where the scene declares an approximate field (a code node): 0 means a whole step.
  let stepScale = select(1.0, frame.overlay.w, frame.overlay.w > 0.0);
  var t = 0.0;
  var result = Hit(maxDistance, 0.0, false, false, true);
  for (var i = 0; i < maxSteps; i++) {
    let d = sceneDistance(ro + rd * t);
    // A fraction of the pixel's footprint there: far surfaces cost no more steps than near ones,
    // and no ray stops short of what its pixel can show.
    let threshold = max(epsilon * (frame.footprint.x * t + frame.footprint.y), 1e-6);
    if (d < -4.0 * threshold) {
      result.overstep = true;
    }
    if (abs(d) < threshold) {
      result.t = t;
      result.steps = f32(i + 1);
      result.hit = true;
      result.exhausted = false;
      return result;
    }
    t += d * stepScale;
    if (t > maxDistance) {
      result.t = maxDistance;
      result.steps = f32(i + 1);
      result.exhausted = false;
      return result;
    }
    result.steps = f32(i + 1);
  }
  result.t = t;
  return result;
}

// What one pixel asks of the field, in three loops around one call of sceneDistance each
// (drivers inline the scene at every call site, so each site is another copy of it): the
// march; the taps near the hit, that is the normal's four (Quilez's tetrahedron), the five
// occlusion taps along it and, for the distance-slice view, the field on the slice plane;
// and the soft shadow's steps towards the light (Quilez's improved technique, 2018: the
// penumbra estimate uses the previous step to place the nearest approach).
struct Trace {
  hit: Hit,
  normal: vec3f,
  // Occlusion from the taps (1: none computed), and the shadow's light (1: lit or none computed).
  ao: f32,
  shadow: f32,
  // The slice view: the ray distance to the plane (-1: behind the camera or not the slice view), the field there.
  slicePlane: f32,
  slice: f32,
}

// The tetrahedron's corners: (1,-1,-1), (-1,-1,1), (-1,1,-1), (1,1,1).
fn normalTap(i: i32) -> vec3f {
  return vec3f(select(-1.0, 1.0, i == 0 || i == 3), select(-1.0, 1.0, i >= 2), select(-1.0, 1.0, i == 1 || i == 3));
}

// wantAo: the occlusion view; wantShading: a shaded view (shadow and occlusion as the settings say).
fn trace(ray: Ray, wantAo: bool, wantShading: bool, sliceView: bool) -> Trace {
  let ro = ray.origin;
  let rd = ray.direction;
  var tr: Trace;
  tr.hit = march(ro, rd);
  tr.normal = vec3f(0.0, 1.0, 0.0);
  tr.ao = 1.0;
  tr.shadow = 1.0;
  tr.slicePlane = -1.0;
  tr.slice = 0.0;
  if (sliceView) {
    // A section: the plane cuts away what is in front of it and shows the field on itself, inside and out.
    let dn = dot(rd, frame.slice.xyz);
    if (abs(dn) > 1e-6) {
      let tp = (frame.slice.w - dot(ro, frame.slice.xyz)) / dn;
      if (tp > 0.0) {
        tr.slicePlane = tp;
      }
    }
  }
  let p = ro + rd * tr.hit.t;
  let h = 0.0005 * max(tr.hit.t, 1.0);
  let occlusion = wantAo || (wantShading && frame.shading.y > 0.0);
  // The taps: the slice point alone, or the normal's four and then the occlusion's.
  var taps = select(0, 4 + select(0, ${AO_TAPS}, occlusion), tr.hit.hit);
  if (tr.slicePlane > 0.0) {
    taps = 1;
  }
  var gradient = vec3f(0.0);
  var occ = 0.0;
  var occScale = 1.0;
  for (var i = 0; i < taps; i++) {
    let k = f32(i - 4);
    let aoH = 0.01 + 0.15 * k / 4.0;
    var q = select(p + aoH * tr.normal, p + normalTap(i) * h, i < 4);
    if (tr.slicePlane > 0.0) {
      q = ro + rd * tr.slicePlane;
    }
    let d = sceneDistance(q);
    if (i < 4) {
      gradient += normalTap(i) * d;
      if (i == 3) {
        tr.normal = normalize(gradient);
      }
    } else {
      // Occlusion: how much nearer the field is than the tap (Quilez).
      occ += (aoH - d) * occScale;
      occScale *= 0.9;
    }
    tr.slice = d;
  }
  if (occlusion && tr.hit.hit) {
    tr.ao = clamp(1.0 - 2.5 * occ, 0.0, 1.0);
  }
  let l = normalize(frame.lightDirection.xyz);
  let k = frame.shading.x;
  if (wantShading && tr.hit.hit && k > 0.0 && dot(tr.normal, l) > 0.0) {
    let lift = max(0.002 * max(tr.hit.t, 1.0), 3.0 * frame.march.z * (frame.footprint.x * tr.hit.t + frame.footprint.y));
    let so = p + tr.normal * lift;
    var res = 1.0;
    var t = 0.02;
    var ph = 1e10;
    for (var i = 0; i < ${SHADOW_STEPS}; i++) {
      let d = sceneDistance(so + l * t);
      // The improved estimate assumes a 1-Lipschitz field; where the field jumps up between steps
      // (a bound that tightens, as at the edge of a pruning grid) it would give y > d, a false black:
      // take the classic estimate there.
      let y0 = d * d / (2.0 * ph);
      let y = select(0.0, y0, y0 < d);
      let e = sqrt(max(d * d - y * y, 0.0));
      res = min(res, k * e / max(1e-4, t - y));
      ph = d;
      t += clamp(d, 0.01, 0.5);
      if (res < 0.001 || t > 20.0) {
        break;
      }
    }
    let r = clamp(res, 0.0, 1.0);
    tr.shadow = r * r * (3.0 - 2.0 * r);
  }
  return tr;
}
`;
