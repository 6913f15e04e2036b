/** The viewer's own camera math gives the matrices the editor's three.js camera does. */
import { Matrix4, OrthographicCamera, PerspectiveCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { formatOrbit, inverseViewProjection, orbitFrom, orbitPosition, parseOrbit } from '../../src/viewer/orbit.ts';

describe('viewer orbit camera', () => {
  it('matches three.js: the inverse of projection * view for the same eye, target, fov and aspect', () => {
    for (const [eye, target, fov, aspect] of [
      [[3.2, 2.4, 4.2], [0, 0.4, 0], 45, 1.6],
      [[-1, 5, 0.3], [0.2, 0, -0.4], 30, 0.7],
      [[0, 0.5, -6], [0, 0.5, 0], 60, 2],
    ] as const) {
      const cam = new PerspectiveCamera(fov, aspect, 0.05, 500);
      cam.position.set(eye[0], eye[1], eye[2]);
      cam.lookAt(target[0], target[1], target[2]);
      cam.updateMatrixWorld();
      const want = new Matrix4().multiplyMatrices(cam.matrixWorld, cam.projectionMatrixInverse).elements;
      const got = inverseViewProjection(eye, target, fov, aspect);
      got.forEach((v, i) => expect(v, `element ${i}`).toBeCloseTo(want[i]!, 4));
    }
  });

  it('orthographic: matches a three.js orthographic camera as tall as the perspective view at the target (as the editor switches)', () => {
    for (const [eye, target, fov, aspect] of [
      [[3.2, 2.4, 4.2], [0, 0.4, 0], 45, 1.6],
      [[0, 0.5, -6], [0, 0.5, 0], 60, 0.8],
    ] as const) {
      const half = Math.hypot(eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]) * Math.tan((fov * Math.PI) / 360);
      const cam = new OrthographicCamera(-half * aspect, half * aspect, half, -half, 0.05, 500);
      cam.position.set(eye[0], eye[1], eye[2]);
      cam.lookAt(target[0], target[1], target[2]);
      cam.updateMatrixWorld();
      const want = new Matrix4().multiplyMatrices(cam.matrixWorld, cam.projectionMatrixInverse).elements;
      const got = inverseViewProjection(eye, target, fov, aspect, 'orthographic');
      got.forEach((v, i) => expect(v, `element ${i}`).toBeCloseTo(want[i]!, 4));
    }
  });

  it('turns a position into an orbit and back', () => {
    const target = [0.5, 0.4, -0.2] as const;
    const o = orbitFrom([3, 2, 4], target);
    orbitPosition(o, target).forEach((v, i) => expect(v).toBeCloseTo([3, 2, 4][i]!, 10));
    expect(orbitPosition({ azimuth: 0, elevation: 0, distance: 2 }, [0, 0, 0])).toEqual([0, 0, 2]);
  });

  it('parses camera-orbit like <model-viewer>: units, auto, and refuses nonsense', () => {
    const base = { azimuth: 10, elevation: 20, distance: 3 };
    expect(parseOrbit('45deg 30deg 5m', base)).toEqual({ azimuth: 45, elevation: 30, distance: 5 });
    expect(parseOrbit('90 auto', base)).toEqual({ azimuth: 90, elevation: 20, distance: 3 });
    expect(parseOrbit('3.14159265rad 0 2', base)!.azimuth).toBeCloseTo(180, 4);
    expect(parseOrbit('0 120deg 1', base)!.elevation).toBe(89);
    expect(parseOrbit('left 0 1', base)).toBeNull();
    expect(parseOrbit('0 0 -2', base)).toBeNull();
    expect(parseOrbit('', base)).toBeNull();
    expect(formatOrbit({ azimuth: 12.3456, elevation: -5, distance: 4.56789 })).toBe('12.35deg -5deg 4.568m');
  });
});
