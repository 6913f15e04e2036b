/**
 * Packing a document's values into the layout of a program plan (plan.ts):
 * every node's composed frame and parameters, its material and pick id, each
 * group's static slots and extras, and the pruning grids of pruned unions.
 * Runs on every value edit; never changes the code.
 */
import { dataBlockOf, extentOf, getModifier, getOp, type Aabb, type CombinerOp, type PrimitiveOp } from '../ops/index.ts';
import { finishOf, shownScene, walk, type SceneDocument, type SceneNode } from '../scene/index.ts';
import {
  applyFrame2, applyFrame3, boxToAnchor, compose2, compose3, frame2Of, frame3Of, identity2, identity3, quatConjugate, unapplyFrame3,
  type Frame2, type Frame3,
} from './frames.ts';
import { atlasLayout, meshValues } from './atlas.ts';
import { buildGrid, type GridCache, type GridMember, type GridOptions } from './grid.ts';
import { DATA_AT, FRAME_POSITION, FRAME_ROTATION, FRAME_SCALE, Shapes, type NodePlan, type ProgramPlan } from './plan.ts';

export interface ValueLayout {
  readonly plan: ProgramPlan;
  /** vec4 slots the shader's values array holds (the buffer's size). */
  readonly slotCount: number;
}

export class LayoutMismatchError extends Error {
  override readonly name = 'LayoutMismatchError';
}

/** Node ids by pick id - 1: the shown tree, depth first (a node and its descendants are consecutive). */
export function pickIdsOf(doc: SceneDocument): string[] {
  const ids: string[] = [];
  walk(shownScene(doc).root, (n) => { ids.push(n.id); });
  return ids;
}

/** A growable values buffer with a u32 view of the same bytes. */
class Writer {
  f32: Float32Array;
  u32: Uint32Array;
  top: number;

  constructor(slots: number) {
    this.f32 = new Float32Array(Math.max(64, slots * 2) * 4);
    this.u32 = new Uint32Array(this.f32.buffer);
    this.top = slots;
  }

  alloc(slots: number): number {
    const at = this.top;
    this.top += slots;
    if (this.top * 4 > this.f32.length) {
      const next = new Float32Array(Math.max(this.top * 2, 64) * 4);
      next.set(this.f32);
      this.f32 = next;
      this.u32 = new Uint32Array(next.buffer);
    }
    return at;
  }
}

const finite = (b: Aabb | null): Aabb | null => (b && [...b.min, ...b.max].every(Number.isFinite) ? b : null);

/** Bounds of nodes in their own frames, and the facts pruning needs, for one document. */
export class Bounds {
  private readonly own = new Map<string, Aabb | null>();

  constructor(private readonly shapes: Shapes) {}

  /** A node's bounds in its own frame (before its transform), through its modifiers; null when unbounded. */
  local(n: SceneNode): Aabb | null {
    if (this.own.has(n.id)) return this.own.get(n.id)!;
    const out = this.afterModifier(n, this.shapes.typeOf(n).modifiers.length - 1);
    this.own.set(n.id, out);
    return out;
  }

  /** A node's bounds in its own frame after positions 0..j of its checked modifier stack (-1: none). */
  afterModifier(n: SceneNode, j: number): Aabb | null {
    const op = getOp(n.kind);
    if (op.category === 'instance') throw new Error('instances are expanded before bounds are taken (shownScene)');
    const ty = this.shapes.typeOf(n);
    let b = op.category === 'combiner' ? op.bounds(n.params, ty.children.map((c) => this.inParent(c))) : op.nodeBounds ? op.nodeBounds(n) : op.bounds(n.params);
    for (const m of ty.modifiers.slice(0, j + 1)) {
      const entry = n.modifiers[m.index]!;
      b = getModifier(entry.kind).bounds(entry.params, finite(b));
    }
    return finite(b);
  }

  /** A node's bounds in its parent's frame. */
  inParent(n: SceneNode): Aabb | null {
    const b = this.local(n);
    if (!b) return null;
    const flat = this.shapes.typeOf(n).output === 'sdf2';
    return flat ? boxToAnchor(b, (p) => applyFrame2(frame2Of(n.transform), p)) : boxToAnchor(b, (p) => applyFrame3(frame3Of(n.transform), p));
  }

  /**
   * Outside its box the field is at least this many times the distance to
   * it: 1 for an exact field, what a primitive claims otherwise
   * (`outsideFactor`), 0 where nothing is known (a modifier that is not
   * exact, most combiners). A union or smooth union takes the least of its
   * children's, an intersection the most, a subtraction its base's.
   */
  outsideFactor(n: SceneNode): number {
    const op = getOp(n.kind);
    const ty = this.shapes.typeOf(n);
    if (ty.modifiers.some((m) => getModifier(n.modifiers[m.index]!.kind).exactness !== 'exact')) return 0;
    if (op.category === 'combiner') {
      const kids = ty.children;
      if (kids.length === 0) return 0;
      if (n.kind === 'union' || n.kind === 'smoothUnion') return Math.min(...kids.map((c) => this.outsideFactor(c)));
      if (n.kind === 'intersection' || n.kind === 'smoothIntersection') return Math.max(...kids.map((c) => this.outsideFactor(c)));
      if (n.kind === 'subtraction' || n.kind === 'smoothSubtraction') return this.outsideFactor(kids[0]!);
      return 0;
    }
    if (op.category === 'instance') return 0;
    const exactness = n.exactness ?? op.exactnessFor?.(n.params) ?? op.exactness;
    if (exactness === 'exact') return 1;
    return Math.max(0, Math.min(1, (op as PrimitiveOp).outsideFactor?.(n.params) ?? 0));
  }

  /** The field never exceeds the distance to a non-empty shape inside its box. */
  upperSafe(n: SceneNode): boolean {
    const op = getOp(n.kind);
    const ty = this.shapes.typeOf(n);
    if ((n.exactness ?? op.exactnessFor?.(n.params) ?? op.exactness) === 'approximate') return false;
    if (ty.modifiers.some((m) => getModifier(n.modifiers[m.index]!.kind).exactness === 'approximate')) return false;
    if (op.category !== 'combiner') return true;
    return (n.kind === 'union' || n.kind === 'smoothUnion') && ty.children.length > 0 && ty.children.every((c) => this.upperSafe(c));
  }
}

/** Every node's bounds in its own frame (null: unbounded), as the pruning grid sees them. */
export function nodeBounds(doc: SceneDocument): Map<string, Aabb | null> {
  const shown = shownScene(doc);
  const bounds = new Bounds(new Shapes(shown));
  const out = new Map<string, Aabb | null>();
  walk(shown.root, (n) => { out.set(n.id, bounds.local(n)); });
  return out;
}

/**
 * The box around what can be bounded, in world coordinates: the root's own
 * bounds, or where those are infinite (a ground plane), the union of the
 * bounded parts, found down through combiners without modifiers. Null when
 * nothing is bounded. Mesh export meshes within it by default.
 */
export function contentBounds(doc: SceneDocument): Aabb | null {
  const shown = shownScene(doc);
  const shapes = new Shapes(shown);
  const bounds = new Bounds(shapes);
  const inFrame = (n: SceneNode): Aabb | null => {
    const own = bounds.local(n);
    if (own) return own;
    if (getOp(n.kind).category !== 'combiner' || shapes.typeOf(n).modifiers.length > 0) return null;
    let out: Aabb | null = null;
    for (const c of shapes.typeOf(n).children) {
      const b = inFrame(c);
      if (!b) continue;
      const moved = shapes.typeOf(c).output === 'sdf2' ? null : boxToAnchor(b, (p) => applyFrame3(frame3Of(c.transform), p));
      if (!moved) continue;
      out = out ? { min: out.min.map((x, i) => Math.min(x, moved.min[i]!)) as unknown as Aabb['min'], max: out.max.map((x, i) => Math.max(x, moved.max[i]!)) as unknown as Aabb['max'] } : moved;
    }
    return out;
  };
  const b = inFrame(shown.root);
  return b && boxToAnchor(b, (p) => applyFrame3(frame3Of(shown.root.transform), p));
}

/**
 * The last grids built, by node: a drag repacks the same union with one
 * child moved, and buildGrid then redoes only the cells it touches. An entry
 * is only a hint (buildGrid checks that it fits the members), so documents
 * sharing a node id cost at most a full build. A few are kept.
 */
const gridCaches = new Map<string, GridCache>();
const GRID_CACHES = 8;
function gridCache(key: string): GridCache {
  let c = gridCaches.get(key);
  if (c) gridCaches.delete(key);
  else c = {};
  gridCaches.set(key, c);
  while (gridCaches.size > GRID_CACHES) gridCaches.delete(gridCaches.keys().next().value!);
  return c;
}

/** Where a node's record is, and the plan it follows. */
export interface NodePlace {
  readonly plan: NodePlan;
  readonly slot: number;
}

/**
 * Packs `doc`'s values for a program built with `layout`. Throws
 * LayoutMismatchError when the document does not have the plan's shape, or
 * needs more room than the program's values array has.
 */
export function packValues(input: SceneDocument, layout: ValueLayout, shapes?: Shapes): Float32Array {
  return packDocument(input, layout, false, shapes).values;
}

/**
 * packValues, and with `places` where each node's record went. `shapes`: the
 * shown document's, when the caller has them already.
 */
export function packDocument(input: SceneDocument, layout: ValueLayout, places: boolean, known?: Shapes): { values: Float32Array; nodes: Map<string, NodePlace> } {
  const nodes = new Map<string, NodePlace>();
  const doc = known?.doc ?? shownScene(input);
  const shapes = known ?? new Shapes(doc);
  const shape = shapes.shape();
  if (shape !== layout.plan.shape) throw new LayoutMismatchError('layout does not match the document: its structure differs');
  const bounds = new Bounds(shapes);
  /** Each extent a modifier reads (min and max are two fields of one box), computed once per pack. */
  const extents = new Map<string, ReturnType<typeof extentOf>>();
  const pickId = new Map(pickIdsOf(doc).map((id, i) => [id, i + 1]));
  const w = new Writer(layout.plan.root.recordSlots);

  const pack = (n: SceneNode, plan: NodePlan, base: number, anchor: Frame3 | Frame2): void => {
    if (places) nodes.set(n.id, { plan, slot: base });
    const ty = shapes.typeOf(n);
    const three = plan.dim === 3;
    const f3 = three ? compose3(anchor as Frame3, frame3Of(n.transform)) : null;
    const f2 = three ? null : compose2(anchor as Frame2, frame2Of(n.transform));
    const s = f3 ? f3.s : f2!.s;
    // An imported mesh's box and place in the atlas, once for all its fields; a text's block of words.
    const block = dataBlockOf(getOp(n.kind))?.(n.params) ?? null;
    const derived = n.grid ? meshValues(n.grid, atlasLayout(doc)) : block ? { dataAt: blockWord(block) } : null;
    // A modifier's block (a sweep's path), by its place in the node's stack; written before the record, as allocating may move the arrays.
    const modifierWords = new Map<number, number>();
    ty.modifiers.forEach((m, j) => {
      const entry = n.modifiers[m.index]!;
      const layout = dataBlockOf(getModifier(entry.kind));
      if (layout) modifierWords.set(j, blockWord(layout(entry.params)));
    });
    const { f32, u32 } = w;
    for (const f of plan.fields) {
      const at = (base + f.slot) * 4 + f.comp;
      let v: number | readonly number[];
      if (f.key === FRAME_POSITION) v = f3 ? f3.t : f2!.t;
      else if (f.key === FRAME_ROTATION) v = f3 ? quatConjugate(f3.q) : [Math.cos(f2!.angle), Math.sin(f2!.angle)];
      else if (f.key === FRAME_SCALE) v = s;
      else if (f.key.startsWith('m') && /^m\d+\./.test(f.key)) {
        const dot = f.key.indexOf('.');
        const j = Number(f.key.slice(1, dot));
        const entry = n.modifiers[ty.modifiers[j]!.index]!;
        const name = f.key.slice(dot + 1);
        if (name === DATA_AT) v = modifierWords.get(j)!;
        else if (name === 'extentMin' || name === 'extentMax') {
          const key = `${n.id}:${j}`;
          let e = extents.get(key);
          if (!e) { e = extentOf(bounds.afterModifier(n, j)); extents.set(key, e); }
          v = name === 'extentMin' ? e.min : e.max;
        } else v = entry.params[name] as number | readonly number[];
      } else if (derived && f.key in derived) v = derived[f.key]!;
      else v = n.params[f.key] as number | readonly number[];
      const k = f.scaled ? s : 1;
      if (typeof v === 'number') f32[at] = v * k;
      else for (let i = 0; i < f.size; i++) f32[at + i] = (v[i] ?? 0) * k;
    }
    const m = (base + plan.material) * 4;
    const [roughness, metalness] = finishOf(n.material);
    f32[m] = n.material.color[0]; f32[m + 1] = n.material.color[1]; f32[m + 2] = n.material.color[2];
    u32[m + 3] = pickId.get(n.id) ?? 0;
    f32[m + 4] = roughness; f32[m + 5] = metalness; f32[m + 6] = 0; f32[m + 7] = 0;
    if (plan.groups.length === 0) return;

    const childAnchor: Frame3 | Frame2 = plan.framed ? (plan.coreDim === 3 ? identity3 : identity2) : (f3 ?? f2!);
    const groups = shapes.childGroups(n);
    if (groups.length !== plan.groups.length || groups.some((g, i) => g.sig !== plan.groups[i]!.sig)) {
      throw new LayoutMismatchError(`layout does not match the document at node "${n.id}"`);
    }
    const gridMembers: GridMember[] = [];
    // An ordered fold's lists keep document order, and name each member's group and record.
    const order = plan.ordered ? new Map(shapes.foldOrder(n).map((c, i) => [c, i])) : null;
    groups.forEach((g, gi) => {
      const gp = plan.groups[gi]!;
      if (gp.mode === 'single') {
        pack(g.members[0]!, gp.member, base + gp.first, childAnchor);
        // A lone child of a pruned union is always evaluated, and bounds the others.
        if (plan.grid !== null) gridMembers.push({ ...gridMember(g.members[0]!, gi, 0, 0, childAnchor as Frame3), fixed: true });
        return;
      }
      const statics = Math.min(gp.staticCount, g.members.length);
      const extras = g.members.length - statics;
      const first = extras > 0 ? w.alloc(extras * gp.stride) : 0;
      g.members.forEach((c, j) => {
        const slot = j < statics ? base + gp.first + j * gp.stride : first + (j - statics) * gp.stride;
        pack(c, gp.member, slot, childAnchor);
        if (plan.grid === null) return;
        if (order) {
          if (slot >= 1 << 24) throw new LayoutMismatchError('layout does not match the document: a smooth union\'s member lies beyond the 2^24 slots its lists can name');
          gridMembers.push(gridMember(c, gi, ((gi << 24) | slot) >>> 0, order.get(c)!, childAnchor as Frame3));
        } else gridMembers.push(gridMember(c, gi, j, 0, childAnchor as Frame3));
      });
      const h = (base + gp.header!) * 4;
      w.u32[h] = first; w.u32[h + 1] = extras; w.u32[h + 2] = statics; w.u32[h + 3] = 0;
    });
    if (plan.grid !== null) {
      const reach = (getOp(n.kind) as CombinerOp).reach?.(n.params) ?? 0;
      packGrid(base + plan.grid, gridMembers, groups.length, { ordered: plan.ordered, reach: reach ?? 0, keepAll: plan.exhaustive }, `${n.id}|${plan.fn}|${base}`);
    }
  };

  /** The slot (quad) where a data block starts, written once per distinct block (duplicates of a text share it). */
  const blockAt = new Map<Float32Array, number>();
  const blockWord = (block: Float32Array): number => {
    let word = blockAt.get(block);
    if (word === undefined) {
      const slot = w.alloc(Math.max(1, Math.ceil(block.length / 4)));
      w.f32.set(block, slot * 4);
      word = slot;
      blockAt.set(block, word);
    }
    return word;
  };

  const gridMember = (c: SceneNode, group: number, word: number, order: number, anchor: Frame3): GridMember => {
    const frame = compose3(anchor, frame3Of(c.transform));
    const local = bounds.local(c);
    const op = getOp(c.kind);
    const plain = op.category !== 'combiner' && shapes.typeOf(c).modifiers.length === 0;
    const linear = plain && (op as PrimitiveOp).linearField
      ? (p: readonly [number, number, number]) => frame.s * (op as PrimitiveOp).linearField!(c.params, unapplyFrame3(frame, p))
      : null;
    const ball = plain ? (op as PrimitiveOp).innerBall?.(c.params) : undefined;
    const inner = ball ? { centre: applyFrame3(frame, ball.centre), radius: ball.radius * frame.s } : null;
    return {
      group, word, order, box: local && boxToAnchor(local, (p) => applyFrame3(frame, p)), upper: bounds.upperSafe(c), outside: bounds.outsideFactor(c),
      inner, linear, fixed: false,
    };
  };

  const packGrid = (header: number, members: GridMember[], groupCount: number, options: GridOptions, cacheKey: string): void => {
    const grid = buildGrid(members, groupCount, options, gridCache(cacheKey));
    const words = grid.table.length + grid.lists.length;
    const at = w.alloc(Math.ceil(words / 4));
    const { f32, u32 } = w;
    const tableWord = at * 4, listWord = tableWord + grid.table.length;
    // Table entries are (list start, count): starts become absolute word indices.
    for (let i = 0; i < grid.table.length; i += 2) {
      u32[tableWord + i] = listWord + grid.table[i]!;
      u32[tableWord + i + 1] = grid.table[i + 1]!;
    }
    u32.set(grid.lists, listWord);
    const h = header * 4;
    f32[h] = grid.origin[0]; f32[h + 1] = grid.origin[1]; f32[h + 2] = grid.origin[2]; f32[h + 3] = grid.cell;
    u32[h + 4] = grid.dims[0]; u32[h + 5] = grid.dims[1]; u32[h + 6] = grid.dims[2]; u32[h + 7] = tableWord;
    f32[h + 8] = grid.max[0]; f32[h + 9] = grid.max[1]; f32[h + 10] = grid.max[2]; f32[h + 11] = grid.margin;
  };

  pack(doc.root, layout.plan.root, 0, layout.plan.root.dim === 3 ? identity3 : identity2);
  if (w.top > layout.slotCount) throw new LayoutMismatchError(`layout does not match the document: it needs ${w.top} value slots, the program holds ${layout.slotCount}`);
  return { values: w.f32.slice(0, Math.max(1, w.top) * 4), nodes };
}
