/**
 * How buildGrid (grid.ts) finds a grid's lists: the cells from the members'
 * extent, members binned into blocks of B x B x B cells, a ring search per
 * block, then each cell from its block's list; or, given the last grid, only
 * the blocks and cells a moved child touches.
 */
import type { Vec3 } from './frames.ts';
import type { Grid, GridMember, GridOptions, GridState } from './grid.ts';

/** A growable list of u32. */
class Words {
  data: Uint32Array;
  length = 0;
  constructor(size = 1024) { this.data = new Uint32Array(Math.max(16, size)); }
  push(x: number): void {
    if (this.length === this.data.length) this.grow(1);
    this.data[this.length++] = x;
  }
  /** Appends `from[start, start + count)`. */
  copy(from: Uint32Array | Int32Array, start: number, count: number): void {
    if (this.length + count > this.data.length) this.grow(count);
    this.data.set(from.subarray(start, start + count), this.length);
    this.length += count;
  }
  private grow(more: number): void {
    const next = new Uint32Array(Math.max(this.data.length * 2, this.length + more));
    next.set(this.data);
    this.data = next;
  }
  done(): Uint32Array { return this.data.slice(0, this.length); }
}

/** About this many cells per bounded child, within these limits. */
const CELLS_PER_CHILD = 2;
/** An ordered fold keeps what lies within this many of its blend's reaches (see the Builder constructor). */
const ORDERED_REACH = 2;
const REACH_CELLS = 1.5;
const MIN_CELLS = 8;
const MAX_CELLS = 16384;
/** A blend's lists are longer (they reach farther), so its cells may be more and smaller. */
const MAX_BLEND_CELLS = 65536;
/** Outside the grid (no bounded children at all), the bound that says "nothing here". */
const FAR = 1e9;
/** Blocks are this many cells a side. */
const B = 2;
/** More changed children than this, and the whole grid is found again. */
const MOST_CHANGED = 32;

export class Builder {
  readonly n: number;
  readonly ordered: boolean;
  readonly reach: number;
  /** The blend's own reach, which sizes the cells. */
  readonly blendReach: number;
  readonly keepAll: boolean;
  readonly G: number;
  readonly optionsKey: string;
  readonly bmin: Float64Array;
  readonly bmax: Float64Array;
  readonly ball: Float64Array;
  readonly factor: Float64Array;
  readonly upperOk: Uint8Array;
  readonly isPlane: Uint8Array;
  readonly planes: Float64Array;
  readonly planeList: number[] = [];
  readonly always: number[] = [];
  readonly boxed: number[] = [];
  readonly special: Uint8Array;
  readonly facts: Int32Array;
  /** Least outside factor of the bounded members (1 for a union). */
  readonly nearest: number;
  lo = [Infinity, Infinity, Infinity];
  hi = [-Infinity, -Infinity, -Infinity];
  origin: Vec3 = [0, 0, 0];
  cell = 1;
  dims: [number, number, number] = [0, 0, 0];
  pad = 1;
  bx = 0; by = 0; bz = 0;
  counts = new Int32Array(1);
  bucket = new Int32Array(0);
  state: GridState | null = null;
  cellsFound = 0;
  // Scratch.
  private readonly stamp: Int32Array;
  private readonly lower: Float64Array;
  private readonly seen: Int32Array;
  private readonly kept: Int32Array;
  private readonly perGroup: Int32Array;
  private readonly orderOf: Int32Array;
  private readonly wordAtPlace: Uint32Array;
  private readonly places: Int32Array;
  private lowOut = 0;
  private highOut = 0;

  constructor(readonly members: readonly GridMember[], readonly groupCount: number, options: GridOptions) {
    const n = members.length;
    this.n = n;
    this.ordered = options.ordered === true;
    // A fold in document order can take far children before the near ones, and a cluster of them blends
    // its own accumulated distance down by several k before a near child meets it: half a reach more
    // keeps what that reaches (measured: 1e-4 near the surfaces of random clay, tests/renderer/pruning.test.ts).
    this.blendReach = Math.max(0, options.reach ?? 0);
    this.reach = this.blendReach * (this.ordered ? ORDERED_REACH : 1);
    this.keepAll = options.keepAll === true;
    this.G = this.ordered ? 1 : groupCount;
    this.optionsKey = `${this.ordered}|${this.reach}|${this.keepAll}|${groupCount}`;
    this.bmin = new Float64Array(n * 3);
    this.bmax = new Float64Array(n * 3);
    // Inner balls: centre and radius (radius < 0: none).
    this.ball = new Float64Array(n * 4).fill(-1);
    this.factor = Float64Array.from(members, (m) => m.outside);
    this.upperOk = Uint8Array.from(members, (m) => (m.upper ? 1 : 0));
    this.isPlane = new Uint8Array(n);
    this.special = new Uint8Array(n);
    this.planes = new Float64Array(n * 4);
    this.facts = new Int32Array(n * 5);
    members.forEach((m, i) => {
      this.facts.set([m.group, m.word | 0, m.order, m.fixed ? 1 : 0, m.upper ? 1 : 0], i * 5);
      if (m.inner && m.upper) this.ball.set([...m.inner.centre, m.inner.radius], i * 4);
      if (m.linear) {
        const c = m.linear([0, 0, 0]);
        this.planes.set([m.linear([1, 0, 0]) - c, m.linear([0, 1, 0]) - c, m.linear([0, 0, 1]) - c, c], i * 4);
        this.isPlane[i] = 1;
        this.special[i] = 1;
        this.planeList.push(i);
        return;
      }
      // Unbounded, or (for a blend) bounded but with nothing known of its value outside: in every cell.
      if (!m.box || (this.reach > 0 && m.outside <= 0)) {
        this.always.push(i);
        this.special[i] = 1;
        return;
      }
      for (let k = 0; k < 3; k++) {
        this.bmin[i * 3 + k] = m.box.min[k]!;
        this.bmax[i * 3 + k] = m.box.max[k]!;
        this.lo[k] = Math.min(this.lo[k]!, m.box.min[k]!);
        this.hi[k] = Math.max(this.hi[k]!, m.box.max[k]!);
      }
      this.boxed.push(i);
    });
    // Members binned and searched include those bounded but listed everywhere (their boxes still give the grid its size).
    for (const i of this.always) {
      const box = members[i]!.box;
      if (!box) continue;
      for (let k = 0; k < 3; k++) { this.lo[k] = Math.min(this.lo[k]!, box.min[k]!); this.hi[k] = Math.max(this.hi[k]!, box.max[k]!); }
    }
    // A ring r blocks out is at least (r - 1) blocks from this one; its members' L at least that times their factor.
    let nearest = 1;
    if (this.reach > 0) for (const i of this.boxed) nearest = Math.min(nearest, this.factor[i]!);
    this.nearest = nearest;
    this.stamp = new Int32Array(n).fill(-1);
    this.lower = new Float64Array(n);
    this.seen = new Int32Array(n);
    this.kept = new Int32Array(n);
    this.perGroup = new Int32Array(this.G);
    this.orderOf = Int32Array.from(members, (m) => m.order);
    let most = 0;
    for (const m of members) most = Math.max(most, m.order);
    this.wordAtPlace = new Uint32Array(most + 1);
    for (const m of members) this.wordAtPlace[m.order] = m.word;
    this.places = new Int32Array(n);
  }

  run(previous: GridState | undefined): Grid {
    const { members, G } = this;
    const bounded = members.some((m) => m.box);
    if (!bounded || this.keepAll) {
      // No cells: the outside is all there is, with the unbounded children (or, kept all, every child).
      const lists = new Words();
      const table = new Uint32Array(G * 2);
      const listed = this.keepAll ? Int32Array.from(members.map((_, i) => i)) : Int32Array.from(members.map((m, i) => (m.box ? -1 : i)).filter((i) => i >= 0));
      this.emit(lists, table, 0, listed, listed.length);
      return { origin: [0, 0, 0], cell: 1, dims: [0, 0, 0], max: [0, 0, 0], margin: FAR, table, lists: lists.done() };
    }
    if (previous && this.fits(previous)) {
      const grid = this.update(previous);
      if (grid) return grid;
    }
    this.geometry(null);
    return this.full();
  }

  /** The cells: from the members' extent, or kept from the last grid while every box stays within its extent. */
  private geometry(previous: GridState | null): void {
    if (previous) {
      const g = previous.grid;
      this.origin = [...g.origin];
      this.cell = g.cell;
      this.dims = [...g.dims];
      this.pad = Math.round(g.margin / g.cell);
      this.lo = [...previous.lo];
      this.hi = [...previous.hi];
    } else {
      const reach = this.reach;
      const ext = [0, 1, 2].map((i) => Math.max(this.hi[i]! - this.lo[i]!, 1e-3));
      const count = this.boxed.length + this.always.filter((i) => this.members[i]!.box).length;
      // A blend keeps what lies within its reach of the best bound, so cells much wider than the reach keep
      // far more than a ray there needs: for a blend, cells of about REACH_CELLS of its reach, where the count allows.
      const volume = ext[0]! * ext[1]! * ext[2]!;
      const byReach = reach > 0 ? volume / (this.blendReach * REACH_CELLS) ** 3 : 0;
      const most = reach > 0 ? MAX_BLEND_CELLS : MAX_CELLS;
      const target = Math.min(most, Math.max(MIN_CELLS, CELLS_PER_CHILD * count, byReach));
      // Cells about cubic; extra cells all round (one, or more to cover the reach), so every bounded
      // child lies `margin` inside, and outside the grid the bound is beyond every blend's reach.
      let cell = Math.cbrt(volume / target);
      cell = Math.max(cell, Math.max(...ext) / 256);
      const padOf = (c: number) => 1 + Math.ceil(reach / c);
      const dims = ext.map((e) => Math.ceil(e / cell) + 2 * padOf(cell)) as [number, number, number];
      while (dims[0] * dims[1] * dims[2] > most) {
        cell *= 1.25;
        for (let i = 0; i < 3; i++) dims[i] = Math.ceil(ext[i]! / cell) + 2 * padOf(cell);
      }
      this.pad = padOf(cell);
      this.cell = cell;
      this.dims = dims;
      this.origin = [this.lo[0]! - this.pad * cell, this.lo[1]! - this.pad * cell, this.lo[2]! - this.pad * cell];
    }
    this.bx = Math.ceil(this.dims[0] / B);
    this.by = Math.ceil(this.dims[1] / B);
    this.bz = Math.ceil(this.dims[2] / B);
  }

  private get gridBox(): { max: Vec3; margin: number } {
    const { origin, dims, cell } = this;
    return { max: [origin[0] + dims[0] * cell, origin[1] + dims[1] * cell, origin[2] + dims[2] * cell], margin: this.pad * cell };
  }

  /** Bounded members into the blocks their boxes overlap (CSR). */
  private bin(): void {
    const { bx, by, bz, origin } = this;
    const bsize = B * this.cell;
    const blockCount = bx * by * bz;
    const blockOf = (x: number, k: number, nb: number) => Math.min(nb - 1, Math.max(0, Math.floor((x - origin[k]!) / bsize)));
    const counts = new Int32Array(blockCount + 1);
    const spans = new Int32Array(this.n * 6);
    const { bmin, bmax } = this;
    for (const i of this.boxed) {
      const s0 = blockOf(bmin[i * 3]!, 0, bx), s1 = blockOf(bmax[i * 3]!, 0, bx), s2 = blockOf(bmin[i * 3 + 1]!, 1, by);
      const s3 = blockOf(bmax[i * 3 + 1]!, 1, by), s4 = blockOf(bmin[i * 3 + 2]!, 2, bz), s5 = blockOf(bmax[i * 3 + 2]!, 2, bz);
      spans.set([s0, s1, s2, s3, s4, s5], i * 6);
      for (let z = s4; z <= s5; z++) for (let y = s2; y <= s3; y++) for (let x = s0; x <= s1; x++) counts[x + bx * (y + by * z) + 1]!++;
    }
    for (let c = 0; c < blockCount; c++) counts[c + 1]! += counts[c]!;
    const bucket = new Int32Array(counts[blockCount]!);
    const fill = counts.slice(0, blockCount);
    for (const i of this.boxed) {
      for (let z = spans[i * 6 + 4]!; z <= spans[i * 6 + 5]!; z++) for (let y = spans[i * 6 + 2]!; y <= spans[i * 6 + 3]!; y++) {
        for (let x = spans[i * 6]!; x <= spans[i * 6 + 1]!; x++) bucket[fill[x + bx * (y + by * z)]!++] = i;
      }
    }
    this.counts = counts;
    this.bucket = bucket;
  }

  /** Member i over the cube at (x0, y0, z0) of side `size`: `lowOut` (L) and `highOut` (U, Infinity when not an upper bound). */
  private measure(i: number, x0: number, y0: number, z0: number, size: number): void {
    if (this.isPlane[i]) {
      // A linear field's extremes over the cube are at its corners.
      const p = this.planes;
      let a = Infinity, b = -Infinity;
      for (let k = 0; k < 8; k++) {
        const v = p[i * 4]! * (x0 + (k & 1 ? size : 0)) + p[i * 4 + 1]! * (y0 + (k & 2 ? size : 0)) + p[i * 4 + 2]! * (z0 + (k & 4 ? size : 0)) + p[i * 4 + 3]!;
        if (v < a) a = v;
        if (v > b) b = v;
      }
      this.lowOut = a;
      this.highOut = this.upperOk[i] ? b : Infinity;
      return;
    }
    const { bmin, bmax } = this;
    let near = 0, far = 0;
    for (let k = 0; k < 3; k++) {
      const cmin = k === 0 ? x0 : k === 1 ? y0 : z0, cmax = cmin + size;
      const a = bmin[i * 3 + k]!, bb = bmax[i * 3 + k]!;
      const gap = Math.max(0, a - cmax, cmin - bb);
      const span = Math.max(Math.abs(bb - cmin), Math.abs(cmax - a));
      near += gap * gap;
      far += span * span;
    }
    this.lowOut = this.reach > 0 ? this.factor[i]! * Math.sqrt(near) : Math.sqrt(near);
    this.highOut = Infinity;
    if (!this.upperOk[i]) return;
    let u = Math.sqrt(far);
    // Within a ball inside the shape, the field is at most the distance to the ball: its farthest over the cube is at a corner.
    const ball = this.ball;
    const radius = ball[i * 4 + 3]!;
    if (radius >= 0) {
      const dx = Math.max(Math.abs(x0 - ball[i * 4]!), Math.abs(x0 + size - ball[i * 4]!));
      const dy = Math.max(Math.abs(y0 - ball[i * 4 + 1]!), Math.abs(y0 + size - ball[i * 4 + 1]!));
      const dz = Math.max(Math.abs(z0 - ball[i * 4 + 2]!), Math.abs(z0 + size - ball[i * 4 + 2]!));
      u = Math.min(u, Math.sqrt(dx * dx + dy * dy + dz * dz) - radius);
    }
    this.highOut = u;
  }

  /** L of a box (min, max at offset i * 3 of the arrays given) over a cube, times the factor: what decides whether it is kept. */
  private lowerOfBox(bmin: Float64Array, bmax: Float64Array, factor: number, i: number, x0: number, y0: number, z0: number, size: number): number {
    let near = 0;
    for (let k = 0; k < 3; k++) {
      const cmin = k === 0 ? x0 : k === 1 ? y0 : z0;
      const gap = Math.max(0, bmin[i * 3 + k]! - cmin - size, cmin - bmax[i * 3 + k]!);
      near += gap * gap;
    }
    return this.reach > 0 ? factor * Math.sqrt(near) : Math.sqrt(near);
  }

  /** The ring search for one block: appends its kept members to `out`; returns its best bound. */
  private searchBlock(ix: number, iy: number, iz: number, out: Words): number {
    const { bx, by, bz, counts, bucket, lower, seen, stamp, reach } = this;
    const bsize = B * this.cell;
    const id = ix + bx * (iy + by * iz);
    const x0 = this.origin[0] + ix * bsize, y0 = this.origin[1] + iy * bsize, z0 = this.origin[2] + iz * bsize;
    let best = Infinity;
    let seenCount = 0;
    for (const i of this.planeList) {
      this.measure(i, x0, y0, z0, bsize);
      lower[i] = this.lowOut;
      if (this.highOut < best) best = this.highOut;
      seen[seenCount++] = i;
    }
    // Rings of blocks outwards until every member not yet seen must lie farther than `best` plus the reach.
    for (let r = 0; ; r++) {
      if ((r - 1) * bsize * this.nearest > best + reach) break;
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
              this.measure(i, x0, y0, z0, bsize);
              lower[i] = this.lowOut;
              if (this.highOut < best) best = this.highOut;
              seen[seenCount++] = i;
            }
          }
        }
      }
    }
    for (let j = 0; j < seenCount; j++) if (lower[seen[j]!]! <= best + reach) out.push(seen[j]!);
    return best;
  }

  /** One cell from its block's members: emits its lists; returns its best bound. */
  private refineCell(ix: number, iy: number, iz: number, blockStart: Int32Array, blockItems: Uint32Array | Int32Array, lists: Words, table: Uint32Array): number {
    const { lower, seen, kept, reach, cell } = this;
    const id = ix + this.dims[0] * (iy + this.dims[1] * iz);
    const block = Math.floor(ix / B) + this.bx * (Math.floor(iy / B) + this.by * Math.floor(iz / B));
    const x0 = this.origin[0] + ix * cell, y0 = this.origin[1] + iy * cell, z0 = this.origin[2] + iz * cell;
    let best = Infinity;
    let seenCount = 0;
    for (let b = blockStart[block]!; b < blockStart[block + 1]!; b++) {
      const i = blockItems[b]!;
      this.measure(i, x0, y0, z0, cell);
      lower[i] = this.lowOut;
      if (this.highOut < best) best = this.highOut;
      seen[seenCount++] = i;
    }
    let keptCount = 0;
    for (const i of this.always) kept[keptCount++] = i;
    for (let j = 0; j < seenCount; j++) if (lower[seen[j]!]! <= best + reach) kept[keptCount++] = seen[j]!;
    this.emit(lists, table, id, kept, keptCount);
    return best;
  }

  /** Appends one cell's lists (members given by index into `members`), sorted by group or by document order, and its table entries. */
  private emit(lists: Words, table: Uint32Array, cellIndex: number, kept: Int32Array, count: number): void {
    const { members, G } = this;
    if (this.ordered) {
      // Sorted by document order (each member's place is its own), with the typed array's numeric sort.
      const places = this.places;
      for (let j = 0; j < count; j++) places[j] = this.orderOf[kept[j]!]!;
      const chosen = places.subarray(0, count).sort();
      table[cellIndex * 2] = lists.length;
      table[cellIndex * 2 + 1] = count;
      for (let j = 0; j < count; j++) lists.push(this.wordAtPlace[chosen[j]!]!);
      return;
    }
    const perGroup = this.perGroup;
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
  }

  /** Copies a cell's lists from the last grid. */
  private copyCell(prev: Grid, lists: Words, table: Uint32Array, cellIndex: number): void {
    const G = this.G;
    for (let g = 0; g < G; g++) {
      const e = (cellIndex * G + g) * 2;
      table[e] = lists.length;
      table[e + 1] = prev.table[e + 1]!;
      lists.copy(prev.lists, prev.table[e]!, prev.table[e + 1]!);
    }
  }

  private outsideCell(lists: Words, table: Uint32Array): void {
    const unbounded = Int32Array.from(this.members.map((m, i) => (m.box ? -1 : i)).filter((i) => i >= 0));
    this.emit(lists, table, this.dims[0] * this.dims[1] * this.dims[2], unbounded, unbounded.length);
  }

  private finish(table: Uint32Array, lists: Words, blockBest: Float64Array, blockStart: Int32Array, blockItems: Int32Array, cellBest: Float64Array): Grid {
    const { max, margin } = this.gridBox;
    const grid: Grid = { origin: this.origin, cell: this.cell, dims: this.dims, max, margin, table, lists: lists.done() };
    this.state = {
      grid, options: this.optionsKey, groupCount: this.groupCount, n: this.n, facts: this.facts, outside: this.factor,
      bmin: this.bmin, bmax: this.bmax, ball: this.ball, special: this.special, planes: this.planes, lo: this.lo, hi: this.hi,
      blockBest, blockStart, blockItems, cellBest,
    };
    return grid;
  }

  private full(): Grid {
    this.bin();
    return this.find(null, []);
  }

  /** Whether the last grid can be updated: the same members, options and facts, and no plane or unbounded child changed. */
  private fits(prev: GridState): boolean {
    if (prev.options !== this.optionsKey || prev.n !== this.n || prev.groupCount !== this.groupCount) return false;
    const f = this.facts, g = prev.facts;
    for (let i = 0; i < f.length; i++) if (f[i] !== g[i]) return false;
    for (let i = 0; i < this.n; i++) {
      if (this.special[i] !== prev.special[i]) return false;
      if (this.special[i]) {
        for (let k = 0; k < 4; k++) if (this.planes[i * 4 + k] !== prev.planes[i * 4 + k]) return false;
        for (let k = 0; k < 3; k++) if (this.bmin[i * 3 + k] !== prev.bmin[i * 3 + k] || this.bmax[i * 3 + k] !== prev.bmax[i * 3 + k]) return false;
      }
    }
    // Every box within the last grid's extent, so that the margin holds.
    for (let k = 0; k < 3; k++) if (this.lo[k]! < prev.lo[k]! || this.hi[k]! > prev.hi[k]!) return false;
    return true;
  }

  /** The last grid with the cells a few moved children touch found again; null when too many moved. */
  private update(prev: GridState): Grid | null {
    const changed: number[] = [];
    for (const i of this.boxed) {
      let same = this.factor[i] === prev.outside[i];
      for (let k = 0; k < 3 && same; k++) same = this.bmin[i * 3 + k] === prev.bmin[i * 3 + k] && this.bmax[i * 3 + k] === prev.bmax[i * 3 + k];
      for (let k = 0; k < 4 && same; k++) same = this.ball[i * 4 + k] === prev.ball[i * 4 + k];
      if (!same) changed.push(i);
      if (changed.length > MOST_CHANGED) return null;
    }
    this.geometry(prev);
    if (changed.length === 0) {
      this.state = prev;
      return prev.grid;
    }
    this.bin();
    return this.find(prev, changed);
  }

  /**
   * Finds the blocks' and cells' lists: all of them (no last grid), or those
   * where a changed child's old or new L is within the old threshold, the
   * rest copied from the last grid.
   */
  private find(prev: GridState | null, changed: readonly number[]): Grid {
    const { bx, by, bz, reach } = this;
    const bsize = B * this.cell;
    // A list can change only where a moved child's old or new L is within the old threshold.
    const touches = (x0: number, y0: number, z0: number, size: number, threshold: number): boolean => {
      if (!prev) return true;
      for (const i of changed) {
        if (this.lowerOfBox(prev.bmin, prev.bmax, prev.outside[i]!, i, x0, y0, z0, size) <= threshold) return true;
        if (this.lowerOfBox(this.bmin, this.bmax, this.factor[i]!, i, x0, y0, z0, size) <= threshold) return true;
      }
      return false;
    };
    const blockCount = bx * by * bz;
    const blockBest = new Float64Array(blockCount);
    const blockStart = new Int32Array(blockCount + 1);
    const items = new Words(prev ? prev.blockItems.length + 64 : blockCount * 8);
    for (let iz = 0; iz < bz; iz++) for (let iy = 0; iy < by; iy++) for (let ix = 0; ix < bx; ix++) {
      const id = ix + bx * (iy + by * iz);
      const x0 = this.origin[0] + ix * bsize, y0 = this.origin[1] + iy * bsize, z0 = this.origin[2] + iz * bsize;
      if (!prev || touches(x0, y0, z0, bsize, prev.blockBest[id]! + reach)) blockBest[id] = this.searchBlock(ix, iy, iz, items);
      else {
        blockBest[id] = prev.blockBest[id]!;
        items.copy(prev.blockItems, prev.blockStart[id]!, prev.blockStart[id + 1]! - prev.blockStart[id]!);
      }
      blockStart[id + 1] = items.length;
    }
    const blockItems = new Int32Array(items.done().buffer);
    const [nx, ny, nz] = this.dims;
    const cellCount = nx * ny * nz;
    const table = new Uint32Array((cellCount + 1) * this.G * 2);
    const cellBest = new Float64Array(cellCount);
    const lists = new Words(prev ? prev.grid.lists.length + 64 : cellCount * 8);
    const cell = this.cell;
    this.cellsFound = 0;
    for (let iz = 0; iz < nz; iz++) for (let iy = 0; iy < ny; iy++) for (let ix = 0; ix < nx; ix++) {
      const id = ix + nx * (iy + ny * iz);
      const x0 = this.origin[0] + ix * cell, y0 = this.origin[1] + iy * cell, z0 = this.origin[2] + iz * cell;
      if (!prev || touches(x0, y0, z0, cell, prev.cellBest[id]! + reach)) {
        cellBest[id] = this.refineCell(ix, iy, iz, blockStart, blockItems, lists, table);
        this.cellsFound++;
      } else {
        cellBest[id] = prev.cellBest[id]!;
        this.copyCell(prev.grid, lists, table, id);
      }
    }
    if (prev) this.copyCell(prev.grid, lists, table, cellCount);
    else this.outsideCell(lists, table);
    return this.finish(table, lists, blockBest, blockStart, blockItems, cellBest);
  }
}
