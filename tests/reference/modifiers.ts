/** CPU references for the modifiers: each wraps an inner field (a function of a 2D or 3D point). */
import { extentOf, getModifier, isModifierKind, type Aabb, type ParamValues } from '../../src/ops/index.ts';
import { DEG, type Vn } from './vec.ts';
import { fbm } from './noise.ts';
import { sweepRef } from './sweep.ts';

export type Field = (p: Vn) => number;
type Ref = (inner: Field, p: Vn, q: ParamValues) => number;
const n = (q: ParamValues, k: string) => q[k] as number;
const v = (q: ParamValues, k: string) => q[k] as unknown as number[];

/**
 * The bound a modifier that reads its extent adds (twist, bend): outside its box, the larger of
 * the field and the distance to the box. `q.extentMin` / `q.extentMax` are that box (see withExtent).
 */
function boxed(d: number, p: Vn, q: ParamValues): number {
  const lo = v(q, 'extentMin'), hi = v(q, 'extentMax');
  const far = Math.hypot(...p.map((x, i) => Math.max(lo[i]! - x, x - hi[i]!, 0)));
  return far > 0 ? Math.max(d, far) : d;
}

/** The radius about an axis that the extent's box reaches (its corners' largest, in the two other axes). */
const reach = (q: ParamValues, a: number, b: number): number => {
  const lo = v(q, 'extentMin'), hi = v(q, 'extentMax');
  return Math.hypot(Math.max(Math.abs(lo[a]!), Math.abs(hi[a]!)), Math.max(Math.abs(lo[b]!), Math.abs(hi[b]!)));
};

export const modifiers: Record<string, Ref> = {
  round: (f, p, q) => f(p) - n(q, 'radius'),
  onion: (f, p, q) => {
    let d = f(p);
    for (let i = 0; i < n(q, 'layers'); i++) d = Math.abs(d) - n(q, 'thickness') / 2 ** i;
    return d;
  },
  shell: (f, p, q) => {
    const d = f(p), t = n(q, 'thickness');
    return q.side === 'outward' ? Math.max(-d, d - t) : q.side === 'centred' ? Math.abs(d) - t / 2 : Math.max(d, -d - t);
  },
  elongate: (f, p, q) => {
    // Move each half out by h: the point is pulled back towards the node origin by up to h per axis.
    const h = v(q, 'extent');
    const inner = p.map((x, i) => x - Math.max(-h[i]!, Math.min(h[i]!, x)));
    const depth = Math.min(Math.max(...p.map((x, i) => Math.abs(x) - h[i]!)), 0);
    return f(inner) + depth;
  },
  twist: (f, p, q) => {
    const a = n(q, 'amount') * DEG * p[1]!;
    const c = Math.cos(a), s = Math.sin(a);
    const d = f([c * p[0]! - s * p[2]!, p[1]!, s * p[0]! + c * p[2]!]);
    const r = Math.hypot(p[0]!, p[2]!);
    const g = Math.abs(n(q, 'amount') * DEG) * Math.min(r + Math.abs(d), Math.max(r, reach(q, 0, 2)));
    return boxed((d * 2) / (g + Math.sqrt(g * g + 4)), p, q);
  },
  bend: (f, p, q) => {
    const a = n(q, 'amount') * DEG * p[0]!;
    const c = Math.cos(a), s = Math.sin(a);
    const d = f([c * p[0]! - s * p[1]!, s * p[0]! + c * p[1]!, p[2]!]);
    const r = Math.hypot(p[0]!, p[1]!);
    return boxed(d / (1 + Math.abs(n(q, 'amount') * DEG) * Math.min(r + Math.abs(d), Math.max(r, reach(q, 0, 1)))), p, q);
  },
  repeat: (f, p, q) => {
    const s = v(q, 'period');
    return f(p.map((x, i) => (s[i]! > 0 ? x - s[i]! * Math.round(x / s[i]!) : x)));
  },
  limitedRepeat: (f, p, q) => {
    // The nearest of every copy: brute force over the whole block.
    const s = v(q, 'period'), l = v(q, 'count').map((c) => Math.floor(c + 0.5));
    if (!q.neighbours) {
      // Without neighbour checking only the copy whose cell holds the point counts.
      return f(p.map((x, i) => x - s[i]! * Math.max(-l[i]!, Math.min(l[i]!, Math.floor(x / s[i]! + 0.5)))));
    }
    const ranges = p.map((_, i) => Array.from({ length: 2 * l[i]! + 1 }, (_, k) => k - l[i]!));
    let best = Infinity;
    const visit = (i: number, offset: number[]) => {
      if (i === p.length) { best = Math.min(best, f(p.map((x, j) => x - s[j]! * offset[j]!))); return; }
      for (const k of ranges[i]!) visit(i + 1, [...offset, k]);
    };
    visit(0, []);
    return best;
  },
  polarRepeat: (f, p, q) => {
    const count = Math.max(Math.floor(n(q, 'count') + 0.5), 1);
    const an = (2 * Math.PI) / count;
    const a = Math.atan2(p[2]!, p[0]!);
    const b = a - an * Math.round(a / an);
    const r = Math.hypot(p[0]!, p[2]!);
    return f([r * Math.cos(b), p[1]!, r * Math.sin(b)]);
  },
  mirror: (f, p, q) => {
    const k = n(q, 'smoothness');
    return f(p.map((x, i) => (q[['x', 'y', 'z'][i]!] ? Math.sqrt(x * x + k * k) : x)));
  },
  scale: (f, p, q) => f(p.map((x) => x / n(q, 'factor'))) * n(q, 'factor'),
  invert: (f, p) => -f(p),
  displace: (f, p, q) => {
    const value = q.noise === 'value';
    const a = n(q, 'amplitude'), o = n(q, 'octaves');
    const base = f(p);
    const d = base + a * fbm(p as [number, number, number], n(q, 'frequency'), o, q.noise as string);
    const bounded = d / (1 + a * o * n(q, 'frequency') * (value ? 3 : 6));
    const push = a * Number(((value ? 1 : 1.2) * 2 * (1 - 0.5 ** o)).toFixed(4));
    return d > 0 ? Math.max(bounded, base - push) : Math.min(bounded, base + push);
  },
  extrude: (f, p, q) => {
    const w = [f([p[0]!, p[1]!]), Math.abs(p[2]!) - n(q, 'halfHeight')];
    return Math.min(Math.max(w[0]!, w[1]!), 0) + Math.hypot(Math.max(w[0]!, 0), Math.max(w[1]!, 0));
  },
  revolve: (f, p, q) => f([Math.hypot(p[0]!, p[2]!) - n(q, 'offset'), p[1]!]),
  sweep: sweepRef,
};

/** A modifier's parameters with the extent it reads (as the shader gets it), for an input of these bounds. */
export function withExtent(kind: string, params: ParamValues, inner: Aabb | null): ParamValues {
  if (!isModifierKind(kind)) return params;
  const mod = getModifier(kind);
  if (!mod.readsExtent) return params;
  const e = extentOf(mod.bounds(params, inner));
  return { ...params, extentMin: e.min, extentMax: e.max } as unknown as ParamValues;
}
