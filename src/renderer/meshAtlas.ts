/**
 * The grid atlas on the GPU: imported meshes' distance grids in one 3D
 * texture (R8 unorm, filtered linearly, clamped to the edge), bound beside
 * the values buffer at MESH_ATLAS_BINDING for every program, with one texel
 * when the scene has no imported mesh. A new atlas is a new texture and bind
 * group, never a new pipeline.
 */
import type { MeshAtlasData } from '../codegen/index.ts';

export interface AtlasTexture {
  readonly key: string;
  readonly texture: GPUTexture;
  readonly view: GPUTextureView;
}

export function atlasSampler(device: GPUDevice): GPUSampler {
  return device.createSampler({
    addressModeU: 'clamp-to-edge', addressModeV: 'clamp-to-edge', addressModeW: 'clamp-to-edge', magFilter: 'linear', minFilter: 'linear', label: 'mesh atlas sampler',
  });
}

/** Uploads an atlas (null: the one-texel atlas of a scene without meshes). */
export function uploadAtlas(device: GPUDevice, data: MeshAtlasData | null): AtlasTexture {
  const size = data?.texels ? data.size : [1, 1, 1] as const;
  const limit = device.limits.maxTextureDimension3D;
  if (size.some((n) => n > limit)) throw new RangeError(`the mesh atlas is ${size.join(' × ')} texels; this GPU's 3D textures hold ${limit} a side`);
  const texture = device.createTexture({
    size: { width: size[0], height: size[1], depthOrArrayLayers: size[2] }, dimension: '3d', format: 'r8unorm',
    usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST, label: 'mesh atlas',
  });
  const texels = data?.texels ?? new Uint8Array([255]);
  device.queue.writeTexture({ texture }, texels as Uint8Array<ArrayBuffer>, { bytesPerRow: size[0], rowsPerImage: size[1] }, { width: size[0], height: size[1], depthOrArrayLayers: size[2] });
  return { key: data?.texels ? data.key : 'none', texture, view: texture.createView({ dimension: '3d' }) };
}
