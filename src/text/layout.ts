/**
 * Text laid out in a font: each glyph's outline as segments in the text's
 * frame (x right, y up, scene units), ready for the distance field.
 *
 * - `size` is the em height; the last line's baseline is y = 0 and earlier
 *   lines stand above it, one line height (the font's ascender - descender +
 *   line gap) apart, so a sign stands on its baseline.
 * - `align` places each line: its left end, its middle or its right end at x = 0.
 * - Advances and kerning (GPOS pairs, or the kern table) come from the font;
 *   `spacing` adds that fraction of the em after every character.
 * - Outlines keep the font's lines and quadratic Béziers. A cubic (a CFF
 *   font's) becomes quadratics within 1e-4 em; a quadratic whose control
 *   point lies within 1e-5 em of its chord is that chord. Every quadratic is
 *   split where it turns in y and in x, so each segment is monotonic in both
 *   (the field counts crossings of a level line, at most one per segment,
 *   and a segment lies in the box of its two ends).
 * - A segment is six numbers (a, b, c): a line has b = a, which as a
 *   quadratic is the same straight path.
 */
import type { Font, Glyph } from 'opentype.js';
import { fontOf, type FontName } from './fonts.ts';

export type TextAlign = 'left' | 'centre' | 'right';

export interface TextSpec {
  readonly text: string;
  readonly font: FontName;
  readonly size: number;
  readonly align: TextAlign;
  readonly spacing: number;
}

/** A box as [minX, minY, maxX, maxY]. */
export type Box2 = readonly [number, number, number, number];

export interface TextGlyph {
  /** The character it draws. */
  readonly char: string;
  /** Segments, six numbers each (see the top of this file). */
  readonly segments: Float64Array;
  /** The box of its segments' control points (which holds the outline). */
  readonly box: Box2;
}

export interface TextLayout {
  /** Glyphs with an outline (spaces have none), in reading order. */
  readonly glyphs: readonly TextGlyph[];
  /** The box of every glyph, or null for text with no outline (empty, or only spaces). */
  readonly box: Box2 | null;
  /** The font is not loaded yet: no glyphs, and `box` is an estimate. */
  readonly pending: boolean;
  /** Characters the font has no glyph for (drawn as its missing-glyph box). */
  readonly missing: readonly string[];
  readonly segmentCount: number;
}

/** Most characters a text may hold. */
export const MAX_TEXT_LENGTH = 1000;
const CUBIC_TOLERANCE = 1e-4;
const FLAT_TOLERANCE = 1e-5;

type Kern = (a: Glyph, b: Glyph) => number;
const kerns = new WeakMap<Font, Kern>();

interface Positioning {
  getKerningTables(script: string, language?: string): unknown;
  getKerningValue(tables: unknown, left: number, right: number): number;
  defaultKerningTables?: unknown;
}

/** The font's pair kerning, in font units: its GPOS pairs for Latin script where it has them, else its kern table. */
function kernOf(font: Font): Kern {
  let k = kerns.get(font);
  if (k) return k;
  const pos = (font as unknown as { position?: Positioning }).position;
  let tables: unknown;
  try {
    tables = pos?.getKerningTables('latn') ?? pos?.defaultKerningTables;
  } catch {
    tables = undefined;
  }
  k = tables && pos
    ? (a, b) => pos.getKerningValue(tables, a.index, b.index) || 0
    : (a, b) => font.getKerningValue(a, b) || 0;
  kerns.set(font, k);
  return k;
}

/** Appends a quadratic a-b-c (in scene units) as pieces monotonic in x and in y; one within `flat` of its chord as that line. */
function pushQuad(out: number[], ax: number, ay: number, bx: number, by: number, cx: number, cy: number, flat: number): void {
  const ex = ax - 2 * bx + cx, ey = ay - 2 * by + cy;
  if (Math.hypot(ex, ey) / 4 <= flat) {
    if (ax !== cx || ay !== cy) out.push(ax, ay, ax, ay, cx, cy);
    return;
  }
  splitAt(out, [ax, ay, bx, by, cx, cy], 1);
}

/**
 * Splits a quadratic where it turns along `axis` (1: y, then 0: x), so that
 * each piece is monotonic in both: the control point of each half takes the
 * turning point's coordinate along that axis, exactly.
 */
function splitAt(out: number[], q: readonly number[], axis: 0 | 1 | -1): void {
  if (axis === -1) {
    out.push(...q);
    return;
  }
  const [ax, ay, bx, by, cx, cy] = q as [number, number, number, number, number, number];
  const a = axis === 1 ? ay : ax, b = axis === 1 ? by : bx, c = axis === 1 ? cy : cx;
  const e = a - 2 * b + c;
  const t = e !== 0 ? (a - b) / e : -1;
  const next = (axis - 1) as 0 | -1;
  if (!(t > 1e-9 && t < 1 - 1e-9)) {
    splitAt(out, q, next);
    return;
  }
  const abx = ax + (bx - ax) * t, aby = ay + (by - ay) * t;
  const bcx = bx + (cx - bx) * t, bcy = by + (cy - by) * t;
  const mx = abx + (bcx - abx) * t, my = aby + (bcy - aby) * t;
  if (axis === 1) {
    splitAt(out, [ax, ay, abx, my, mx, my], next);
    splitAt(out, [mx, my, bcx, my, cx, cy], next);
  } else {
    splitAt(out, [ax, ay, mx, aby, mx, my], next);
    splitAt(out, [mx, my, mx, bcy, cx, cy], next);
  }
}

/** Appends a cubic as quadratics within `tol` (halving it until each half is close to one quadratic). */
function pushCubic(out: number[], p: readonly number[], tol: number, flat: number, depth = 0): void {
  const [x0, y0, x1, y1, x2, y2, x3, y3] = p as [number, number, number, number, number, number, number, number];
  // The distance between a cubic and the quadratic with control point (3(c1 + c2) - (p0 + p3)) / 4 is at most √3/36 |p3 - 3c2 + 3c1 - p0|.
  const err = (Math.sqrt(3) / 36) * Math.hypot(x3 - 3 * x2 + 3 * x1 - x0, y3 - 3 * y2 + 3 * y1 - y0);
  if (err <= tol || depth >= 12) {
    pushQuad(out, x0, y0, (3 * (x1 + x2) - x0 - x3) / 4, (3 * (y1 + y2) - y0 - y3) / 4, x3, y3, flat);
    return;
  }
  const m = (a: number, b: number) => (a + b) / 2;
  const ax = m(x0, x1), ay = m(y0, y1), bx = m(x1, x2), by = m(y1, y2), cx = m(x2, x3), cy = m(y2, y3);
  const dx = m(ax, bx), dy = m(ay, by), ex = m(bx, cx), ey = m(by, cy), fx = m(dx, ex), fy = m(dy, ey);
  pushCubic(out, [x0, y0, ax, ay, dx, dy, fx, fy], tol, flat, depth + 1);
  pushCubic(out, [fx, fy, ex, ey, cx, cy, x3, y3], tol, flat, depth + 1);
}

/** A glyph's outline at pen position (x, y), scaled by `s` (scene units per font unit). */
function outline(glyph: Glyph, x: number, y: number, s: number, em: number): number[] {
  const out: number[] = [];
  const tol = CUBIC_TOLERANCE * em, flat = FLAT_TOLERANCE * em;
  let sx = 0, sy = 0, px = 0, py = 0, open = false;
  const close = () => {
    if (open && (px !== sx || py !== sy)) out.push(px, py, px, py, sx, sy);
    open = false;
  };
  for (const c of glyph.path.commands) {
    if (c.type === 'M') {
      close();
      sx = px = x + c.x * s; sy = py = y + c.y * s; open = true;
    } else if (c.type === 'L') {
      const nx = x + c.x * s, ny = y + c.y * s;
      if (nx !== px || ny !== py) out.push(px, py, px, py, nx, ny);
      px = nx; py = ny;
    } else if (c.type === 'Q') {
      const nx = x + c.x * s, ny = y + c.y * s;
      pushQuad(out, px, py, x + c.x1 * s, y + c.y1 * s, nx, ny, flat);
      px = nx; py = ny;
    } else if (c.type === 'C') {
      const nx = x + c.x * s, ny = y + c.y * s;
      pushCubic(out, [px, py, x + c.x1 * s, y + c.y1 * s, x + c.x2 * s, y + c.y2 * s, nx, ny], tol, flat);
      px = nx; py = ny;
    } else if (c.type === 'Z') close();
  }
  close();
  return out;
}

function boxOf(seg: ArrayLike<number>): Box2 {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < seg.length; i += 2) {
    const x = seg[i]!, y = seg[i + 1]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return [x0, y0, x1, y1];
}

export const unionBox = (a: Box2 | null, b: Box2): Box2 => (a ? [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.max(a[2], b[2]), Math.max(a[3], b[3])] : b);

/** The lines of a text, tabs as four spaces, a carriage return before a line break ignored. */
export const textLines = (text: string): string[] => text.replace(/\r\n?/g, '\n').replace(/\t/g, '    ').split('\n');

function layoutWith(font: Font, spec: TextSpec): TextLayout {
  const em = spec.size;
  const s = em / font.unitsPerEm;
  const hhea = (font.tables as { hhea?: { lineGap?: number } }).hhea;
  const lineHeight = (font.ascender - font.descender + (hhea?.lineGap ?? 0)) * s;
  const kern = kernOf(font);
  const lines = textLines(spec.text);
  const glyphs: TextGlyph[] = [];
  const missing = new Set<string>();
  let box: Box2 | null = null;
  let segmentCount = 0;
  lines.forEach((line, li) => {
    const baseline = (lines.length - 1 - li) * lineHeight;
    const placed: { glyph: Glyph; char: string; x: number }[] = [];
    let x = 0;
    let prev: Glyph | null = null;
    for (const char of line) {
      const glyph = font.charToGlyph(char);
      if (glyph.index === 0 && char !== ' ') missing.add(char);
      if (prev) x += kern(prev, glyph) * s;
      placed.push({ glyph, char, x });
      x += (glyph.advanceWidth ?? 0) * s + spec.spacing * em;
      prev = glyph;
    }
    const width = placed.length > 0 ? x - spec.spacing * em : 0;
    const shift = spec.align === 'left' ? 0 : spec.align === 'right' ? -width : -width / 2;
    for (const g of placed) {
      const seg = outline(g.glyph, g.x + shift, baseline, s, em);
      if (seg.length === 0) continue;
      const segments = new Float64Array(seg);
      const gb = boxOf(segments);
      glyphs.push({ char: g.char, segments, box: gb });
      box = unionBox(box, gb);
      segmentCount += segments.length / 6;
    }
  });
  return { glyphs, box, pending: false, missing: [...missing], segmentCount };
}

/** While the font loads: no glyphs, and a box of about the text's size (0.6 em a character). */
function pendingLayout(spec: TextSpec): TextLayout {
  const lines = textLines(spec.text);
  const longest = Math.max(0, ...lines.map((l) => [...l].length));
  const w = longest * 0.6 * spec.size, h = lines.length * 1.2 * spec.size;
  const x0 = spec.align === 'left' ? 0 : spec.align === 'right' ? -w : -w / 2;
  return { glyphs: [], box: longest > 0 ? [x0, -0.25 * spec.size, x0 + w, h - 0.25 * spec.size] : null, pending: true, missing: [], segmentCount: 0 };
}

const cache = new Map<string, TextLayout>();
const CACHE_KEPT = 32;

/** The layout of a text (cached: equal specs give the same object). */
export function layoutText(spec: TextSpec): TextLayout {
  const font = fontOf(spec.font);
  const key = JSON.stringify([spec.text, spec.font, spec.size, spec.align, spec.spacing, font ? 1 : 0]);
  const hit = cache.get(key);
  if (hit) {
    cache.delete(key);
    cache.set(key, hit);
    return hit;
  }
  const out = font ? layoutWith(font, spec) : pendingLayout(spec);
  cache.set(key, out);
  while (cache.size > CACHE_KEPT) cache.delete(cache.keys().next().value!);
  return out;
}
