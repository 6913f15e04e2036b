/** The mesh dialog's box, drawn over the field: twelve bars along the box's edges, each face facing out. */
import { describe, expect, it } from 'vitest';
import { boxOutline } from '../../src/ui/dialogs/meshDialog.ts';

describe('the mesh box outline', () => {
  it('has twelve closed bars on the box\'s edges, each triangle wound the way its normal faces', () => {
    const b = { min: [-1, -0.5, -2], max: [1, 1.5, 2] } as const;
    const m = boxOutline(b);
    expect(m.positions.length / 9).toBe(12 * 6 * 2);
    const t = 4 * 0.003;
    let outward = 0;
    for (let tri = 0; tri < m.positions.length / 9; tri++) {
      const v = [0, 1, 2].map((k) => [0, 1, 2].map((a) => m.positions[tri * 9 + k * 3 + a]!));
      for (const p of v) {
        // Every point is within the bar's width of two of the box's faces: on an edge.
        const near = [0, 1, 2].filter((a) => Math.min(Math.abs(p[a]! - b.min[a]!), Math.abs(p[a]! - b.max[a]!)) <= t + 1e-6).length;
        expect(near).toBeGreaterThanOrEqual(2);
      }
      const u = [0, 1, 2].map((a) => v[1]![a]! - v[0]![a]!), w = [0, 1, 2].map((a) => v[2]![a]! - v[0]![a]!);
      const n = [u[1]! * w[2]! - u[2]! * w[1]!, u[2]! * w[0]! - u[0]! * w[2]!, u[0]! * w[1]! - u[1]! * w[0]!];
      if (n[0]! * m.normals[tri * 9]! + n[1]! * m.normals[tri * 9 + 1]! + n[2]! * m.normals[tri * 9 + 2]! > 0) outward++;
    }
    expect(outward).toBe(12 * 6 * 2);
  });
});
