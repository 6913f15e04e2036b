/**
 * The viewport's picking: a click selects the surface under it (the same ray
 * the pixel marched, on the GPU), the point under the view centre is where a
 * new node goes, and F frames the selection.
 */
import { Vector3 } from 'three';
import { nodeBounds, type CompiledScene } from '../../codegen/index.ts';
import type { Renderer } from '../../renderer/index.ts';
import { worldMatrix, type FlatOf, type Gizmo } from './gizmo.ts';
import { pointerRay } from './overlay.ts';
import { addPathPoint } from './pathPoints.ts';
import type { Store } from '../pipeline/store.ts';
import type { ViewportCamera } from './viewport.ts';

/** What picking reads from the editor, now. */
export interface PickContext {
  readonly store: Store;
  readonly camera: ViewportCamera;
  readonly canvas: HTMLCanvasElement;
  readonly flatOf: FlatOf;
  renderer(): Renderer | null;
  compiled(): CompiledScene | null;
  gizmo(): Gizmo | null;
  /** Node ids by pick id - 1, for the document drawn. */
  pickIds(): readonly string[];
}

/** The most the look point (where a new node goes) waits for the pipeline, then for the pick. */
export const LOOK_WAIT_MS = 600;

export class ViewportPicker {
  constructor(private readonly ctx: PickContext) {}

  /** Milliseconds the last viewport pick took, from the click to the node id (benchmarks read it), and how many have finished. */
  lastPickMs = 0;
  picks = 0;

  /**
   * Selects what is drawn at a viewport point (client coordinates): the node
   * whose surface the pixel's ray hits, or nothing for the sky. `additive`
   * (Shift) adds it to the selection or takes it out. Returns the node id.
   */
  async pickAt(clientX: number, clientY: number, additive: boolean, alt = false): Promise<string | null> {
    const r = this.ctx.renderer();
    if (!r) return null;
    const t0 = performance.now();
    await r.whenBuilt();
    const canvas = this.ctx.canvas;
    const rect = canvas.getBoundingClientRect();
    // The centre of the canvas pixel under the pointer, as the fragment shader sees it.
    const px = Math.floor(((clientX - rect.left) / rect.width) * canvas.width) + 0.5;
    const py = Math.floor(((clientY - rect.top) / rect.height) * canvas.height) + 0.5;
    const hit = await r.pick((px / canvas.width) * 2 - 1, 1 - (py / canvas.height) * 2);
    const compiled = this.ctx.compiled();
    // A build landed in between: the ids belong to another layout, so pick again on the new one.
    if (hit && compiled && hit.key !== compiled.structureKey) return this.pickAt(clientX, clientY, additive, alt);
    this.lastPickMs = performance.now() - t0;
    this.picks++;
    if (!hit || !compiled) return null;
    const id = hit.id > 0 ? this.ctx.pickIds()[hit.id - 1] ?? null : null;
    // Alt+click on a path (a curve, a sweep): a point where the path passes nearest, and the node selected to show it.
    if (alt && id && hit.t >= 0) {
      const m = worldMatrix(this.ctx.store.doc.root, id, this.ctx.flatOf);
      const cam = this.ctx.camera.camera;
      cam.updateMatrixWorld();
      const world = pointerRay(clientX, clientY, cam, canvas).at(hit.t, new Vector3());
      const added = m ? addPathPoint(this.ctx.store, id, world, m) : false;
      if (typeof added === 'string') this.ctx.store.say({ kind: 'error', text: added });
      if (added !== false) {
        this.ctx.store.select(id);
        return id;
      }
    }
    if (additive) {
      if (id) this.ctx.store.toggleSelected(id);
    } else {
      this.ctx.store.select(id);
    }
    return id;
  }

  /** A click on the viewport (a press and release without dragging the camera) picks. */
  install(): void {
    const canvas = this.ctx.canvas;
    let down: { x: number; y: number } | null = null;
    canvas.addEventListener('pointerdown', (e) => {
      down = e.button === 0 && !this.ctx.gizmo()?.active ? { x: e.clientX, y: e.clientY } : null;
    });
    canvas.addEventListener('pointerup', (e) => {
      if (!down || e.button !== 0) return;
      const moved = Math.hypot(e.clientX - down.x, e.clientY - down.y);
      down = null;
      if (moved <= 4) void this.pickAt(e.clientX, e.clientY, e.shiftKey, e.altKey);
    });
  }

  /**
   * Where a new node goes in the world: the surface point under the viewport
   * centre, or (the sky there, or no GPU) the camera's target, in front of it.
   */
  async lookPoint(): Promise<[number, number, number]> {
    const t = this.ctx.camera.controls.target;
    const fallback: [number, number, number] = [t.x, t.y, t.z];
    const r = this.ctx.renderer();
    if (!r) return fallback;
    // Placing a node never waits on the GPU for more than a moment: a build that does not finish (a lost
    // device, a slow compile) leaves the new node at the camera's target, and later adds do not queue behind it.
    const within = <T>(p: Promise<T>, ms: number): Promise<T | null> => Promise.race([p, new Promise<null>((done) => setTimeout(() => done(null), ms))]);
    if ((await within(r.whenBuilt().then(() => true), LOOK_WAIT_MS)) === null) return fallback;
    const hit = await within(r.pick(0, 0).catch(() => null), LOOK_WAIT_MS);
    if (!hit || hit.t < 0) return fallback;
    // The pick marched the centre pixel's ray from the near plane: the same ray, as the handles take it.
    const cam = this.ctx.camera.camera;
    cam.updateMatrixWorld();
    const rect = this.ctx.canvas.getBoundingClientRect();
    const p = pointerRay(rect.left + rect.width / 2, rect.top + rect.height / 2, cam, this.ctx.canvas).at(hit.t, new Vector3());
    return [p.x, p.y, p.z];
  }

  /**
   * Points the camera at the selection (F), or at the whole scene when
   * nothing is selected; unbounded nodes (a plane) count as a unit sphere at their origin.
   */
  frameSelection(): void {
    const doc = this.ctx.store.doc;
    const compiled = this.ctx.compiled();
    if (!compiled) return;
    const bounds = nodeBounds(doc);
    const ids = this.ctx.store.selected.length > 0 ? this.ctx.store.selected : [doc.root.id];
    const points: Vector3[] = [];
    for (const id of ids) {
      const m = worldMatrix(doc.root, id, this.ctx.flatOf);
      if (!m) continue;
      const b = bounds.get(id);
      if (!b) {
        for (const d of [-1, 1]) for (const k of [0, 1, 2]) points.push(new Vector3(k === 0 ? d : 0, k === 1 ? d : 0, k === 2 ? d : 0).applyMatrix4(m));
        continue;
      }
      for (let k = 0; k < 8; k++) {
        points.push(new Vector3(k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]).applyMatrix4(m));
      }
    }
    if (points.length === 0) return;
    const min = points.reduce((a, p) => a.min(p), points[0]!.clone());
    const max = points.reduce((a, p) => a.max(p), points[0]!.clone());
    const centre = min.clone().add(max).multiplyScalar(0.5);
    this.ctx.camera.frame([centre.x, centre.y, centre.z], max.distanceTo(min) / 2);
  }
}
