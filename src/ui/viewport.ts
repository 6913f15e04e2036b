/**
 * The viewport's camera: a three.js PerspectiveCamera driven by
 * OrbitControls is the source of truth; its matrices go to the raymarcher.
 */
import { PerspectiveCamera, Matrix4, Vector3 } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { CameraState } from '../scene/index.ts';

export class ViewportCamera {
  readonly camera: PerspectiveCamera;
  readonly controls: OrbitControls;
  private readonly invViewProj = new Matrix4();
  onChange: (() => void) | null = null;

  constructor(readonly element: HTMLElement, state: CameraState) {
    this.camera = new PerspectiveCamera(state.fov, 1, 0.05, 500);
    this.camera.position.set(...state.position);
    this.controls = new OrbitControls(this.camera, element);
    this.controls.target.set(...state.target);
    this.controls.screenSpacePanning = true;
    this.controls.update();
    this.controls.addEventListener('change', () => this.onChange?.());
  }

  /** Moves the camera to a document's saved view. */
  setState(state: CameraState): void {
    this.camera.position.set(...state.position);
    this.camera.fov = state.fov;
    this.camera.updateProjectionMatrix();
    this.controls.target.set(...state.target);
    this.controls.update();
    this.onChange?.();
  }

  /** Turns the view onto a sphere (centre, radius) from the current direction, so that it fills about 80% of the view. */
  frame(centre: readonly [number, number, number], radius: number): void {
    const dir = this.camera.position.clone().sub(this.controls.target);
    if (dir.lengthSq() < 1e-12) dir.set(0, 0, 1);
    dir.normalize();
    const halfFov = (Math.min(this.camera.fov, this.camera.fov * this.camera.aspect) * Math.PI) / 360;
    const distance = Math.max(radius, 0.05) / Math.sin(halfFov) / 0.8;
    this.controls.target.set(...centre);
    this.camera.position.copy(this.controls.target).addScaledVector(dir, distance);
    this.controls.update();
    this.onChange?.();
  }

  setAspect(aspect: number): void {
    this.camera.aspect = aspect;
    this.camera.updateProjectionMatrix();
    this.onChange?.();
  }

  /** Inverse view-projection (column-major) and eye position, for the shader. */
  uniforms(): { invViewProj: Float32Array; position: [number, number, number] } {
    this.camera.updateMatrixWorld();
    this.invViewProj.multiplyMatrices(this.camera.matrixWorld, this.camera.projectionMatrixInverse);
    const p: Vector3 = this.camera.position;
    return { invViewProj: new Float32Array(this.invViewProj.elements), position: [p.x, p.y, p.z] };
  }

  state(): CameraState {
    const p = this.camera.position;
    const t = this.controls.target;
    return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z], fov: this.camera.fov };
  }

  dispose(): void {
    this.controls.dispose();
  }
}
