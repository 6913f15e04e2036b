/**
 * CPU references for the combiners on plain distances: each gives the
 * combined distance and the weight of b in the colour (0: all a, 1: all b).
 */
import type { ParamValues } from '../../src/ops/index.ts';

export interface Combined { d: number; w: number }
type Ref = (a: number, b: number, q: ParamValues) => Combined;

/** The smooth minimum of each kernel, normalised so it drops by exactly k where a = b; w = ∂/∂b. */
export const smin: Record<string, (a: number, b: number, k: number) => Combined> = {
  quadratic: (a, b, k) => poly(a, b, 4 * k, (h) => (h * h) / 4, (h) => h / 2),
  cubic: (a, b, k) => poly(a, b, 6 * k, (h) => (h ** 3) / 6, (h) => (h * h) / 2),
  quartic: (a, b, k) => poly(a, b, (16 / 3) * k, (h) => (h ** 3 * (4 - h)) / 16, (h) => (h * h * (3 - h)) / 4),
  circular: (a, b, k) => poly(a, b, k / (1 - Math.SQRT1_2),
    (h) => 0.5 * (1 + h - Math.sqrt(1 + 2 * h - h * h)), (h) => 0.5 * (1 - (1 - h) / Math.sqrt(1 + 2 * h - h * h))),
  exponential: (a, b, k) => {
    const d = -k * Math.log2(2 ** (-a / k) + 2 ** (-b / k));
    return { d, w: 1 / (1 + 2 ** ((b - a) / k)) };
  },
  root: (a, b, k) => {
    const kk = 2 * k, x = b - a, s = Math.sqrt(x * x + kk * kk);
    return { d: 0.5 * (a + b - s), w: 0.5 * (1 - x / s) };
  },
  circularGeometric: (a, b, k) => {
    const kk = k / (1 - Math.SQRT1_2);
    const wa = Math.max(kk - a, 0), wb = Math.max(kk - b, 0);
    const d = Math.max(kk, Math.min(a, b)) - Math.hypot(wa, wb);
    const w = wa > 0 && wb > 0 ? wb / (wa + wb) : b < a ? 1 : 0;
    return { d, w };
  },
};

/** A polynomial kernel: min(a, b) - k s(h) with h = max(k - |a - b|, 0) / k; m(h) is the weight of the larger. */
function poly(a: number, b: number, k: number, s: (h: number) => number, m: (h: number) => number): Combined {
  const h = Math.max(k - Math.abs(a - b), 0) / k;
  return a < b ? { d: a - k * s(h), w: m(h) } : { d: b - k * s(h), w: 1 - m(h) };
}

const pick = (a: number, b: number, d: number): Combined => ({ d, w: Math.abs(a) <= Math.abs(b) ? 0 : 1 });
const mod = (x: number, y: number) => x - y * Math.floor(x / y);

/** A union blend term kept within reach of m = min(a, b) (see hgCombiners.ts). */
const withinReach = (d: number, m: number, r: number) => Math.max(d, m - Math.SQRT1_2 * r * Math.max(0, 1 + m / Math.max(r, 1e-6)));

function chamfer(a: number, b: number, r: number): number {
  const m = Math.min(a, b);
  return Math.min(m, withinReach((a - r + b) * Math.SQRT1_2, m, r));
}
function stairs(a: number, b: number, r: number, n: number): number {
  const s = r / n, u = b - r;
  return Math.min(a, b, 0.5 * (u + a + Math.abs(mod(u - a + s, 2 * s) - s)));
}
function columns(a: number, b: number, r: number, n0: number): number {
  const n = Math.max(Math.floor(n0), 1);
  if (!(a < r && b < r)) return Math.min(a, b);
  const cr = (r * Math.SQRT2) / ((n - 1) * 2 + Math.SQRT2);
  let px = (a + b) * Math.SQRT1_2, py = (b - a) * Math.SQRT1_2;
  px += -Math.SQRT1_2 * r + cr * Math.SQRT2;
  if (n % 2 === 1) py += cr;
  py = mod(py + cr, 2 * cr) - cr;
  return withinReach(Math.min(Math.hypot(px, py) - cr, px, a, b), Math.min(a, b), r);
}

const k = (q: ParamValues) => q.k as number;
const smooth = (q: ParamValues) => smin[(q.kernel as string) ?? 'quadratic']!;

export const combiners: Record<string, Ref> = {
  union: (a, b) => ({ d: Math.min(a, b), w: b < a ? 1 : 0 }),
  intersection: (a, b) => ({ d: Math.max(a, b), w: b > a ? 1 : 0 }),
  subtraction: (a, b) => ({ d: Math.max(a, -b), w: -b > a ? 1 : 0 }),
  xor: (a, b) => pick(a, b, Math.max(Math.min(a, b), -Math.max(a, b))),
  smoothUnion: (a, b, q) => smooth(q)(a, b, k(q)),
  smoothIntersection: (a, b, q) => { const r = smooth(q)(-a, -b, k(q)); return { d: -r.d, w: r.w }; },
  smoothSubtraction: (a, b, q) => { const r = smooth(q)(-a, b, k(q)); return { d: -r.d, w: r.w }; },
  chamferUnion: (a, b, q) => pick(a, b, chamfer(a, b, q.r as number)),
  chamferIntersection: (a, b, q) => pick(a, b, -chamfer(-a, -b, q.r as number)),
  chamferSubtraction: (a, b, q) => pick(a, b, -chamfer(-a, b, q.r as number)),
  stairsUnion: (a, b, q) => pick(a, b, stairs(a, b, q.r as number, Math.max(q.steps as number, 1))),
  stairsIntersection: (a, b, q) => pick(a, b, -stairs(-a, -b, q.r as number, Math.max(q.steps as number, 1))),
  stairsSubtraction: (a, b, q) => pick(a, b, -stairs(-a, b, q.r as number, Math.max(q.steps as number, 1))),
  columnsUnion: (a, b, q) => pick(a, b, columns(a, b, q.r as number, q.steps as number)),
  columnsIntersection: (a, b, q) => pick(a, b, -columns(-a, -b, q.r as number, q.steps as number)),
  columnsSubtraction: (a, b, q) => pick(a, b, -columns(-a, b, q.r as number, q.steps as number)),
  morph: (a, b, q) => ({ d: a + (b - a) * (q.t as number), w: q.t as number }),
  infill: (a, b, q) => {
    // Graded: the lattice thicker by up to grade at the wall's inner face, fading over gradeDepth, divided by its slope.
    const w = q.wall as number, g = (q.grade as number | undefined) ?? 0, gd = Math.max((q.gradeDepth as number | undefined) ?? 0.2, 1e-6);
    const e = g * Math.min(Math.max(1 - (-a - w) / gd, 0), 1);
    b = (b - e / 2) / (1 + g / gd / 2);
    const inner = Math.min(-a - w, b);
    return a > inner ? { d: a, w: 0 } : { d: inner, w: inner === b ? 1 : 0 };
  },
};
