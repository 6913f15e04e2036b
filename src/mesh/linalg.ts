/** Small 3D linear algebra for sharpen.ts: a symmetric eigensolver, cross products, three planes' point. */

/** Eigenvalues and unit eigenvectors of a symmetric 3×3 matrix (xx, xy, xz, yy, yz, zz), by Jacobi rotations. */
export function eigenSymmetric3(s: readonly number[]): { values: number[]; vectors: number[][] } {
  const a = [[s[0]!, s[1]!, s[2]!], [s[1]!, s[3]!, s[4]!], [s[2]!, s[4]!, s[5]!]];
  const v = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let sweep = 0; sweep < 12; sweep++) {
    const off = a[0]![1]! ** 2 + a[0]![2]! ** 2 + a[1]![2]! ** 2;
    if (off < 1e-30) break;
    for (const [i, j] of [[0, 1], [0, 2], [1, 2]] as const) {
      if (Math.abs(a[i]![j]!) < 1e-300) continue;
      const theta = (a[j]![j]! - a[i]![i]!) / (2 * a[i]![j]!);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1), sn = t * c;
      for (let k = 0; k < 3; k++) {
        const aki = a[k]![i]!, akj = a[k]![j]!;
        a[k]![i] = c * aki - sn * akj; a[k]![j] = sn * aki + c * akj;
      }
      for (let k = 0; k < 3; k++) {
        const aik = a[i]![k]!, ajk = a[j]![k]!;
        a[i]![k] = c * aik - sn * ajk; a[j]![k] = sn * aik + c * ajk;
      }
      for (let k = 0; k < 3; k++) {
        const vki = v[k]![i]!, vkj = v[k]![j]!;
        v[k]![i] = c * vki - sn * vkj; v[k]![j] = sn * vki + c * vkj;
      }
    }
  }
  return { values: [a[0]![0]!, a[1]![1]!, a[2]![2]!], vectors: [0, 1, 2].map((k) => [v[0]![k]!, v[1]![k]!, v[2]![k]!]) };
}

export function cross(a: readonly number[], b: readonly number[]): number[] {
  return [a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!];
}

export function normalize(v: number[]): void {
  const l = Math.hypot(v[0]!, v[1]!, v[2]!);
  if (l > 0) { v[0]! /= l; v[1]! /= l; v[2]! /= l; }
}

/** The point on three planes n·x = d, or null where they nearly share a line. */
export function solve3(n1: readonly number[], d1: number, n2: readonly number[], d2: number, n3: readonly number[], d3: number): number[] | null {
  const c23 = cross(n2, n3), c31 = cross(n3, n1), c12 = cross(n1, n2);
  const det = n1[0]! * c23[0]! + n1[1]! * c23[1]! + n1[2]! * c23[2]!;
  if (Math.abs(det) < 1e-9) return null;
  return [0, 1, 2].map((a) => (d1 * c23[a]! + d2 * c31[a]! + d3 * c12[a]!) / det);
}
