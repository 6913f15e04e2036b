/**
 * Writes public/environments/studio.png: the "studio" environment, an
 * equirectangular picture (256x128, sRGB) of a grey photo studio with a large
 * key softbox, a cool strip light, a warm overhead light and a dark floor.
 * Drawn from these few shapes, so it is reproducible and small.
 *
 *   node --import tsx scripts/environment.ts
 */
import { writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import { equirectDirection } from '../src/renderer/environment.ts';

const WIDTH = 256, HEIGHT = 128;
const DEG = Math.PI / 180;

type Rgb = [number, number, number];

/** A soft-edged rectangle of light centred at (azimuth, elevation), sizes in degrees. */
function softbox(az: number, el: number, dAz: number, dEl: number, azimuth: number, elevation: number): number {
  let da = Math.abs(azimuth - az);
  if (da > 180) da = 360 - da;
  const edge = (x: number, half: number) => Math.min(1, Math.max(0, (half - x) / 3 + 0.5));
  return edge(da, dAz / 2) * edge(Math.abs(elevation - el), dEl / 2);
}

function radiance(dir: readonly [number, number, number]): Rgb {
  const [x, y, z] = dir;
  const elevation = Math.asin(Math.max(-1, Math.min(1, y))) / DEG;
  const azimuth = Math.atan2(x, -z) / DEG;
  let c: Rgb;
  if (y < 0) {
    // The floor: dark, lighter towards the horizon where the walls meet it.
    const t = Math.min(1, -y * 3);
    const g = 0.16 * (1 - t) + 0.05 * t;
    c = [g * 1.02, g, g * 0.96];
  } else {
    // Walls and ceiling: a grey that brightens upwards.
    const g = 0.2 + 0.16 * Math.min(1, y * 1.4);
    c = [g, g, g * 1.03];
  }
  const add = (w: number, tint: Rgb, k: number) => { for (let i = 0; i < 3; i++) c[i] = c[i]! + w * tint[i]! * k; };
  add(softbox(-40, 28, 44, 28, azimuth, elevation), [1, 0.97, 0.92], 1.2);
  add(softbox(115, 12, 12, 44, azimuth, elevation), [0.85, 0.92, 1], 1.0);
  add(Math.min(1, Math.max(0, (y - 0.9) / 0.03)), [1, 0.93, 0.8], 0.9);
  add(softbox(190, 5, 30, 8, azimuth, elevation), [1, 0.85, 0.7], 0.35);
  return c;
}

const toSrgb = (x: number): number => {
  const v = Math.min(1, Math.max(0, x));
  return Math.round((v <= 0.0031308 ? v * 12.92 : 1.055 * v ** (1 / 2.4) - 0.055) * 255);
};

const png = new PNG({ width: WIDTH, height: HEIGHT });
for (let j = 0; j < HEIGHT; j++) {
  for (let i = 0; i < WIDTH; i++) {
    // 2x2 supersampling keeps the softbox edges clean.
    const sum: Rgb = [0, 0, 0];
    for (const [di, dj] of [[0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]]) {
      const r = radiance(equirectDirection((i + di!) / WIDTH, (j + dj!) / HEIGHT));
      for (let k = 0; k < 3; k++) sum[k] = sum[k]! + r[k]! / 4;
    }
    const o = (j * WIDTH + i) * 4;
    png.data[o] = toSrgb(sum[0]); png.data[o + 1] = toSrgb(sum[1]); png.data[o + 2] = toSrgb(sum[2]); png.data[o + 3] = 255;
  }
}
const file = PNG.sync.write(png, { colorType: 2 });
writeFileSync('public/environments/studio.png', file);
console.log(`public/environments/studio.png: ${WIDTH}x${HEIGHT}, ${file.length} bytes`);
