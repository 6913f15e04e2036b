/**
 * The pruning grid's update: after a few children move (a drag), the grid
 * found from the last one (GridCache) is the grid found from scratch, word
 * for word, for a smooth union's ordered lists and a union's per-group ones.
 */
import { describe, expect, it } from 'vitest';
import { buildGrid, type GridCache, type GridMember, type GridOptions } from '../../src/codegen/grid.ts';
import { rng } from '../ops/cases.ts';

type V = [number, number, number];

function members(seed: number, n: number): GridMember[] {
  const r = rng(seed);
  const out: GridMember[] = [{
    group: 0, word: 0, order: 0, box: null, upper: true, outside: 1, inner: null, fixed: false, linear: (p) => p[1] + 0.5,
  }];
  for (let i = 1; i < n; i++) out.push(brush(r, i, [r() * 6 - 3, r() * 2, r() * 6 - 3]));
  return out;
}

function brush(r: () => number, i: number, at: V): GridMember {
  const s = 0.15 + 0.2 * r();
  return {
    group: 1 + (i % 3), word: (((1 + (i % 3)) << 24) | (100 + i * 7)) >>> 0, order: i,
    box: { min: [at[0] - s, at[1] - s, at[2] - s], max: [at[0] + s, at[1] + s, at[2] + s] },
    upper: true, outside: i % 5 === 0 ? 0.6 : 1, inner: { centre: at, radius: s * 0.9 }, fixed: false, linear: null,
  };
}

const moved = (list: GridMember[], which: number[], seed: number): GridMember[] => {
  const r = rng(seed);
  return list.map((m, i) => {
    if (!which.includes(i) || !m.box) return m;
    const c = m.box.min.map((x, k) => (x + m.box!.max[k]!) / 2) as V;
    return brush(r, i, [c[0] + r() * 0.6 - 0.3, c[1] + r() * 0.3, c[2] + r() * 0.6 - 0.3]);
  });
};

describe('the pruning grid', () => {
  for (const [what, options, groups] of [
    ['a smooth union (ordered lists, a reach)', { ordered: true, reach: 0.4 }, 4],
    ['a union (per-group lists)', {}, 4],
  ] as [string, GridOptions, number][]) {
    it(`of ${what}: updated after a drag is the grid found from scratch`, () => {
      const first = members(3, 400);
      const cache: GridCache = {};
      const a = buildGrid(first, groups, options, cache);
      expect(cache.state).toBeDefined();
      // Interior children moved a little, one at a time and three at once, over several steps.
      let now = first;
      for (const [step, which] of [[1, [57]], [2, [57]], [3, [10, 200, 333]], [4, [57]]] as [number, number[]][]) {
        now = moved(now, which, step);
        const updated = buildGrid(now, groups, options, cache);
        // An update: it found again only some of the cells.
        const cells = updated.dims[0] * updated.dims[1] * updated.dims[2];
        expect(cache.cellsFound, `step ${step}`).toBeGreaterThan(0);
        expect(cache.cellsFound!, `step ${step}`).toBeLessThan(which.length === 1 ? cells / 2 : cells);
        const fresh = buildGrid(now, groups, options);
        expect([...updated.dims], `step ${step}`).toEqual([...fresh.dims]);
        expect(updated.cell).toBe(fresh.cell);
        expect(Buffer.from(updated.table.buffer).equals(Buffer.from(fresh.table.buffer)), `table, step ${step}`).toBe(true);
        expect(Buffer.from(updated.lists.buffer).equals(Buffer.from(fresh.lists.buffer)), `lists, step ${step}`).toBe(true);
      }
      // The grid did change: something moved.
      expect(Buffer.from(a.lists.buffer).equals(Buffer.from(buildGrid(now, groups, options).lists.buffer))).toBe(false);
    });
  }
});
