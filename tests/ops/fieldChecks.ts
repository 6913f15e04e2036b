/**
 * Numerical checks of what a field claims to be, run on CPU references that
 * the GPU tests prove equal to the generated code: surface samples by
 * projection, the true distance to them, gradient norms and Lipschitz pairs.
 */
import type { Aabb } from '../../src/ops/index.ts';
import { rng } from './cases.ts';

export type F = (p: readonly number[]) => number;

export function gradient(f: F, p: readonly number[], h: number): number[] {
  return p.map((_, i) => {
    const a = [...p], b = [...p];
    a[i]! += h; b[i]! -= h;
    return (f(a) - f(b)) / (2 * h);
  });
}

const norm = (v: readonly number[]) => Math.hypot(...v);

export function randomIn(region: Aabb, dim: number, r: () => number): number[] {
  return Array.from({ length: dim }, (_, i) => region.min[i]! + (region.max[i]! - region.min[i]!) * r());
}

/**
 * Points on the zero set: random points moved by Newton steps along the
 * gradient until |f| < 1e-7. Any field with the right zero set gives the same
 * surface, so the samples do not depend on the field being a distance.
 */
export function surfaceSamples(f: F, region: Aabb, dim: number, count: number, seed: number): number[][] {
  const r = rng(seed);
  const out: number[][] = [];
  for (let tries = 0; tries < count * 3 && out.length < count; tries++) {
    let p = randomIn(region, dim, r);
    for (let it = 0; it < 40; it++) {
      const d = f(p);
      if (Math.abs(d) < 1e-7) { out.push(p); break; }
      const g = gradient(f, p, 1e-6);
      const g2 = g.reduce((s, x) => s + x * x, 0);
      if (!(g2 > 1e-12)) break;
      // Damped: never step further than the field value suggests (bounds underestimate).
      const step = Math.min(1, 0.5 + it / 10);
      p = p.map((x, i) => x - (step * d * g[i]!) / g2);
    }
  }
  return out;
}

/** Distance from q to the nearest sample. */
export function sampledDistance(q: readonly number[], samples: readonly number[][]): number {
  let best = Infinity;
  for (const s of samples) {
    let d = 0;
    for (let i = 0; i < q.length; i++) d += (q[i]! - s[i]!) ** 2;
    if (d < best) best = d;
  }
  return Math.sqrt(best);
}

export interface ExactReport {
  checkedGradients: number;
  problems: string[];
}

/** |∇f| = 1 ± 1e-3 wherever the field is smooth (two step sizes agree); off the medial axis in practice. */
export function checkGradients(f: F, points: readonly number[][]): ExactReport {
  const problems: string[] = [];
  let checked = 0;
  for (const p of points) {
    const g1 = norm(gradient(f, p, 1e-4)), g2 = norm(gradient(f, p, 1e-5));
    if (Math.abs(g1 - g2) > 1e-5) continue; // a crease or the medial axis is within reach of the stencil
    checked++;
    if (Math.abs(g2 - 1) > 1e-3) problems.push(`|∇f| = ${g2.toFixed(5)} at [${p.map((x) => x.toFixed(3))}]`);
  }
  return { checkedGradients: checked, problems };
}

/** The field never exceeds the distance to the surface samples (within their gap). */
export function checkBound(f: F, points: readonly number[][], samples: readonly number[][]): string[] {
  const out: string[] = [];
  for (const q of points) {
    const d = Math.abs(f(q)), s = sampledDistance(q, samples);
    if (d > s + 1e-3) out.push(`|f| = ${d.toFixed(5)} > ${s.toFixed(5)} (distance to the surface) at [${q.map((x) => x.toFixed(3))}]`);
  }
  return out;
}

/**
 * The field is the distance: from q, a step of |f(q)| down the gradient lands
 * on the surface (so the surface is at most |f| away), and no surface sample
 * is nearer than |f| (so it is at least that far, up to the samples' spacing,
 * which only weakens this half).
 */
export function checkDistance(f: F, points: readonly number[][], samples: readonly number[][]): string[] {
  const out: string[] = [];
  for (const q of points) {
    const d = f(q);
    const g = gradient(f, q, 1e-6), gl = norm(g);
    if (Math.abs(norm(gradient(f, q, 1e-4)) - gl) > 1e-5 || gl === 0) continue; // not smooth here
    const foot = q.map((x, i) => x - (d * g[i]!) / gl);
    const s = sampledDistance(q, samples);
    if (Math.abs(f(foot)) > 1e-4 + 1e-3 * Math.abs(d)) {
      out.push(`a step of ${d.toFixed(5)} from [${q.map((x) => x.toFixed(3))}] ends ${f(foot).toFixed(5)} off the surface`);
    } else if (Math.abs(d) > s + 1e-3) {
      out.push(`|f| = ${Math.abs(d).toFixed(5)} but a surface point is ${s.toFixed(5)} away at [${q.map((x) => x.toFixed(3))}]`);
    }
  }
  return out;
}

/** |f(a) - f(b)| <= |a - b| (1 + 1e-3) on random nearby pairs. */
export function checkLipschitz(f: F, region: Aabb, dim: number, pairs: number, seed: number): string[] {
  const r = rng(seed);
  const out: string[] = [];
  for (let i = 0; i < pairs; i++) {
    const a = randomIn(region, dim, r);
    const dir = Array.from({ length: dim }, () => r() * 2 - 1);
    const l = (0.01 + 0.3 * r()) / norm(dir);
    const b = a.map((x, k) => x + dir[k]! * l);
    const dist = norm(a.map((x, k) => x - b[k]!));
    const df = Math.abs(f(a) - f(b));
    if (df > dist * (1 + 1e-3) + 1e-9) out.push(`|f(a) - f(b)| = ${df.toFixed(5)} > |a - b| = ${dist.toFixed(5)} at [${a.map((x) => x.toFixed(3))}]`);
  }
  return out;
}

/** Every sample lies inside the box (2D shapes: x and y only). */
export function checkContains(box: Aabb, samples: readonly number[][]): string[] {
  const out: string[] = [];
  for (const s of samples) {
    if (s.some((x, i) => x < box.min[i]! - 1e-4 || x > box.max[i]! + 1e-4)) {
      out.push(`surface point [${s.map((x) => x.toFixed(3))}] outside the bounds [${box.min}]..[${box.max}]`);
      if (out.length > 3) break;
    }
  }
  return out;
}
