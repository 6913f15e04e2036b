/**
 * Parameter handles in the viewport: the dots the ops declare
 * (src/ops/handles.ts) for the selected node and its modifiers, drawn in the
 * gizmo's WebGL overlay with the raymarcher's camera. Dragging one writes its
 * parameter as one coalesced edit (one undo step, values only: no pipeline
 * build). A linear handle follows the pointer along its line, an angle handle
 * around its circle (unwrapped, so a twist can pass a full turn), a point
 * handle in the plane facing the camera. Hold Ctrl to snap (0.05 units, 5°).
 */
import {
  BufferGeometry, CanvasTexture, Float32BufferAttribute, Group, Line, LineBasicMaterial, Matrix4, Plane, Ray, Sprite, SpriteMaterial, Vector2,
  Vector3, type Camera,
} from 'three';
import {
  expandHandles, findParam, getModifier, getOp, handleCircle, handleCurrent, handleLine, handlePoint, handleValue, modifierHandles, opHandles,
  type HandleDecl, type HandleVec, type ParamDecl, type ParamValues,
} from '../../ops/index.ts';
import { dragNumbers, findNode, setModifierParam, setParam, type SceneNode } from '../../scene/index.ts';
import { nearestOnScreen, pointerRay, toScreen } from './overlay.ts';
import { deletePathPoint } from './pathPoints.ts';
import { h, roundDragged } from '../dom.ts';
import { worldMatrix, type FlatOf } from './gizmo.ts';
import type { Store } from '../pipeline/store.ts';

/** One handle of the selected node: its declaration, which modifier it belongs to (null: the node's own) and where it is. */
export interface LiveHandle {
  readonly decl: HandleDecl;
  readonly modifier: number | null;
  readonly paramDecl: ParamDecl;
  /** World position. */
  readonly world: Vector3;
  /** The guide drawn with it (world points of a polyline): the line it slides on up to it, or the dial's arc. */
  readonly guide: readonly Vector3[];
  readonly label: string;
}

/** What `screenPoints` reports for each handle (test hooks and benchmarks drive drags with it). */
export interface HandleOnScreen {
  readonly param: string;
  readonly component: number | null;
  readonly modifier: number | null;
  readonly label: string;
  readonly x: number;
  readonly y: number;
}

const HIT_PX = 10;
const COLOR = 0xffd54a;
const MODIFIER_COLOR = 0x5ad1ff;

function dotTexture(): CanvasTexture | null {
  const c = document.createElement('canvas');
  c.width = c.height = 32;
  const g = c.getContext('2d');
  if (!g) return null;
  g.beginPath();
  g.arc(16, 16, 11, 0, Math.PI * 2);
  g.fillStyle = '#fff';
  g.fill();
  g.lineWidth = 4;
  g.strokeStyle = '#111';
  g.stroke();
  return new CanvasTexture(c);
}

/**
 * The guide of a handle in the node's frame: a linear handle's line from its
 * origin, a dial's spoke at zero and its arc round to the value (a full turn
 * at most; past that the ring is closed).
 */
function guideOf(decl: HandleDecl, params: ParamValues): HandleVec[] {
  if (decl.type === 'point') return [];
  if (decl.type === 'linear') return [handleLine(decl, params).origin, handlePoint(decl, params)];
  const c = handleCircle(decl, params);
  const turn = Math.max(-2 * Math.PI, Math.min(2 * Math.PI, (handleCurrent(decl, params) as number) * (decl.per ?? 1) * Math.PI / 180));
  const at = (a: number): HandleVec => [0, 1, 2].map((i) => c.origin[i]! + c.radius * (c.from[i]! * Math.cos(a) + c.toward[i]! * Math.sin(a))) as unknown as HandleVec;
  const steps = Math.max(2, Math.ceil(Math.abs(turn) / 0.1));
  return [c.origin, at(0), ...Array.from({ length: steps }, (_, k) => at((turn * (k + 1)) / steps))];
}

export class ParamHandles {
  private readonly group = new Group();
  private readonly texture = dotTexture();
  private live: LiveHandle[] = [];
  private sprites: Sprite[] = [];
  private hovered = -1;
  private drag: {
    index: number; handle: LiveHandle; nodeId: string; start: ParamValues; inverse: Matrix4; flat: boolean;
    lastRaw: number; value: number; pointerId: number;
  } | null = null;
  private readonly label: HTMLElement;

  constructor(
    private readonly viewport: HTMLElement,
    private readonly canvas: HTMLElement,
    /** The viewport's camera (it changes with the projection). */
    private readonly cameraOf: () => Camera,
    private readonly store: Store,
    private readonly flatOf: FlatOf,
    scene: { add(o: Group): void },
    private readonly redraw: () => void,
    /** Whether the transform gizmo has the pointer (its handles win over ours only when ours are not under it). */
    private readonly gizmoDragging: () => boolean,
  ) {
    scene.add(this.group);
    this.label = h('div', { class: 'handle-label', hidden: '' });
    viewport.append(this.label);
    store.subscribe((e) => {
      if (e === 'selection' || e === 'document' || e === 'opened') this.sync();
    });
    // Capture on the viewport: a press on a handle never reaches the canvas (no pick, no orbit, no gizmo).
    viewport.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true });
    viewport.addEventListener('pointermove', (e) => this.onMove(e));
    viewport.addEventListener('pointerup', (e) => this.onUp(e));
    viewport.addEventListener('pointercancel', (e) => this.onUp(e, true));
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.drag) {
        e.stopImmediatePropagation();
        this.cancel();
      }
    }, { capture: true });
    this.sync();
  }

  /** Told when a drag starts and ends (the editor draws at a lower resolution meanwhile). */
  onDragging: ((on: boolean) => void) | null = null;

  /** True while a handle is dragged. */
  get dragging(): boolean {
    return this.drag !== null;
  }

  /** The selected node's handles where they are on screen (client coordinates). */
  screenPoints(): HandleOnScreen[] {
    return this.live.map((l) => {
      const s = this.toScreen(l.world);
      return {
        param: l.decl.param, component: l.decl.type === 'linear' ? l.decl.component ?? null : null, modifier: l.modifier, label: l.label, x: s.x, y: s.y,
      };
    });
  }

  /** Rebuilds the handles of the selected node from the document (not during a drag, which moves its own). */
  sync(): void {
    // During a drag, write() moves the dragged handle and draws once per step.
    if (this.drag) return;
    const doc = this.store.doc;
    const id = this.store.selection;
    const node = id ? findNode(doc.root, id) : null;
    this.live = node && node.id !== doc.root.id ? this.handlesOf(node) : [];
    // The handles may be others now (a point deleted): what was hovered is gone.
    this.hovered = -1;
    this.label.hidden = true;
    this.build();
  }

  private handlesOf(node: SceneNode): LiveHandle[] {
    const m = worldMatrix(this.store.doc.root, node.id, this.flatOf);
    if (!m) return [];
    const out: LiveHandle[] = [];
    const add = (decl: HandleDecl, params: ParamValues, decls: readonly ParamDecl[], modifier: number | null, owner: string) => {
      if (decl.visible && !decl.visible(params)) return;
      const paramDecl = findParam({ params: decls }, decl.param);
      if (!paramDecl) return;
      const component = decl.type === 'linear' && decl.component !== undefined ? ` ${'XYZ'[decl.component]}`
        : decl.type === 'point' && decl.item !== undefined ? ` ${decl.item + 1}` : '';
      out.push({
        decl, modifier, paramDecl, label: `${owner}${paramDecl.label}${component}`,
        world: new Vector3(...handlePoint(decl, params)).applyMatrix4(m),
        guide: guideOf(decl, params).map((p) => new Vector3(...p).applyMatrix4(m)),
      });
    };
    const op = getOp(node.kind);
    for (const d of expandHandles(opHandles[node.kind] ?? [], node.params)) add(d, node.params, op.params, null, '');
    node.modifiers.forEach((entry, i) => {
      const mod = getModifier(entry.kind);
      for (const d of expandHandles(modifierHandles[entry.kind] ?? [], entry.params)) add(d, entry.params, mod.params, i, `${mod.label}: `);
    });
    return out;
  }

  private build(): void {
    for (const o of [...this.group.children] as (Sprite | Line)[]) {
      this.group.remove(o);
      // Sprites share one geometry; lines own theirs.
      if (o instanceof Line) o.geometry.dispose();
      (o.material as SpriteMaterial | LineBasicMaterial).dispose();
    }
    this.sprites = this.live.map((l) => {
      const s = new Sprite(new SpriteMaterial({
        map: this.texture, color: l.modifier === null ? COLOR : MODIFIER_COLOR, sizeAttenuation: false, depthTest: false, depthWrite: false, transparent: true,
      }));
      s.renderOrder = 20;
      this.group.add(s);
      return s;
    });
    for (const l of this.live) {
      const line = new Line(new BufferGeometry(), new LineBasicMaterial({
        color: l.modifier === null ? COLOR : MODIFIER_COLOR, depthTest: false, depthWrite: false, transparent: true, opacity: 0.7,
      }));
      line.renderOrder = 19;
      this.group.add(line);
    }
    this.place();
  }

  /** Puts the sprites and guide lines where the live handles are. */
  private place(): void {
    const lines = this.group.children.filter((o): o is Line => o instanceof Line);
    this.live.forEach((l, i) => {
      const s = this.sprites[i]!;
      s.position.copy(l.world);
      const size = i === this.hovered || this.drag?.index === i ? 0.03 : 0.022;
      s.scale.set(size, size, 1);
      const line = lines[i];
      if (line) {
        line.geometry.setAttribute('position', new Float32BufferAttribute(l.guide.flatMap((p) => p.toArray()), 3));
        line.visible = l.guide.length > 1;
      }
    });
    this.redraw();
  }

  private toScreen(p: Vector3): Vector2 {
    return toScreen(p, this.cameraOf(), this.canvas);
  }

  /** The handle under a client point, or -1. */
  private hit(x: number, y: number): number {
    return nearestOnScreen(this.live.map((l) => l.world), x, y, HIT_PX, this.cameraOf(), this.canvas);
  }

  /** The pointer's ray in world space. */
  private ray(x: number, y: number): Ray {
    return pointerRay(x, y, this.cameraOf(), this.canvas);
  }

  private onDown(e: PointerEvent): void {
    if (e.button !== 0 || this.gizmoDragging() || !(e.target instanceof Node) || !this.canvas.contains(e.target)) return;
    const i = this.hit(e.clientX, e.clientY);
    if (i < 0) return;
    e.stopPropagation();
    e.preventDefault();
    const handle = this.live[i]!;
    const nodeId = this.store.selection!;
    // Alt+click on a point of a path deletes it.
    if (e.altKey && handle.decl.type === 'point' && handle.decl.item !== undefined) {
      const refused = deletePathPoint(this.store, nodeId, handle.modifier, handle.decl.param, handle.decl.item);
      if (refused !== null) this.onRefused?.(refused);
      return;
    }
    const node = findNode(this.store.doc.root, nodeId)!;
    const start = handle.modifier === null ? node.params : node.modifiers[handle.modifier]!.params;
    const m = worldMatrix(this.store.doc.root, nodeId, this.flatOf)!;
    const current = handleCurrent(handle.decl, start);
    const raw = typeof current === 'number' ? current : 0;
    this.drag = { index: i, handle, nodeId, start, inverse: m.clone().invert(), flat: this.flatOf(nodeId), lastRaw: raw, value: raw, pointerId: e.pointerId };
    this.viewport.setPointerCapture(e.pointerId);
    this.onDragging?.(true);
    this.showLabel(handle, current, e);
    this.place();
  }

  private onMove(e: PointerEvent): void {
    const d = this.drag;
    if (!d) {
      if (e.buttons !== 0) return;
      const i = e.target instanceof Node && this.canvas.contains(e.target) ? this.hit(e.clientX, e.clientY) : -1;
      if (i !== this.hovered) {
        this.hovered = i;
        this.canvas.style.cursor = i >= 0 ? 'grab' : '';
        if (i >= 0) this.showLabel(this.live[i]!, this.currentValue(this.live[i]!), e);
        else this.label.hidden = true;
        this.place();
      }
      return;
    }
    if (e.pointerId !== d.pointerId) return;
    const value = this.valueAt(d, e.clientX, e.clientY, e.ctrlKey || e.metaKey);
    if (value === null) return;
    this.write(d, value);
    this.showLabel(d.handle, value, e);
  }

  private onUp(e: PointerEvent, cancelled = false): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointerId) return;
    e.stopPropagation();
    if (cancelled) this.cancel();
    else this.finish();
  }

  private finish(): void {
    const d = this.drag;
    if (!d) return;
    if (this.viewport.hasPointerCapture(d.pointerId)) this.viewport.releasePointerCapture(d.pointerId);
    this.drag = null;
    this.onDragging?.(false);
    this.label.hidden = true;
    this.store.commit();
    this.sync();
  }

  /** Esc or a cancelled pointer: the parameter goes back to where the drag started. */
  cancel(): void {
    const d = this.drag;
    if (!d) return;
    const v = handleCurrent(d.handle.decl, d.start);
    this.write(d, v);
    this.finish();
  }

  private currentValue(l: LiveHandle): number | HandleVec {
    const node = findNode(this.store.doc.root, this.store.selection ?? '');
    const params = node ? (l.modifier === null ? node.params : node.modifiers[l.modifier]?.params) : null;
    return params ? handleCurrent(l.decl, params) : 0;
  }

  /** The value the handle takes with the pointer at a client point, or null when its line is end-on to the view. */
  private valueAt(d: NonNullable<ParamHandles['drag']>, x: number, y: number, snap: boolean): number | HandleVec | null {
    const world = this.ray(x, y);
    const local = world.clone().applyMatrix4(d.inverse);
    local.direction.normalize();
    const decl = d.handle.decl;
    let q: Vector3 | null = null;
    if (decl.type === 'linear') {
      const { origin, direction } = handleLine(decl, d.start);
      const o = new Vector3(...origin), dir = new Vector3(...direction);
      // The point of the handle's line nearest the pointer's ray.
      const w0 = o.clone().sub(local.origin);
      const b = dir.dot(local.direction), dd = dir.dot(w0), ee = local.direction.dot(w0);
      const denom = 1 - b * b;
      if (denom < 1e-6) return null;
      q = o.addScaledVector(dir, (b * ee - dd) / denom);
    } else if (decl.type === 'angle') {
      const c = handleCircle(decl, d.start);
      const plane = new Plane().setFromNormalAndCoplanarPoint(new Vector3(...c.normal), new Vector3(...c.origin));
      q = local.intersectPlane(plane, new Vector3());
    } else {
      // A point moves in the plane through it facing the camera (the node's XY plane for a 2D node).
      const at = new Vector3(...handlePoint(decl, d.start));
      const facing = d.flat ? new Vector3(0, 0, 1) : local.direction.clone().negate();
      q = local.intersectPlane(new Plane().setFromNormalAndCoplanarPoint(facing, at), new Vector3());
    }
    if (!q) return null;
    const raw = handleValue(decl, d.start, [q.x, q.y, q.z]);
    if (typeof raw !== 'number') {
      const step = snap ? 0.05 : 1e-3;
      return raw.map((v) => roundDragged(v, step)) as unknown as HandleVec;
    }
    let value = raw;
    if (decl.type === 'angle') {
      // Unwrap: follow the pointer across ±180° so a dial can turn past a full turn.
      const period = 360 / (decl.per ?? 1);
      let delta = raw - d.lastRaw;
      delta -= Math.round(delta / period) * period;
      d.lastRaw = raw;
      d.value += delta;
      value = d.value;
    }
    const step = snap ? (decl.type === 'angle' ? 5 : 0.05) : decl.type === 'angle' ? 0.1 : 1e-3;
    value = Math.round(value / step) * step;
    const pd = d.handle.paramDecl;
    if (pd.type === 'float' || pd.type === 'vec3') value = Math.min(pd.max ?? Infinity, Math.max(pd.min ?? -Infinity, value));
    return roundDragged(value, decl.type === 'angle' ? 0.1 : 1e-3);
  }

  private write(d: NonNullable<ParamHandles['drag']>, value: number | HandleVec): void {
    const decl = d.handle.decl;
    const node = findNode(this.store.doc.root, d.nodeId);
    if (!node) return;
    const params = d.handle.modifier === null ? node.params : node.modifiers[d.handle.modifier]?.params;
    if (!params) return;
    // The numbers the handle moves, by path: through their parameter where an expression gives them (dragNumbers).
    const m = d.handle.modifier;
    const base = `${m === null ? '' : `modifiers[${m}].`}params.${decl.param}`;
    const values: Record<string, number> = {};
    const current = params[decl.param];
    // One point of a list (a path): the list with it moved; points take no expressions.
    const item = decl.type === 'point' ? decl.item : undefined;
    const listed = item === undefined ? null : (current as readonly HandleVec[]).map((q, i) => (i === item ? value as HandleVec : q));
    if (typeof value === 'number') {
      if (decl.type === 'linear' && decl.component !== undefined) values[`${base}[${decl.component}]`] = value;
      else values[base] = value;
    } else if (listed === null) (value as readonly number[]).forEach((v, i) => { if (Array.isArray(current) && current[i] !== v) values[`${base}[${i}]`] = v; });
    const key = m === null ? decl.param : `m${m}.${decl.param}`;
    const label = `Drag ${node.name} ${d.handle.label}`;
    const refused = this.store.apply(label, (doc) => (listed === null ? dragNumbers(doc, d.nodeId, values)
      : m === null ? setParam(doc, d.nodeId, decl.param, listed) : setModifierParam(doc, d.nodeId, m, decl.param, listed)), `handle:${d.nodeId}:${key}`);
    if (refused !== null) this.onRefused?.(refused);
    // Follow the value: the handle moves with it (the document event rebuilt nothing while dragging).
    const updated = findNode(this.store.doc.root, d.nodeId);
    if (updated) {
      const fresh = this.handlesOf(updated);
      const same = fresh.find((f) => f.modifier === m && (f.decl === decl
        || (f.decl.type === 'point' && decl.type === 'point' && f.decl.param === decl.param && f.decl.item !== undefined && f.decl.item === decl.item)));
      if (same) this.live[d.index] = same;
      this.place();
    }
  }

  /** Says why a drag was refused (the viewport's notice). */
  onRefused: ((why: string) => void) | null = null;

  private showLabel(l: LiveHandle, value: number | HandleVec, e: { clientX: number; clientY: number }): void {
    const rect = this.viewport.getBoundingClientRect();
    const text = typeof value === 'number'
      ? `${value.toFixed(3).replace(/\.?0+$/, '')}${l.paramDecl.type === 'float' && l.paramDecl.unit === 'degrees' ? '°' : ''}`
      : value.map((v) => v.toFixed(2)).join(', ');
    this.label.textContent = `${l.label}: ${text}`;
    this.label.style.left = `${e.clientX - rect.left + 14}px`;
    this.label.style.top = `${e.clientY - rect.top + 10}px`;
    this.label.hidden = false;
  }
}
