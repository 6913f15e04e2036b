import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { PerspectiveCamera, OrthographicCamera, Vector3 } from 'three';
import { equirectDirection, evalIrradiance, irradianceOf, prepareEnvironment } from '../../src/renderer/environment.ts';
import { pixelFootprint } from '../../src/renderer/cameraMath.ts';

/** An equirectangular RGBA8 image whose every pixel is f(direction). */
function image(w: number, h: number, f: (d: [number, number, number]) => number): Uint8Array {
  const out = new Uint8Array(w * h * 4);
  for (let j = 0; j < h; j++) for (let i = 0; i < w; i++) {
    const v = Math.round(f(equirectDirection((i + 0.5) / w, (j + 0.5) / h)) * 255);
    out.set([v, v, v, 255], (j * w + i) * 4);
  }
  return out;
}
const linear = (c: number) => ((c / 255 + 0.055) / 1.055) ** 2.4;

describe('environment images', () => {
  it('maps the image centre to -z, the top row to +y, and the left edge to +z', () => {
    const c = equirectDirection(0.5, 0.5);
    expect(c[2]).toBeCloseTo(-1, 6);
    expect(equirectDirection(0.3, 0)[1]).toBeCloseTo(1, 6);
    expect(equirectDirection(0, 0.5)[2]).toBeCloseTo(1, 6);
  });

  it('gives a uniform environment the same irradiance for every normal: its radiance', () => {
    const sh = irradianceOf(image(64, 32, () => 0.5), 64, 32);
    const want = linear(Math.round(0.5 * 255));
    for (const n of [[0, 1, 0], [0, -1, 0], [1, 0, 0], [0, 0.6, -0.8]] as [number, number, number][]) {
      for (const c of evalIrradiance(sh, n)) expect(c).toBeCloseTo(want, 2);
    }
  });

  it('lights a surface facing a bright sky more than one facing a dark floor, by the cosine law', () => {
    // Sky 1 above the horizon, 0 below: a face up sees irradiance/pi of 1, a face down 0, a side face 1/2.
    const sh = irradianceOf(image(128, 64, (d) => (d[1] > 0 ? 1 : 0)), 128, 64);
    expect(evalIrradiance(sh, [0, 1, 0])[0]).toBeCloseTo(1, 1);
    expect(evalIrradiance(sh, [1, 0, 0])[0]).toBeCloseTo(0.5, 1);
    expect(Math.abs(evalIrradiance(sh, [0, -1, 0])[0])).toBeLessThan(0.1);
  });

  it('builds mips down to a few pixels, each the linear-light average of the one above', () => {
    const data = new Uint8Array(8 * 4 * 4);
    for (let i = 0; i < 32; i++) data.set(i % 2 ? [255, 255, 255, 255] : [0, 0, 0, 255], i * 4);
    const env = prepareEnvironment(data, 8, 4);
    expect(env.levels.map((l) => `${l.width}x${l.height}`)).toEqual(['8x4']);
    const big = prepareEnvironment(new Uint8Array(64 * 32 * 4).fill(255), 64, 32);
    expect(big.levels.map((l) => `${l.width}x${l.height}`)).toEqual(['64x32', '32x16', '16x8', '8x4']);
    // Black and white columns average to half the light: sRGB 188, not 128.
    const stripes = new Uint8Array(8 * 6 * 4);
    for (let i = 0; i < 48; i++) stripes.set(i % 2 ? [255, 255, 255, 255] : [0, 0, 0, 255], i * 4);
    const two = prepareEnvironment(stripes, 8, 6);
    expect(two.levels[1]!.data[0]).toBe(188);
    expect(() => prepareEnvironment(new Uint8Array(10), 8, 4)).toThrow(/width \* height \* 4 bytes/);
  });

  it('ships a studio image: 256x128, lit from above more than from below', () => {
    const png = PNG.sync.read(readFileSync('public/environments/studio.png'));
    expect([png.width, png.height]).toEqual([256, 128]);
    const sh = irradianceOf(png.data, png.width, png.height);
    expect(evalIrradiance(sh, [0, 1, 0])[1]).toBeGreaterThan(evalIrradiance(sh, [0, -1, 0])[1] * 2);
  });
});

describe('pixelFootprint', () => {
  it('grows with distance in perspective: 2 tan(fov/2) / height per unit, as three.js frames it', () => {
    const cam = new PerspectiveCamera(45, 320 / 200, 0.1, 100);
    cam.position.set(3, 2, 4);
    cam.lookAt(new Vector3(0, 0, 0));
    cam.updateMatrixWorld();
    const inv = cam.projectionMatrixInverse.clone().premultiply(cam.matrixWorld);
    const [perT, constant] = pixelFootprint(inv.elements, 320);
    expect(perT).toBeCloseTo((2 * Math.tan((22.5 * Math.PI) / 180)) / 200, 5);
    expect(constant).toBe(0);
  });

  it('is constant in orthographic: the view height over the pixel count', () => {
    const cam = new OrthographicCamera(-1.6, 1.6, 1, -1, 0.1, 100);
    cam.position.set(0, 0, 5);
    cam.updateMatrixWorld();
    const inv = cam.projectionMatrixInverse.clone().premultiply(cam.matrixWorld);
    const [perT, constant] = pixelFootprint(inv.elements, 320);
    expect(perT).toBeCloseTo(0, 6);
    expect(constant).toBeCloseTo(3.2 / 320, 6);
  });
});
