/** Shared pieces of modifier declarations. */
import type { Aabb, ModifierOp } from '../types.ts';

/** The vector type name and the swizzle that narrows a vec3 parameter, per dimension. */
export function dimNames(dim: 2 | 3): { V: string; sw: string } {
  return dim === 3 ? { V: 'vec3f', sw: '' } : { V: 'vec2f', sw: '.xy' };
}

export const anyField = ['sdf3', 'sdf2'] as const;
export const only3d = ['sdf3'] as const;

/** Grows a box by r on every side (null stays null). */
export function grow(b: Aabb | null, r: number | readonly number[]): Aabb | null {
  if (!b) return null;
  const g = (i: number) => (typeof r === 'number' ? r : r[i]!);
  return {
    min: [b.min[0] - g(0), b.min[1] - g(1), b.min[2] - g(2)],
    max: [b.max[0] + g(0), b.max[1] + g(1), b.max[2] + g(2)],
  };
}

/** The box swept by rotating b about the Y axis. */
export function aroundY(b: Aabb | null): Aabb | null {
  if (!b) return null;
  const r = Math.hypot(Math.max(Math.abs(b.min[0]), Math.abs(b.max[0])), Math.max(Math.abs(b.min[2]), Math.abs(b.max[2])));
  return { min: [-r, b.min[1], -r], max: [r, b.max[1], r] };
}

/** The box swept by turning `b` about Z: the XY extent becomes a disc, Z stays. */
export function aroundZ(b: Aabb | null): Aabb | null {
  if (!b) return null;
  const r = Math.hypot(Math.max(Math.abs(b.min[0]), Math.abs(b.max[0])), Math.max(Math.abs(b.min[1]), Math.abs(b.max[1])));
  return { min: [-r, -r, b.min[2]], max: [r, r, b.max[2]] };
}

/** What `extentMin` / `extentMax` hold on an axis without bounds. */
export const EXTENT_UNBOUNDED = 1e30;

/** The extent a modifier reads (`readsExtent`), from its result's bounds. */
export function extentOf(b: Aabb | null): { min: [number, number, number]; max: [number, number, number] } {
  const U = EXTENT_UNBOUNDED;
  if (!b) return { min: [-U, -U, -U], max: [U, U, U] };
  const c = (x: number) => (Number.isFinite(x) ? Math.max(-U, Math.min(U, x)) : Math.sign(x) * U);
  return { min: b.min.map(c) as [number, number, number], max: b.max.map(c) as [number, number, number] };
}

export const modifier = (m: ModifierOp): ModifierOp => m;
