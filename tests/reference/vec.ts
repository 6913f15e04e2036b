/** Small vector helpers for the CPU references (plain arrays, double precision). */
export type V2 = [number, number];
export type V3 = [number, number, number];
export type Vn = number[];

export const len = (v: readonly number[]): number => Math.hypot(...v);
export const dot = (a: readonly number[], b: readonly number[]): number => a.reduce((s, x, i) => s + x * b[i]!, 0);
export const dot2 = (a: readonly number[]): number => dot(a, a);
export const add = <T extends Vn>(a: T, b: readonly number[]): T => a.map((x, i) => x + b[i]!) as T;
export const sub = <T extends Vn>(a: T, b: readonly number[]): T => a.map((x, i) => x - b[i]!) as T;
export const scale = <T extends Vn>(a: T, s: number): T => a.map((x) => x * s) as T;
export const vabs = <T extends Vn>(a: T): T => a.map(Math.abs) as T;
export const vmax0 = <T extends Vn>(a: T): T => a.map((x) => Math.max(x, 0)) as T;
export const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);
export const sign = (x: number): number => (x > 0 ? 1 : x < 0 ? -1 : 0);
export const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const mix = (a: number, b: number, t: number): number => a + (b - a) * t;
export const DEG = Math.PI / 180;
/** Signed distance from the inside of an axis-aligned box (any dimension) with half extents b. */
export function boxDist(p: readonly number[], b: readonly number[]): number {
  const q = p.map((x, i) => Math.abs(x) - b[i]!);
  return len(q.map((x) => Math.max(x, 0))) + Math.min(Math.max(...q), 0);
}
