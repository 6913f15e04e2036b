/**
 * Noise for the displacement modifier. The hashes use only multiply, add and
 * fract on integer lattice points (Dave Hoskins, "Hash without Sine"), so
 * every target computes the same values, unlike sin-based hashes whose result
 * depends on the GPU's sin precision.
 */
import { wgslHelper } from '../helper.ts';

export const hash31 = wgslHelper('Hash of a lattice point to [0, 1) (Hoskins, hash without sine).', `
fn hash31(p0: vec3f) -> f32 {
  var p3: vec3f = fract(p0 * 0.1031);
  p3 = p3 + dot(p3, p3.zyx + 31.32);
  return fract((p3.x + p3.y) * p3.z);
}`);

export const hash33 = wgslHelper('Hash of a lattice point to a vector in [-1, 1)^3 (Hoskins, hash without sine).', `
fn hash33(p0: vec3f) -> vec3f {
  var p3: vec3f = fract(p0 * vec3f(0.1031, 0.1030, 0.0973));
  p3 = p3 + dot(p3, p3.yxz + 33.33);
  return fract((p3.xxy + p3.yxx) * p3.zyx) * 2.0 - 1.0;
}`);

export const valueNoise = wgslHelper('Value noise in [-1, 1]: smoothly interpolated lattice hashes.', `
fn valueNoise(x: vec3f) -> f32 {
  let i: vec3f = floor(x);
  let f: vec3f = fract(x);
  let u: vec3f = f * f * (3.0 - 2.0 * f);
  let a: f32 = mix(mix(hash31(i), hash31(i + vec3f(1.0, 0.0, 0.0)), u.x),
    mix(hash31(i + vec3f(0.0, 1.0, 0.0)), hash31(i + vec3f(1.0, 1.0, 0.0)), u.x), u.y);
  let b: f32 = mix(mix(hash31(i + vec3f(0.0, 0.0, 1.0)), hash31(i + vec3f(1.0, 0.0, 1.0)), u.x),
    mix(hash31(i + vec3f(0.0, 1.0, 1.0)), hash31(i + vec3f(1.0, 1.0, 1.0)), u.x), u.y);
  return mix(a, b, u.z) * 2.0 - 1.0;
}`, [hash31]);

export const simplexNoise = wgslHelper('Simplex noise in about [-1, 1] with hashed gradients (skewed tetrahedral lattice).', `
fn simplexNoise(p: vec3f) -> f32 {
  let i: vec3f = floor(p + (p.x + p.y + p.z) * 0.3333333333);
  let d0: vec3f = p - (i - (i.x + i.y + i.z) * 0.1666666667);
  let e: vec3f = step(vec3f(0.0), d0 - d0.yzx);
  let i1: vec3f = e * (1.0 - e.zxy);
  let i2: vec3f = 1.0 - e.zxy * (1.0 - e);
  let d1: vec3f = d0 - (i1 - 0.1666666667);
  let d2: vec3f = d0 - (i2 - 0.3333333333);
  let d3: vec3f = d0 - 0.5;
  let h: vec4f = max(0.6 - vec4f(dot(d0, d0), dot(d1, d1), dot(d2, d2), dot(d3, d3)), vec4f(0.0));
  let n: vec4f = h * h * h * h * vec4f(dot(d0, hash33(i)), dot(d1, hash33(i + i1)), dot(d2, hash33(i + i2)), dot(d3, hash33(i + 1.0)));
  return dot(n, vec4f(31.316));
}`, [hash33]);
