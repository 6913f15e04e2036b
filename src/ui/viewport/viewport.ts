/**
 * The viewport's camera: a three.js camera driven by OrbitControls is the
 * source of truth; its matrices go to the raymarcher. Perspective or
 * orthographic (O, or the button over the viewport): the orthographic view
 * shows the height the perspective one has at the target, so a switch keeps
 * the framing; zooming it changes the zoom, not the distance.
 */
import { Matrix4, OrthographicCamera, PerspectiveCamera, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { CameraState } from '../../scene/index.ts';

export type Projection = CameraState['projection'];

export class ViewportCamera {
  readonly perspective: PerspectiveCamera;
  readonly orthographic: OrthographicCamera;
  readonly controls: OrbitControls;
  private readonly invViewProj = new Matrix4();
  private aspect = 1;
  private _projection: Projection = 'perspective';
  onChange: (() => void) | null = null;
  /** After a switch of projection (the gizmo follows the camera object). */
  onProjection: (() => void) | null = null;

  constructor(readonly element: HTMLElement, state: CameraState) {
    this.perspective = new PerspectiveCamera(state.fov, 1, 0.05, 500);
    this.orthographic = new OrthographicCamera(-1, 1, 1, -1, 0.05, 500);
    this.perspective.position.set(...state.position);
    this.controls = new OrbitControls(this.perspective, element);
    this.controls.target.set(...state.target);
    this.controls.screenSpacePanning = true;
    this.controls.update();
    this.controls.addEventListener('change', () => this.onChange?.());
    if (state.projection === 'orthographic') this.setProjection('orthographic');
  }

  /** The camera in use. */
  get camera(): PerspectiveCamera | OrthographicCamera {
    return this._projection === 'orthographic' ? this.orthographic : this.perspective;
  }

  get projection(): Projection {
    return this._projection;
  }

  /** Switches projection, keeping the eye, the target and what the view holds at the target. */
  setProjection(p: Projection): void {
    if (p === this._projection) return;
    const from = this.camera;
    const distance = from.position.distanceTo(this.controls.target);
    const tanHalf = Math.tan((this.perspective.fov * Math.PI) / 360);
    if (p === 'orthographic') {
      this.orthographic.position.copy(from.position);
      this.orthographic.quaternion.copy(from.quaternion);
      this.orthographic.zoom = 1;
      this.orthoHalfHeight = distance * tanHalf;
    } else {
      // Back to perspective at the distance that shows what the orthographic view showed.
      const half = this.orthoHalfHeight / this.orthographic.zoom;
      const dir = from.position.clone().sub(this.controls.target).normalize();
      this.perspective.position.copy(this.controls.target).addScaledVector(dir, half / tanHalf);
    }
    this._projection = p;
    this.controls.object = this.camera;
    this.updateProjection();
    this.controls.update();
    this.onProjection?.();
    this.onChange?.();
  }

  /** Half the orthographic view's height at zoom 1. */
  private orthoHalfHeight = 1;

  private updateProjection(): void {
    this.perspective.aspect = this.aspect;
    this.perspective.updateProjectionMatrix();
    const h = this.orthoHalfHeight;
    this.orthographic.left = -h * this.aspect;
    this.orthographic.right = h * this.aspect;
    this.orthographic.top = h;
    this.orthographic.bottom = -h;
    this.orthographic.updateProjectionMatrix();
  }

  /** Moves the camera to a document's saved view. */
  setState(state: CameraState): void {
    this.setProjection('perspective');
    this.perspective.position.set(...state.position);
    this.perspective.fov = state.fov;
    this.perspective.updateProjectionMatrix();
    this.controls.target.set(...state.target);
    this.controls.update();
    if (state.projection === 'orthographic') this.setProjection('orthographic');
    this.onChange?.();
  }

  /** Turns the view onto a sphere (centre, radius) from the current direction, so that it fills about 80% of the view. */
  frame(centre: readonly [number, number, number], radius: number): void {
    const cam = this.camera;
    const dir = cam.position.clone().sub(this.controls.target);
    if (dir.lengthSq() < 1e-12) dir.set(0, 0, 1);
    dir.normalize();
    const fov = this.perspective.fov;
    const halfFov = (Math.min(fov, fov * this.aspect) * Math.PI) / 360;
    const distance = Math.max(radius, 0.05) / Math.sin(halfFov) / 0.8;
    this.controls.target.set(...centre);
    cam.position.copy(this.controls.target).addScaledVector(dir, distance);
    if (cam === this.orthographic) {
      const half = Math.max(radius, 0.05) / 0.8 / Math.min(1, this.aspect);
      this.orthographic.zoom = this.orthoHalfHeight / half;
      this.orthographic.updateProjectionMatrix();
    }
    this.controls.update();
    this.onChange?.();
  }

  setAspect(aspect: number): void {
    this.aspect = aspect;
    this.updateProjection();
    this.onChange?.();
  }

  /** Inverse view-projection (column-major) and eye position, for the shader. */
  uniforms(): { invViewProj: Float32Array; position: [number, number, number] } {
    const cam = this.camera;
    cam.updateMatrixWorld();
    this.invViewProj.multiplyMatrices(cam.matrixWorld, cam.projectionMatrixInverse);
    const p: Vector3 = cam.position;
    return { invViewProj: new Float32Array(this.invViewProj.elements), position: [p.x, p.y, p.z] };
  }

  state(): CameraState {
    const t = this.controls.target;
    let p = this.camera.position.clone();
    if (this._projection === 'orthographic') {
      // The eye where the perspective view would show what this zoom shows: reopening restores the framing.
      const tanHalf = Math.tan((this.perspective.fov * Math.PI) / 360);
      const dir = p.clone().sub(t).normalize();
      p = t.clone().addScaledVector(dir, this.orthoHalfHeight / this.orthographic.zoom / tanHalf);
    }
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z], fov: this.perspective.fov, projection: this._projection };
  }

  dispose(): void {
    this.controls.dispose();
  }
}
