/** Builders for the parameter declarations ops share. */
import type { BoolParam, FloatParam, IntParam, PointsParam, Vec3Param } from './types.ts';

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

/** A strictly positive size (a divisor somewhere in the formula). */
export function sizeParam(
  name: string, label: string, def: number, help: string, range: readonly [number, number] = [0.01, 2],
): FloatParam {
  return { name, label, help, type: 'float', structural: false, default: def, min: 0.001, range, step: 0.01, unit: 'length' };
}

/** An angle in degrees (the shader converts to radians). */
export function angleParam(
  name: string, label: string, def: number, help: string, min = 0, max = 180,
): FloatParam {
  return { name, label, help, type: 'float', structural: false, default: def, min, max, range: [min, max], step: 1, unit: 'degrees' };
}

/** A plain number (a ratio, a count the shader reads at run time). */
export function numberParam(
  name: string, label: string, def: number, help: string, min: number | undefined, max: number | undefined,
  range: readonly [number, number], step = 0.01,
): FloatParam {
  return { name, label, help, type: 'float', structural: false, default: def, min, max, range, step, unit: 'none' };
}

/** A signed offset along one axis, in scene units. */
export function offsetParam(name: string, label: string, def: number, help: string, range: readonly [number, number] = [-2, 2]): FloatParam {
  return { name, label, help, type: 'float', structural: false, default: def, range, step: 0.01, unit: 'length' };
}

export function intParam(name: string, label: string, def: number, min: number, max: number, help: string): IntParam {
  return { name, label, help, type: 'int', structural: true, default: def, min, max };
}

export function boolParam(name: string, label: string, def: boolean, help: string): BoolParam {
  return { name, label, help, type: 'bool', structural: true, default: def };
}

/** A list of control points (a curve's or a sweep's path), laid out on the CPU. */
export function pointsParam(name: string, label: string, def: readonly (readonly [number, number, number])[], help: string, maxPoints: number): PointsParam {
  return { name, label, help, type: 'points', structural: false, default: def, minPoints: 2, maxPoints, unit: 'length' };
}
