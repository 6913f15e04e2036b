/** Checks one parameter value against its declaration; returns a reason or null. */
import type { ParamDecl } from '../ops/index.ts';
import { numberRange } from './limits.ts';

function isFiniteNumber(v: unknown): v is number {
  return typeof v === 'number' && Number.isFinite(v);
}

function describe(v: unknown): string {
  if (typeof v === 'number') return String(v);
  if (v === null) return 'null';
  if (v === undefined) return 'nothing (the field is missing)';
  if (Array.isArray(v)) return `an array of ${v.length} ${v.length === 1 ? 'item' : 'items'}`;
  return typeof v === 'object' ? 'an object' : `a ${typeof v}`;
}

/** Within the declared range, and always within ±NUMBER_LIMIT (limits.ts). */
function rangeProblem(v: number, declaredMin: number | undefined, declaredMax: number | undefined): string | null {
  const [min, max] = numberRange(declaredMin, declaredMax);
  if (v < min) return `${v} is below the minimum ${min}`;
  if (v > max) return `${v} is above the maximum ${max}`;
  return null;
}

export function checkParamValue(decl: ParamDecl, value: unknown): string | null {
  switch (decl.type) {
    case 'float':
      if (!isFiniteNumber(value)) return `must be a finite number, got ${describe(value)}`;
      return rangeProblem(value, decl.min, decl.max);
    case 'vec3': {
      if (!Array.isArray(value) || value.length !== 3) return `must be an array of 3 numbers, got ${describe(value)}`;
      for (let i = 0; i < 3; i++) {
        const c = value[i] as unknown;
        if (!isFiniteNumber(c)) return `component ${i} must be a finite number, got ${describe(c)}`;
        const r = rangeProblem(c, decl.min, decl.max);
        if (r) return `component ${i}: ${r}`;
      }
      if (decl.nonZero && value.every((c: number) => c === 0)) return 'must not be the zero vector';
      return null;
    }
    case 'enum':
      if (typeof value !== 'string' || !decl.options.some((o) => o.value === value)) {
        return `must be one of ${decl.options.map((o) => `"${o.value}"`).join(', ')}, got ${describe(value)}`;
      }
      return null;
    case 'bool':
      return typeof value === 'boolean' ? null : `must be true or false, got ${describe(value)}`;
    case 'int':
      if (!isFiniteNumber(value) || !Number.isInteger(value)) return `must be a whole number, got ${describe(value)}`;
      return rangeProblem(value, decl.min, decl.max);
    case 'points': {
      if (!Array.isArray(value)) return `must be a list of points [x, y, z], got ${describe(value)}`;
      if (value.length < decl.minPoints) return `has ${value.length} ${value.length === 1 ? 'point' : 'points'}; the fewest is ${decl.minPoints}`;
      if (value.length > decl.maxPoints) return `has ${value.length} points; the most is ${decl.maxPoints}`;
      for (let i = 0; i < value.length; i++) {
        const q = value[i] as unknown;
        if (!Array.isArray(q) || q.length !== 3) return `point ${i + 1} must be an array of 3 numbers, got ${describe(q)}`;
        for (let k = 0; k < 3; k++) {
          const c = q[k] as unknown;
          if (!isFiniteNumber(c)) return `point ${i + 1}, component ${k} must be a finite number, got ${describe(c)}`;
          const r = rangeProblem(c, undefined, undefined);
          if (r) return `point ${i + 1}, component ${k}: ${r}`;
        }
      }
      return null;
    }
    case 'string': {
      if (typeof value !== 'string') return `must be a string, got ${describe(value)}`;
      const length = [...value].length;
      if (length > decl.maxLength) return `has ${length} characters; the most is ${decl.maxLength}`;
      const bad = [...value].findIndex((c) => /[\u0000-\u001f\u007f]/.test(c) && !(decl.multiline && (c === '\n' || c === '\r' || c === '\t')));
      if (bad >= 0) return `holds the control character U+${value.codePointAt([...value].slice(0, bad).join('').length)!.toString(16).toUpperCase().padStart(4, '0')} at character ${bad + 1}${decl.multiline ? ' (line breaks and tabs are allowed)' : ''}`;
      return null;
    }
  }
}

export { isFiniteNumber, describe, rangeProblem };
