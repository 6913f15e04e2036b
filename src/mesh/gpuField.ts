/**
 * The field on the GPU: a WGSL compute entry appended to the scene's module
 * (the same `sceneDistance` the raymarcher marches), dispatched over each
 * batch of points. It needs only a `GPUDevice`: the editor's mesh worker
 * asks for one of its own, a caller with the renderer's device can pass it.
 */
import { MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING, type MeshAtlasData } from '../codegen/index.ts';
import type { FieldBatch } from './extract.ts';

/** Points per dispatch at most (the storage buffers' size: 12 bytes in, 4 out, each). */
const CAPACITY = 1 << 18;
const WORKGROUP = 64;

/** The compute entry over a scene module that defines `sceneDistance(p: vec3f) -> f32`. */
export function gpuFieldWgsl(sceneWgsl: string): string {
  return `${sceneWgsl}

// Mesh export: the field at a batch of points (x, y, z each), one distance per point.
@group(0) @binding(0) var<storage, read> isoformMeshPoints: array<f32>;
@group(0) @binding(1) var<storage, read_write> isoformMeshOut: array<f32>;

@compute @workgroup_size(${WORKGROUP})
fn isoformMeshField(@builtin(global_invocation_id) id: vec3u) {
  let i: u32 = id.x + id.y * ${WORKGROUP * 65535}u;
  if (i >= arrayLength(&isoformMeshOut)) { return; }
  isoformMeshOut[i] = sceneDistance(vec3f(isoformMeshPoints[i * 3u], isoformMeshPoints[i * 3u + 1u], isoformMeshPoints[i * 3u + 2u]));
}
`;
}

export interface GpuField {
  readonly field: FieldBatch;
  destroy(): void;
}

/**
 * Compiles the entry for a scene module (with its values inlined) on a device. Rejects with the compiler's message.
 * `atlas`: the imported meshes' grids the module samples (codegen's meshAtlasData of the document).
 */
export async function gpuField(device: GPUDevice, sceneWgsl: string, atlas?: MeshAtlasData): Promise<GpuField> {
  const module = device.createShaderModule({ code: gpuFieldWgsl(sceneWgsl) });
  const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
  if (errors.length > 0) throw new Error(`the field's compute shader did not compile: ${errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('; ')}`);
  const pipeline = await device.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'isoformMeshField' } });
  const grids = atlas?.texels ? uploadGrids(device, atlas) : null;
  const run = async (points: Float32Array, out: Float32Array, count: number): Promise<void> => {
    const input = device.createBuffer({ size: Math.max(16, count * 12), usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
    const result = device.createBuffer({ size: Math.max(16, count * 4), usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    const read = device.createBuffer({ size: Math.max(16, count * 4), usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    try {
      device.queue.writeBuffer(input, 0, points.buffer, points.byteOffset, count * 12);
      const bind = device.createBindGroup({
        layout: pipeline.getBindGroupLayout(0),
        entries: [
          { binding: 0, resource: { buffer: input } }, { binding: 1, resource: { buffer: result, size: count * 4 } },
          ...(grids ? [{ binding: MESH_ATLAS_BINDING, resource: grids.view }, { binding: MESH_ATLAS_SAMPLER_BINDING, resource: grids.sampler }] : []),
        ],
      });
      const encoder = device.createCommandEncoder();
      const pass = encoder.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bind);
      const groups = Math.ceil(count / WORKGROUP);
      pass.dispatchWorkgroups(Math.min(groups, 65535), Math.ceil(groups / 65535));
      pass.end();
      encoder.copyBufferToBuffer(result, 0, read, 0, count * 4);
      device.queue.submit([encoder.finish()]);
      await read.mapAsync(GPUMapMode.READ);
      out.set(new Float32Array(read.getMappedRange(0, count * 4)), 0);
      read.unmap();
    } finally {
      input.destroy(); result.destroy(); read.destroy();
    }
  };
  const field: FieldBatch = async (points, out, count) => {
    for (let from = 0; from < count; from += CAPACITY) {
      const n = Math.min(CAPACITY, count - from);
      const part = new Float32Array(n);
      await run(points.subarray(from * 3, (from + n) * 3), part, n);
      out.set(part, from);
    }
  };
  return { field, destroy: () => { /* buffers are per dispatch; the pipeline goes with the device */ } };
}

/** The grid atlas as a 3D texture and a linear sampler (as the renderer binds it). */
function uploadGrids(device: GPUDevice, atlas: MeshAtlasData): { view: GPUTextureView; sampler: GPUSampler } {
  const [w, h, d] = atlas.size;
  const texture = device.createTexture({ size: { width: w, height: h, depthOrArrayLayers: d }, dimension: '3d', format: 'r8unorm', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
  device.queue.writeTexture({ texture }, atlas.texels as Uint8Array<ArrayBuffer>, { bytesPerRow: w, rowsPerImage: h }, { width: w, height: h, depthOrArrayLayers: d });
  return { view: texture.createView({ dimension: '3d' }), sampler: device.createSampler({ magFilter: 'linear', minFilter: 'linear' }) };
}
