/** The displacement noise, computed on the CPU (same lattice hashes as src/ops/modifiers/noise.ts). */
import type { V3 } from './vec.ts';

const fract = (x: number) => x - Math.floor(x);
// The hashes multiply numbers in the thousands, so they are computed in f32 as
// the GPU does: in doubles their fractional parts would differ by up to 1e-3.
const f = Math.fround;
const ff = (x: number) => f(f(x) - Math.floor(f(x)));

function hash31(p: V3): number {
  let p3 = p.map((x) => ff(f(x) * f(0.1031))) as V3;
  const d = f(f(f(p3[0] * f(p3[2] + f(31.32))) + f(p3[1] * f(p3[1] + f(31.32)))) + f(p3[2] * f(p3[0] + f(31.32))));
  p3 = p3.map((x) => f(x + d)) as V3;
  return ff(f(p3[0] + p3[1]) * p3[2]);
}

function hash33(p: V3): V3 {
  let p3 = [ff(f(p[0]) * f(0.1031)), ff(f(p[1]) * f(0.103)), ff(f(p[2]) * f(0.0973))] as V3;
  const d = f(f(f(p3[0] * f(p3[1] + f(33.33))) + f(p3[1] * f(p3[0] + f(33.33)))) + f(p3[2] * f(p3[2] + f(33.33))));
  p3 = p3.map((x) => f(x + d)) as V3;
  const a: V3 = [f(p3[0] + p3[1]), f(p3[0] + p3[0]), f(p3[1] + p3[0])];
  const m: V3 = [p3[2], p3[1], p3[0]];
  return a.map((x, i) => ff(x * m[i]!) * 2 - 1) as V3;
}

function valueNoise(x: V3): number {
  const i = x.map(Math.floor) as V3, f = x.map(fract) as V3;
  const u = f.map((t) => t * t * (3 - 2 * t));
  const h = (dx: number, dy: number, dz: number) => hash31([i[0] + dx, i[1] + dy, i[2] + dz]);
  const mix = (a: number, b: number, t: number) => a + (b - a) * t;
  const a = mix(mix(h(0, 0, 0), h(1, 0, 0), u[0]!), mix(h(0, 1, 0), h(1, 1, 0), u[0]!), u[1]!);
  const b = mix(mix(h(0, 0, 1), h(1, 0, 1), u[0]!), mix(h(0, 1, 1), h(1, 1, 1), u[0]!), u[1]!);
  return mix(a, b, u[2]!) * 2 - 1;
}

function simplexNoise(p: V3): number {
  const s = (p[0] + p[1] + p[2]) / 3;
  const i = p.map((x) => Math.floor(x + s)) as V3;
  const t = (i[0] + i[1] + i[2]) / 6;
  const d0 = p.map((x, k) => x - (i[k]! - t)) as V3;
  const e = [d0[0] - d0[1], d0[1] - d0[2], d0[2] - d0[0]].map((x) => (x >= 0 ? 1 : 0)) as V3;
  const ezxy: V3 = [e[2], e[0], e[1]];
  const i1 = e.map((x, k) => x * (1 - ezxy[k]!)) as V3;
  const i2 = e.map((x, k) => 1 - ezxy[k]! * (1 - x)) as V3;
  const corners: [V3, V3][] = [
    [d0, i],
    [d0.map((x, k) => x - (i1[k]! - 1 / 6)) as V3, i.map((x, k) => x + i1[k]!) as V3],
    [d0.map((x, k) => x - (i2[k]! - 1 / 3)) as V3, i.map((x, k) => x + i2[k]!) as V3],
    [d0.map((x) => x - 0.5) as V3, i.map((x) => x + 1) as V3],
  ];
  let sum = 0;
  for (const [d, lattice] of corners) {
    const h = Math.max(0.6 - (d[0] ** 2 + d[1] ** 2 + d[2] ** 2), 0);
    const g = hash33(lattice);
    sum += h ** 4 * (d[0] * g[0] + d[1] * g[1] + d[2] * g[2]) * 31.316;
  }
  return sum;
}

/** Octaves of noise, each twice the frequency and half the amplitude, offset as the shader does. */
export function fbm(p: V3, frequency: number, octaves: number, kind: string): number {
  const f = kind === 'value' ? valueNoise : simplexNoise;
  let n = 0;
  for (let i = 0; i < octaves; i++) {
    const offset = Number((i * 17.3).toFixed(1));
    n += 0.5 ** i * f(p.map((x) => x * frequency * 2 ** i + offset) as V3);
  }
  return n;
}
