/**
 * The transform gizmo: three.js TransformControls on a proxy Object3D that
 * stands for the selected node, drawn by a WebGL overlay over the raymarched
 * viewport with the very camera the raymarcher uses. The proxy is never the
 * source of truth: it is placed from the document (the node's world matrix,
 * its ancestors' transforms composed), and a drag turns it back into the
 * node's local transform and applies that as one coalesced edit, so a drag is
 * one undo step and only repacks values (no pipeline build).
 *
 * W / E / R: move, rotate, scale (uniform); Q: local or world axes; hold Ctrl
 * while dragging to snap (0.1 units, 15 degrees, 0.1 scale steps).
 */
import { Euler, MathUtils, Matrix4, Object3D, Quaternion, Scene, Vector2, Vector3, WebGLRenderer } from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { dragNumbers, findNode, type SceneNode, type Transform } from '../../scene/index.ts';
import { h, roundDragged } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';
import type { ViewportCamera } from './viewport.ts';

export type GizmoMode = 'translate' | 'rotate' | 'scale';

const DEG = MathUtils.DEG2RAD;

/**
 * The matrix a node's transform stands for: T * R(XYZ) * S, the frame codegen
 * inverts. A flat (2D) frame uses x, y and the turn about Z only, as codegen does.
 */
export function localMatrix(t: Transform, flat = false, out = new Matrix4()): Matrix4 {
  const [rx, ry, rz] = flat ? [0, 0, t.rotation[2]] : t.rotation;
  const q = new Quaternion().setFromEuler(new Euler(rx * DEG, ry * DEG, rz * DEG, 'XYZ'));
  const position = flat ? new Vector3(t.position[0], t.position[1], 0) : new Vector3(...t.position);
  return out.compose(position, q, new Vector3(t.scale, t.scale, t.scale));
}

/** Whether a node's frame is 2D (the layout's `flat`: its output field is 2D). */
export type FlatOf = (id: string) => boolean;

/** A node's world matrix: its ancestors' transforms and its own, composed; null when it is not in the tree. */
export function worldMatrix(root: SceneNode, id: string, flatOf: FlatOf): Matrix4 | null {
  const path = pathTo(root, id);
  if (!path) return null;
  const m = new Matrix4();
  for (const n of path) m.multiply(localMatrix(n.transform, flatOf(n.id)));
  return m;
}

/** The chain of nodes from the root down to `id` (inclusive), or null when it is not in the tree. */
function pathTo(root: SceneNode, id: string): SceneNode[] | null {
  if (root.id === id) return [root];
  for (const c of root.children) {
    const p = pathTo(c, id);
    if (p) return [root, ...p];
  }
  return null;
}


export class Gizmo {
  private readonly renderer: WebGLRenderer | null;
  /** What the overlay draws (the parameter handles add theirs). */
  readonly scene = new Scene();
  private readonly proxy = new Object3D();
  readonly controls: TransformControls;
  private readonly parentWorld = new Matrix4();
  private readonly overlay: HTMLCanvasElement;
  private nodeId: string | null = null;
  private flat = false;
  private readonly buttons = new Map<GizmoMode, HTMLButtonElement>();
  private readonly spaceButton: HTMLButtonElement;
  /** Why there is no gizmo (no WebGL), or null. */
  readonly unavailable: string | null;

  /** `bar`: where the gizmo's mode buttons go (the viewport's overlay bar). */
  constructor(
    viewport: HTMLElement, bar: HTMLElement, events: HTMLElement,
    private readonly camera: ViewportCamera, private readonly store: Store, private readonly flatOf: FlatOf,
  ) {
    this.overlay = h('canvas', { class: 'gizmo-canvas', 'aria-hidden': 'true' });
    viewport.append(this.overlay);
    let renderer: WebGLRenderer | null = null;
    let unavailable: string | null = null;
    try {
      renderer = new WebGLRenderer({ canvas: this.overlay, alpha: true, antialias: true });
      renderer.setClearColor(0x000000, 0);
    } catch (e) {
      unavailable = `The transform gizmo needs WebGL, which this browser does not give (${(e as Error).message}); move nodes in the inspector.`;
    }
    this.renderer = renderer;
    this.unavailable = unavailable;

    this.controls = new TransformControls(camera.camera, events);
    this.controls.size = 0.9;
    this.scene.add(this.proxy, this.controls.getHelper());
    this.controls.addEventListener('dragging-changed', (e) => {
      camera.controls.enabled = !e.value;
      if (!e.value) {
        this.store.commit();
        this.sync();
      }
    });
    this.controls.addEventListener('objectChange', () => this.write());
    this.controls.addEventListener('change', () => this.render());

    const group = h('div', { class: 'gizmo-bar', role: 'toolbar', 'aria-label': 'Transform gizmo' });
    for (const [mode, label, key] of [['translate', 'Move', 'W'], ['rotate', 'Rotate', 'E'], ['scale', 'Scale', 'R']] as const) {
      const b = h('button', { class: 'gizmo-button', title: `${label} (${key})`, 'aria-pressed': 'false' }, label);
      b.addEventListener('click', () => this.setMode(mode));
      this.buttons.set(mode, b);
      group.append(b);
    }
    this.spaceButton = h('button', { class: 'gizmo-button', title: 'Local or world axes (Q)' }, 'World');
    this.spaceButton.addEventListener('click', () => this.toggleSpace());
    group.append(this.spaceButton);
    bar.prepend(group);
    if (!renderer) group.hidden = true;

    store.subscribe((e) => {
      if (e === 'selection' || e === 'document' || e === 'opened') this.sync();
    });
    window.addEventListener('keydown', (e) => this.snap(e.ctrlKey || e.metaKey));
    window.addEventListener('keyup', (e) => this.snap(e.ctrlKey || e.metaKey));
    this.setMode('translate');
    this.syncSpace();
    this.sync();
  }

  /** True while the pointer is over a gizmo handle or dragging one (a click there is not a pick). */
  get active(): boolean {
    return this.nodeId !== null && (this.controls.dragging || this.controls.axis !== null);
  }

  get mode(): GizmoMode {
    return this.controls.mode as GizmoMode;
  }

  setMode(mode: GizmoMode): void {
    this.controls.setMode(mode);
    for (const [m, b] of this.buttons) b.setAttribute('aria-pressed', String(m === mode));
    this.applyAxes();
    this.render();
  }

  toggleSpace(): void {
    this.controls.setSpace(this.controls.space === 'local' ? 'world' : 'local');
    this.syncSpace();
    this.render();
  }

  private syncSpace(): void {
    this.spaceButton.textContent = this.controls.space === 'local' ? 'Local' : 'World';
  }

  /** Cancels a drag in progress (Esc): the node goes back to where the drag started. */
  cancelDrag(): boolean {
    if (!this.controls.dragging) return false;
    this.controls.reset();
    return true;
  }

  private snap(on: boolean): void {
    this.controls.setTranslationSnap(on ? 0.1 : null);
    this.controls.setRotationSnap(on ? 15 * DEG : null);
    this.controls.setScaleSnap(on ? 0.1 : null);
  }

  /** Places the proxy on the selected node (unless a drag is writing it). */
  private sync(): void {
    if (this.controls.dragging) return;
    const doc = this.store.doc;
    const id = this.store.selection;
    // The root is the whole scene; it moves in the inspector, not with a gizmo in the middle of everything.
    const path = id && id !== doc.root.id ? pathTo(doc.root, id) : null;
    if (!path || !this.renderer) {
      this.nodeId = null;
      this.controls.detach();
      this.render();
      return;
    }
    const node = path.at(-1)!;
    this.nodeId = node.id;
    this.flat = this.flatOf(node.id);
    this.parentWorld.identity();
    for (const a of path.slice(0, -1)) this.parentWorld.multiply(localMatrix(a.transform, this.flatOf(a.id)));
    const world = this.parentWorld.clone().multiply(localMatrix(node.transform, this.flat));
    world.decompose(this.proxy.position, this.proxy.quaternion, this.proxy.scale);
    this.proxy.updateMatrixWorld(true);
    if (this.controls.object !== this.proxy) this.controls.attach(this.proxy);
    this.applyAxes();
    this.render();
  }

  /** 2D nodes move in their XY plane and turn about Z only. */
  private applyAxes(): void {
    const flat = this.flat && this.nodeId !== null;
    const rotate = this.controls.mode === 'rotate';
    this.controls.showX = !(flat && rotate);
    this.controls.showY = !(flat && rotate);
    this.controls.showZ = !flat || rotate;
  }

  /** Turns the dragged proxy back into the node's local transform, as one coalesced edit. */
  private write(): void {
    const id = this.nodeId;
    if (!id) return;
    const node = findNode(this.store.doc.root, id);
    if (!node) return;
    if (this.controls.mode === 'scale') {
      // Scale is uniform: the dragged axis sets all three.
      const s = this.proxy.scale;
      const axis = this.controls.axis ?? 'XYZ';
      const v = axis.startsWith('X') ? s.x : axis.startsWith('Y') ? s.y : axis.startsWith('Z') ? s.z : s.x;
      s.setScalar(v);
    }
    this.proxy.updateMatrix();
    const local = this.parentWorld.clone().invert().multiply(this.proxy.matrix);
    const p = new Vector3(), q = new Quaternion(), sc = new Vector3();
    local.decompose(p, q, sc);
    const e = new Euler().setFromQuaternion(q, 'XYZ');
    const old = node.transform;
    const scale = MathUtils.clamp(roundDragged((sc.x + sc.y + sc.z) / 3), 0.0001, 10000);
    const position: [number, number, number] = this.flat ? [roundDragged(p.x), roundDragged(p.y), old.position[2]] : [roundDragged(p.x), roundDragged(p.y), roundDragged(p.z)];
    const rotation: [number, number, number] = this.flat
      ? [old.rotation[0], old.rotation[1], roundDragged(e.z / DEG, 0.1)]
      : [roundDragged(e.x / DEG, 0.1), roundDragged(e.y / DEG, 0.1), roundDragged(e.z / DEG, 0.1)];
    const label = { translate: 'Move', rotate: 'Rotate', scale: 'Scale' }[this.controls.mode as GizmoMode];
    // Only what this mode moves, and only what moved: a number given by an expression goes through its
    // parameter (dragNumbers), so one that is not a single parameter refuses the drag only when it is dragged.
    const values: Record<string, number> = {};
    const put = (key: string, now: number, was: number) => { if (Math.abs(now - was) > 1e-9) values[key] = now; };
    if (this.controls.mode === 'translate') position.forEach((v, i) => put(`transform.position[${i}]`, v, old.position[i]!));
    else if (this.controls.mode === 'rotate') rotation.forEach((v, i) => put(`transform.rotation[${i}]`, v, old.rotation[i]!));
    else put('transform.scale', scale, old.scale);
    if (Object.keys(values).length === 0) return;
    const refused = this.store.apply(`${label} ${node.name}`, (d) => dragNumbers(d, id, values), `gizmo:${id}`);
    if (refused !== null) {
      this.controls.reset();
      this.onRefused?.(refused);
    }
  }

  /** Says why a drag was refused (the viewport's notice). */
  onRefused: ((why: string) => void) | null = null;

  /** After the viewport switched camera (perspective / orthographic): the handles take the new one. */
  followCamera(): void {
    this.controls.camera = this.camera.camera;
    this.render();
  }

  /** Draws the gizmo over the viewport at the canvas's size, with the raymarcher's camera. */
  render(): void {
    const r = this.renderer;
    if (!r) return;
    const w = this.overlay.clientWidth, hgt = this.overlay.clientHeight;
    if (w < 1 || hgt < 1) return;
    r.setPixelRatio(window.devicePixelRatio || 1);
    const size = r.getSize(new Vector2());
    if (size.x !== w || size.y !== hgt) r.setSize(w, hgt, false);
    r.render(this.scene, this.camera.camera);
  }
}
