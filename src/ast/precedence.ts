/**
 * Operator precedence shared by the C-family targets (WGSL, GLSL, HLSL):
 * higher binds tighter. Printers parenthesise from this table alone.
 */
import type { BinaryOp } from './nodes.ts';

export const binaryPrecedence: Readonly<Record<BinaryOp, number>> = {
  '||': 1,
  '&&': 2,
  '==': 3, '!=': 3,
  '<': 4, '<=': 4, '>': 4, '>=': 4,
  '+': 5, '-': 5,
  '*': 6, '/': 6, '%': 6,
};

/** Precedence of unary operators and of postfix forms (calls, members, indexing). */
export const unaryPrecedence = 7;
export const postfixPrecedence = 8;

/**
 * WGSL (and good taste elsewhere) refuses to chain comparisons or mix `&&`
 * with `||` without parentheses; such pairs are always parenthesised.
 */
export function needsParensAlways(parent: BinaryOp, child: BinaryOp): boolean {
  const p = binaryPrecedence[parent];
  const c = binaryPrecedence[child];
  if (p <= 4 && c <= 4 && parent !== child) return true;
  return (p === 3 || p === 4) && (c === 3 || c === 4);
}

/** Formats a finite number as a float literal that every target reads as float. */
export function formatFloat(value: number): string {
  if (Object.is(value, -0)) return '-0.0';
  const s = String(value);
  return /[.eE]/.test(s) ? s : `${s}.0`;
}

/** The shortest float literal that reads back as the same f32 (a table's words). */
export function formatF32(value: number): string {
  const f = Math.fround(value);
  for (let digits = 1; digits < 9; digits++) {
    const s = Number(f.toPrecision(digits));
    if (Math.fround(s) === f) return formatFloat(s);
  }
  return formatFloat(f);
}

/** A table's words as literal lines, `perLine` to a line. */
export function tableLines(data: readonly number[], perLine = 12): string[] {
  const out: string[] = [];
  for (let i = 0; i < data.length; i += perLine) out.push(data.slice(i, i + perLine).map(formatF32).join(', '));
  return out;
}
