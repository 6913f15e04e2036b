/**
 * Region pruning for a union: a grid over its bounded children, and for each
 * cell the children that can be the nearest somewhere in it.
 *
 * In a cell C, a child's field is at least L = the distance from C to its box
 * (the true distance to a shape inside a box is never less), and for a child
 * whose field never overestimates the distance to a non-empty shape in its
 * box, at most U = the largest distance from C to its box. A plane's field is
 * linear: its range over C is its range over C's corners. A child with
 * L > min U cannot be the minimum anywhere in C, so the union there is the
 * minimum of the others: the field is the same, not an approximation, and so
 * are hits, normals, shadows, occlusion and picks. The lists are uniform over
 * a cell, so the shader's loops over them do not diverge inside it.
 *
 * Outside the grid only unbounded children are evaluated; the bounded ones
 * lie at least `margin` inside the grid's box, so `distance to the box +
 * margin` is a lower bound of them there, which is safe to march with.
 *
 * A smooth blend changes the result wherever a child is within its *reach*
 * of the accumulated distance (4k for the quadratic kernel), so there a child
 * is kept when L <= min U + reach (Barbier et al., "Lipschitz pruning",
 * EG 2025), and the grid's border is wide enough (margin > reach) that the
 * bound outside it never blends with an unbounded child. An ordered fold
 * (`ordered`) gets one list per cell, in document order, of entries that
 * name their group themselves; a union's lists are per group.
 *
 * Lists are found for blocks of 2 x 2 x 2 cells first (a ring search
 * outwards), then each cell from its block's. Given the grid of the last
 * values (`GridCache`), a change of a few children's boxes (a drag) redoes
 * only the blocks and cells where one of them was or now can be kept: a
 * cell's list changes only where a moved child's L was or is within the
 * cell's old threshold (its best bound only falls elsewhere, where the moved
 * child comes within it).
 */
import type { Aabb } from '../ops/index.ts';
import type { Vec3 } from './frames.ts';
import { Builder } from './gridBuilder.ts';

export interface GridMember {
  /** Group, and the word its list holds: its index within the group, or for an ordered fold its group and record slot. */
  readonly group: number;
  readonly word: number;
  /** Place in the fold's document order (ordered folds keep it in each cell). */
  readonly order: number;
  /** The child's box in the union's frame, or null when unbounded. */
  readonly box: Aabb | null;
  /** The field never exceeds the distance to a non-empty shape inside `box` (exact or bound ops). */
  readonly upper: boolean;
  /**
   * Outside `box` the field is at least this many times the distance to it
   * (1 exact, 0 unknown). A smooth blend (reach > 0) uses it for L, since
   * there the field's value matters, not only its zero set; a union's min
   * does not (pruning there never moves a surface).
   */
  readonly outside: number;
  /** A ball inside the shape (union frame): with `upper`, the field is at most the distance to it. */
  readonly inner: { readonly centre: Vec3; readonly radius: number } | null;
  /** For a linear unbounded field: its value at a point of the union's frame. */
  readonly linear: ((p: Vec3) => number) | null;
  /** Evaluated everywhere (a lone child at its fixed place): never listed, but it bounds the others. */
  readonly fixed: boolean;
}

export interface Grid {
  readonly origin: Vec3;
  readonly cell: number;
  readonly dims: readonly [number, number, number];
  readonly max: Vec3;
  /** How far inside the box every bounded child lies. */
  readonly margin: number;
  /**
   * For each cell, then the outside (index cellCount), for each group (one
   * list for an ordered fold): the first word of its list in `lists` and its length.
   */
  readonly table: Uint32Array;
  /** The lists: the members' words. */
  readonly lists: Uint32Array;
}

export interface GridOptions {
  /** One list per cell in document order (`order`), rather than one per group. */
  readonly ordered?: boolean;
  /** How far above the best upper bound a child still changes the fold (0 for a union). */
  readonly reach?: number;
  /** Keep every child in every cell (an unpruned reference with the same layout). */
  readonly keepAll?: boolean;
}

/** The grid of the last values of one union, for an incremental update (see buildGrid). */
export interface GridCache {
  state?: GridState;
  /** Cells the last build found (all of them, or for an update those a moved child touched). */
  cellsFound?: number;
}

/** What an update needs of the last grid. */
export interface GridState {
  readonly grid: Grid;
  readonly options: string;
  readonly groupCount: number;
  readonly n: number;
  /** Per member: group, word, order, fixed, upper (the facts that must not change for an update). */
  readonly facts: Int32Array;
  readonly outside: Float64Array;
  readonly bmin: Float64Array;
  readonly bmax: Float64Array;
  readonly ball: Float64Array;
  /** Per member, 1 for a plane or an unbounded child (an update with one of those changed starts again). */
  readonly special: Uint8Array;
  readonly planes: Float64Array;
  readonly lo: readonly number[];
  readonly hi: readonly number[];
  readonly blockBest: Float64Array;
  readonly blockStart: Int32Array;
  readonly blockItems: Int32Array;
  readonly cellBest: Float64Array;
}

export function buildGrid(members: readonly GridMember[], groupCount: number, options: GridOptions = {}, cache?: GridCache): Grid {
  const builder = new Builder(members, groupCount, options);
  const grid = builder.run(cache?.state);
  if (cache) {
    cache.state = builder.state ?? undefined;
    cache.cellsFound = builder.cellsFound;
  }
  return grid;
}
