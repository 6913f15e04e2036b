/**
 * Smooth-minimum kernels from Quilez's "smooth minimum" article, each
 * normalised as he publishes them, so k is the blend thickness: every kernel
 * gives 0 where a = b = k (two planes at right angles are filled to k from
 * both), and all but the circular-geometric one drop by exactly k below
 * min(a, b) where a = b (that one drops by √2 k there). Each returns vec2(distance, weight of b),
 * the weight being ∂smin/∂b, so colours blend exactly as the distance does.
 */
import type { Requirement } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import type { EnumParam } from '../types.ts';

export type KernelName = 'quadratic' | 'cubic' | 'quartic' | 'exponential' | 'root' | 'circular' | 'circularGeometric';

const polynomial = (name: string, scale: string, body: string, doc: string): Requirement => wgslHelper(doc, `
fn ${name}(a: f32, b: f32, k0: f32) -> vec2f {
  let k: f32 = max(k0, 1e-6) * ${scale};
  let h: f32 = max(k - abs(a - b), 0.0) / k;
  ${body}
  return select(vec2f(b - s, 1.0 - m), vec2f(a - s, m), a < b);
}`);

export const kernels: Readonly<Record<KernelName, Requirement>> = {
  quadratic: polynomial('sminQuadratic', '4.0', 'let s: f32 = h * h * k * 0.25;\n  let m: f32 = h * 0.5;',
    'Quadratic smooth minimum, k = blend thickness; y is the weight of b.'),
  cubic: polynomial('sminCubic', '6.0', 'let s: f32 = h * h * h * k / 6.0;\n  let m: f32 = h * h * 0.5;',
    'Cubic smooth minimum (C2), k = blend thickness; y is the weight of b.'),
  quartic: polynomial('sminQuartic', '5.333333333', 'let s: f32 = h * h * h * (4.0 - h) * k / 16.0;\n  let m: f32 = h * h * (3.0 - h) * 0.25;',
    'Quartic smooth minimum (C3), k = blend thickness; y is the weight of b.'),
  circular: polynomial('sminCircular', '3.414213562',
    'let s: f32 = k * 0.5 * (1.0 + h - sqrt(1.0 - h * (h - 2.0)));\n  let m: f32 = 0.5 * (1.0 - (1.0 - h) / sqrt(1.0 - h * (h - 2.0)));',
    'Circular smooth minimum, k = blend thickness; y is the weight of b.'),
  exponential: wgslHelper('Exponential smooth minimum (base 2), k = blend thickness; y is the weight of b.', `
fn sminExponential(a: f32, b: f32, k0: f32) -> vec2f {
  let k: f32 = max(k0, 1e-6);
  let e: f32 = exp(-abs(a - b) / k * 0.6931471806);
  let d: f32 = min(a, b) - k * log(1.0 + e) * 1.442695041;
  let m: f32 = e / (1.0 + e);
  return select(vec2f(d, 1.0 - m), vec2f(d, m), a < b);
}`),
  root: wgslHelper('Root smooth minimum, k = blend thickness; y is the weight of b.', `
fn sminRoot(a: f32, b: f32, k0: f32) -> vec2f {
  let k: f32 = max(k0, 1e-6) * 2.0;
  let x: f32 = b - a;
  let q: f32 = sqrt(x * x + k * k);
  // (a + b - q) / 2 written as min(a, b) - k^2 / (2 (q + |x|)): the same value without
  // cancellation when one side is far (an accumulator starting at the far identity).
  return vec2f(min(a, b) - 0.5 * k * k / (q + abs(x)), 0.5 * (1.0 - x / q));
}`),
  circularGeometric: wgslHelper('Circular-geometric smooth minimum (a true rounded fillet), k = blend thickness; y is the weight of b.', `
fn sminCircularGeometric(a: f32, b: f32, k0: f32) -> vec2f {
  let k: f32 = max(k0, 1e-6) * 3.414213562;
  let w: vec2f = max(vec2f(k) - vec2f(a, b), vec2f(0.0));
  let d: f32 = max(k, min(a, b)) - length(w);
  let m: f32 = select(select(0.0, 1.0, b < a), w.y / (w.x + w.y), w.x > 0.0 && w.y > 0.0);
  return vec2f(d, m);
}`),
};

export const kernelParam: EnumParam = {
  name: 'kernel', label: 'Kernel', type: 'enum', structural: true, default: 'quadratic',
  help: 'Shape of the blend. Every kernel takes the same blend thickness; they differ in smoothness and reach.',
  options: [
    { value: 'quadratic', label: 'Quadratic' },
    { value: 'cubic', label: 'Cubic' },
    { value: 'quartic', label: 'Quartic' },
    { value: 'exponential', label: 'Exponential' },
    { value: 'root', label: 'Root' },
    { value: 'circular', label: 'Circular' },
    { value: 'circularGeometric', label: 'Circular geometric' },
  ],
};

export function kernelFor(option: string | boolean | number): Requirement {
  const k = kernels[option as KernelName];
  if (!k) throw new Error(`unknown smooth kernel "${String(option)}"`);
  return k;
}
