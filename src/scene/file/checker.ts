/**
 * The validator's collector: it records problems by JSON path and reads
 * values of the expected shape, returning null (and a recorded problem)
 * otherwise. Shared by the document, node and parameter checks.
 */
import { describe, isFiniteNumber, rangeProblem } from '../paramCheck.ts';
import type { Vec3 } from '../types.ts';

export interface ValidationError {
  readonly path: string;
  readonly message: string;
}

/**
 * Text from the document as it appears in a message: JSON-quoted (so control
 * characters show as escapes, never reach a terminal raw) and shortened.
 */
export const quote = (s: string): string => JSON.stringify(s.length > 40 ? `${s.slice(0, 40)}...` : s);

/** A path step for a key: `.key` where it is a plain word, `["..."]` otherwise. */
export const keyPath = (path: string, key: string): string => (/^[A-Za-z_][A-Za-z0-9_]{0,63}$/.test(key) ? `${path}.${key}` : `${path}[${quote(key)}]`);

export class Checker {
  readonly errors: ValidationError[] = [];
  readonly ids = new Map<string, string>();
  /**
   * Paths whose number came from an expression, with its text: a problem
   * with the number there says which expression gave it.
   */
  readonly fromExpr = new Map<string, { readonly text: string; readonly value: number }>();

  /** Paths whose expression failed: the number check that follows says nothing more there. */
  readonly failed = new Set<string>();

  fail(path: string, message: string): void {
    if (this.failed.has(path) || [...this.failed].some((f) => f.startsWith(`${path}[`))) return;
    // Only a problem with the value itself (out of range, not finite) is about what the expression gave.
    const aboutValue = /^(-?[\d.]+(e[-+]?\d+)? is |component \d|must be a finite)/.test(message);
    const e = aboutValue ? this.fromExpr.get(path) ?? [...this.fromExpr].find(([k]) => k.startsWith(`${path}[`))?.[1] : undefined;
    this.errors.push({ path, message: e ? `${quote(e.text)} gives ${e.value}, but ${message.replace(/^\S+ is /, 'that is ')}` : message });
  }

  object(v: unknown, path: string): Record<string, unknown> | null {
    if (typeof v !== 'object' || v === null || Array.isArray(v)) {
      this.fail(path, `must be an object, got ${describe(v)}`);
      return null;
    }
    return v as Record<string, unknown>;
  }

  number(v: unknown, path: string, min?: number, max?: number): number | null {
    if (!isFiniteNumber(v)) {
      this.fail(path, `must be a finite number, got ${describe(v)}`);
      return null;
    }
    const problem = rangeProblem(v, min, max);
    if (problem === null) return v;
    this.fail(path, problem);
    return null;
  }

  vec3(v: unknown, path: string, min?: number, max?: number): Vec3 | null {
    if (!Array.isArray(v) || v.length !== 3) {
      this.fail(path, `must be an array of 3 numbers, got ${describe(v)}`);
      return null;
    }
    const out = v.map((c, i) => this.number(c, `${path}[${i}]`, min, max));
    return out.every((c) => c !== null) ? (Object.freeze(out) as unknown as Vec3) : null;
  }

  string(v: unknown, path: string): string | null {
    if (typeof v !== 'string') {
      this.fail(path, `must be a string, got ${describe(v)}`);
      return null;
    }
    return v;
  }

  unknownKeys(o: Record<string, unknown>, allowed: readonly string[], path: string): void {
    for (const k of Object.keys(o)) if (!allowed.includes(k)) this.fail(keyPath(path, k), 'is not a known field');
  }
}

