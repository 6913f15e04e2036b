/** Small helpers several primitives share. */
import { wgslHelper } from '../helper.ts';

export const dot2v2 = wgslHelper('Squared length of a 2D vector.', `
fn dot2v2(v: vec2f) -> f32 { return dot(v, v); }`);

export const dot2v3 = wgslHelper('Squared length of a 3D vector.', `
fn dot2v3(v: vec3f) -> f32 { return dot(v, v); }`);

export const ndot = wgslHelper('a.x * b.x - a.y * b.y (Quilez\'s ndot).', `
fn ndot(a: vec2f, b: vec2f) -> f32 { return a.x * b.x - a.y * b.y; }`);
