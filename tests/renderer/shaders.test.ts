/** The renderer's fixed shaders compile, and its matrix inverse gives three.js's projection * view back. */
import { Matrix4, PerspectiveCamera } from 'three';
import { describe, expect, it } from 'vitest';
import { invert4 } from '../../src/renderer/cameraMath.ts';
import { meshWgsl } from '../../src/renderer/raymarchShader.ts';
import { tintErrors } from '../helpers/gpu.ts';

describe('renderer shaders', () => {
  it('the reference-mesh shader passes Tint', async () => {
    expect(await tintErrors(meshWgsl)).toEqual([]);
  });

  it('invert4 turns the inverse view-projection back into projection * view', () => {
    const cam = new PerspectiveCamera(45, 1.5, 0.05, 500);
    cam.position.set(3.2, 2.4, 4.2);
    cam.lookAt(0, 0.4, 0);
    cam.updateMatrixWorld();
    const inv = new Matrix4().multiplyMatrices(cam.matrixWorld, cam.projectionMatrixInverse);
    const want = new Matrix4().multiplyMatrices(cam.projectionMatrix, cam.matrixWorldInverse).elements;
    const got = invert4(inv.elements);
    got.forEach((v, i) => expect(v, `element ${i}`).toBeCloseTo(want[i]!, 3));
    expect(Array.from(invert4(new Array(16).fill(0)))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
  });
});
