/**
 * The program plan: how a scene's structure becomes shader functions and a
 * values layout.
 *
 * Children of a combiner that share a *signature* (kind, structural options,
 * modifier stack, and for combiners the signatures of their own children,
 * never a count or a value) form a group: wherever they are among its children
 * when the fold does not depend on order (union, intersection, the cuts of a
 * subtraction: groups then sort by signature), else runs of consecutive
 * children, so the fold keeps document order exactly (the smooth blends). The shader evaluates a group with
 * one function. A child alone in its signature is called once, at a fixed
 * place. A group of two or more is called for a few *static* members at fixed
 * places in the values buffer (constant-index reads, the fastest there are;
 * primitives only) and then in a loop over *extra* members whose place and
 * number the buffer holds; in a union pruned by region, in a loop over the
 * members listed for the grid cell. So the size of a group of two or more is a
 * value: adding, duplicating or deleting one of its members is a values edit,
 * and the module's size depends on the signatures in the scene, not on how
 * many nodes share them.
 *
 * (A loop costs something even when it runs no times: SwiftShader, the CPU
 * implementation the tests run on, executes a loop body once with every lane
 * masked off before it looks at the condition. So a lone child gets no loop.)
 *
 * `structureKey` (the *shape*) is the tree of signatures, each group marked
 * as one child or several. Any document with the shape of a plan fits it; the
 * plan's own choices (how many static slots a group has, which unions are
 * pruned by region, the buffer's capacity) come from the document it was
 * built for.
 *
 * Each node has a *record* in the values buffer: headers of its groups (where
 * the extras are, how many, which static slots are in use), a pruning grid for
 * a pruned union, its frame and parameters (the distance part: everything a
 * distance query reads), its material (colour, pick id, finish: only the
 * sample path reads it), then its static members' records.
 */
import {
  codeInputsOf, compileCode, dataBlockOf, getModifier, getOp, type CodeProgram, type CombinerOp, type ModifierKind, type OpDecl, type ParamDecl, type ParamValues, type PrimitiveOp,
} from '../ops/index.ts';
import { nodeParamDecls, typecheckScene, type NodeTyping, type SceneDocument, type SceneNode, type SceneTyping } from '../scene/index.ts';

/** The values a modifier that `readsExtent` gets beside its parameters: its result's box. */
export const EXTENT_KEYS = ['extentMin', 'extentMax'] as const;

/** Most static slots a group gets; its other members are read in a loop. */
export const STATIC_MAX = 8;
/** A union of at least this many children is pruned by region (codegen/grid.ts). */
export const PRUNE_MIN = 12;
/**
 * Most signatures an ordered fold (a smooth union) of PRUNE_MIN children or
 * more may have and still be one loop over its cell's list in document order
 * (every iteration pays for every signature's branch on SwiftShader); beyond
 * it, its runs are groups as in a small one.
 */
export const MIXED_MAX_SIGNATURES = 32;
/** The smallest values capacity, in vec4 slots (64 KiB). */
export const MIN_CAPACITY = 4096;

/** The derived value naming the quad where an op's or a modifier's data block starts (`dataBlock`). */
export const DATA_AT = 'dataAt';

/** Whether a planned node, or one of its modifiers, reads a data block (a text, a curve, a sweep). */
export function readsData(p: NodePlan): boolean {
  return dataBlockOf(p.op) !== undefined || p.modifiers.some((m) => dataBlockOf(getModifier(m.kind)) !== undefined);
}

/** Keys of a node's frame fields: no parameter can have these names. */
export const FRAME_POSITION = '@position';
export const FRAME_ROTATION = '@rotation';
export const FRAME_SCALE = '@scale';

/** A value in a record: `size` floats at component `comp` of vec4 `slot` (relative to the record). */
export interface Field {
  readonly key: string;
  readonly size: 1 | 2 | 3 | 4;
  readonly slot: number;
  readonly comp: number;
  /** A length folded with the node's scale when packed (codegen never scales it). */
  readonly scaled: boolean;
}

export interface ModifierPlan {
  readonly kind: ModifierKind;
  /** Structural parameters, as in the documents the plan was built for. */
  readonly options: ParamValues;
  readonly inDim: 2 | 3;
  readonly outDim: 2 | 3;
}

export interface GroupPlan {
  readonly sig: string;
  readonly member: NodePlan;
  /**
   * `single`: one child at a fixed place (a lone signature, a positional child);
   * `loop`: static slots, then a loop over the extras; `pruned`: a loop over the grid cell's list.
   */
  readonly mode: 'single' | 'loop' | 'pruned';
  /** Slot of the group's header (extras' first slot, extras' count, static slots in use), or null for `single`. */
  readonly header: number | null;
  /** Slot of the first static member's record. */
  readonly first: number;
  readonly staticCount: number;
  /** Slots per member record. */
  readonly stride: number;
}

export interface NodePlan {
  /** Identity of the generated code: equal keys, one function. */
  readonly key: string;
  /** Function stem: `<fn>_d` (distance) and `<fn>_s` (sample). */
  readonly fn: string;
  readonly sig: string;
  readonly op: OpDecl;
  readonly options: ParamValues;
  /** A code node's checked program, else null. */
  readonly code: CodeProgram | null;
  /** Dimension of the point the node's function takes (its output). */
  readonly dim: 2 | 3;
  /** Dimension of its own field, before modifiers. */
  readonly coreDim: 2 | 3;
  /** Applies its own (composed) frame: primitives, and combiners with modifiers. */
  readonly framed: boolean;
  /** A framed primitive without modifiers: its lengths are packed scaled, so the shader never scales. */
  readonly foldScale: boolean;
  /** Framed and turned (an isotropic primitive without modifiers is not). */
  readonly rotates: boolean;
  readonly modifiers: readonly ModifierPlan[];
  readonly fields: readonly Field[];
  /** Slot of the material (colour and pick id, then roughness and metalness). */
  readonly material: number;
  readonly groups: readonly GroupPlan[];
  /** Slot of the pruning grid's header (three slots), for a union pruned by region. */
  readonly grid: number | null;
  /**
   * An ordered fold pruned by region (a smooth union of many children): each
   * cell has one list, in document order, of every group's members, each
   * entry its group (high 8 bits) and its record's slot; the loop over it
   * branches on the group. So the fold keeps document order among the
   * children kept, and the module does not grow with the children.
   */
  readonly ordered: boolean;
  /** Lists every child in every cell (the unpruned reference the tests compare with). */
  readonly exhaustive: boolean;
  readonly recordSlots: number;
}

export interface ProgramPlan {
  readonly root: NodePlan;
  /** The root's output is a 3D field (otherwise nothing is drawn). */
  readonly included: boolean;
  /** Every node plan, one per generated function, callee first. */
  readonly plans: readonly NodePlan[];
  /** The shape this plan was built for (see `shapeOf`). */
  readonly shape: string;
}

/** A child group in a document: the members sharing one signature, in document order. */
export interface ChildGroup {
  readonly sig: string;
  readonly members: readonly SceneNode[];
  /** A positional child: always there, one member, no header. */
  readonly positional: boolean;
}

/**
 * A group evaluated as one fixed child: a positional one, or the only child
 * with its signature. Instances (expanded into unions that keep their
 * `component`) always get a loop, so that adding a second builds nothing.
 */
export const isSingle = (g: ChildGroup): boolean => g.positional || (g.members.length === 1 && g.members[0]!.component === undefined);

/** A code node's checked program (null for every other node, or a source that does not check: validation refuses those). */
export function codeProgramOf(n: SceneNode): CodeProgram | null {
  if (n.source === undefined) return null;
  const r = compileCode(n.source, codeInputsOf(n.params));
  return r.ok ? r.program : null;
}

/** The part of a signature a node's own code gives: its program's key. */
const codeKey = (n: SceneNode): string => (n.source === undefined ? '' : `{code=${codeProgramOf(n)?.key ?? 'invalid'}}`);

/** Signatures and groups of one document, computed once per document. */
export class Shapes {
  readonly typing: SceneTyping;
  private readonly sigs = new Map<string, string>();
  private readonly groups = new Map<string, readonly ChildGroup[]>();
  private readonly mixedNodes = new Map<string, boolean>();

  constructor(readonly doc: SceneDocument) {
    this.typing = typecheckScene(doc);
  }

  typeOf(n: SceneNode): NodeTyping {
    return this.typing.nodes.get(n.id)!;
  }

  sig(n: SceneNode): string {
    let s = this.sigs.get(n.id);
    if (s !== undefined) return s;
    const op = getOp(n.kind);
    const ty = this.typeOf(n);
    const mods = ty.modifiers.map((m) => {
      const entry = n.modifiers[m.index]!;
      return `${entry.kind}${optionsKey(getModifier(entry.kind).params, entry.params)}`;
    }).join('|');
    // A group of several is marked (`*`): it has a loop that a lone child does not. An ordered fold
    // pruned by region (`~`) loops over every group.
    const mixed = this.mixed(n);
    const children = op.category === 'combiner'
      ? `[${mixed ? '~' : ''}${this.childGroups(n).map((g) => (g.positional ? `@${g.sig}` : isSingle(g) && !mixed ? g.sig : `${g.sig}*`)).join(',')}]` : '';
    s = `${n.kind}${optionsKey(shaderParamDecls(n), n.params)}${codeKey(n)}${mods ? `<${mods}>` : ''}${children}`;
    this.sigs.set(n.id, s);
    return s;
  }

  /**
   * An ordered fold (the smooth blends with a finite reach) of PRUNE_MIN
   * children or more, of at most MIXED_MAX_SIGNATURES signatures, in 3D: its
   * groups are its signatures wherever the children sit (like a union's), and
   * the shader folds the members kept in a cell in document order
   * (`NodePlan.ordered`).
   */
  mixed(n: SceneNode): boolean {
    const known = this.mixedNodes.get(n.id);
    if (known !== undefined) return known;
    const op = getOp(n.kind);
    let out = false;
    if (op.category === 'combiner' && op.grouping.kind === 'any' && op.grouping.ordered) {
      const reach = op.reach?.(n.params);
      const ty = this.typeOf(n);
      if (typeof reach === 'number' && Number.isFinite(reach) && ty.core === 'sdf3' && ty.children.length >= PRUNE_MIN) {
        const sigs = new Set(ty.children.map((c) => this.sig(c)));
        out = sigs.size <= MIXED_MAX_SIGNATURES;
      }
    }
    this.mixedNodes.set(n.id, out);
    return out;
  }

  /** A combiner's children (those that fit) in the order its fold takes them. */
  foldOrder(n: SceneNode): readonly SceneNode[] {
    if (!this.mixed(n)) return this.childGroups(n).flatMap((g) => g.members);
    const kept = new Set(this.childGroups(n).flatMap((g) => g.members));
    return this.typeOf(n).children.filter((c) => kept.has(c));
  }

  /** The groups of a combiner's children (those that fit), in the order the shader folds them (but see `mixed`). */
  childGroups(n: SceneNode): readonly ChildGroup[] {
    const cached = this.groups.get(n.id);
    if (cached) return cached;
    const op = getOp(n.kind) as CombinerOp;
    const children = this.typeOf(n).children;
    const used = op.signature.minChildren > children.length ? children.slice(0, 1) : children;
    const out: ChildGroup[] = [];
    // Order-dependent folds: runs of consecutive children of one signature, in document order.
    const runs = (list: readonly SceneNode[]) => {
      const groups: ChildGroup[] = [];
      for (const c of list) {
        const s = this.sig(c);
        const last = groups[groups.length - 1];
        if (last && last.sig === s) (last.members as SceneNode[]).push(c);
        else groups.push({ sig: s, members: [c], positional: false });
      }
      return groups;
    };
    const byShared = (list: readonly SceneNode[]) => {
      const m = new Map<string, SceneNode[]>();
      for (const c of list) {
        const s = this.sig(c);
        const g = m.get(s);
        if (g) g.push(c); else m.set(s, [c]);
      }
      // A fixed order that does not depend on where children sit in the document.
      return [...m.entries()].sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0)).map(([sig, members]) => ({ sig, members, positional: false }));
    };
    if (op.grouping.kind === 'positional') {
      for (const c of used) out.push({ sig: this.sig(c), members: [c], positional: true });
    } else {
      const group = op.grouping.ordered && !this.mixed(n) ? runs : byShared;
      if (op.grouping.kind === 'afterFirst') {
        if (used.length > 0) out.push({ sig: this.sig(used[0]!), members: [used[0]!], positional: true });
        out.push(...group(used.slice(1)));
      } else {
        out.push(...group(used));
      }
    }
    this.groups.set(n.id, out);
    return out;
  }

  /** The document's shape: what a program depends on, and nothing that a values edit changes. */
  shape(): string {
    const root = this.doc.root;
    return `v${this.doc.version}|${this.typeOf(root).included ? '' : 'excluded:'}${this.sig(root)}`;
  }
}

/**
 * The parameters a node's shader code reads or is built from: none for an op
 * that lays its parameters out on the CPU (`dataBlock`: a text), whose
 * words are its derived `dataAt`'s block.
 */
export function shaderParamDecls(n: Pick<SceneNode, 'kind' | 'params'>): readonly ParamDecl[] {
  return dataBlockOf(getOp(n.kind)) ? [] : nodeParamDecls(n);
}

function optionsKey(decls: readonly ParamDecl[], params: ParamValues): string {
  const options = decls.filter((p) => p.structural).map((p) => `${p.name}=${JSON.stringify(params[p.name])}`).join(',');
  return options ? `{${options}}` : '';
}

function structuralOptions(decls: readonly ParamDecl[], params: ParamValues): ParamValues {
  const out: Record<string, ParamValues[string]> = {};
  for (const d of decls) if (d.structural) out[d.name] = params[d.name]!;
  return out;
}

const dimOf = (t: 'sdf3' | 'sdf2'): 2 | 3 => (t === 'sdf3' ? 3 : 2);

/** First-fit packing of fields into vec4 slots; a field never straddles two slots. */
function packFields(items: readonly { key: string; size: 1 | 2 | 3 | 4; scaled: boolean }[], firstSlot: number): { fields: Field[]; slots: number } {
  const used: number[] = [];
  const fields = items.map((it) => {
    let slot = used.findIndex((u) => u + it.size <= 4);
    if (slot < 0) { slot = used.length; used.push(0); }
    const comp = used[slot]!;
    used[slot] = comp + it.size;
    return { key: it.key, size: it.size, slot: firstSlot + slot, comp, scaled: it.scaled };
  });
  return { fields, slots: used.length };
}

/**
 * Builds the plan for a document. Group members are planned together across
 * every instance of their signature, so one plan (and one function) serves
 * them all; a group's static slots are as many as its largest instance has
 * members, up to STATIC_MAX, and none for a union pruned by region.
 */
export function planProgram(shapes: Shapes, options: { readonly prune?: boolean } = {}): ProgramPlan {
  const plans = new Map<string, NodePlan>();
  const order: NodePlan[] = [];
  const counters = new Map<string, number>();

  const build = (instances: readonly SceneNode[]): NodePlan => {
    const n0 = instances[0]!;
    const op = getOp(n0.kind);
    if (op.category === 'instance') throw new Error('instances are expanded before a program is planned (shownScene)');
    const ty = shapes.typeOf(n0);
    const modifiers: ModifierPlan[] = ty.modifiers.map((m) => {
      const entry = n0.modifiers[m.index]!;
      return { kind: entry.kind, options: structuralOptions(getModifier(entry.kind).params, entry.params), inDim: dimOf(m.input), outDim: dimOf(m.output) };
    });
    const dim = dimOf(ty.output);
    const coreDim = dimOf(ty.core);
    const combiner = op.category === 'combiner';
    const framed = !combiner || modifiers.length > 0;
    const foldScale = framed && !combiner && modifiers.length === 0 && !(op as PrimitiveOp).documentParams && !(op as PrimitiveOp).derivedParams;
    const rotates = framed && !(modifiers.length === 0 && !combiner && op.isotropic === true);

    // Groups: the same for every instance (they share a signature), members pooled.
    const groupSpecs: { sig: string; single: boolean; members: SceneNode[]; most: number }[] = [];
    // Instances share a signature, so all of them are ordered folds pruned by region or none.
    const ordered = combiner && shapes.mixed(n0);
    if (combiner) {
      for (const inst of instances) {
        shapes.childGroups(inst).forEach((g, gi) => {
          const spec = groupSpecs[gi] ??= { sig: g.sig, single: isSingle(g) && !ordered, members: [], most: 0 };
          spec.members.push(...g.members);
          spec.most = Math.max(spec.most, g.members.length);
        });
      }
    }
    // A union of many children loops over its grid cell's members, group by group; a lone child stays
    // at its fixed place (always evaluated, as a loop would be at least once), and can still bound the others.
    const total = Math.max(0, ...instances.map((inst) => (combiner ? shapes.typeOf(inst).children.length : 0)));
    // An ordered fold of many children needs its grid for the order, so unpruned it lists every child everywhere.
    const pruned = ordered || (options.prune !== false && combiner && coreDim === 3 && (op as CombinerOp).grouping.kind === 'any' && (op as CombinerOp).reach?.(n0.params) === 0
      && total >= PRUNE_MIN && groupSpecs.some((g) => !g.single));
    const exhaustive = ordered && options.prune === false;

    let slot = 0;
    const headers = groupSpecs.map((g) => (g.single ? null : slot++));
    const grid = pruned ? slot : null;
    if (pruned) slot += 3;

    const items: { key: string; size: 1 | 2 | 3 | 4; scaled: boolean }[] = [];
    if (framed) {
      items.push({ key: FRAME_POSITION, size: dim === 3 ? 3 : 2, scaled: false });
      if (rotates) items.push({ key: FRAME_ROTATION, size: dim === 3 ? 4 : 2, scaled: false });
      if (!foldScale) items.push({ key: FRAME_SCALE, size: 1, scaled: false });
    }
    const scaleParams = foldScale || !framed;
    const decls = shaderParamDecls(n0);
    for (const p of [...decls, ...(combiner ? [] : (op as PrimitiveOp).derivedParams ?? [])]) {
      if (p.structural) continue;
      if (p.type === 'enum' || p.type === 'string' || p.type === 'points' || p.type === 'bool') {
        throw new Error(`${op.kind}.${p.name}: a ${p.type} parameter is laid out on the CPU (dataBlock), never read by a shader`);
      }
      items.push({ key: p.name, size: p.type === 'vec3' ? 3 : 1, scaled: scaleParams && p.unit === 'length' });
    }
    modifiers.forEach((m, j) => {
      const mod = getModifier(m.kind);
      // A modifier that lays its parameters out (a sweep's path) reads only where its words start.
      if (mod.dataBlock) items.push({ key: `m${j}.${DATA_AT}`, size: 1, scaled: false });
      else for (const p of mod.params) if (!p.structural) items.push({ key: `m${j}.${p.name}`, size: p.type === 'vec3' ? 3 : 1, scaled: false });
      if (mod.readsExtent) for (const key of EXTENT_KEYS) items.push({ key: `m${j}.${key}`, size: 3, scaled: false });
    });
    const packed = packFields(items, slot);
    slot += packed.slots;
    const material = slot;
    slot += 2;
    const groups: GroupPlan[] = groupSpecs.map((g, gi) => {
      const member = build(g.members);
      const mode = g.single ? 'single' : pruned ? 'pruned' : 'loop';
      // A subtree in a group is evaluated at one place in its parent, the loop: every static slot would
      // be one more copy of it, nested copies multiply, and drivers inline each.
      const staticCount = mode === 'single' ? 1 : mode === 'pruned' || member.op.category === 'combiner' ? 0 : Math.min(STATIC_MAX, g.most);
      const first = slot;
      slot += staticCount * member.recordSlots;
      return { sig: g.sig, member, mode, header: headers[gi]!, first, staticCount, stride: member.recordSlots } as GroupPlan;
    });

    const key = JSON.stringify([
      n0.kind, structuralOptions(decls, n0.params), codeKey(n0), modifiers, dim, coreDim, framed, foldScale, rotates,
      packed.fields.map((f) => [f.key, f.slot, f.comp, f.scaled]), material, grid, ordered, exhaustive,
      groups.map((g) => [g.member.key, g.mode, g.header, g.first, g.staticCount]),
    ]);
    const existing = plans.get(key);
    if (existing) return existing;
    const count = counters.get(n0.kind) ?? 0;
    counters.set(n0.kind, count + 1);
    const plan: NodePlan = {
      key, fn: `${n0.kind}_${count}`, sig: shapes.sig(n0), op, options: structuralOptions(decls, n0.params), code: codeProgramOf(n0),
      dim, coreDim, framed, foldScale, rotates, modifiers, fields: packed.fields, material, groups, grid, ordered, exhaustive, recordSlots: slot,
    };
    plans.set(key, plan);
    order.push(plan);
    return plan;
  };

  const root = build([shapes.doc.root]);
  return { root, included: shapes.typeOf(shapes.doc.root).included, plans: order, shape: shapes.shape() };
}
