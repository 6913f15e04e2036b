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

export const modifier = (m: ModifierOp): ModifierOp => m;
