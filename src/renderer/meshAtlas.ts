/**
 * The grid atlas on the GPU: imported meshes' distance grids in one 3D
 * texture (R8 unorm, filtered linearly, clamped to the edge), bound beside
 * the values buffer at MESH_ATLAS_BINDING for every program, with one texel
 * when the scene has no imported mesh. A new atlas is a new texture and bind
 * group, never a new pipeline.
 */
import { MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING, type MeshAtlasData } from '../codegen/index.ts';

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

/** A renderer's atlas: the texture on the GPU and its sampler, as bind group entries. */
export class MeshAtlasBinding {
  private texture: AtlasTexture;
  private readonly sampler: GPUSampler;

  constructor(private readonly device: GPUDevice) {
    this.texture = uploadAtlas(device, null);
    this.sampler = atlasSampler(device);
  }

  /** Uploads `data` unless it is the atlas already there; true when it changed (bind groups must be made again). */
  set(data: MeshAtlasData): boolean {
    if (data.key === this.texture.key) return false;
    const old = this.texture;
    this.texture = uploadAtlas(this.device, data);
    old.texture.destroy();
    return true;
  }

  /** The texture and sampler entries of a bind group (MESH_ATLAS_BINDING and the one after). */
  entries(): GPUBindGroupEntry[] {
    return [{ binding: MESH_ATLAS_BINDING, resource: this.texture.view }, { binding: MESH_ATLAS_SAMPLER_BINDING, resource: this.sampler }];
  }
}
