/**
 * The `text` 2D primitive: the exact signed distance to glyph outlines
 * (docs/text.md). The string, font, size, alignment and spacing are laid out
 * on the CPU (text/layout.ts) into a block of words (text/block.ts) that the
 * field reads through `dataQuad(i)`: from the values buffer in the live
 * module, from a constant table in exports. So typing, resizing or
 * realigning text is a values edit.
 *
 * Per point: the least distance to the segments its grid cell lists (lines
 * and quadratic Béziers, monotonic in x and y: closed forms), negative where
 * the nonzero winding number of the outlines is not zero. The winding is the
 * count the cell stores at a reference point on its right edge plus the
 * crossings between there and the point, each counted half-open, so a path
 * through a vertex counts once. Outside the grid (the text's box and half an
 * em more) the field is √(e² + d²), with e the distance to the grid and d the
 * field at the nearest point of it: a lower bound of the distance (the text
 * lies inside the grid, so the nearest point of the outline is at least that
 * far), and 1-Lipschitz.
 */
import {
  add, assign, binary, call, construct, float, fnDecl, for_, ident, if_, index, int, intrinsic, let_, member, mul, param, requirement, ret, sub,
  types, unary, var_, type Expr, type Requirement, type Stmt,
} from '../../ast/index.ts';
import { FONTS, FONT_NAMES, type FontName } from '../../text/fonts.ts';
import { layoutText, MAX_TEXT_LENGTH, type TextAlign, type TextSpec } from '../../text/layout.ts';
import { textBlock, TEXT_HEADER_QUADS } from '../../text/block.ts';
import { DATA_QUAD, dataQuadRequirement } from '../dataTable.ts';
import { bezierRoots } from '../bezier.ts';
import { wgslHelper } from '../helper.ts';
import { numberParam, sizeParam } from '../params.ts';
import type { Aabb, ParamDecl, ParamValues, PrimitiveOp } from '../types.ts';

const bezier = wgslHelper(
  'The squared distance from p to the quadratic Bézier a-b-c (the closed form: the roots of a cubic; after Inigo Quilez, sdBezier).',
  `
fn textBezier(p: vec2f, a: vec2f, b: vec2f, c: vec2f) -> f32 {${bezierRoots('vec2f')}
  let e0: vec2f = dd + (cc + bb * t0) * t0;
  let e1: vec2f = dd + (cc + bb * t1) * t1;
  let e2: vec2f = dd + (cc + bb * t2) * t2;
  let three: f32 = min(dot(e1, e1), dot(e2, e2));
  let ends: f32 = min(dot(dd, dd), dot(c - p, c - p));
  return min(select(three, dot(e0, e0), hh >= 0.0), ends);
}`,
);

const rootOf = wgslHelper(
  'Where the monotonic quadratic with coordinates a, b, c (one axis) takes the value v: its parameter in [0, 1], from the stable quadratic formula.',
  `
fn textRoot(a: f32, b: f32, c: f32, v: f32) -> f32 {
  let qa: f32 = a - 2.0 * b + c;
  let qb: f32 = 2.0 * (b - a);
  let qc: f32 = a - v;
  let root: f32 = sqrt(max(qb * qb - 4.0 * qa * qc, 0.0));
  let qq: f32 = -0.5 * (qb + select(-root, root, qb >= 0.0));
  let t1: f32 = select(qq / qa, -1.0, abs(qa) < 1e-12);
  let t2: f32 = select(qc / qq, -qc / qb, abs(qq) < 1e-20);
  return clamp(select(t2, t1, t1 >= -1e-4 && t1 <= 1.0001), 0.0, 1.0);
}`,
);

const crossings = wgslHelper(
  'What the outline segment a-b-c (monotonic in x and y; a line where b = a) adds to the winding number between the '
  + 'cell\'s reference point (xr, yr) on its right edge and p: its crossing of the edge between yr and p.y (sign of its x '
  + 'direction, going up), and of the ray from p to the edge (its y direction). Half-open in each axis, so a '
  + 'path through a vertex counts it once.',
  `
fn textCrossings(p: vec2f, a: vec2f, b: vec2f, c: vec2f, xr: f32, yr: f32) -> f32 {
  let spansY: bool = (a.y <= p.y && p.y < c.y) || (c.y <= p.y && p.y < a.y);
  let ty: f32 = textRoot(a.y, b.y, c.y, p.y);
  let sy: f32 = 1.0 - ty;
  let xs: f32 = sy * sy * a.x + 2.0 * sy * ty * b.x + ty * ty * c.x;
  let ray: f32 = select(0.0, select(-1.0, 1.0, c.y > a.y), spansY && p.x < xs && xs <= xr);
  let spansX: bool = (a.x <= xr && xr < c.x) || (c.x <= xr && xr < a.x);
  let tx: f32 = textRoot(a.x, b.x, c.x, xr);
  let sx: f32 = 1.0 - tx;
  let ys: f32 = sx * sx * a.y + 2.0 * sx * tx * b.y + tx * tx * c.y;
  let dir: f32 = select(-1.0, 1.0, c.x > a.x);
  let upward: bool = yr < ys && ys <= p.y;
  let downward: bool = p.y < ys && ys <= yr;
  let edge: f32 = select(0.0, select(-dir, dir, upward), spansX && (upward || downward));
  return edge + ray;
}`,
  [rootOf],
);

const lineDistance = wgslHelper(
  'The squared distance from p to the line segment a-c.',
  `
fn textLine(p: vec2f, a: vec2f, c: vec2f) -> f32 {
  let ca: vec2f = c - a;
  let h: f32 = clamp(dot(p - a, ca) / max(dot(ca, ca), 1e-30), 0.0, 1.0);
  let e: vec2f = p - a - ca * h;
  return dot(e, e);
}`,
);

const Q = (i: Expr): Expr => call(DATA_QUAD, i);
const u = (n: number): Expr => int(n, true);
const { u32: u32t, f32: f32t, vec2f: v2f, vec4f: v4f } = types;
const v2u = { kind: 'vec', size: 2, elem: 'u32' } as const;
const toU = (e: Expr): Expr => construct(u32t, e);
const at = (off: Expr | number): Expr => add(ident('at'), typeof off === 'number' ? u(off) : off);
const m = (e: Expr, c: string): Expr => member(e, c);

const f = (x: number): Expr => float(x);
const id = ident;

/**
 * sdText(p, at): the field of the text whose block starts at quad `at` (see
 * the top of this file and text/block.ts): the least distance to the cell's
 * segments, negative where the winding number (the cell's reference count
 * and the crossings between there and p) is not zero.
 */
const sdText: Requirement = requirement('sdText', [dataQuadRequirement, crossings, lineDistance, bezier], () => {
  const body: Stmt[] = [
    let_('h0', v4f, Q(at(0))),
    let_('lo', v2f, m(id('h0'), 'xy')),
    let_('cell', f32t, m(id('h0'), 'z')),
    let_('dims', v2u, construct(v2u, toU(m(id('h0'), 'w')), toU(m(Q(at(1)), 'x')))),
    let_('hi', v2f, add(id('lo'), mul(id('cell'), construct(v2f, id('dims'))))),
    let_('q', v2f, intrinsic('clamp', id('p'), id('lo'), id('hi'))),
    let_('e', f32t, intrinsic('length', sub(id('p'), id('q')))),
    let_('c', v2u, intrinsic('min', construct(v2u, intrinsic('floor', binary('/', sub(id('q'), id('lo')), id('cell')))), sub(id('dims'), construct(v2u, u(1))))),
    let_('ci', u32t, add(m(id('c'), 'x'), mul(m(id('dims'), 'x'), m(id('c'), 'y')))),
    let_('info', v4f, Q(at(add(u(TEXT_HEADER_QUADS), id('ci'))))),
    let_('edgeWord', u32t, add(mul(u(4), add(u(TEXT_HEADER_QUADS), mul(m(id('dims'), 'x'), m(id('dims'), 'y')))), m(id('c'), 'x'))),
    let_('xr', f32t, index(Q(at(binary('/', id('edgeWord'), u(4)))), binary('%', id('edgeWord'), u(4)))),
    let_('first', u32t, toU(m(id('info'), 'x'))),
    let_('count', u32t, toU(m(id('info'), 'y'))),
    var_('wind', f32t, m(id('info'), 'z')),
    var_('d2', f32t, f(1e20)),
    for_('i', u32t, u(0), id('count'), [
      let_('le', u32t, add(id('first'), id('i'))),
      let_('k', u32t, at(toU(index(Q(at(binary('/', id('le'), u(4)))), binary('%', id('le'), u(4)))))),
      let_('ab', v4f, Q(id('k'))),
      let_('a', v2f, m(id('ab'), 'xy')),
      let_('b', v2f, m(id('ab'), 'zw')),
      let_('cc', v2f, m(Q(add(id('k'), u(1))), 'xy')),
      if_(binary('&&', binary('==', m(id('b'), 'x'), m(id('a'), 'x')), binary('==', m(id('b'), 'y'), m(id('a'), 'y'))),
        [assign(id('d2'), intrinsic('min', id('d2'), call('textLine', id('q'), id('a'), id('cc'))))],
        [assign(id('d2'), intrinsic('min', id('d2'), call('textBezier', id('q'), id('a'), id('b'), id('cc'))))]),
      assign(id('wind'), add(id('wind'), call('textCrossings', id('q'), id('a'), id('b'), id('cc'), id('xr'), m(id('info'), 'w')))),
    ]),
    let_('d', f32t, intrinsic('sqrt', id('d2'))),
    let_('best', f32t, intrinsic('select', binary('!=', id('wind'), f(0)), unaryNeg(id('d')), intrinsic('min', id('d'), f(1e10)))),
    // Inside a glyph e is 0; outside the grid best > 0 (the grid holds the text), and e = 0 gives best itself.
    ret(intrinsic('select', binary('<', id('best'), f(0)), id('best'), intrinsic('sqrt', add(mul(id('e'), id('e')), mul(id('best'), id('best')))))),
  ];
  return [fnDecl('sdText', [param('p', v2f), param('at', u32t)], f32t, body,
    'A text\'s signed distance at p (its block of words starts at `at`): exact within its grid, a lower bound beyond it.')];
});

const unaryNeg = (e: Expr): Expr => unary('-', e);

const fontParam: ParamDecl = {
  name: 'font', label: 'Font', type: 'enum', structural: false, default: 'sans',
  options: FONT_NAMES.map((n) => ({ value: n, label: FONTS[n].label })),
  help: 'One of the three open fonts Isoform ships (SIL Open Font License).',
};

const alignParam: ParamDecl = {
  name: 'align', label: 'Align', type: 'enum', structural: false, default: 'centre',
  options: [{ value: 'left', label: 'Left' }, { value: 'centre', label: 'Centre' }, { value: 'right', label: 'Right' }],
  help: 'Where each line sits: its left end, middle or right end at the node\'s origin.',
};

/** A text node's parameters as the layout takes them. */
export function textSpecOf(params: ParamValues): TextSpec {
  return {
    text: String(params.text ?? ''),
    font: (params.font as FontName) ?? 'sans',
    size: Number(params.size ?? 1),
    align: (params.align as TextAlign) ?? 'centre',
    spacing: Number(params.spacing ?? 0),
  };
}

export const text: PrimitiveOp = {
  kind: 'text',
  category: 'primitive2d',
  label: 'Text',
  description: 'Lines of text in one of three open fonts, as the exact distance to the glyphs\' outlines. Extrude or revolve it for 3D.',
  signature: { children: 'none', output: 'sdf2' },
  params: [
    { name: 'text', label: 'Text', type: 'string', structural: false, default: 'Text', maxLength: MAX_TEXT_LENGTH, multiline: true,
      help: `The characters, at most ${MAX_TEXT_LENGTH.toLocaleString('en-GB')}; line breaks start new lines.` },
    fontParam,
    sizeParam('size', 'Size', 0.5, 'The em height in scene units (a capital is about 0.7 of it).', [0.05, 2]),
    alignParam,
    numberParam('spacing', 'Spacing', 0, 'Letter spacing added after each character, as a fraction of the em.', -0.5, 2, [-0.2, 0.5]),
  ],
  exactness: 'bound',
  exactnessNote: 'Exact within half an em of the text\'s box (the distance to the outlines, tested against a dense reference); beyond that '
    + '√(e² + d²), with e the distance to that region and d the field at its nearest point: below the distance, 1-Lipschitz, and '
    + 'equal to it at the region\'s edge. Cubic outlines (none in the bundled fonts) are followed within 1e-4 em.',
  // Inside the region the field is the distance (at least the distance to the box); beyond it √(e² + d²) ≥ (e + d)/√2.
  outsideFactor: () => Math.SQRT1_2,
  citation: 'Quadratic Bézier distance after Inigo Quilez, "2D distance functions", sdBezier — https://iquilezles.org/articles/distfunctions2d/; '
    + 'glyphs read with opentype.js',
  derivedParams: [{ name: 'dataAt', label: 'Data', type: 'float', structural: false, default: 0, unit: 'none', help: 'Where the text\'s words start (computed, not set by hand).' }],
  dataBlock: (params) => {
    const spec = textSpecOf(params);
    return textBlock(layoutText(spec), spec.size);
  },
  notice: (params) => {
    const spec = textSpecOf(params);
    const missing = layoutText(spec).missing;
    if (missing.length === 0) return null;
    const list = missing.slice(0, 8).map((c) => `U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}`).join(', ');
    return `${FONTS[spec.font].label} has no glyph for ${missing.length === 1 ? 'one character' : `${missing.length} characters`} (${list}${missing.length > 8 ? ', …' : ''}); ${missing.length === 1 ? 'it shows' : 'they show'} as the font's missing-glyph box`;
  },
  emit: (ctx) => {
    ctx.require(sdText);
    return call('sdText', ctx.p, construct(u32t, ctx.param('dataAt')));
  },
  bounds: (params): Aabb | null => {
    const spec = textSpecOf(params);
    const b = layoutText(spec).box;
    return b ? { min: [b[0], b[1], 0], max: [b[2], b[3], 0] } : { min: [0, 0, 0], max: [0, 0, 0] };
  },
};
