/** Builders for the parameter declarations ops share. */
import type { FloatParam, Vec3Param } from './types.ts';

/** A non-negative length in scene units. */
export function lengthParam(
  name: string, label: string, def: number, help: string, range: readonly [number, number] = [0, 2],
): FloatParam {
  return { name, label, help, type: 'float', structural: false, default: def, min: 0, range, step: 0.01, unit: 'length' };
}

/** A point or offset in the node's local frame. */
export function pointParam(name: string, label: string, def: readonly [number, number, number], help: string): Vec3Param {
  return { name, label, help, type: 'vec3', structural: false, default: def, unit: 'length' };
}

/** Positive half-extents of a box-like shape. */
export function extentsParam(name: string, label: string, def: readonly [number, number, number], help: string): Vec3Param {
  return { name, label, help, type: 'vec3', structural: false, default: def, min: 0, unit: 'length' };
}

/** The blend thickness of a smooth combiner, in scene units. */
export const blendParam: FloatParam = {
  name: 'k', label: 'Blend', type: 'float', structural: false, default: 0.25, min: 0, range: [0, 1], step: 0.01,
  unit: 'length', help: 'Blend thickness in scene units: the most the blend adds to (or removes from) either shape.',
};
