/**
 * Triply periodic minimal surfaces (TPMS): gyroid, Schwarz P, Schwarz D
 * (diamond), Neovius and lidinoid, as sheets of a given wall thickness or as
 * one of their two solid labyrinths.
 *
 * Each level-set function g(q), q = p · 2π / cell, is not a distance. Its
 * first-order distance g / |∇g| is accurate near the surface, which makes the
 * wall as thick as asked, but it is not a bound. So the field is
 *
 *   φ = (|g| − ½ t w |∇g|) / (w (G + ½ t w H))      (sheet; g for the solid)
 *
 * with w = 2π / cell, G = max |∇g| and H = max ‖∇²g‖ over a period (both in
 * q): φ is zero where g / |∇g| is t / 2, and its gradient is at most
 * w G + ½ t w² H, so dividing by that makes it 1-Lipschitz, which is a bound
 * (tests/ops/claims.test.ts measures it). G and H are the maxima found by a
 * dense search over a period (then refined), rounded to the closed forms they are.
 *
 * g / |∇g| is only first-order: along the normal g grows less (or more) than
 * linearly, so the wall came out thin by a share that grows with the square of
 * d = t w / 2 (the half wall in radians): at d = 0.31, 3.6 % for the gyroid,
 * 5 % for the diamond, 8 % for the lidinoid, and 3 % thick for Neovius. So the
 * half wall used is t w / 2 (1 + C d²), with C per surface measured from
 * meshes at two ratios (tests/mesh/lattice.test.ts holds them within 5 %).
 * It is a different thickness, not a different formula: the bound still holds.
 */
import { float, type Expr } from '../../ast/index.ts';
import { primitive3d } from '../define.ts';
import { wgslHelper } from '../helper.ts';
import { lengthParam, sizeParam } from '../params.ts';
import type { EmitContext, EnumParam, ParamDecl, PrimitiveOp } from '../types.ts';

const shell = wgslHelper('A TPMS sheet (or solid) of wall thickness t from v = (g, ∇g) at q = p w; G and H bound |∇g| and ‖∇²g‖, C corrects the wall to second order (bound).', `
fn tpmsWall(v: vec4f, w: f32, t: f32, G: f32, H: f32, C: f32, solid: f32) -> f32 {
  let g: f32 = select(abs(v.x), v.x, solid > 0.5);
  let d: f32 = min(0.5 * t * w, 1.0);
  let hw: f32 = 0.5 * t * w * (1.0 + C * d * d);
  return (g - hw * length(v.yzw)) / (w * (G + hw * H));
}`);

interface Surface {
  readonly kind: string;
  readonly label: string;
  readonly description: string;
  readonly citation: string;
  /** max |∇g|, max ‖∇²g‖ over a period. */
  readonly G: number;
  readonly H: number;
  /** The wall's second-order correction (see the module comment). */
  readonly C: number;
  /** WGSL body returning vec4f(g, ∇g) of q. */
  readonly body: string;
}

const surfaces: readonly Surface[] = [
  {
    kind: 'gyroid', label: 'Gyroid', G: Math.sqrt(3), H: 2, C: 0.34,
    description: 'Schoen\'s gyroid: a triply periodic minimal surface with no straight lines or planes of symmetry.',
    citation: 'Schoen gyroid, g = sin x cos y + sin y cos z + sin z cos x (|∇g| ≤ √3 at q = 0, ‖∇²g‖ ≤ 2)',
    body: `let s: vec3f = sin(q);
  let c: vec3f = cos(q);
  return vec4f(dot(s, c.yzx), c * c.yzx - s.zxy * s);`,
  },
  {
    kind: 'schwarzP', label: 'Schwarz P', G: Math.sqrt(3), H: 1, C: 0.09,
    description: 'Schwarz\'s primitive surface: a cubic lattice of tubes meeting at right angles.',
    citation: 'Schwarz P, g = cos x + cos y + cos z (|∇g| ≤ √3, ‖∇²g‖ ≤ 1)',
    body: `return vec4f(cos(q.x) + cos(q.y) + cos(q.z), -sin(q));`,
  },
  {
    kind: 'schwarzD', label: 'Schwarz D (diamond)', G: Math.sqrt(3), H: 2, C: 0.46,
    description: 'Schwarz\'s diamond surface: two interwoven diamond lattices of tubes.',
    citation: 'Schwarz D, g = sin x sin y sin z + sin x cos y cos z + cos x sin y cos z + cos x cos y sin z (|∇g| ≤ √3, ‖∇²g‖ ≤ 2)',
    body: `let s: vec3f = sin(q);
  let c: vec3f = cos(q);
  let g: f32 = s.x * s.y * s.z + s.x * c.y * c.z + c.x * s.y * c.z + c.x * c.y * s.z;
  let gx: f32 = c.x * s.y * s.z + c.x * c.y * c.z - s.x * s.y * c.z - s.x * c.y * s.z;
  let gy: f32 = s.x * c.y * s.z - s.x * s.y * c.z + c.x * c.y * c.z - c.x * s.y * s.z;
  let gz: f32 = s.x * s.y * c.z - s.x * c.y * s.z - c.x * s.y * s.z + c.x * c.y * c.z;
  return vec4f(g, gx, gy, gz);`,
  },
  {
    kind: 'neovius', label: 'Neovius', G: 7, H: 7, C: -0.3,
    description: 'Neovius\'s surface: a Schwarz P with a second, finer set of tubes at each cell\'s corners.',
    citation: 'Neovius, g = 3 (cos x + cos y + cos z) + 4 cos x cos y cos z (|∇g| ≤ 7, ‖∇²g‖ ≤ 7)',
    body: `let s: vec3f = sin(q);
  let c: vec3f = cos(q);
  let g: f32 = 3.0 * (c.x + c.y + c.z) + 4.0 * c.x * c.y * c.z;
  return vec4f(g, -3.0 * s - 4.0 * s * c.yzx * c.zxy);`,
  },
  {
    kind: 'lidinoid', label: 'Lidinoid', G: 1.5 * Math.sqrt(3), H: 6, C: 0.8,
    description: 'Lidin\'s lidinoid: a gyroid-like surface of lower symmetry, in its usual trigonometric approximation.',
    citation: 'Lidinoid (Lidin & Larsson 1990), g = ½ Σ sin 2x cos y sin z − ½ Σ cos 2x cos 2y + 0.15 (|∇g| ≤ 3√3 / 2, ‖∇²g‖ ≤ 6)',
    body: `let s: vec3f = sin(q);
  let c: vec3f = cos(q);
  let s2: vec3f = sin(2.0 * q);
  let c2: vec3f = cos(2.0 * q);
  let g: f32 = 0.5 * dot(s2, c.yzx * s.zxy) - 0.5 * dot(c2, c2.yzx) + 0.15;
  let d: vec3f = 0.5 * (2.0 * c2 * c.yzx * s.zxy + s2.yzx * c.zxy * c - s2.zxy * s * s.yzx) + s2 * (c2.yzx + c2.zxy);
  return vec4f(g, d);`,
  },
];

/** Sheet or solid: the enum every lattice takes. */
export const variantParam: EnumParam = {
  name: 'variant', label: 'Variant', type: 'enum', structural: true, default: 'sheet',
  help: 'Sheet: a wall of the given thickness along the surface. Solid: one of the two labyrinths the surface divides space into, grown by half the thickness.',
  options: [{ value: 'sheet', label: 'Sheet' }, { value: 'solid', label: 'Solid' }],
};

/** The parameters every lattice takes, so the infill and the handles can name them. */
export const latticeParams: readonly ParamDecl[] = [
  sizeParam('cell', 'Cell size', 1, 'Length of one repeating cell (the period).', [0.1, 4]),
  lengthParam('thickness', 'Thickness', 0.1, 'Thickness of the wall (sheet), or how far the solid reaches past the surface on each side (twice that).', [0, 1]),
  variantParam,
];

const ucfirst = (s: string) => s[0]!.toUpperCase() + s.slice(1);

function lattice(s: Surface): PrimitiveOp {
  const field = wgslHelper(`${s.label}: vec4f(g, ∇g) at q.`, `
fn tpms${ucfirst(s.kind)}(q: vec3f) -> vec4f {
  ${s.body}
}`);
  const helper = wgslHelper(`${s.label} lattice of cell size cell and wall thickness t (bound).`, `
fn sd${ucfirst(s.kind)}(p: vec3f, cell: f32, t: f32, solid: f32) -> f32 {
  let w: f32 = 6.283185307 / cell;
  return tpmsWall(tpms${ucfirst(s.kind)}(p * w), w, t, ${s.G.toFixed(9)}, ${s.H.toFixed(9)}, ${s.C.toFixed(2)}, solid);
}`, [shell, field]);
  return primitive3d({
    kind: s.kind,
    label: s.label,
    description: `${s.description} Fills space: intersect it with a shape, or use it as an Infill's lattice.`,
    params: latticeParams,
    exactness: 'bound',
    exactnessNote: 'g over the bound of its gradient, corrected by its Hessian so the wall is as thick as asked',
    citation: s.citation,
    helper,
    args: (ctx: EmitContext): Expr[] => [ctx.param('cell'), ctx.param('thickness'), float(ctx.option('variant') === 'solid' ? 1 : 0)],
    bounds: () => null,
  });
}

export const [gyroid, schwarzP, schwarzD, neovius, lidinoid] = surfaces.map(lattice) as [PrimitiveOp, PrimitiveOp, PrimitiveOp, PrimitiveOp, PrimitiveOp];
/** The lattice kinds, for the infill and the tests. */
export const latticeKinds: readonly string[] = surfaces.map((s) => s.kind);
