/**
 * Handles for what lights and inspects the scene rather than for a node: the
 * key light's direction (a sun on a sphere round the view's target, shown
 * while the Render panel is open) and the distance slice's plane (shown in
 * the slice view: a dot on the plane moves it along its normal, a dot at the
 * tip of the normal tilts it to any orientation). Drawn in the gizmo's WebGL
 * overlay like the parameter handles, and caught before them.
 *
 * A light drag is one coalesced document edit (one undo step, values only);
 * the slice plane is view state, not in the document. Esc puts either back.
 */
import {
  BufferGeometry, CanvasTexture, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Plane, Ray, Sprite, SpriteMaterial, Vector2, Vector3,
  type Camera,
} from 'three';
import { nearestOnScreen, pointerRay, toScreen } from './overlay.ts';
import { h } from '../dom.ts';

export type Vec3 = [number, number, number];

/** One view handle: where it is, what it draws, and what a drag to a pointer ray does. */
export interface ViewHandle {
  readonly id: 'light' | 'slice-offset' | 'slice-tilt';
  readonly label: string;
  readonly color: number;
  /** World position, or null while hidden. */
  position(): Vector3 | null;
  /** Polylines drawn with it (world points). */
  guides(): Vector3[][];
  /** Starts a drag: returns what moves it to a ray, what a finished drag commits, and what Esc restores. */
  begin(): { to(ray: Ray, camera: Camera): string; commit(): void; cancel(): void };
}

const HIT_PX = 11;

function sunTexture(): CanvasTexture | null {
  const c = document.createElement('canvas');
  c.width = c.height = 40;
  const g = c.getContext('2d');
  if (!g) return null;
  g.strokeStyle = '#111';
  g.lineWidth = 3;
  for (let i = 0; i < 8; i++) {
    const a = (i / 8) * Math.PI * 2;
    g.beginPath();
    g.moveTo(20 + Math.cos(a) * 11, 20 + Math.sin(a) * 11);
    g.lineTo(20 + Math.cos(a) * 18, 20 + Math.sin(a) * 18);
    g.stroke();
  }
  g.beginPath();
  g.arc(20, 20, 9, 0, Math.PI * 2);
  g.fillStyle = '#fff';
  g.fill();
  g.stroke();
  return new CanvasTexture(c);
}

/** Where a ray meets a sphere (the near side), or the point of the sphere nearest the ray when it misses. */
export function raySphere(ray: Ray, centre: Vector3, radius: number): Vector3 {
  const oc = ray.origin.clone().sub(centre);
  const b = oc.dot(ray.direction);
  const disc = b * b - (oc.lengthSq() - radius * radius);
  if (disc >= 0) {
    const t = -b - Math.sqrt(disc);
    if (t > 0) return ray.at(t, new Vector3());
  }
  const closest = ray.closestPointToPoint(centre, new Vector3());
  return closest.sub(centre).setLength(radius).add(centre);
}

export class ViewHandles {
  private readonly group = new Group();
  private readonly sun = sunTexture();
  private handles: ViewHandle[] = [];
  private sprites: Sprite[] = [];
  private lines: LineSegments[] = [];
  private hovered = -1;
  private drag: { index: number; pointerId: number; session: ReturnType<ViewHandle['begin']> } | null = null;
  private readonly label: HTMLElement;

  /** Told when a drag starts and ends (the editor draws at a lower resolution meanwhile). */
  onDragging: ((on: boolean) => void) | null = null;

  constructor(
    private readonly viewport: HTMLElement,
    private readonly canvas: HTMLElement,
    private readonly cameraOf: () => Camera,
    scene: { add(o: Group): void },
    private readonly redraw: () => void,
  ) {
    scene.add(this.group);
    this.label = h('div', { class: 'handle-label', hidden: '' });
    viewport.append(this.label);
    viewport.addEventListener('pointerdown', (e) => this.onDown(e), { capture: true });
    viewport.addEventListener('pointermove', (e) => this.onMove(e));
    viewport.addEventListener('pointerup', (e) => this.onUp(e));
    viewport.addEventListener('pointercancel', (e) => this.onUp(e, true));
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.drag) {
        e.stopImmediatePropagation();
        this.end(true);
      }
    }, { capture: true });
  }

  /** Replaces the handles shown (the app passes those its panels and view call for). */
  set(handles: ViewHandle[]): void {
    if (this.drag) return;
    this.handles = handles;
    this.hovered = -1;
    for (const o of [...this.group.children] as (Sprite | LineSegments)[]) {
      this.group.remove(o);
      if (o instanceof LineSegments) o.geometry.dispose();
      (o.material as SpriteMaterial | LineBasicMaterial).dispose();
    }
    this.sprites = handles.map((hd) => {
      const s = new Sprite(new SpriteMaterial({ map: this.sun, color: hd.color, sizeAttenuation: false, depthTest: false, depthWrite: false, transparent: true }));
      s.renderOrder = 22;
      this.group.add(s);
      return s;
    });
    this.lines = handles.map(() => {
      const l = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ color: 0xffffff, depthTest: false, depthWrite: false, transparent: true, opacity: 0.75 }));
      l.renderOrder = 21;
      this.group.add(l);
      return l;
    });
    this.place();
  }

  /** True while a view handle is dragged. */
  get dragging(): boolean {
    return this.drag !== null;
  }

  /** Each shown handle's id and client position (tests drive drags with it). */
  screenPoints(): { id: string; x: number; y: number }[] {
    return this.handles.flatMap((hd) => {
      const p = hd.position();
      if (!p) return [];
      const s = this.toScreen(p);
      return [{ id: hd.id, x: s.x, y: s.y }];
    });
  }

  /** Moves the sprites and guides to where the handles are now (after a camera move or an edit). */
  place(): void {
    this.handles.forEach((hd, i) => {
      const p = hd.position();
      const s = this.sprites[i]!, line = this.lines[i]!;
      s.visible = p !== null;
      if (p) s.position.copy(p);
      const size = i === this.hovered || this.drag?.index === i ? 0.05 : 0.038;
      s.scale.set(size, size, 1);
      // One segments object per handle: each polyline as pairs of points.
      const pts = p ? hd.guides().flatMap((g) => g.slice(1).flatMap((v, k) => [g[k]!, v])) : [];
      line.geometry.setAttribute('position', new Float32BufferAttribute(pts.flatMap((v) => v.toArray()), 3));
      line.visible = pts.length > 1;
    });
    this.redraw();
  }

  private toScreen(p: Vector3): Vector2 {
    return toScreen(p, this.cameraOf(), this.canvas);
  }

  /** The handle under a client point, or -1. */
  private hit(x: number, y: number): number {
    return nearestOnScreen(this.handles.map((hd) => hd.position()), x, y, HIT_PX, this.cameraOf(), this.canvas);
  }

  /** The pointer's ray in world space. */
  private ray(x: number, y: number): Ray {
    return pointerRay(x, y, this.cameraOf(), this.canvas);
  }

  private onDown(e: PointerEvent): void {
    if (e.button !== 0 || !(e.target instanceof Node) || !this.canvas.contains(e.target)) return;
    const i = this.hit(e.clientX, e.clientY);
    if (i < 0) return;
    // Before the parameter handles, the gizmo, picking and orbiting.
    e.stopImmediatePropagation();
    e.preventDefault();
    this.drag = { index: i, pointerId: e.pointerId, session: this.handles[i]!.begin() };
    this.viewport.setPointerCapture(e.pointerId);
    this.onDragging?.(true);
    this.place();
  }

  private onMove(e: PointerEvent): void {
    const d = this.drag;
    if (!d) {
      if (e.buttons !== 0 || this.handles.length === 0) return;
      const i = e.target instanceof Node && this.canvas.contains(e.target) ? this.hit(e.clientX, e.clientY) : -1;
      if (i !== this.hovered) {
        this.hovered = i;
        if (i >= 0) this.canvas.style.cursor = 'grab';
        this.showLabel(i >= 0 ? this.handles[i]!.label : null, e);
        this.place();
      }
      return;
    }
    if (e.pointerId !== d.pointerId) return;
    const text = d.session.to(this.ray(e.clientX, e.clientY), this.cameraOf());
    this.showLabel(`${this.handles[d.index]!.label}: ${text}`, e);
    this.place();
  }

  private onUp(e: PointerEvent, cancelled = false): void {
    const d = this.drag;
    if (!d || e.pointerId !== d.pointerId) return;
    e.stopPropagation();
    this.end(cancelled);
  }

  private end(cancelled: boolean): void {
    const d = this.drag;
    if (!d) return;
    if (this.viewport.hasPointerCapture(d.pointerId)) this.viewport.releasePointerCapture(d.pointerId);
    this.drag = null;
    if (cancelled) d.session.cancel();
    else d.session.commit();
    this.onDragging?.(false);
    this.label.hidden = true;
    this.place();
  }

  private showLabel(text: string | null, e: { clientX: number; clientY: number }): void {
    if (text === null) {
      this.label.hidden = true;
      return;
    }
    const rect = this.viewport.getBoundingClientRect();
    this.label.textContent = text;
    this.label.style.left = `${e.clientX - rect.left + 14}px`;
    this.label.style.top = `${e.clientY - rect.top + 10}px`;
    this.label.hidden = false;
  }
}

/** A square of side 2r on the plane through c with normal n, as a closed polyline. */
export function planeSquare(c: Vector3, n: Vector3, r: number): Vector3[] {
  const u = new Vector3().crossVectors(n, Math.abs(n.y) < 0.9 ? new Vector3(0, 1, 0) : new Vector3(1, 0, 0)).normalize();
  const v = new Vector3().crossVectors(n, u);
  return [[1, 1], [-1, 1], [-1, -1], [1, -1], [1, 1]].map(([a, b]) => c.clone().addScaledVector(u, a! * r).addScaledVector(v, b! * r));
}

/** The point of the line p + s d nearest a ray, as the parameter s. */
export function lineParameter(ray: Ray, p: Vector3, d: Vector3): number {
  const w = p.clone().sub(ray.origin);
  const b = d.dot(ray.direction);
  const denom = 1 - b * b;
  if (Math.abs(denom) < 1e-6) return 0;
  return (b * w.dot(ray.direction) - w.dot(d)) / denom;
}

/** Where a ray meets the plane through p facing the camera. */
export function cameraPlanePoint(ray: Ray, p: Vector3, camera: Camera): Vector3 | null {
  const facing = camera.getWorldDirection(new Vector3());
  return ray.intersectPlane(new Plane().setFromNormalAndCoplanarPoint(facing, p), new Vector3());
}

/** The distance slice's plane: unit normal, offset along it, contour spacing. */
export interface SlicePlane {
  readonly normal: Vec3;
  readonly offset: number;
  readonly spacing: number;
}

/** 'x', 'y' or 'z' for a plane facing an axis, else 'tilted'. */
export function sliceAxis(n: readonly number[]): 'x' | 'y' | 'z' | 'tilted' {
  const i = n.findIndex((c) => Math.abs(Math.abs(c) - 1) < 1e-6);
  return i < 0 ? 'tilted' : (['x', 'y', 'z'] as const)[i]!;
}

const round3 = (v: Vector3): Vec3 => v.toArray().map((c) => Number(c.toFixed(3)) + 0) as Vec3;

/** What the view handles read and write; the app provides it. */
export interface ViewHandleHost {
  /** The orbit target and the camera's distance to it. */
  target(): Vector3;
  distance(): number;
  lightDirection(): Vec3;
  /** Sets the light direction as a coalesced edit; commit ends the undo step. */
  setLightDirection(d: Vec3): void;
  commit(): void;
  slice(): SlicePlane;
  setSlice(change: Partial<SlicePlane>): void;
}

/** The key light: a sun on a sphere round the target; a drag swings it (the direction is towards the light). */
export function lightHandle(host: ViewHandleHost): ViewHandle {
  const radius = () => host.distance() * 0.3;
  const at = () => {
    const d = new Vector3(...host.lightDirection()).normalize();
    return host.target().clone().addScaledVector(d, radius());
  };
  return {
    id: 'light', label: 'Light direction', color: 0xffe08a,
    position: at,
    guides: () => [[host.target(), at()]],
    begin: () => {
      const start = host.lightDirection();
      const centre = host.target().clone(), r = radius();
      return {
        to: (ray) => {
          const d = raySphere(ray, centre, r).sub(centre).normalize();
          host.setLightDirection(round3(d));
          return round3(d).join(', ');
        },
        commit: () => host.commit(),
        cancel: () => { host.setLightDirection(start); host.commit(); },
      };
    },
  };
}

/** The slice plane: a dot where it is nearest the target moves it along its normal; one at the normal's tip tilts it. */
export function sliceHandles(host: ViewHandleHost): ViewHandle[] {
  const size = () => host.distance() * 0.22;
  const centre = () => {
    const { normal, offset } = host.slice();
    const n = new Vector3(...normal);
    const t = host.target();
    return t.clone().addScaledVector(n, offset - n.dot(t));
  };
  const tip = () => centre().addScaledVector(new Vector3(...host.slice().normal), size());
  const outline = () => {
    const n = new Vector3(...host.slice().normal);
    return [planeSquare(centre(), n, size()), [centre(), tip()]];
  };
  const offsetHandle: ViewHandle = {
    id: 'slice-offset', label: 'Slice offset', color: 0x9be7ff,
    position: centre, guides: outline,
    begin: () => {
      const start = host.slice();
      const c = centre(), n = new Vector3(...start.normal);
      return {
        to: (ray) => {
          const offset = Number((start.offset + lineParameter(ray, c, n)).toFixed(3));
          host.setSlice({ offset });
          return offset.toFixed(3);
        },
        commit: () => {},
        cancel: () => host.setSlice(start),
      };
    },
  };
  const tiltHandle: ViewHandle = {
    id: 'slice-tilt', label: 'Slice normal', color: 0x9be7ff,
    position: tip, guides: () => [],
    begin: () => {
      const start = host.slice();
      const c = centre(), t0 = tip();
      return {
        to: (ray, camera) => {
          const q = cameraPlanePoint(ray, t0, camera);
          if (!q) return round3(new Vector3(...host.slice().normal)).join(', ');
          const n = q.sub(c);
          if (n.lengthSq() < 1e-12) return round3(new Vector3(...host.slice().normal)).join(', ');
          n.normalize();
          // The plane keeps passing through the centre it had.
          host.setSlice({ normal: round3(n), offset: Number(n.dot(c).toFixed(3)) });
          return round3(n).join(', ');
        },
        commit: () => {},
        cancel: () => host.setSlice(start),
      };
    },
  };
  return [offsetHandle, tiltHandle];
}
