/**
 * Rendering a scene module with the editor's raymarcher
 * (src/renderer/raymarchShader.ts) into an offscreen texture on a page that
 * holds a WebGPU device as `globalThis.device`: no canvas, no compositor.
 * The tests compare pictures with it; the bench times frames with it.
 */
import type { Page } from 'playwright-core';
import { PerspectiveCamera, Vector3 } from 'three';
import { invert4, pixelFootprint } from '../../src/renderer/cameraMath.ts';
import { FRAME_UNIFORM_BYTES, raymarchWgsl } from '../../src/renderer/raymarchShader.ts';
import type { SceneDocument } from '../../src/scene/index.ts';

/** The Frame uniforms for a document's camera and render settings at a size (shadows and occlusion as given). */
export function frameUniforms(doc: SceneDocument, width: number, height: number, o: { shadows?: boolean; ao?: boolean; debugView?: number } = {}): Float32Array {
  const f = new Float32Array(FRAME_UNIFORM_BYTES / 4);
  const cam = new PerspectiveCamera(doc.camera.fov, width / height, 0.05, 200);
  cam.position.set(...doc.camera.position);
  cam.lookAt(new Vector3(...doc.camera.target));
  cam.updateMatrixWorld();
  cam.updateProjectionMatrix();
  const viewProj = cam.projectionMatrix.clone().multiply(cam.matrixWorldInverse);
  const inv = invert4(viewProj.elements);
  const r = doc.render;
  f.set(inv, 0);
  f.set([...doc.camera.position, 1], 16);
  f.set([...r.lightDirection, 0], 20);
  f.set([...r.background, 1], 24);
  f.set([width, height, 1 / width, 1 / height], 28);
  f.set([r.maxSteps, r.maxDistance, r.hitEpsilon, o.debugView ?? 0], 32);
  for (let i = 0; i < 8; i++) { f[36 + i * 2] = 1; f[37 + i * 2] = 0; }
  f.set([(o.shadows ?? r.shadows) ? r.shadowSoftness : 0, (o.ao ?? r.ambientOcclusion) ? r.aoStrength : 0, r.exposure, r.fog], 52);
  f.set([0, 1, 0.1, 0], 56);
  f.set([0, 0, 1, 0], 60);
  f.set(viewProj.elements, 64);
  f.set([0, r.environmentIntensity, 0, r.minWall], 80);
  f.set(pixelFootprint(inv, width), 84);
  return f;
}

export interface TimingRequest {
  readonly sceneWgsl: string;
  /** Storage buffers by binding (binding 1: the values). */
  readonly buffers: Readonly<Record<number, Float32Array | Uint32Array>>;
  readonly frame: Float32Array;
  readonly width: number;
  readonly height: number;
  readonly frames: number;
  /** The raymarcher to prepend the scene to (default: the editor's). */
  readonly raymarcher?: string;
  /** Imported meshes' grid atlas (codegen's meshAtlasData), bound at 7 (texture) and 8 (sampler). */
  readonly atlas?: { readonly size: readonly [number, number, number]; readonly texels: Uint8Array | null };
}

export interface TimingResult {
  /** Module creation to pipeline ready. */
  readonly buildMs: number;
  /** The first frame (the driver compiles here). */
  readonly firstFrameMs: number;
  /** Median of the other frames. */
  readonly frameMs: number;
  /** The fastest frame. */
  readonly minMs: number;
  /** RGBA8 pixels of the last frame, row by row. */
  readonly pixels: Uint8Array;
  readonly error?: string;
}

/** Builds the raymarch pipeline for a scene module, draws one frame and `frames` more (timed), and reads the last back. */
export async function renderOnPage(page: Page, req: TimingRequest): Promise<TimingResult> {
  const code = `${req.sceneWgsl}\n${req.raymarcher ?? raymarchWgsl}`;
  // As base64: millions of values cross to the page in a string far faster than in a JSON array.
  const buffers = Object.entries(req.buffers).map(([b, data]) => ({
    binding: Number(b), data: Buffer.from(data.buffer, data.byteOffset, data.byteLength).toString('base64'), u32: data instanceof Uint32Array,
  }));
  const atlas = req.atlas?.texels ? { size: req.atlas.size, data: Buffer.from(req.atlas.texels).toString('base64') } : null;
  const out = await page.evaluate(async ({ code, buffers, frame, width, height, frames, atlas }) => {
    const d = (globalThis as unknown as { device: GPUDevice }).device;
    const t0 = performance.now();
    const module = d.createShaderModule({ code });
    const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
    if (errors.length) return { error: errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('; ') };
    const bindings: GPUBindGroupLayoutEntry[] = [
      { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      { binding: 3, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
      { binding: 4, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
      ...buffers.map((b) => (b.binding === 6 ? { binding: 6, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'unfilterable-float' as const } }
        : { binding: b.binding, visibility: GPUShaderStage.FRAGMENT, buffer: { type: b.binding === 5 && !b.u32 ? 'uniform' as const : 'read-only-storage' as const } })),
      ...(atlas ? [
        { binding: 7, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' as const, viewDimension: '3d' as const } },
        { binding: 8, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' as const } },
      ] : []),
    ];
    const bgl = d.createBindGroupLayout({ entries: bindings });
    const pipeline = await d.createRenderPipelineAsync({
      layout: d.createPipelineLayout({ bindGroupLayouts: [bgl] }),
      vertex: { module, entryPoint: 'vs_main' },
      fragment: { module, entryPoint: 'fs_main', targets: [{ format: 'rgba8unorm' }] },
      primitive: { topology: 'triangle-list' },
      depthStencil: { format: 'depth24plus', depthWriteEnabled: true, depthCompare: 'always' },
    });
    const buildMs = performance.now() - t0;
    const frameBuf = d.createBuffer({ size: frame.length * 4, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    d.queue.writeBuffer(frameBuf, 0, new Float32Array(frame));
    const env = d.createTexture({ size: [1, 1], format: 'rgba8unorm', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
    const entries: GPUBindGroupEntry[] = [
      { binding: 0, resource: { buffer: frameBuf } },
      { binding: 3, resource: env.createView() },
      { binding: 4, resource: d.createSampler({ magFilter: 'linear', minFilter: 'linear' }) },
    ];
    if (atlas) {
      const raw = atob(atlas.data);
      const u8 = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) u8[i] = raw.charCodeAt(i);
      const [w, h, z] = atlas.size;
      const texture = d.createTexture({ size: { width: w, height: h, depthOrArrayLayers: z }, dimension: '3d', format: 'r8unorm', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
      d.queue.writeTexture({ texture }, u8, { bytesPerRow: w, rowsPerImage: h }, { width: w, height: h, depthOrArrayLayers: z });
      entries.push({ binding: 7, resource: texture.createView({ dimension: '3d' }) }, { binding: 8, resource: d.createSampler({ magFilter: 'linear', minFilter: 'linear' }) });
    }
    for (const b of buffers) {
      const raw = atob(b.data);
      const bytes = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) bytes[i] = raw.charCodeAt(i);
      if (b.binding === 6) {
        const texels = bytes.byteLength / 16;
        const tex = d.createTexture({ size: [texels, 1], format: 'rgba32float', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
        d.queue.writeTexture({ texture: tex }, new Float32Array(bytes.buffer), { bytesPerRow: texels * 16 }, [texels, 1]);
        entries.push({ binding: 6, resource: tex.createView() });
        continue;
      }
      const uniform = b.binding === 5 && !b.u32;
      const data = b.u32 ? new Uint32Array(bytes.buffer) : new Float32Array(bytes.buffer);
      const buf = d.createBuffer({ size: Math.max(16, Math.ceil(data.byteLength / 16) * 16), usage: (uniform ? GPUBufferUsage.UNIFORM : GPUBufferUsage.STORAGE) | GPUBufferUsage.COPY_DST });
      d.queue.writeBuffer(buf, 0, data);
      entries.push({ binding: b.binding, resource: { buffer: buf } });
    }
    const bindGroup = d.createBindGroup({ layout: bgl, entries });
    const target = d.createTexture({ size: [width, height], format: 'rgba8unorm', usage: GPUTextureUsage.RENDER_ATTACHMENT | GPUTextureUsage.COPY_SRC });
    const depth = d.createTexture({ size: [width, height], format: 'depth24plus', usage: GPUTextureUsage.RENDER_ATTACHMENT });
    const draw = async () => {
      const s = performance.now();
      const enc = d.createCommandEncoder();
      const pass = enc.beginRenderPass({
        colorAttachments: [{ view: target.createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
        depthStencilAttachment: { view: depth.createView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' },
      });
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bindGroup);
      pass.draw(3);
      pass.end();
      d.queue.submit([enc.finish()]);
      await d.queue.onSubmittedWorkDone();
      return performance.now() - s;
    };
    const firstFrameMs = await draw();
    const times: number[] = [];
    for (let i = 0; i < frames; i++) times.push(await draw());
    times.sort((a, b) => a - b);
    const bpr = Math.ceil(width * 4 / 256) * 256;
    const read = d.createBuffer({ size: bpr * height, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    const enc = d.createCommandEncoder();
    enc.copyTextureToBuffer({ texture: target }, { buffer: read, bytesPerRow: bpr }, [width, height]);
    d.queue.submit([enc.finish()]);
    await read.mapAsync(GPUMapMode.READ);
    const raw = new Uint8Array(read.getMappedRange());
    let px = '';
    for (let y = 0; y < height; y++) {
      const row = raw.subarray(y * bpr, y * bpr + width * 4);
      for (let x = 0; x < row.length; x += 4096) px += String.fromCharCode(...row.subarray(x, x + 4096));
    }
    read.unmap();
    for (const t of [target, depth, env]) t.destroy();
    return { buildMs, firstFrameMs, frameMs: times[Math.floor(times.length / 2)]!, minMs: times[0]!, pixels: btoa(px) };
  }, { code, buffers, frame: Array.from(req.frame), width: req.width, height: req.height, frames: req.frames, atlas });
  if ('error' in out) return { buildMs: 0, firstFrameMs: 0, frameMs: Number.NaN, minMs: Number.NaN, pixels: new Uint8Array(), error: out.error };
  return { ...out, pixels: new Uint8Array(Buffer.from(out.pixels, 'base64')) };
}

/** How many pixels differ by more than `tolerance` (0..255) in any channel. */
export function differingPixels(a: Uint8Array, b: Uint8Array, tolerance = 8): number {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i]! - b[i]!) > tolerance || Math.abs(a[i + 1]! - b[i + 1]!) > tolerance || Math.abs(a[i + 2]! - b[i + 2]!) > tolerance) n++;
  }
  return n;
}
