/**
 * Environment images: an equirectangular picture of everything around the
 * scene, used for the background, for reflections (blurrier mip levels for
 * rougher surfaces) and for diffuse light (its irradiance as nine spherical
 * harmonic coefficients, Ramamoorthi and Hanrahan, "An Efficient
 * Representation for Irradiance Environment Maps", 2001).
 *
 * Direction convention (y up): u = atan2(x, -z) / 2π + 0.5, v = acos(y) / π,
 * so the image's centre column looks down -z and its top row is straight up.
 */

export interface EnvironmentMap {
  readonly width: number;
  readonly height: number;
  /** Mip levels, largest first, each RGBA8 in sRGB, rows top to bottom. */
  readonly levels: readonly { readonly width: number; readonly height: number; readonly data: Uint8Array<ArrayBuffer> }[];
  /**
   * Irradiance over π (the light a white Lambertian surface sends back) as
   * nine SH coefficients, linear RGB, one vec4 each (w unused): 36 floats.
   */
  readonly irradiance: Float32Array;
}

/** The SH coefficient count and the smallest mip level kept. */
export const SH_COEFFICIENTS = 9;
const SMALLEST_LEVEL = 4;

const srgbToLinear = (c: number): number => {
  const x = c / 255;
  return x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055) ** 2.4;
};
const linearToSrgb = (x: number): number => {
  const c = x <= 0.0031308 ? x * 12.92 : 1.055 * x ** (1 / 2.4) - 0.055;
  return Math.round(Math.min(1, Math.max(0, c)) * 255);
};

/** The direction a point (u, v) of an equirectangular image looks along. */
export function equirectDirection(u: number, v: number): [number, number, number] {
  const phi = (u - 0.5) * 2 * Math.PI;
  const theta = v * Math.PI;
  return [Math.sin(theta) * Math.sin(phi), Math.cos(theta), -Math.sin(theta) * Math.cos(phi)];
}

/** The nine real SH basis functions at a unit direction, bands 0 to 2. */
function basis(x: number, y: number, z: number): number[] {
  return [
    0.282095,
    0.488603 * y, 0.488603 * z, 0.488603 * x,
    1.092548 * x * y, 1.092548 * y * z, 0.315392 * (3 * z * z - 1), 1.092548 * x * z, 0.546274 * (x * x - y * y),
  ];
}

/** Each band's convolution with the clamped cosine, over π: 1, 2/3, 1/4. */
const BAND_WEIGHT = [1, 2 / 3, 2 / 3, 2 / 3, 1 / 4, 1 / 4, 1 / 4, 1 / 4, 1 / 4];

/** The irradiance (over π) the coefficients give for a surface facing n. */
export function evalIrradiance(sh: Float32Array, n: readonly [number, number, number]): [number, number, number] {
  const y = basis(n[0], n[1], n[2]);
  const out: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < SH_COEFFICIENTS; k++) for (let c = 0; c < 3; c++) out[c] = out[c]! + sh[k * 4 + c]! * y[k]!;
  return out;
}

/** Projects an equirectangular image (RGBA8, sRGB) to irradiance coefficients. */
export function irradianceOf(rgba: ArrayLike<number>, width: number, height: number): Float32Array {
  const acc = new Float64Array(SH_COEFFICIENTS * 3);
  const dPhi = (2 * Math.PI) / width, dTheta = Math.PI / height;
  for (let j = 0; j < height; j++) {
    const v = (j + 0.5) / height;
    const solidAngle = dPhi * dTheta * Math.sin(v * Math.PI);
    for (let i = 0; i < width; i++) {
      const [x, y, z] = equirectDirection((i + 0.5) / width, v);
      const b = basis(x, y, z);
      const o = (j * width + i) * 4;
      const r = srgbToLinear(rgba[o]!), g = srgbToLinear(rgba[o + 1]!), bl = srgbToLinear(rgba[o + 2]!);
      for (let k = 0; k < SH_COEFFICIENTS; k++) {
        const w = b[k]! * solidAngle;
        acc[k * 3] = acc[k * 3]! + r * w; acc[k * 3 + 1] = acc[k * 3 + 1]! + g * w; acc[k * 3 + 2] = acc[k * 3 + 2]! + bl * w;
      }
    }
  }
  const sh = new Float32Array(SH_COEFFICIENTS * 4);
  for (let k = 0; k < SH_COEFFICIENTS; k++) {
    // E(n) = Σ A_l L_lm Y_lm(n) with A_l = π, 2π/3, π/4; divided by π here.
    for (let c = 0; c < 3; c++) sh[k * 4 + c] = acc[k * 3 + c]! * BAND_WEIGHT[k]!;
  }
  return sh;
}

/** Halves an RGBA8 sRGB image, averaging in linear light (odd sizes keep their last row or column). */
function halve(data: Uint8Array, width: number, height: number): { width: number; height: number; data: Uint8Array<ArrayBuffer> } {
  const w = Math.max(1, width >> 1), h = Math.max(1, height >> 1);
  const out = new Uint8Array(w * h * 4);
  for (let j = 0; j < h; j++) {
    for (let i = 0; i < w; i++) {
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (const [di, dj] of [[0, 0], [1, 0], [0, 1], [1, 1]] as const) {
          const x = Math.min(width - 1, i * 2 + di), y = Math.min(height - 1, j * 2 + dj);
          const v = data[(y * width + x) * 4 + c]!;
          sum += c === 3 ? v / 255 : srgbToLinear(v);
        }
        out[(j * w + i) * 4 + c] = c === 3 ? Math.round((sum / 4) * 255) : linearToSrgb(sum / 4);
      }
    }
  }
  return { width: w, height: h, data: out };
}

/** Everything the renderer needs from an equirectangular image (RGBA8, sRGB). */
export function prepareEnvironment(rgba: ArrayLike<number>, width: number, height: number): EnvironmentMap {
  if (width < 2 || height < 1 || rgba.length < width * height * 4) throw new Error(`an environment image needs width * height * 4 bytes; got ${rgba.length} for ${width}x${height}`);
  const levels = [{ width, height, data: Uint8Array.from(Array.prototype.slice.call(rgba, 0, width * height * 4) as number[]) }];
  while (levels.at(-1)!.height > SMALLEST_LEVEL && levels.at(-1)!.width > SMALLEST_LEVEL) {
    const last = levels.at(-1)!;
    levels.push(halve(last.data, last.width, last.height));
  }
  return { width, height, levels, irradiance: irradianceOf(rgba, width, height) };
}

/**
 * Fetches and decodes an environment image (browser only). Rejects with the
 * URL and the reason when it is missing or not an image.
 */
export async function loadEnvironment(url: string): Promise<EnvironmentMap> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`environment image ${url}: HTTP ${response.status}`);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(await response.blob(), { colorSpaceConversion: 'none' });
  } catch {
    throw new Error(`environment image ${url} is not an image the browser can decode`);
  }
  const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
  const ctx = canvas.getContext('2d')!;
  ctx.drawImage(bitmap, 0, 0);
  const pixels = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
  return prepareEnvironment(pixels, bitmap.width, bitmap.height);
}

/** An environment map on the GPU: the texture with its mips, and the frame values that go with it. */
export interface EnvironmentTexture {
  readonly texture: GPUTexture;
  /** The last mip level (the blurriest), for roughness 1. */
  readonly lastLevel: number;
}

/** Uploads `map` with its mips; null gives a 1x1 stand-in (the gradient sky needs no image). */
export function uploadEnvironment(device: GPUDevice, map: EnvironmentMap | null): EnvironmentTexture {
  const levels = map?.levels ?? [{ width: 1, height: 1, data: new Uint8Array([0, 0, 0, 255]) }];
  const texture = device.createTexture({
    size: [levels[0]!.width, levels[0]!.height],
    format: 'rgba8unorm-srgb',
    mipLevelCount: levels.length,
    usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST,
    label: map ? 'environment' : 'no environment',
  });
  levels.forEach((l, mipLevel) => {
    device.queue.writeTexture({ texture, mipLevel }, l.data, { bytesPerRow: l.width * 4 }, [l.width, l.height]);
  });
  return { texture, lastLevel: levels.length - 1 };
}
