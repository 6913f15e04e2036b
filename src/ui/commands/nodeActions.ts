/**
 * What the editor's commands do to the document: add, delete, duplicate,
 * group, wrap, one-step booleans, modifiers, hide and solo, paste. Each is
 * one named undo step through the store; none touches the renderer.
 */
import { Euler, MathUtils, Matrix4, Quaternion, Vector3 } from 'three';
import { defaultParams, getModifier, getOp, type OpKind } from '../../ops/index.ts';
import {
  addModifier, addNode, deleteNode, duplicateNodes, findComponent, findNode, findParent, groupNodes, makeInstance, makeMeshNode, makeNode, moveNode, parseClipboard, pasteParsed,
  setHidden, setTransform, typecheckScene, walk, withFreshIds, type EditResult, type MeshGrid, type SceneDocument, type SceneNode, type Transform,
} from '../../scene/index.ts';
import { worldMatrix, type FlatOf } from '../viewport/gizmo.ts';
import type { Store } from '../pipeline/store.ts';

type Vec3 = [number, number, number];

/** The combiners the one-step booleans build: the picked node first, the selection cut from it or kept where they overlap. */
export const BOOLEAN_KINDS = ['subtraction', 'intersection', 'smoothSubtraction', 'smoothIntersection'] as const;
export type BooleanKind = (typeof BOOLEAN_KINDS)[number];

const round2 = (v: number) => Math.round(v * 100) / 100 || 0;

/** Colours new primitives take, in turn (linear RGB): distinct hues of one lightness, each unlike the last. */
export const NEW_NODE_COLORS: readonly Vec3[] = [
  [0.8, 0.55, 0.35], [0.2, 0.45, 0.85], [0.35, 0.7, 0.3], [0.85, 0.25, 0.3], [0.75, 0.6, 0.15],
  [0.55, 0.35, 0.8], [0.2, 0.65, 0.65], [0.85, 0.4, 0.65],
];

export class NodeActions {
  constructor(private readonly store: Store, private readonly flatOf: FlatOf) {}

  /**
   * Where new nodes go: beside the selection (after it, in its parent), or
   * at the root's end with nothing selected (or the root selected); inside
   * the selected combiner when `inside` (the add palette's switch).
   */
  insertionPoint(inside = false): { parent: SceneNode; index: number | undefined } {
    const doc = this.store.doc;
    const selected = this.store.selection ? findNode(doc.root, this.store.selection) : null;
    if (selected && (selected.id === doc.root.id || (inside && getOp(selected.kind).category === 'combiner'))) return { parent: selected, index: undefined };
    const parent = selected ? findParent(doc.root, selected.id) : null;
    if (!selected || !parent) return { parent: doc.root, index: undefined };
    return { parent, index: parent.children.findIndex((c) => c.id === selected.id) + 1 };
  }

  /** Whether the selection is a combiner new nodes would sensibly go into (the add palette's default). */
  selectionWantsChildren(): boolean {
    return (this.selectedCombiner()?.children.length ?? 2) < 2;
  }

  /** The selected node, when it is a combiner (not the root). */
  selectedCombiner(): SceneNode | null {
    const n = this.store.selection ? findNode(this.store.doc.root, this.store.selection) : null;
    return n && n.id !== this.store.doc.root.id && getOp(n.kind).category === 'combiner' ? n : null;
  }

  /**
   * Adds a node of `kind` where new nodes go, at the world point `at` (put in
   * its parent's frame, rounded to 0.01), or at its parent's origin when it
   * goes inside a combiner. Selects it.
   */
  addNode(kind: OpKind, at: Vec3 | null, into = this.selectionWantsChildren()): string | null {
    return this.place((doc, transform) => {
      const made = makeNode(doc, kind, undefined, transform);
      // A new primitive gets a colour of its own, not its neighbours', so it can be told from them.
      return getOp(kind).category === 'combiner' ? made : { ...made, material: { ...made.material, color: this.freshColor() } };
    }, at, into, `Add ${getOp(kind).label}`);
  }

  /**
   * Adds an imported mesh at the top of the scene, where the file's coordinates are the world's
   * (no recentring), selects it, and returns why it could not, or null.
   */
  addMesh(grid: MeshGrid): string | null {
    const doc = this.store.doc;
    if (getOp(doc.root.kind).category !== 'combiner') return `the scene's root is a ${getOp(doc.root.kind).label}, which holds no children`;
    const node = { ...makeMeshNode(doc, grid), material: { color: this.freshColor() } };
    const error = this.store.apply(`Import ${node.name}`, (d) => addNode(d, d.root.id, node));
    if (error !== null) return error;
    this.store.select(node.id);
    return null;
  }

  /** Adds an instance of a component of the document where new nodes go, as addNode does. */
  addInstance(componentId: string, at: Vec3 | null, into = this.selectionWantsChildren()): string | null {
    const name = findComponent(this.store.doc, componentId)?.name ?? 'component';
    return this.place((doc, transform) => {
      const made = makeInstance(doc, componentId, transform);
      return typeof made === 'string' ? null : made;
    }, at, into, `Add ${name}`);
  }

  /** Puts a node made for a place (its transform there) where new nodes go, selects it, and returns its id. */
  private place(make: (doc: SceneDocument, transform: Transform) => SceneNode | null, at: Vec3 | null, into: boolean, label: string): string | null {
    const doc = this.store.doc;
    const { parent, index } = this.insertionPoint(into);
    const inside = parent.id !== doc.root.id && parent.id === this.store.selection;
    let position: Vec3 = [0, 0, 0];
    if (at && !inside) {
      const m = worldMatrix(doc.root, parent.id, this.flatOf);
      const local = new Vector3(...at).applyMatrix4(m ? m.clone().invert() : new Matrix4());
      position = [round2(local.x), round2(local.y), round2(local.z)];
    }
    const made = make(doc, { position, rotation: [0, 0, 0], scale: 1 });
    if (!made) return null;
    // A 2D shape added where a 3D field goes comes extruded, so it shows at once.
    const wants3d = typecheckScene(doc).nodes.get(parent.id)?.core !== 'sdf2';
    const node = getOp(made.kind).category === 'primitive2d' && wants3d
      ? { ...made, modifiers: [{ kind: 'extrude' as const, params: defaultParams(getModifier('extrude')) }] }
      : made;
    if (this.store.apply(label, (d) => addNode(d, parent.id, node, index)) !== null) return null;
    this.store.select(node.id);
    return node.id;
  }

  /** The next colour of NEW_NODE_COLORS that no primitive of the scene has, or the next in turn. */
  private freshColor(): Vec3 {
    const used = new Set<string>();
    let primitives = 0;
    walk(this.store.doc.root, (n) => {
      if (getOp(n.kind).category === 'combiner') return;
      primitives++;
      used.add(n.material.color.map((c) => c.toFixed(3)).join(','));
    });
    const free = NEW_NODE_COLORS.find((c) => !used.has(c.map((x) => x.toFixed(3)).join(',')));
    return [...(free ?? NEW_NODE_COLORS[primitives % NEW_NODE_COLORS.length]!)] as Vec3;
  }

  deleteNode(id: string): void {
    const parent = findParent(this.store.doc.root, id);
    const name = findNode(this.store.doc.root, id)?.name ?? 'node';
    if (this.store.apply(`Delete ${name}`, (d) => deleteNode(d, id)) === null) this.store.select(parent?.id ?? null);
  }

  /** Deletes every selected node (not the root) as one undo step. */
  deleteSelection(): void {
    const ids = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (ids.length <= 1) {
      if (ids[0]) this.deleteNode(ids[0]);
      return;
    }
    const parent = findParent(this.store.doc.root, ids.at(-1)!);
    const error = this.store.apply(`Delete ${ids.length} nodes`, (d) => ids.reduce<EditResult>(
      (r, id) => (r.ok && findNode(r.doc.root, id) ? deleteNode(r.doc, id) : r), { ok: true, doc: d }));
    if (error === null) this.store.select(parent && findNode(this.store.doc.root, parent.id) ? parent.id : null);
  }

  /** Duplicates the selection next to itself and selects the copies; `key` lets a following move join the same undo step. */
  duplicateSelection(key: string | null = null): readonly string[] {
    const ids = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (ids.length === 0) return [];
    let made: readonly string[] = [];
    const what = ids.length === 1 ? findNode(this.store.doc.root, ids[0]!)?.name ?? 'node' : `${ids.length} nodes`;
    const error = this.store.apply(`Duplicate ${what}`, (d) => {
      const r = duplicateNodes(d, ids);
      if (r.ok) made = r.ids ?? [];
      return r;
    }, key);
    if (error !== null) return [];
    this.store.selectMany(made);
    return made;
  }

  /**
   * Puts the selected siblings into a new combiner where the first was, and
   * selects it: Ctrl+G makes a union; "Wrap in" any combiner.
   */
  groupSelection(kind: OpKind = 'union'): void {
    const ids = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (ids.length === 0) return;
    const op = getOp(kind);
    const group = makeNode(this.store.doc, kind, kind === 'union' ? 'Group' : op.label);
    const what = ids.length === 1 ? findNode(this.store.doc.root, ids[0]!)?.name ?? 'the node' : `${ids.length} nodes`;
    const label = kind === 'union' ? `Group ${what}` : `Wrap ${what} in ${op.label}`;
    if (this.store.apply(label, (d) => groupNodes(d, ids, group)) === null) this.store.select(group.id);
  }

  /**
   * The one-step boolean: a new combiner of `kind` takes `targetId`'s place,
   * with the target first and the `tools` after it (subtracted from it, or
   * intersected with it). The tools keep where they are in the world.
   */
  combineWith(kind: BooleanKind, targetId: string, tools: readonly string[]): string | null {
    const doc = this.store.doc;
    const target = findNode(doc.root, targetId);
    const moving = tools.filter((id) => id !== targetId && id !== doc.root.id);
    if (!target || moving.length === 0) return 'nothing to combine';
    for (const id of moving) {
      const n = findNode(doc.root, id);
      if (!n) return 'the selection has gone';
      if (findNode(n, targetId)) return `${target.name} is inside ${n.name}`;
      if (findNode(target, id)) return `${n.name} is inside ${target.name}`;
    }
    const op = getOp(kind);
    const group = makeNode(doc, kind, op.label);
    const names = moving.map((id) => findNode(doc.root, id)!.name).join(', ');
    const verb = kind.endsWith('ubtraction') ? `Subtract ${names} from ${target.name}` : `Intersect ${target.name} with ${names}`;
    const targetParent = findParent(doc.root, targetId);
    if (!targetParent) return 'the scene root cannot be combined';
    const newParentWorld = worldMatrix(doc.root, targetParent.id, this.flatOf) ?? new Matrix4();
    const error = this.store.apply(verb + (kind.startsWith('smooth') ? ' (smooth)' : ''), (d) => {
      const worlds = new Map(moving.map((id) => [id, worldMatrix(d.root, id, this.flatOf)]));
      let r = groupNodes(d, [targetId], group);
      for (const id of moving) {
        if (!r.ok) return r;
        r = moveNode(r.doc, id, group.id);
        const world = worlds.get(id);
        if (r.ok && world) r = setTransform(r.doc, id, transformFrom(newParentWorld.clone().invert().multiply(world)));
      }
      return r;
    });
    if (error !== null) return error;
    this.store.select(group.id);
    return null;
  }

  /** Adds a modifier (defaults) to the end of every selected node's stack, as one step. */
  addModifierToSelection(kind: string): void {
    const ids = this.store.selected;
    if (ids.length === 0) return;
    const label = `Add ${getModifier(kind).label}`;
    this.store.apply(label, (d) => ids.reduce<EditResult>((r, id) => (r.ok ? addModifier(r.doc, id, kind) : r), { ok: true, doc: d }));
  }

  /** Hides the selection, or shows it when all of it is hidden (H). */
  toggleHidden(ids: readonly string[] = this.store.selected): void {
    const doc = this.store.doc;
    const nodes = ids.filter((id) => id !== doc.root.id).map((id) => findNode(doc.root, id)).filter((n): n is SceneNode => n !== null);
    if (nodes.length === 0) return;
    const hide = !nodes.every((n) => n.hidden);
    const what = nodes.length === 1 ? nodes[0]!.name : `${nodes.length} nodes`;
    this.store.apply(`${hide ? 'Hide' : 'Show'} ${what}`, (d) => setHidden(d, nodes.map((n) => n.id), hide));
  }

  /** Shows every hidden node, as one step (Alt+H). */
  showAll(): void {
    const hidden: string[] = [];
    walk(this.store.doc.root, (n) => { if (n.hidden) hidden.push(n.id); });
    if (hidden.length > 0) this.store.apply('Show all', (d) => setHidden(d, hidden, false));
  }

  /** Shows only the selection (Shift+H); again, or with nothing selected, shows everything. */
  toggleSolo(): void {
    const sel = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    const same = sel.length === this.store.solo.length && sel.every((id) => this.store.solo.includes(id));
    this.store.setSolo(same ? [] : sel);
  }

  /** Pastes clipboard text holding copied nodes beside the selection; says why when the text is not nodes. */
  pasteNodes(text: string): boolean {
    const parsed = parseClipboard(text);
    if (!parsed.ok) {
      this.store.say({
        kind: 'error',
        text: text.includes('isoform-nodes') ? `Paste: ${parsed.error}` : 'Paste: the clipboard holds text, not Isoform nodes (copy nodes with Ctrl+C first)',
      });
      return false;
    }
    const { parent, index } = this.insertionPoint();
    const label = parsed.nodes.length === 1 ? `Paste ${parsed.nodes[0]!.name}` : `Paste ${parsed.nodes.length} nodes`;
    let pasted: readonly string[] = [];
    const error = this.store.apply(label, (d) => {
      const r = pasteParsed(d, parsed, parent.id, index);
      if (r.ok) pasted = r.ids ?? [];
      return r;
    });
    if (error === null) this.store.selectMany(pasted);
    return true;
  }

  /** Selects every child of the root (Ctrl+A). */
  selectAll(): void {
    this.store.selectMany(this.store.doc.root.children.map((c) => c.id));
  }
}

/** A node transform (position, XYZ degrees, uniform scale) from a matrix, rounded as drags round. */
export function transformFrom(m: Matrix4): Transform {
  const p = new Vector3(), q = new Quaternion(), s = new Vector3();
  m.decompose(p, q, s);
  const e = new Euler().setFromQuaternion(q, 'XYZ');
  const r = (v: number) => Math.round(v * 1e4) / 1e4 || 0;
  return {
    position: [r(p.x), r(p.y), r(p.z)],
    rotation: [r(MathUtils.radToDeg(e.x)), r(MathUtils.radToDeg(e.y)), r(MathUtils.radToDeg(e.z))],
    scale: r((s.x + s.y + s.z) / 3),
  };
}
