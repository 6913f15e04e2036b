/**
 * The WebGPU raymarch renderer. Draws on demand, never in a busy loop.
 *
 * A `Program` is one compiled scene structure: its pipeline, its values buffer
 * and bind group. A structural change builds a new program asynchronously
 * while the current one keeps drawing; it is swapped in when ready. A build
 * that fails leaves the current program in place and reports the error.
 */
import type { CompiledScene, MeshAtlasData } from '../codegen/index.ts';
import { MeshAtlasBinding } from './meshAtlas.ts';
import {
  FRAME_ENVIRONMENT_OFFSET, FRAME_FOOTPRINT_OFFSET, FRAME_HIGHLIGHT_OFFSET, FRAME_IRRADIANCE_OFFSET, FRAME_OVERLAY_OFFSET,
  FRAME_PEERS_OFFSET, FRAME_SHADING_OFFSET, FRAME_SLICE_OFFSET, FRAME_UNIFORM_BYTES, FRAME_VIEW_PROJ_OFFSET, highlightData, peerData,
} from './frameLayout.ts';
import { uploadEnvironment, type EnvironmentMap, type EnvironmentTexture } from './environment.ts';
import { DEPTH_FORMAT, PipelineCache } from './pipelineCache.ts';
import { PresentationError } from './gpu.ts';
import { invert4, pixelFootprint } from './cameraMath.ts';
import { RestPipelines } from './restPipeline.ts';

/** The debug view that counts evaluations (DEBUG_VIEWS 'cost'); the rest pipeline cannot draw it. */
const COST_VIEW = 9;

/** A triangle mesh in world space to draw with the scene (a reference for scale or tracing). */
export interface ReferenceMesh {
  /** x, y, z per vertex, three vertices per triangle (not indexed). */
  readonly positions: Float32Array;
  /** A normal per vertex, like `positions`. */
  readonly normals: Float32Array;
  /** Linear RGB. */
  readonly color: readonly [number, number, number];
}

export interface CameraUniforms {
  /** Inverse of projection * view, column-major (three.js `elements`). */
  readonly invViewProj: ArrayLike<number>;
  readonly position: readonly [number, number, number];
}

export interface MarchSettings {
  readonly maxSteps: number;
  readonly maxDistance: number;
  /** Hit threshold in pixels: the field below this fraction of the pixel's footprint is a hit. */
  readonly hitEpsilon: number;
  readonly lightDirection: readonly [number, number, number];
  readonly background: readonly [number, number, number];
  /** A value of DEBUG_VIEWS (0 shaded). */
  readonly debugView: number;
  /** Soft shadows from the key light, and their sharpness k (larger: harder). Default on, 8. */
  readonly shadows?: boolean;
  readonly shadowSoftness?: number;
  /** Ambient occlusion and its strength 0..1. Default on, 1. */
  readonly ambientOcclusion?: boolean;
  readonly aoStrength?: number;
  /** Multiplies the light before gamma. Default 1. */
  readonly exposure?: number;
  /** Fog density towards the sky (0: none). Default 0.0008. */
  readonly fog?: number;
  /** Multiplies the environment's light (the image set by `setEnvironment`, or the gradient sky). Default 1. */
  readonly environmentIntensity?: number;
  /** The Thickness view's threshold: walls thinner than this show red. Default 0.05. */
  readonly minWall?: number;
  /** World-space grid lines over any view, every `gridSpacing` units. */
  readonly grid?: boolean;
  readonly gridSpacing?: number;
  /** The distance-slice view's plane (unit normal, offset along it) and contour spacing. */
  readonly slice?: { readonly normal: readonly [number, number, number]; readonly offset: number; readonly spacing: number };
}

export interface RendererStats {
  pipelineBuilds: number;
  /** Rest pipelines built (values inlined), and frames drawn with one. */
  restBuilds: number;
  restFrames: number;
  failedBuilds: number;
  frames: number;
  valueWrites: number;
  /** Grid atlases uploaded (imported meshes added, removed or hidden). */
  atlasUploads: number;
  /** Milliseconds from the last structural `setScene` to its first frame. */
  lastSwapMs: number;
}

interface Program {
  readonly key: string;
  readonly module: GPUShaderModule;
  readonly pipeline: GPURenderPipeline;
  readonly values: GPUBuffer;
  /** Remade when the environment texture changes. */
  bindGroup: GPUBindGroup;
  /** The picking pipeline, built on the first pick. */
  pick?: Promise<GPUComputePipeline>;
  /** The pick pass's bindings (made again when the atlas changes). */
  pickBindGroup?: GPUBindGroup;
}

/** What a pick found: the pick id (0: nothing) and the ray distance, for the program with `key`. */
export interface PickResult {
  readonly id: number;
  readonly t: number;
  readonly key: string;
}

export class Renderer {
  readonly stats: RendererStats = { pipelineBuilds: 0, restBuilds: 0, restFrames: 0, failedBuilds: 0, frames: 0, valueWrites: 0, atlasUploads: 0, lastSwapMs: 0 };
  /** Called after each frame is submitted. */
  onFrame: (() => void) | null = null;
  /** Test hook: rewrites generated source before compiling (to simulate a broken shader). */
  sourceTransform: ((wgsl: string) => string) | null = null;

  private readonly context: GPUCanvasContext;
  private readonly frameBuffer: GPUBuffer;
  private readonly frameData = new Float32Array(FRAME_UNIFORM_BYTES / 4);
  private readonly cache: PipelineCache;
  private current: Program | null = null;
  private pendingKey: string | null = null;
  private pendingValues: Float32Array | null = null;
  private buildGeneration = 0;
  private frameRequested = false;
  private swapStartedAt = 0;
  private building: Promise<void> = Promise.resolve();
  private readonly pickIo: GPUBuffer;
  private readonly pickRead: GPUBuffer;
  private environment: EnvironmentTexture;
  private readonly environmentSampler: GPUSampler;
  private picking: Promise<unknown> = Promise.resolve();
  private readonly rest: RestPipelines;
  private readonly atlas: MeshAtlasBinding;

  /** `cache`: layouts and pipelines to share with other renderers on the device (default: this renderer's own). */
  constructor(readonly device: GPUDevice, readonly canvas: HTMLCanvasElement, readonly format: GPUTextureFormat, cache?: PipelineCache) {
    const context = canvas.getContext('webgpu');
    if (!context) throw new PresentationError('the canvas gave no WebGPU context');
    this.context = context;
    try {
      context.configure({ device, format, alphaMode: 'opaque' });
    } catch (e) {
      throw new PresentationError(`configuring the canvas failed: ${(e as Error).message.replace(/\.$/, '')}`);
    }
    this.cache = cache ?? new PipelineCache(device, format);
    this.rest = new RestPipelines((code, label) => this.cache.pipeline(code, label, false), () => {
      this.stats.restBuilds++;
      this.requestRender();
    });
    this.frameBuffer = device.createBuffer({ size: FRAME_UNIFORM_BYTES, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.pickIo = device.createBuffer({ size: 16, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST | GPUBufferUsage.COPY_SRC, label: 'pick io' });
    this.pickRead = device.createBuffer({ size: 16, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST, label: 'pick readback' });
    this.environment = uploadEnvironment(device, null);
    this.atlas = new MeshAtlasBinding(device);
    // Round the world in u; clamped at the poles in v.
    this.environmentSampler = device.createSampler({
      addressModeU: 'repeat', addressModeV: 'clamp-to-edge', magFilter: 'linear', minFilter: 'linear', mipmapFilter: 'linear',
    });
    this.frameData[FRAME_ENVIRONMENT_OFFSET + 1] = 1;
    this.frameData[FRAME_OVERLAY_OFFSET + 3] = 1;
    this.setHighlight([]);
    this.setPeerHighlight([]);
  }

  /** The structure key of the program on screen. */
  get currentKey(): string | null {
    return this.current?.key ?? null;
  }

  /** Resolves when every started build has finished (swapped or failed). */
  whenBuilt(): Promise<void> {
    return this.building;
  }

  /**
   * Makes `scene` the scene to draw. Same structure as on screen (or being
   * built): nothing happens. New structure: a pipeline is built; the old one
   * draws until it is ready. Rejects with ShaderCompileError on bad WGSL.
   */
  setScene(scene: Pick<CompiledScene, 'structureKey' | 'wgsl' | 'layout'>, values: Float32Array, replacesPicture = false): Promise<void> {
    const key = scene.structureKey;
    // Another document: its predecessor's picture must not stand in for it while it builds.
    if (replacesPicture && key !== this.current?.key) {
      this.blankUntilBuilt = true;
      this.requestRender();
    }
    if (key === this.pendingKey) {
      this.pendingValues = values;
      return this.building;
    }
    if (key === this.current?.key) {
      // Back to the structure on screen: drop any build in flight.
      this.buildGeneration++;
      this.pendingKey = null;
      this.pendingValues = null;
      this.writeValues(key, values);
      return this.building;
    }
    this.pendingKey = key;
    this.pendingValues = values;
    const generation = ++this.buildGeneration;
    const build = this.build(scene, generation);
    this.building = build.catch(() => undefined);
    return build;
  }

  /**
   * Builds run one at a time, and a build whose structure was superseded
   * while it waited never starts: a burst of structural edits (undo held down,
   * a script) costs the GPU at most the build in flight and the last one.
   */
  private async build(scene: Pick<CompiledScene, 'structureKey' | 'wgsl' | 'layout'>, generation: number): Promise<void> {
    await this.building;
    if (generation !== this.buildGeneration) return;
    const startedAt = performance.now();
    const sceneSource = this.sourceTransform ? this.sourceTransform(scene.wgsl) : scene.wgsl;
    try {
      const { module, pipeline } = await this.cache.pipeline(sceneSource, `scene ${scene.structureKey.slice(0, 40)}`);
      if (generation !== this.buildGeneration) return; // a newer structure superseded this one
      this.stats.pipelineBuilds++;
      const values = this.device.createBuffer({
        size: Math.max(16, scene.layout.slotCount * 16),
        usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST,
        label: 'scene values',
      });
      const bindGroup = this.drawBindGroup(values);
      const old = this.current;
      this.current = { key: scene.structureKey, module, pipeline, values, bindGroup };
      this.blankUntilBuilt = false;
      this.pendingKey = null;
      if (this.pendingValues) this.writeValues(scene.structureKey, this.pendingValues);
      this.pendingValues = null;
      this.swapStartedAt = startedAt;
      old?.values.destroy();
      this.rest.changed();
      this.requestRender();
    } catch (e) {
      if (generation === this.buildGeneration) {
        this.pendingKey = null;
        this.pendingValues = null;
        this.stats.failedBuilds++;
      }
      throw e;
    }
  }

  private drawBindGroup(values: GPUBuffer): GPUBindGroup {
    return this.device.createBindGroup({
      layout: this.cache.bindGroupLayout,
      entries: [
        { binding: 0, resource: { buffer: this.frameBuffer } },
        { binding: 1, resource: { buffer: values } },
        { binding: 3, resource: this.environment.texture.createView() },
        { binding: 4, resource: this.environmentSampler },
        ...this.atlas.entries(),
      ],
    });
  }

  /**
   * The imported meshes' grids (codegen's meshAtlasData for the document
   * drawn). Equal keys keep the texture; a new atlas is a texture and a bind
   * group, never a pipeline.
   */
  setMeshAtlas(data: MeshAtlasData): void {
    if (!this.atlas.set(data)) return;
    this.stats.atlasUploads++;
    if (this.current) {
      this.current.bindGroup = this.drawBindGroup(this.current.values);
      this.current.pickBindGroup = undefined;
    }
    this.rest.changed();
    this.requestRender();
  }

  /**
   * Lights the scene with an environment image (background, reflections and
   * diffuse light), or with the background colour's gradient when null. A
   * texture and uniforms: no rebuild.
   */
  setEnvironment(map: EnvironmentMap | null): void {
    const old = this.environment;
    this.environment = uploadEnvironment(this.device, map);
    old.texture.destroy();
    this.frameData[FRAME_ENVIRONMENT_OFFSET] = map ? 1 : 0;
    this.frameData[FRAME_ENVIRONMENT_OFFSET + 2] = this.environment.lastLevel;
    this.frameData.set(map ? map.irradiance : new Float32Array(36), FRAME_IRRADIANCE_OFFSET);
    if (this.current) this.current.bindGroup = this.drawBindGroup(this.current.values);
    this.requestRender();
  }

  /** Whether an environment image lights the scene. */
  get hasEnvironment(): boolean {
    return this.frameData[FRAME_ENVIRONMENT_OFFSET] === 1;
  }

  /** Writes runtime values for the program with `key` (current or being built). */
  writeValues(key: string, values: Float32Array): void {
    if (key === this.pendingKey) {
      this.pendingValues = values;
      return;
    }
    if (!this.current || key !== this.current.key) return;
    this.device.queue.writeBuffer(this.current.values, 0, values.buffer, values.byteOffset, Math.min(values.byteLength, this.current.values.size));
    this.stats.valueWrites++;
    this.rest.changed();
    this.requestRender();
  }

  /**
   * Frames at rest: once values have not changed for `restDelayMs` and frames
   * keep coming, `source` gives the scene module with those values inlined
   * (codegen's restModule), or null where that would not pay, and a pipeline
   * is built from it in the background (restPipeline.ts). Frames draw with it
   * once it is ready, until the next value write or swap, which draws with
   * the buffer pipeline again at once (the buffer always holds the values).
   */
  setRestSource(source: (() => string | null) | null): void {
    this.rest.source = source;
    this.rest.changed();
  }

  /** How long values must stay unchanged before a rest pipeline is built (ms). */
  get restDelayMs(): number {
    return this.rest.delayMs;
  }

  set restDelayMs(ms: number) {
    this.rest.delayMs = ms;
  }

  /** Whether the frames now draw with a rest pipeline. */
  get atRest(): boolean {
    return this.rest.pipelineFor(this.current) !== null;
  }

  setCamera(camera: CameraUniforms): void {
    this.frameData.set(Array.from(camera.invViewProj).slice(0, 16), 0);
    this.frameData.set(invert4(camera.invViewProj), FRAME_VIEW_PROJ_OFFSET);
    this.frameData.set([...camera.position, 1], 16);
    this.requestRender();
  }

  /**
   * Tints the surfaces whose pick ids fall in `ranges` (inclusive; at most
   * eight, the rest are not shown). A uniform: no rebuild.
   */
  setHighlight(ranges: readonly (readonly [number, number])[]): void {
    this.frameData.set(highlightData(ranges), FRAME_HIGHLIGHT_OFFSET);
    this.requestRender();
  }

  /** Outlines others' selections in a room, each range in its person's colour (0xRRGGBB; at most four). A uniform. */
  setPeerHighlight(ranges: readonly { readonly first: number; readonly last: number; readonly color: number }[]): void {
    this.frameData.set(peerData(ranges), FRAME_PEERS_OFFSET);
    this.requestRender();
  }

  /**
   * Marches the ray through the pixel at `ndc` (x right, y up, -1..1) with
   * the program on screen and reads back what it hit. Picks run one at a time.
   */
  pick(ndcX: number, ndcY: number): Promise<PickResult | null> {
    const run = async (): Promise<PickResult | null> => {
      const program = this.current;
      if (!program) return null;
      program.pick ??= this.device.createComputePipelineAsync({
        layout: this.cache.pickPipelineLayout,
        compute: { module: program.module, entryPoint: 'cs_pick' },
      });
      const pipeline = await program.pick;
      if (program !== this.current) return null; // swapped while the pipeline was built
      const bindGroup = program.pickBindGroup ??= this.device.createBindGroup({
        layout: this.cache.pickLayout,
        entries: [
          { binding: 0, resource: { buffer: this.frameBuffer } },
          { binding: 1, resource: { buffer: program.values } },
          { binding: 2, resource: { buffer: this.pickIo } },
          ...this.atlas.entries(),
        ],
      });
      this.writeFrame();
      this.device.queue.writeBuffer(this.pickIo, 0, new Float32Array([ndcX, ndcY, 0, -1]));
      const encoder = this.device.createCommandEncoder();
      const pass = encoder.beginComputePass();
      pass.setPipeline(pipeline);
      pass.setBindGroup(0, bindGroup);
      pass.dispatchWorkgroups(1);
      pass.end();
      encoder.copyBufferToBuffer(this.pickIo, 0, this.pickRead, 0, 16);
      this.device.queue.submit([encoder.finish()]);
      await this.pickRead.mapAsync(GPUMapMode.READ);
      const out = new Float32Array(this.pickRead.getMappedRange().slice(0));
      this.pickRead.unmap();
      return { id: Math.round(out[2]!), t: out[3]!, key: program.key };
    };
    const result = this.picking.then(run, run);
    this.picking = result.catch(() => undefined);
    return result;
  }

  /**
   * The march's step as a share of the field's distance: 1 for a scene of
   * exact fields and bounds, less where one declares itself approximate
   * (`CompiledScene.marchStep`). A uniform: no rebuild.
   */
  setMarchStep(share: number): void {
    const v = Math.min(1, Math.max(0.05, share));
    if (this.frameData[FRAME_OVERLAY_OFFSET + 3] === v) return;
    this.frameData[FRAME_OVERLAY_OFFSET + 3] = v;
    this.requestRender();
  }

  setSettings(s: MarchSettings): void {
    this.frameData.set([...s.lightDirection, 0], 20);
    this.frameData.set([...s.background, 1], 24);
    this.frameData.set([s.maxSteps, s.maxDistance, s.hitEpsilon, s.debugView], 32);
    const shadows = s.shadows ?? true, ao = s.ambientOcclusion ?? true;
    this.frameData.set([shadows ? Math.max(0.5, s.shadowSoftness ?? 8) : 0, ao ? Math.max(0, s.aoStrength ?? 1) : 0, s.exposure ?? 1, s.fog ?? 0.0008], FRAME_SHADING_OFFSET);
    this.frameData[FRAME_ENVIRONMENT_OFFSET + 1] = s.environmentIntensity ?? 1;
    this.frameData[FRAME_ENVIRONMENT_OFFSET + 3] = s.minWall ?? 0.05;
    const slice = s.slice ?? { normal: [0, 0, 1], offset: 0, spacing: 0.1 };
    this.frameData.set([s.grid ? 1 : 0, s.gridSpacing ?? 1, slice.spacing, this.frameData[FRAME_OVERLAY_OFFSET + 3] || 1], FRAME_OVERLAY_OFFSET);
    const len = Math.hypot(...slice.normal) || 1;
    this.frameData.set([slice.normal[0] / len, slice.normal[1] / len, slice.normal[2] / len, slice.offset], FRAME_SLICE_OFFSET);
    this.requestRender();
  }

  /** Matches the canvas's drawing buffer to its displayed size times devicePixelRatio. */
  resize(cssWidth: number, cssHeight: number, pixelRatio: number): void {
    const w = Math.max(1, Math.round(cssWidth * pixelRatio));
    const h = Math.max(1, Math.round(cssHeight * pixelRatio));
    if (this.canvas.width !== w || this.canvas.height !== h) {
      this.canvas.width = w;
      this.canvas.height = h;
    }
    this.requestRender();
  }

  private pausedFrame = false;
  private _paused = false;

  /**
   * While paused (off screen, a hidden tab) no frame is drawn; a frame
   * requested meanwhile is drawn on resuming.
   */
  get paused(): boolean {
    return this._paused;
  }

  set paused(on: boolean) {
    this._paused = on;
    if (!on && this.pausedFrame) {
      this.pausedFrame = false;
      this.requestRender();
    }
  }

  /** Schedules one frame on the next animation frame (several requests make one frame). */
  requestRender(): void {
    if (this._paused) {
      this.pausedFrame = true;
      return;
    }
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.draw();
    });
  }

  private writeFrame(): void {
    const w = this.canvas.width;
    const h = this.canvas.height;
    this.frameData.set([w, h, 1 / w, 1 / h], 28);
    this.frameData.set(pixelFootprint(this.frameData.subarray(0, 16), w), FRAME_FOOTPRINT_OFFSET);
    this.device.queue.writeBuffer(this.frameBuffer, 0, this.frameData);
  }

  private depth: GPUTexture | null = null;
  private meshes: { buffer: GPUBuffer; color: GPUBuffer; bindGroup: GPUBindGroup; count: number }[] = [];

  /**
   * Meshes to draw with the scene, in world space (reference meshes). They
   * share the depth buffer with the march: the field hides them where it is
   * nearer and they hide it. Replaces the meshes set before; [] removes them.
   */
  setMeshes(meshes: readonly ReferenceMesh[]): void {
    for (const m of this.meshes) {
      m.buffer.destroy();
      m.color.destroy();
    }
    this.meshes = [];
    if (meshes.length > 0) {
      const { layout } = this.cache.meshPipeline();
      for (const m of meshes) {
        const count = Math.floor(m.positions.length / 3);
        if (count < 3) continue;
        const data = new Float32Array(count * 6);
        for (let i = 0; i < count; i++) {
          data.set(m.positions.subarray(i * 3, i * 3 + 3), i * 6);
          data.set(m.normals.subarray(i * 3, i * 3 + 3), i * 6 + 3);
        }
        const buffer = this.device.createBuffer({ size: data.byteLength, usage: GPUBufferUsage.VERTEX | GPUBufferUsage.COPY_DST, label: 'reference mesh' });
        this.device.queue.writeBuffer(buffer, 0, data);
        const color = this.device.createBuffer({ size: 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
        this.device.queue.writeBuffer(color, 0, new Float32Array([...m.color, 1]));
        const bindGroup = this.device.createBindGroup({
          layout,
          entries: [{ binding: 0, resource: { buffer: this.frameBuffer } }, { binding: 1, resource: { buffer: color } }],
        });
        this.meshes.push({ buffer, color, bindGroup, count });
      }
    }
    this.requestRender();
  }

  /** How many reference meshes are drawn. */
  get meshCount(): number {
    return this.meshes.length;
  }

  private depthView(): GPUTextureView {
    const w = this.canvas.width, h = this.canvas.height;
    if (!this.depth || this.depth.width !== w || this.depth.height !== h) {
      this.depth?.destroy();
      this.depth = this.device.createTexture({ size: [w, h], format: DEPTH_FORMAT, usage: GPUTextureUsage.RENDER_ATTACHMENT, label: 'depth' });
    }
    return this.depth.createView();
  }

  /** While another document's program builds, frames are only the background. */
  private blankUntilBuilt = false;

  /** Draws one frame now, if a program is ready. */
  draw(): void {
    if (!this.current) return;
    this.writeFrame();
    const encoder = this.device.createCommandEncoder();
    if (this.blankUntilBuilt) {
      const [r, g, b] = this.frameData.subarray(24, 27);
      encoder.beginRenderPass({
        colorAttachments: [{ view: this.context.getCurrentTexture().createView(), loadOp: 'clear', storeOp: 'store', clearValue: [r!, g!, b!, 1] }],
      }).end();
      this.device.queue.submit([encoder.finish()]);
      return;
    }
    const pass = encoder.beginRenderPass({
      colorAttachments: [{ view: this.context.getCurrentTexture().createView(), loadOp: 'clear', storeOp: 'store', clearValue: [0, 0, 0, 1] }],
      depthStencilAttachment: { view: this.depthView(), depthClearValue: 1, depthLoadOp: 'clear', depthStoreOp: 'store' },
    });
    // The cost view counts the live module's evaluations, which an inlined module does not.
    const rest = this.frameData[35] !== COST_VIEW ? this.rest.pipelineFor(this.current) : null;
    pass.setPipeline(rest ?? this.current.pipeline);
    pass.setBindGroup(0, this.current.bindGroup);
    if (rest) this.stats.restFrames++;
    pass.draw(3);
    if (this.meshes.length > 0) {
      pass.setPipeline(this.cache.meshPipeline().pipeline);
      for (const m of this.meshes) {
        pass.setBindGroup(0, m.bindGroup);
        pass.setVertexBuffer(0, m.buffer);
        pass.draw(m.count);
      }
    }
    pass.end();
    this.device.queue.submit([encoder.finish()]);
    if (this.swapStartedAt > 0) {
      this.stats.lastSwapMs = performance.now() - this.swapStartedAt;
      this.swapStartedAt = 0;
    }
    this.stats.frames++;
    this.rest.framed(() => this.current, this.pendingKey !== null);
    this.onFrame?.();
  }

  /**
   * Draws a frame now and returns it scaled to cover `width` x `height`, as a
   * JPEG data URL (for thumbnails); null before the first program is ready.
   * It reads the canvas in the task that drew it, while its texture still
   * holds the frame, so it waits for the GPU.
   */
  snapshot(width: number, height: number): string | null {
    if (!this.current) return null;
    this.draw();
    const out = document.createElement('canvas');
    out.width = width;
    out.height = height;
    const ctx = out.getContext('2d');
    if (!ctx) return null;
    const sw = this.canvas.width, sh = this.canvas.height;
    const scale = Math.max(width / sw, height / sh);
    const w = width / scale, h = height / scale;
    ctx.drawImage(this.canvas, (sw - w) / 2, (sh - h) / 2, w, h, 0, 0, width, height);
    return out.toDataURL('image/jpeg', 0.85);
  }

  /** Releases this renderer's buffers and its canvas (the shared cache stays); it draws no more. */
  destroy(): void {
    this.buildGeneration++;
    this.rest.clear();
    this.current?.values.destroy();
    this.current = null;
    this.frameBuffer.destroy();
    this.setMeshes([]);
    this.depth?.destroy();
    this.pickIo.destroy();
    this.pickRead.destroy();
    this.environment.texture.destroy();
    this.context.unconfigure();
  }

  /** Resolves when the GPU has finished all submitted work. */
  async finished(): Promise<void> {
    await this.device.queue.onSubmittedWorkDone();
  }

  /** True while a frame is scheduled but not yet drawn. */
  get framePending(): boolean {
    return this.frameRequested;
  }
}
