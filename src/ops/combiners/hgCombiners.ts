/**
 * Chamfer, stairs and columns combiners from Mercury's hg_sdf. Each shape
 * comes as union, intersection and subtraction; intersection and subtraction
 * are built from the union by negation, as hg_sdf does. Colours are taken
 * whole from the child nearer to its own surface.
 */
import { call, neg, type Expr, type Requirement } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import { blendParam, numberParam } from '../params.ts';
import { sampleStruct } from '../sample.ts';
import type { CombinerOp, EmitContext, Exactness, ParamDecl } from '../types.ts';
import { unionBounds } from './blend.ts';

const pickSample = wgslHelper('A sample with distance d and the colour and id of whichever of a, b is nearer to its own surface.', `
fn pickSample(a: Sample, b: Sample, d: f32) -> Sample {
  if (abs(a.d) <= abs(b.d)) {
    return Sample(d, a.color, a.id, a.finish);
  }
  return Sample(d, b.color, b.id, b.finish);
}`, [sampleStruct]);

// hg_sdf's chamfer plane (a + b - r) √½, and the columns' rotated p.x, fall √2
// times faster than the surfaces deep inside both shapes; negated for
// intersection and subtraction, that makes the field overshoot √2 times far
// outside, and the raymarcher steps through the shape. The blend term is held
// within 0.71 r of m = min(a, b) near the surfaces and to m beyond r, which
// leaves the blend itself as it was.
const withinReach = wgslHelper('A union blend term d kept from falling more than 0.71 r below m = min(a, b), and not below m past r.', `
fn withinReach(d: f32, m: f32, r: f32) -> f32 {
  return max(d, m - 0.7071067812 * r * max(0.0, 1.0 + m / max(r, 1e-6)));
}`);

const fChamfer = wgslHelper('hg_sdf fOpUnionChamfer: union with a 45° chamfer of size r, kept within reach of the surfaces.', `
fn fOpUnionChamfer(a: f32, b: f32, r: f32) -> f32 {
  let m: f32 = min(a, b);
  return min(m, withinReach((a - r + b) * 0.7071067812, m, r));
}`, [withinReach]);

const fStairs = wgslHelper('hg_sdf fOpUnionStairs: union with n steps across a blend of size r.', `
fn fOpUnionStairs(a: f32, b: f32, r: f32, n0: f32) -> f32 {
  let n: f32 = max(n0, 1.0);
  // Size 0 is the plain union (steps of 1e-6 / n are no steps at all), not 0 / 0.
  let s: f32 = max(r, 1e-6) / n;
  let u: f32 = b - r;
  let x: f32 = u - a + s;
  let m: f32 = x - 2.0 * s * floor(x / (2.0 * s));
  return min(min(a, b), 0.5 * (u + a + abs(m - s)));
}`);

const fColumns = wgslHelper('hg_sdf fOpUnionColumns: union with n round columns across a blend of size r.', `
fn fOpUnionColumns(a: f32, b: f32, r: f32, n0: f32) -> f32 {
  let n: f32 = max(floor(n0), 1.0);
  // Size 0 is the plain union (no columns of radius 0 to divide by).
  if (a < r && b < r && r > 0.0) {
    let cr: f32 = r * 1.414213562 / ((n - 1.0) * 2.0 + 1.414213562);
    var p: vec2f = (vec2f(a, b) + vec2f(b, -a)) * 0.7071067812;
    p.x = p.x - 0.7071067812 * r + cr * 1.414213562;
    if (n - 2.0 * floor(n / 2.0) == 1.0) {
      p.y = p.y + cr;
    }
    let size: f32 = cr * 2.0;
    let y: f32 = p.y + cr;
    p.y = y - size * floor(y / size) - cr;
    var result: f32 = length(p) - cr;
    result = min(result, p.x);
    result = min(result, a);
    result = min(result, b);
    return withinReach(result, min(a, b), r);
  }
  return min(a, b);
}`, [withinReach]);

type Mode = 'union' | 'intersection' | 'subtraction';
type Family = 'chamfer' | 'stairs' | 'columns';
const distanceHelpers: Record<Family, Requirement> = { chamfer: fChamfer, stairs: fStairs, columns: fColumns };

const cache = new Map<string, Requirement>();
function sampleHelper(family: Family, mode: Mode): Requirement {
  const name = `op${family[0]!.toUpperCase()}${family.slice(1)}${mode[0]!.toUpperCase()}${mode.slice(1)}`;
  const cached = cache.get(name);
  if (cached) return cached;
  const f = distanceHelpers[family].name;
  const extra = family === 'chamfer' ? '' : ', n';
  const params = family === 'chamfer' ? 'r: f32' : 'r: f32, n: f32';
  const expr = mode === 'union' ? `${f}(a.d, b.d, r${extra})`
    : mode === 'intersection' ? `-${f}(-a.d, -b.d, r${extra})` : `-${f}(-a.d, b.d, r${extra})`;
  const req = wgslHelper(`${family} ${mode} of two samples (hg_sdf).`,
    `fn ${name}(a: Sample, b: Sample, ${params}) -> Sample {\n  return pickSample(a, b, ${expr});\n}`,
    [sampleStruct, pickSample, distanceHelpers[family]]);
  cache.set(name, req);
  return req;
}

const stepsParam = (label: string, def: number): ParamDecl =>
  numberParam('steps', label, def, 'How many steps or columns fill the blend.', 1, 16, [1, 8], 1);
const sizeParam: ParamDecl = { ...blendParam, name: 'r', label: 'Size', help: 'Size of the blend region in scene units.' };

const labels: Record<Mode, string> = { union: 'union', intersection: 'intersection', subtraction: 'subtraction' };
const descriptions: Record<Family, string> = {
  chamfer: 'joined by a flat 45° bevel',
  stairs: 'joined by a flight of steps',
  columns: 'joined by a row of round columns',
};

function combiner(family: Family, mode: Mode, exactness: Exactness): CombinerOp {
  const kind = `${family}${mode[0]!.toUpperCase()}${mode.slice(1)}`;
  const params = family === 'chamfer' ? [sizeParam] : [sizeParam, stepsParam(family === 'stairs' ? 'Steps' : 'Columns', 4)];
  return {
    kind,
    category: 'combiner',
    label: `${family[0]!.toUpperCase()}${family.slice(1)} ${labels[mode]}`,
    description: `${mode === 'union' ? 'All children' : mode === 'intersection' ? 'Where all children overlap' : 'The first child minus the others'}, ${descriptions[family]}.`,
    signature: { children: 'field-list', minChildren: 1, maxChildren: null, output: 'same' },
    params,
    exactness,
    ...(exactness === 'approximate' ? { exactnessNote: '1-Lipschitz only where the two surfaces meet at about a right angle' } : {}),
    citation: `Mercury, hg_sdf, fOp${mode === 'subtraction' ? 'Difference' : mode[0]!.toUpperCase() + mode.slice(1)}${family[0]!.toUpperCase()}${family.slice(1)} — https://mercury.sexy/hg_sdf/`,
    combine: (ctx: EmitContext, acc, next) => {
      const req = sampleHelper(family, mode);
      ctx.require(req);
      const args = [acc, next, ctx.param('r')];
      if (family !== 'chamfer') args.push(ctx.param('steps'));
      return call(req.name, ...args);
    },
    combineDistance: (ctx: EmitContext, acc: Expr, next: Expr) => {
      const f = distanceHelpers[family];
      ctx.require(f);
      const extra = family === 'chamfer' ? [] : [ctx.param('steps')];
      if (mode === 'union') return call(f.name, acc, next, ctx.param('r'), ...extra);
      return neg(call(f.name, neg(acc), mode === 'intersection' ? neg(next) : next, ctx.param('r'), ...extra));
    },
    grouping: mode === 'subtraction' ? { kind: 'afterFirst', ordered: true } : { kind: 'any', identity: mode === 'union' ? 'outside' : 'inside', ordered: true },
    bounds: (p, children) => (mode === 'subtraction' ? children[0] ?? null : unionBounds(children, p.r as number)),
  };
}

// Measured (tests/ops/claims.test.ts): the chamfer and columns terms have gradients
// up to √2 where the two surfaces face the same way, so they are approximate;
// the stairs stay within the distance.
export const chamferUnion = combiner('chamfer', 'union', 'approximate');
export const chamferIntersection = combiner('chamfer', 'intersection', 'approximate');
export const chamferSubtraction = combiner('chamfer', 'subtraction', 'approximate');
export const stairsUnion = combiner('stairs', 'union', 'bound');
export const stairsIntersection = combiner('stairs', 'intersection', 'bound');
export const stairsSubtraction = combiner('stairs', 'subtraction', 'bound');
export const columnsUnion = combiner('columns', 'union', 'approximate');
export const columnsIntersection = combiner('columns', 'intersection', 'approximate');
export const columnsSubtraction = combiner('columns', 'subtraction', 'approximate');
