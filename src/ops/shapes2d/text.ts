/**
 * The `text` 2D primitive: the exact signed distance to glyph outlines
 * (docs/text.md). The string, font, size, alignment and spacing are laid out
 * on the CPU (text/layout.ts) into a block of words (text/block.ts) that the
 * field reads through `textWord(i)`: from the values buffer in the live
 * module, from a constant table in exports. So typing, resizing or
 * realigning text is a values edit.
 *
 * Per point: the grid cell's glyphs, and per glyph the smallest distance to
 * its segments (lines and quadratic Béziers: closed forms) with the nonzero
 * winding number of a ray towards +x (each segment is monotonic in y and
 * counted half-open, so a ray through a vertex counts once); the glyph's
 * signed distance is negative where the winding is not zero, and the text's
 * is the least over its glyphs. Outside the grid (the text's box and one em
 * more) the field is √(e² + d²), with e the distance to the grid and d the
 * field at the nearest point of it: a lower bound of the distance (the text
 * lies inside the grid, so the nearest point of the outline is at least that
 * far), and 1-Lipschitz.
 */
import {
  add, assign, binary, call, construct, float, fnDecl, for_, ident, index, int, intrinsic, let_, member, mul, param, requirement, ret, sub,
  tableDecl, unary, var_, type Expr, type Requirement, type Stmt,
} from '../../ast/index.ts';
import { FONTS, FONT_NAMES, type FontName } from '../../text/fonts.ts';
import { layoutText, MAX_TEXT_LENGTH, type TextAlign, type TextSpec } from '../../text/layout.ts';
import { textBlock, TEXT_HEADER_WORDS, SEGMENT_WORDS } from '../../text/block.ts';
import { wgslHelper } from '../helper.ts';
import { numberParam, sizeParam } from '../params.ts';
import type { Aabb, ParamDecl, ParamValues, PrimitiveOp } from '../types.ts';

/** The function every target gives for reading word i of the text data (ast `table` declaration). */
export const TEXT_WORD = 'textWord';
export const textWordRequirement: Requirement = requirement(TEXT_WORD, [], () => [tableDecl(TEXT_WORD, [])]);

const bezier = wgslHelper(
  'The squared distance from p to the quadratic Bézier a-b-c (the closed form: the roots of a cubic; after Inigo Quilez, sdBezier).',
  `
fn textBezier(p: vec2f, a: vec2f, b: vec2f, c: vec2f) -> f32 {
  let ab: vec2f = b - a;
  let bb: vec2f = a - 2.0 * b + c;
  let cc: vec2f = ab * 2.0;
  let dd: vec2f = a - p;
  let kk: f32 = 1.0 / max(dot(bb, bb), 1e-30);
  let kx: f32 = kk * dot(ab, bb);
  let ky: f32 = kk * (2.0 * dot(ab, ab) + dot(dd, bb)) / 3.0;
  let kz: f32 = kk * dot(dd, ab);
  let pp: f32 = ky - kx * kx;
  let q: f32 = kx * (2.0 * kx * kx - 3.0 * ky) + kz;
  let hh: f32 = q * q + 4.0 * pp * pp * pp;
  let sq: f32 = sqrt(abs(hh));
  let xs: vec2f = (vec2f(sq, -sq) - q) * 0.5;
  let uv: vec2f = sign(xs) * pow(max(abs(xs), vec2f(1e-30)), vec2f(0.3333333333));
  let t0: f32 = clamp(uv.x + uv.y - kx, 0.0, 1.0);
  let e0: vec2f = dd + (cc + bb * t0) * t0;
  let z: f32 = sqrt(max(-pp, 0.0));
  let v: f32 = acos(clamp(q / min(pp * z * 2.0, -1e-30), -1.0, 1.0)) / 3.0;
  let m: f32 = cos(v);
  let n: f32 = sin(v) * 1.732050808;
  let t1: f32 = clamp((m + m) * z - kx, 0.0, 1.0);
  let t2: f32 = clamp((-n - m) * z - kx, 0.0, 1.0);
  let e1: vec2f = dd + (cc + bb * t1) * t1;
  let e2: vec2f = dd + (cc + bb * t2) * t2;
  let three: f32 = min(dot(e1, e1), dot(e2, e2));
  let ends: f32 = min(dot(dd, dd), dot(c - p, c - p));
  return min(select(three, dot(e0, e0), hh >= 0.0), ends);
}`,
);

const segment = wgslHelper(
  'One outline segment a-b-c (a quadratic Bézier; a line where b = a) seen from p: the squared distance to it, '
  + 'and what it adds to the winding number of the ray from p towards +x (the segment is monotonic in y, counted half-open).',
  `
fn textSegment(p: vec2f, a: vec2f, b: vec2f, c: vec2f) -> vec2f {
  let up: bool = a.y <= p.y && p.y < c.y;
  let down: bool = c.y <= p.y && p.y < a.y;
  let qa: f32 = a.y - 2.0 * b.y + c.y;
  let qb: f32 = 2.0 * (b.y - a.y);
  let qc: f32 = a.y - p.y;
  let root: f32 = sqrt(max(qb * qb - 4.0 * qa * qc, 0.0));
  let qq: f32 = -0.5 * (qb + select(-root, root, qb >= 0.0));
  let t1: f32 = select(qq / qa, -1.0, abs(qa) < 1e-12);
  let t2: f32 = select(qc / qq, -1.0, abs(qq) < 1e-20);
  let t: f32 = clamp(select(t2, t1, t1 >= -1e-4 && t1 <= 1.0001), 0.0, 1.0);
  let s: f32 = 1.0 - t;
  let cx: f32 = s * s * a.x + 2.0 * s * t * b.x + t * t * c.x;
  let crosses: bool = (up || down) && cx > p.x;
  let w: f32 = select(0.0, select(-1.0, 1.0, up), crosses);
  let ca: vec2f = c - a;
  let h: f32 = clamp(dot(p - a, ca) / max(dot(ca, ca), 1e-30), 0.0, 1.0);
  let e: vec2f = p - a - ca * h;
  let straight: f32 = dot(e, e);
  let curved: f32 = textBezier(p, a, b, c);
  return vec2f(select(curved, straight, b.x == a.x && b.y == a.y), w);
}`,
  [bezier],
);

const w = (i: Expr): Expr => call(TEXT_WORD, i);
const u = (n: number): Expr => int(n, true);
const u32t = { kind: 'scalar', name: 'u32' } as const;
const f32t = { kind: 'scalar', name: 'f32' } as const;
const v2f = { kind: 'vec', size: 2, elem: 'f32' } as const;
const v2u = { kind: 'vec', size: 2, elem: 'u32' } as const;
const toU = (e: Expr): Expr => construct(u32t, e);
const at = (off: Expr | number): Expr => add(ident('at'), typeof off === 'number' ? u(off) : off);
const vec2At = (k: Expr, off: number): Expr => construct(v2f, w(add(k, u(off))), w(add(k, u(off + 1))));

/** sdText(p, at): the field of the text whose block starts at word `at` (see the top of this file and text/block.ts). */
const sdText: Requirement = requirement('sdText', [textWordRequirement, segment], () => {
  const body: Stmt[] = [
    let_('lo', v2f, construct(v2f, w(at(0)), w(at(1)))),
    let_('cell', f32t, w(at(2))),
    let_('dims', v2u, construct(v2u, toU(w(at(3))), toU(w(at(4))))),
    let_('hi', v2f, add(ident('lo'), mul(ident('cell'), construct(v2f, ident('dims'))))),
    let_('q', v2f, intrinsic('clamp', ident('p'), ident('lo'), ident('hi'))),
    let_('e', f32t, intrinsic('length', sub(ident('p'), ident('q')))),
    let_('c', v2u, intrinsic('min', construct(v2u, intrinsic('floor', binary('/', sub(ident('q'), ident('lo')), ident('cell')))), sub(ident('dims'), construct(v2u, u(1))))),
    let_('entry', u32t, at(add(u(TEXT_HEADER_WORDS), mul(u(2), add(member(ident('c'), 'x'), mul(member(ident('dims'), 'x'), member(ident('c'), 'y'))))))),
    let_('first', u32t, toU(w(ident('entry')))),
    let_('count', u32t, toU(w(add(ident('entry'), u(1))))),
    var_('best', f32t, float(1e10)),
    for_('i', u32t, u(0), ident('count'), [
      let_('g', u32t, at(toU(w(at(add(ident('first'), ident('i'))))))),
      let_('s0', u32t, at(toU(w(ident('g'))))),
      let_('n', u32t, toU(w(add(ident('g'), u(1))))),
      var_('d2', f32t, float(1e20)),
      var_('wind', f32t, float(0)),
      for_('j', u32t, u(0), ident('n'), [
        let_('k', u32t, add(ident('s0'), mul(u(SEGMENT_WORDS), ident('j')))),
        let_('r', v2f, call('textSegment', ident('q'), vec2At(ident('k'), 0), vec2At(ident('k'), 2), vec2At(ident('k'), 4))),
        assign(ident('d2'), intrinsic('min', ident('d2'), member(ident('r'), 'x'))),
        assign(ident('wind'), add(ident('wind'), member(ident('r'), 'y'))),
      ]),
      let_('d', f32t, intrinsic('sqrt', ident('d2'))),
      assign(ident('best'), intrinsic('min', ident('best'), intrinsic('select', binary('!=', ident('wind'), float(0)), unaryNeg(ident('d')), ident('d')))),
    ]),
    // Inside a glyph e is 0; outside the grid best > 0 (the grid holds the text), and e = 0 gives best itself.
    ret(intrinsic('select', binary('<', ident('best'), float(0)), ident('best'), intrinsic('sqrt', add(mul(ident('e'), ident('e')), mul(ident('best'), ident('best')))))),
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
  exactnessNote: 'Exact within one em of the text\'s box (the distance to the outlines, tested against a dense reference); beyond that '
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
