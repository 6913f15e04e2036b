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
 */
import type { Aabb } from '../ops/index.ts';
import type { Vec3 } from './frames.ts';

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

/** A growable list of u32. */
class Words {
  data = new Uint32Array(1024);
  length = 0;
  push(x: number): void {
    if (this.length === this.data.length) {
      const next = new Uint32Array(this.data.length * 2);
      next.set(this.data);
      this.data = next;
    }
    this.data[this.length++] = x;
  }
}

/** About this many cells per bounded child, within these limits. */
const CELLS_PER_CHILD = 2;
/** An ordered fold keeps what lies within this many of its blend's reaches (see buildGrid). */
const ORDERED_REACH = 1.5;
const REACH_CELLS = 0.75;
const MIN_CELLS = 8;
const MAX_CELLS = 16384;
/** A blend's lists are longer (they reach farther), so its cells may be more and smaller. */
const MAX_BLEND_CELLS = 65536;
/** Outside the grid (no bounded children at all), the bound that says "nothing here". */
const FAR = 1e9;

export function buildGrid(members: readonly GridMember[], groupCount: number, options: GridOptions = {}): Grid {
  const ordered = options.ordered === true;
  // A fold in document order can take far children before the near ones, and a cluster of them blends
  // its own accumulated distance down by several k before a near child meets it: half a reach more
  // keeps what that reaches (measured: 1e-4 near the surfaces of random clay, tests/renderer/pruning.test.ts).
  const reach = Math.max(0, options.reach ?? 0) * (ordered ? ORDERED_REACH : 1);
  const keepAll = options.keepAll === true;
  const G = ordered ? 1 : groupCount;
  const lists = new Words();
  const perGroup = new Int32Array(G);
  const orderOf = Int32Array.from(members, (m) => m.order);
  const wordAtPlace = new Uint32Array(Math.max(0, ...members.map((m) => m.order)) + 1);
  for (const m of members) wordAtPlace[m.order] = m.word;
  const places = new Int32Array(members.length);
  /** Appends one cell's lists (members given by index into `members`), sorted by group, and its table entries. */
  const emit = (table: Uint32Array, cellIndex: number, kept: Int32Array, count: number): void => {
    if (ordered) {
      // Sorted by document order (each member's place is its own), with the typed array's numeric sort.
      for (let j = 0; j < count; j++) places[j] = orderOf[kept[j]!]!;
      const chosen = places.subarray(0, count).sort();
      table[cellIndex * 2] = lists.length;
      table[cellIndex * 2 + 1] = count;
      for (let j = 0; j < count; j++) lists.push(wordAtPlace[chosen[j]!]!);
      return;
    }
    perGroup.fill(0);
    for (let j = 0; j < count; j++) if (!members[kept[j]!]!.fixed) perGroup[members[kept[j]!]!.group]!++;
    let start = lists.length;
    for (let g = 0; g < G; g++) {
      table[(cellIndex * G + g) * 2] = start;
      table[(cellIndex * G + g) * 2 + 1] = perGroup[g]!;
      start += perGroup[g]!;
    }
    for (let g = 0; g < G; g++) {
      if (perGroup[g] === 0) continue;
      for (let j = 0; j < count; j++) { const m = members[kept[j]!]!; if (m.group === g && !m.fixed) lists.push(m.word); }
    }
  };
  const bounded = members.filter((m) => m.box);
  const unboundedIdx = Int32Array.from(members.map((m, i) => (m.box ? -1 : i)).filter((i) => i >= 0));
  if (bounded.length === 0 || keepAll) {
    // No cells: the outside is all there is, with the unbounded children (or, kept all, every child).
    const table = new Uint32Array(G * 2);
    const listed = keepAll ? Int32Array.from(members.map((_, i) => i)) : unboundedIdx;
    emit(table, 0, listed, listed.length);
    return { origin: [0, 0, 0], cell: 1, dims: [0, 0, 0], max: [0, 0, 0], margin: FAR, table, lists: lists.data.slice(0, lists.length) };
  }
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const m of bounded) for (let i = 0; i < 3; i++) { lo[i] = Math.min(lo[i]!, m.box!.min[i]!); hi[i] = Math.max(hi[i]!, m.box!.max[i]!); }
  const ext = [0, 1, 2].map((i) => Math.max(hi[i]! - lo[i]!, 1e-3));
  // A blend keeps what lies within its reach of the best bound, so cells much wider than the reach keep
  // far more than a ray there needs: for a blend, cells of about REACH_CELLS of its reach, where the count allows.
  const volume = ext[0]! * ext[1]! * ext[2]!;
  const byReach = reach > 0 ? volume / (reach * REACH_CELLS) ** 3 : 0;
  const most = reach > 0 ? MAX_BLEND_CELLS : MAX_CELLS;
  const target = Math.min(most, Math.max(MIN_CELLS, CELLS_PER_CHILD * bounded.length, byReach));
  // Cells about cubic; extra cells all round (one, or more to cover the reach), so every bounded
  // child lies `margin` inside, and outside the grid the bound is beyond every blend's reach.
  let cell = Math.cbrt((ext[0]! * ext[1]! * ext[2]!) / target);
  cell = Math.max(cell, Math.max(...ext) / 256);
  const padOf = (c: number) => 1 + Math.ceil(reach / c);
  const dims = ext.map((e) => Math.ceil(e / cell) + 2 * padOf(cell)) as [number, number, number];
  while (dims[0] * dims[1] * dims[2] > most) {
    cell *= 1.25;
    for (let i = 0; i < 3; i++) dims[i] = Math.ceil(ext[i]! / cell) + 2 * padOf(cell);
  }
  const pad = padOf(cell);
  const origin: Vec3 = [lo[0]! - pad * cell, lo[1]! - pad * cell, lo[2]! - pad * cell];
  const max: Vec3 = [origin[0] + dims[0] * cell, origin[1] + dims[1] * cell, origin[2] + dims[2] * cell];

  // Bounded members binned into the cells their boxes overlap (CSR); linear ones as planes n.p + c.
  const n = members.length;
  const bmin = new Float64Array(n * 3), bmax = new Float64Array(n * 3);
  // Inner balls: centre and radius (radius < 0: none).
  const ball = new Float64Array(n * 4).fill(-1);
  members.forEach((m, i) => { if (m.inner && m.upper) ball.set([...m.inner.centre, m.inner.radius], i * 4); });
  const upperOk = new Uint8Array(n);
  const factor = Float64Array.from(members, (m) => m.outside);
  // A ring r cells out is at least (r - 1) cells from this one; its members' L at least that times their factor.
  const nearest = reach > 0 ? Math.min(1, ...members.filter((m) => m.box && m.outside > 0).map((m) => m.outside)) : 1;
  const planes: { i: number; n: Vec3; c: number }[] = [];
  const always: number[] = [];
  const cellCount = dims[0] * dims[1] * dims[2];
  members.forEach((m, i) => {
    upperOk[i] = m.upper ? 1 : 0;
    if (m.linear) {
      const c = m.linear([0, 0, 0]);
      planes.push({ i, n: [m.linear([1, 0, 0]) - c, m.linear([0, 1, 0]) - c, m.linear([0, 0, 1]) - c], c });
      return;
    }
    // Unbounded, or (for a blend) bounded but with nothing known of its value outside: in every cell.
    if (!m.box || (reach > 0 && m.outside <= 0)) { always.push(i); return; }
    for (let k = 0; k < 3; k++) { bmin[i * 3 + k] = m.box.min[k]!; bmax[i * 3 + k] = m.box.max[k]!; }
  });
  const everywhere = new Uint8Array(n);
  for (const i of always) everywhere[i] = 1;
  const boxed = members.map((_, i) => i).filter((i) => !members[i]!.linear && !everywhere[i]);

  /** Member i over the cube at (x0, y0, z0) of side `size`: `lowOut` (L) and `highOut` (U, Infinity when not an upper bound). */
  let lowOut = 0, highOut = 0;
  const measure = (i: number, x0: number, y0: number, z0: number, size: number): void => {
    if (isPlane[i]) {
      // A linear field's extremes over the cube are at its corners.
      const pl = planeOf.get(i)!;
      let a = Infinity, b = -Infinity;
      for (let k = 0; k < 8; k++) {
        const v = pl.n[0] * (x0 + (k & 1 ? size : 0)) + pl.n[1] * (y0 + (k & 2 ? size : 0)) + pl.n[2] * (z0 + (k & 4 ? size : 0)) + pl.c;
        if (v < a) a = v;
        if (v > b) b = v;
      }
      lowOut = a;
      highOut = upperOk[i] ? b : Infinity;
      return;
    }
    let near = 0, far = 0;
    for (let k = 0; k < 3; k++) {
      const cmin = k === 0 ? x0 : k === 1 ? y0 : z0, cmax = cmin + size;
      const a = bmin[i * 3 + k]!, bb = bmax[i * 3 + k]!;
      const gap = Math.max(0, a - cmax, cmin - bb);
      const span = Math.max(Math.abs(bb - cmin), Math.abs(cmax - a));
      near += gap * gap;
      far += span * span;
    }
    lowOut = reach > 0 ? factor[i]! * Math.sqrt(near) : Math.sqrt(near);
    highOut = Infinity;
    if (!upperOk[i]) return;
    let u = Math.sqrt(far);
    // Within a ball inside the shape, the field is at most the distance to the ball: its farthest over the cube is at a corner.
    const radius = ball[i * 4 + 3]!;
    if (radius >= 0) {
      // The farthest corner from the centre, axis by axis.
      const dx = Math.max(Math.abs(x0 - ball[i * 4]!), Math.abs(x0 + size - ball[i * 4]!));
      const dy = Math.max(Math.abs(y0 - ball[i * 4 + 1]!), Math.abs(y0 + size - ball[i * 4 + 1]!));
      const dz = Math.max(Math.abs(z0 - ball[i * 4 + 2]!), Math.abs(z0 + size - ball[i * 4 + 2]!));
      u = Math.min(u, Math.sqrt(dx * dx + dy * dy + dz * dz) - radius);
    }
    highOut = u;
  };
  const planeOf = new Map(planes.map((pl) => [pl.i, pl]));
  const isPlane = new Uint8Array(n);
  for (const pl of planes) isPlane[pl.i] = 1;

  // First for blocks of 2 x 2 x 2 cells: a block's kept members include every cell's in it (a cell's L is
  // at least its block's, its best bound at most its block's, and its best member is kept by the block).
  const B = 2;
  const bsize = B * cell;
  const nx = dims[0], ny = dims[1], nz = dims[2];
  const bx = Math.ceil(nx / B), by = Math.ceil(ny / B), bz = Math.ceil(nz / B);
  const blockCount = bx * by * bz;
  const blockOf = (x: number, k: number, nb: number) => Math.min(nb - 1, Math.max(0, Math.floor((x - origin[k]!) / bsize)));
  const counts = new Int32Array(blockCount + 1);
  const spans = new Int32Array(n * 6);
  for (const i of boxed) {
    const span = [blockOf(bmin[i * 3]!, 0, bx), blockOf(bmax[i * 3]!, 0, bx), blockOf(bmin[i * 3 + 1]!, 1, by), blockOf(bmax[i * 3 + 1]!, 1, by), blockOf(bmin[i * 3 + 2]!, 2, bz), blockOf(bmax[i * 3 + 2]!, 2, bz)];
    spans.set(span, i * 6);
    for (let z = span[4]!; z <= span[5]!; z++) for (let y = span[2]!; y <= span[3]!; y++) for (let x = span[0]!; x <= span[1]!; x++) counts[x + bx * (y + by * z) + 1]!++;
  }
  for (let c = 0; c < blockCount; c++) counts[c + 1]! += counts[c]!;
  const bucket = new Int32Array(counts[blockCount]!);
  const fill = counts.slice(0, blockCount);
  for (const i of boxed) {
    for (let z = spans[i * 6 + 4]!; z <= spans[i * 6 + 5]!; z++) for (let y = spans[i * 6 + 2]!; y <= spans[i * 6 + 3]!; y++) for (let x = spans[i * 6]!; x <= spans[i * 6 + 1]!; x++) bucket[fill[x + bx * (y + by * z)]!++] = i;
  }

  const stamp = new Int32Array(n).fill(-1);
  const lower = new Float64Array(n);
  const seen = new Int32Array(n);
  const kept = new Int32Array(n);
  const blockStart = new Int32Array(blockCount + 1);
  const blockItems = new Words();
  for (let iz = 0; iz < bz; iz++) {
    for (let iy = 0; iy < by; iy++) {
      for (let ix = 0; ix < bx; ix++) {
        const id = ix + bx * (iy + by * iz);
        const x0 = origin[0] + ix * bsize, y0 = origin[1] + iy * bsize, z0 = origin[2] + iz * bsize;
        let best = Infinity;
        let seenCount = 0;
        for (const pl of planes) {
          measure(pl.i, x0, y0, z0, bsize);
          lower[pl.i] = lowOut;
          if (highOut < best) best = highOut;
          seen[seenCount++] = pl.i;
        }
        // Rings of blocks outwards until every member not yet seen must lie farther than `best` plus the reach.
        for (let r = 0; ; r++) {
          if ((r - 1) * bsize * nearest > best + reach) break;
          if (ix - r < 0 && iy - r < 0 && iz - r < 0 && ix + r >= bx && iy + r >= by && iz + r >= bz) break;
          for (let z = Math.max(0, iz - r); z <= Math.min(bz - 1, iz + r); z++) {
            for (let y = Math.max(0, iy - r); y <= Math.min(by - 1, iy + r); y++) {
              const edge = Math.abs(z - iz) === r || Math.abs(y - iy) === r;
              for (let x = Math.max(0, ix - r); x <= Math.min(bx - 1, ix + r); x++) {
                if (!edge && Math.abs(x - ix) !== r) continue;
                const c = x + bx * (y + by * z);
                for (let b = counts[c]!; b < counts[c + 1]!; b++) {
                  const i = bucket[b]!;
                  if (stamp[i] === id) continue;
                  stamp[i] = id;
                  measure(i, x0, y0, z0, bsize);
                  lower[i] = lowOut;
                  if (highOut < best) best = highOut;
                  seen[seenCount++] = i;
                }
              }
            }
          }
        }
        for (let j = 0; j < seenCount; j++) if (lower[seen[j]!]! <= best + reach) blockItems.push(seen[j]!);
        blockStart[id + 1] = blockItems.length;
      }
    }
  }

  // Then each cell, from its block's members.
  const table = new Uint32Array((cellCount + 1) * G * 2);
  for (let iz = 0; iz < nz; iz++) {
    for (let iy = 0; iy < ny; iy++) {
      for (let ix = 0; ix < nx; ix++) {
        const id = ix + nx * (iy + ny * iz);
        const block = Math.floor(ix / B) + bx * (Math.floor(iy / B) + by * Math.floor(iz / B));
        const x0 = origin[0] + ix * cell, y0 = origin[1] + iy * cell, z0 = origin[2] + iz * cell;
        let best = Infinity;
        let seenCount = 0;
        for (let b = blockStart[block]!; b < blockStart[block + 1]!; b++) {
          const i = blockItems.data[b]!;
          measure(i, x0, y0, z0, cell);
          lower[i] = lowOut;
          if (highOut < best) best = highOut;
          seen[seenCount++] = i;
        }
        let keptCount = 0;
        for (const i of always) kept[keptCount++] = i;
        for (let j = 0; j < seenCount; j++) if (lower[seen[j]!]! <= best + reach) kept[keptCount++] = seen[j]!;
        emit(table, id, kept, keptCount);
      }
    }
  }
  emit(table, cellCount, unboundedIdx, unboundedIdx.length);
  return { origin, cell, dims, max, margin: pad * cell, table, lists: lists.data.slice(0, lists.length) };
}
