/**
 * What a name, an id and a number may be, in every document (version 5 on).
 * The validator, the JSON Schema, the edits and the migration from older
 * versions all read these, and docs/scene-format.md states them.
 */

/** Longest name, in characters (code points). */
export const MAX_NAME_LENGTH = 200;
/** Longest id. */
export const MAX_ID_LENGTH = 64;
/**
 * The largest magnitude any number takes where its field declares no
 * narrower range: far past the 1e5 view distance, and small enough that
 * products and squares inside the field stay finite in f32 (3.4e38).
 */
export const NUMBER_LIMIT = 1e6;

/**
 * Characters a name may not hold: C0 and C1 controls (NUL, tab, CR, LF, ...),
 * the Unicode line and paragraph separators, the bidi embeddings, overrides
 * and isolates (which reorder what a reader sees), and noncharacters. Lone
 * surrogates are caught separately (`isWellFormed`).
 */
export const FORBIDDEN_NAME_CHARS = /[\u0000-\u001f\u007f-\u009f\u2028\u2029\u202a-\u202e\u2066-\u2069\ufffe\uffff]/u;

const wellFormed = (s: string): boolean => !/\p{Cs}/u.test(s);

const codePoint = (c: string) => `U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}`;

/** Why a name is refused, or null. */
export function nameProblem(name: string): string | null {
  const length = [...name].length;
  if (length > MAX_NAME_LENGTH) return `is ${length} characters long; a name holds at most ${MAX_NAME_LENGTH}`;
  const bad = FORBIDDEN_NAME_CHARS.exec(name);
  if (bad) return `holds the control character ${codePoint(bad[0])} at character ${[...name.slice(0, bad.index)].length + 1}; names are printable text`;
  if (!wellFormed(name)) return 'holds a lone surrogate (broken UTF-16); names are printable text';
  return null;
}

/** A name made acceptable: forbidden characters and lone surrogates become spaces, runs of space one, capped. */
export function repairName(name: string): string {
  const cleaned = name.replace(new RegExp(FORBIDDEN_NAME_CHARS.source, 'gu'), ' ').replace(/\p{Cs}/gu, ' ').replace(/ {2,}/g, ' ').trim();
  const capped = [...cleaned].slice(0, MAX_NAME_LENGTH).join('').trim();
  return capped === '' ? 'Unnamed' : capped;
}

/** The range a number field accepts: its declared bounds, within ±NUMBER_LIMIT. */
export function numberRange(min?: number, max?: number): readonly [number, number] {
  return [Math.max(min ?? -NUMBER_LIMIT, -NUMBER_LIMIT), Math.min(max ?? NUMBER_LIMIT, NUMBER_LIMIT)];
}

/** Most parameters in one table (the document's, or a component's). Version 6. */
export const MAX_PARAMETERS = 256;
/** Most components a document defines. */
export const MAX_COMPONENTS = 256;
/** Deepest chain of components inside components (an instance in a component is one level). */
export const MAX_COMPONENT_DEPTH = 8;
/** Most instances drawn, counting those inside components once per use. */
export const MAX_INSTANCES = 4096;
/** Most nodes drawn once instances are expanded. */
export const MAX_EXPANDED_NODES = 65_536;
export { MAX_EXPRESSION_DEPTH, MAX_EXPRESSION_LENGTH } from './parameters/expression.ts';
export { MAX_SOURCE_LENGTH, MAX_CODE_INPUTS } from '../ops/index.ts';
