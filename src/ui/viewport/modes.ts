/**
 * Two short-lived viewport modes a command starts:
 * - moving: after Shift+D the copies follow the pointer in the view plane
 *   until a click (or Enter, or any other key) puts them down; Esc puts them
 *   back where the originals are. The duplicate and the move are one undo step.
 * - picking the other node of a one-step boolean ("Subtract from…"): the
 *   next node selected, in the viewport or the tree, gets the combiner.
 * A strip over the viewport says which mode is on and how to leave it; another
 * says when a solo view is on (Shift+H), with a way out.
 */
import { Matrix4, Plane, Vector3 } from 'three';
import { findNode, findParent, setTransform, type EditResult } from '../../scene/index.ts';
import { h } from '../dom.ts';
import { worldMatrix, type FlatOf } from './gizmo.ts';
import { pointerRay } from './overlay.ts';
import type { BooleanKind, NodeActions } from '../commands/nodeActions.ts';
import type { Store } from '../pipeline/store.ts';
import type { ViewportCamera } from './viewport.ts';

type Vec3 = [number, number, number];

interface Moving {
  readonly key: string;
  readonly ids: readonly string[];
  /** Each copy's world position, its parent's world matrix inverse and its local position at the start. */
  readonly start: ReadonlyMap<string, { world: Vector3; parentInverse: Matrix4; local: Vec3 }>;
  from: { x: number; y: number } | null;
}

let moves = 0;

export class ViewportModes {
  private moving: Moving | null = null;
  private boolean: { kind: BooleanKind; tools: readonly string[] } | null = null;
  private readonly banner = h('div', { class: 'mode-banner', role: 'status', hidden: '' });

  constructor(
    private readonly store: Store, private readonly nodes: NodeActions, private readonly viewport: HTMLElement,
    private readonly camera: ViewportCamera, private readonly flatOf: FlatOf,
  ) {
    viewport.append(this.banner);
    window.addEventListener('pointermove', (e) => this.onMove(e));
    // Capture: the click that puts the copies down is not also a pick or an orbit.
    window.addEventListener('pointerdown', (e) => {
      if (!this.moving) return;
      e.stopPropagation();
      e.preventDefault();
      this.confirm();
    }, { capture: true });
    // Capture, before the tree or a field sees it: Esc puts moving copies back, Enter puts them down,
    // any other key puts them down and then does what it does.
    window.addEventListener('keydown', (e) => {
      if (!this.moving || ['Shift', 'Control', 'Alt', 'Meta'].includes(e.key)) return;
      if (e.key === 'Escape' || e.key === 'Enter') {
        e.preventDefault();
        e.stopPropagation();
        if (e.key === 'Escape') this.cancel();
      }
      this.confirm();
    }, { capture: true });
    store.subscribe((e) => {
      if (e === 'selection') this.onSelection();
      if (e === 'opened') this.cancel();
    });
  }

  get active(): boolean {
    return this.moving !== null || this.boolean !== null;
  }

  get isMoving(): boolean {
    return this.moving !== null;
  }

  /** Duplicates the selection and starts moving the copies. */
  duplicateAndMove(): void {
    this.cancel();
    const key = `duplicate-move:${++moves}`;
    const ids = this.nodes.duplicateSelection(key);
    if (ids.length === 0) return;
    const doc = this.store.doc;
    const start = new Map<string, { world: Vector3; parentInverse: Matrix4; local: Vec3 }>();
    for (const id of ids) {
      const node = findNode(doc.root, id);
      const parent = findParent(doc.root, id);
      const world = worldMatrix(doc.root, id, this.flatOf);
      const parentWorld = parent ? worldMatrix(doc.root, parent.id, this.flatOf) : null;
      if (!node || !world) continue;
      start.set(id, {
        world: new Vector3().setFromMatrixPosition(world),
        parentInverse: (parentWorld ?? new Matrix4()).clone().invert(),
        local: [...node.transform.position] as Vec3,
      });
    }
    this.moving = { key, ids, start, from: null };
    this.show(`Moving ${ids.length === 1 ? findNode(doc.root, ids[0]!)?.name ?? 'the copy' : `${ids.length} copies`}: click to put down · Esc leaves it on the original`);
  }

  /** Starts a one-step boolean: the next node selected is the one the selection is cut from or intersected with. */
  startBoolean(kind: BooleanKind): void {
    this.cancel();
    const tools = this.store.selected.filter((id) => id !== this.store.doc.root.id);
    if (tools.length === 0) return;
    this.boolean = { kind, tools };
    const names = tools.map((id) => findNode(this.store.doc.root, id)?.name ?? id).join(', ');
    const what = kind.endsWith('ubtraction') ? `to subtract ${names} from` : `to intersect ${names} with`;
    this.show(`Click the node ${what}, in the viewport or the tree · Esc cancels`);
  }

  /** Leaves any mode: a move puts the copies back on the originals. Returns whether one was on. */
  cancel(): boolean {
    const was = this.active;
    if (this.moving) {
      const m = this.moving;
      this.moving = null;
      this.store.apply('Move copy', (d) => m.ids.reduce<EditResult>((r, id) => {
        const s = m.start.get(id);
        return r.ok && s && findNode(r.doc.root, id) ? setTransform(r.doc, id, { position: s.local }) : r;
      }, { ok: true, doc: d }), m.key);
      this.store.commit();
    }
    this.boolean = null;
    this.show(null);
    return was;
  }

  /** Puts moving copies down where they are. */
  confirm(): void {
    if (!this.moving) return;
    this.moving = null;
    this.store.commit();
    this.show(null);
  }

  private show(text: string | null): void {
    this.banner.hidden = text === null;
    this.banner.textContent = text ?? '';
  }

  private onSelection(): void {
    const b = this.boolean;
    const target = this.store.selection;
    if (!b || !target || this.store.selected.length !== 1 || b.tools.includes(target)) return;
    this.boolean = null;
    this.show(null);
    this.nodes.combineWith(b.kind, target, b.tools);
  }

  /** The copies follow the pointer in the plane through the first of them that faces the camera. */
  private onMove(e: PointerEvent): void {
    const m = this.moving;
    if (!m) return;
    const rect = this.viewport.getBoundingClientRect();
    const inside = e.clientX >= rect.left && e.clientX <= rect.right && e.clientY >= rect.top && e.clientY <= rect.bottom;
    if (!inside) return;
    if (!m.from) {
      m.from = { x: e.clientX, y: e.clientY };
      return;
    }
    const first = m.start.get(m.ids[0]!);
    if (!first) return;
    // Both pointer rays meet the plane through the first copy that faces the camera: their points' difference is the move.
    const cam = this.camera.camera;
    cam.updateMatrixWorld();
    const facing = new Vector3().setFromMatrixColumn(cam.matrixWorld, 2);
    const plane = new Plane().setFromNormalAndCoplanarPoint(facing, first.world);
    const from = pointerRay(m.from.x, m.from.y, cam, this.viewport).intersectPlane(plane, new Vector3());
    const to = pointerRay(e.clientX, e.clientY, cam, this.viewport).intersectPlane(plane, new Vector3());
    if (!from || !to) return;
    const delta = to.sub(from);
    const r2 = (v: number) => Math.round(v * 100) / 100 || 0;
    this.store.apply('Move copy', (d) => m.ids.reduce<EditResult>((r, id) => {
      const s = m.start.get(id);
      if (!r.ok || !s || !findNode(r.doc.root, id)) return r;
      const local = s.world.clone().add(delta).applyMatrix4(s.parentInverse);
      return setTransform(r.doc, id, { position: [r2(local.x), r2(local.y), r2(local.z)] });
    }, { ok: true, doc: d }), m.key);
  }

  private soloBanner: HTMLElement | null = null;

  /** The strip that says a solo view is on, with a way out. */
  showSolo(): void {
    const solo = this.store.solo;
    if (!this.soloBanner) {
      const leave = h('button', { class: 'button small' }, 'Show all');
      leave.addEventListener('click', () => this.store.setSolo([]));
      this.soloBanner = h('div', { class: 'solo-banner', role: 'status' }, h('span', {}), leave);
      this.viewport.append(this.soloBanner);
    }
    this.soloBanner.hidden = solo.length === 0;
    if (solo.length === 0) return;
    // Runs on every edit: touch the DOM only when the text changes.
    const text = `Solo: ${solo.map((id) => findNode(this.store.doc.root, id)?.name ?? id).join(', ')} (Shift+H to leave)`;
    const label = this.soloBanner.firstElementChild!;
    if (label.textContent !== text) label.textContent = text;
  }
}
