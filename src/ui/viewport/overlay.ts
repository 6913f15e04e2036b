/**
 * Screen geometry shared by the viewport's handles (parameter handles and the
 * light and slice handles): where a world point shows on the canvas, the
 * pointer's world ray, and which of a set of points is under the pointer.
 */
import { Ray, Vector2, Vector3, type Camera } from 'three';

/** Where a world point appears, in client coordinates. */
export function toScreen(p: Vector3, camera: Camera, canvas: HTMLElement): Vector2 {
  const rect = canvas.getBoundingClientRect();
  const v = p.clone().project(camera);
  return new Vector2(rect.left + ((v.x + 1) / 2) * rect.width, rect.top + ((1 - v.y) / 2) * rect.height);
}

/** The ray through a client point, in world space. */
export function pointerRay(x: number, y: number, camera: Camera, canvas: HTMLElement): Ray {
  const rect = canvas.getBoundingClientRect();
  const ndc = new Vector2(((x - rect.left) / rect.width) * 2 - 1, 1 - ((y - rect.top) / rect.height) * 2);
  const origin = new Vector3(ndc.x, ndc.y, -1).unproject(camera);
  const far = new Vector3(ndc.x, ndc.y, 1).unproject(camera);
  return new Ray(origin, far.sub(origin).normalize());
}

/** The index of the point nearest (x, y) on screen within `radius` pixels, or -1; null points are skipped. */
export function nearestOnScreen(points: readonly (Vector3 | null)[], x: number, y: number, radius: number, camera: Camera, canvas: HTMLElement): number {
  let best = -1, bestD = radius;
  points.forEach((p, i) => {
    if (!p) return;
    const s = toScreen(p, camera, canvas);
    const d = Math.hypot(s.x - x, s.y - y);
    if (d <= bestD) {
      best = i;
      bestD = d;
    }
  });
  return best;
}
