/**
 * Compiling scene shaders: the layouts every renderer on a device shares,
 * the scene pipeline (the scene module with the raymarcher appended, its
 * compile errors located in one or the other) and the reference-mesh
 * pipeline; with `shared`, one pipeline per distinct scene source.
 */
import { meshWgsl, raymarchWgsl } from './raymarchShader.ts';
import { MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING } from '../codegen/index.ts';

/** The depth buffer the raymarch writes and reference meshes test against. */
export const DEPTH_FORMAT: GPUTextureFormat = 'depth24plus';

export interface ShaderMessage {
  readonly line: number;
  readonly column: number;
  readonly message: string;
  /** True when the line is in the generated scene module (not the fixed raymarcher). */
  readonly inScene: boolean;
}

export class ShaderCompileError extends Error {
  override readonly name = 'ShaderCompileError';
  constructor(message: string, readonly messages: readonly ShaderMessage[]) {
    super(message);
  }
}

/**
 * Layouts and compiled pipelines for one device and canvas format. Every
 * renderer has one; renderers that share one (the viewer element's, on one
 * page) share the layouts and, when `shared`, compile each distinct shader
 * once: the second viewer of a scene structure reuses the first one's pipeline.
 */
export class PipelineCache {
  /** Shader modules and pipelines actually compiled (cache hits not counted). */
  builds = 0;
  readonly bindGroupLayout: GPUBindGroupLayout;
  readonly pipelineLayout: GPUPipelineLayout;
  readonly pickLayout: GPUBindGroupLayout;
  readonly pickPipelineLayout: GPUPipelineLayout;
  private readonly entries = new Map<string, Promise<{ module: GPUShaderModule; pipeline: GPURenderPipeline }>>();
  private meshPipelineValue: { pipeline: GPURenderPipeline; layout: GPUBindGroupLayout } | null = null;

  /** The reference-mesh pipeline (fixed code, built on first use). */
  meshPipeline(): { pipeline: GPURenderPipeline; layout: GPUBindGroupLayout } {
    if (this.meshPipelineValue) return this.meshPipelineValue;
    const layout = this.device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.VERTEX | GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
      ],
    });
    const module = this.device.createShaderModule({ code: meshWgsl, label: 'reference mesh' });
    const pipeline = this.device.createRenderPipeline({
      layout: this.device.createPipelineLayout({ bindGroupLayouts: [layout] }),
      vertex: {
        module, entryPoint: 'vs_mesh',
        buffers: [{ arrayStride: 24, attributes: [{ shaderLocation: 0, offset: 0, format: 'float32x3' }, { shaderLocation: 1, offset: 12, format: 'float32x3' }] }],
      },
      fragment: { module, entryPoint: 'fs_mesh', targets: [{ format: this.format }] },
      primitive: { topology: 'triangle-list', cullMode: 'none' },
      depthStencil: { format: DEPTH_FORMAT, depthWriteEnabled: true, depthCompare: 'less' },
    });
    this.meshPipelineValue = { pipeline, layout };
    return this.meshPipelineValue;
  }

  constructor(readonly device: GPUDevice, readonly format: GPUTextureFormat, readonly shared = false) {
    this.bindGroupLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.FRAGMENT, buffer: { type: 'read-only-storage' } },
        { binding: 3, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float' } },
        { binding: 4, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
        // The imported meshes' grid atlas and its sampler (renderer/meshAtlas.ts).
        { binding: MESH_ATLAS_BINDING, visibility: GPUShaderStage.FRAGMENT, texture: { sampleType: 'float', viewDimension: '3d' } },
        { binding: MESH_ATLAS_SAMPLER_BINDING, visibility: GPUShaderStage.FRAGMENT, sampler: { type: 'filtering' } },
      ],
    });
    this.pipelineLayout = device.createPipelineLayout({ bindGroupLayouts: [this.bindGroupLayout] });
    this.pickLayout = device.createBindGroupLayout({
      entries: [
        { binding: 0, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'uniform' } },
        { binding: 1, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'read-only-storage' } },
        { binding: 2, visibility: GPUShaderStage.COMPUTE, buffer: { type: 'storage' } },
        { binding: MESH_ATLAS_BINDING, visibility: GPUShaderStage.COMPUTE, texture: { sampleType: 'float', viewDimension: '3d' } },
        { binding: MESH_ATLAS_SAMPLER_BINDING, visibility: GPUShaderStage.COMPUTE, sampler: { type: 'filtering' } },
      ],
    });
    this.pickPipelineLayout = device.createPipelineLayout({ bindGroupLayouts: [this.pickLayout] });
  }

  /**
   * The module and render pipeline for a scene module's source (the
   * raymarcher is appended here). Rejects with ShaderCompileError, whose
   * lines are counted in the scene module or the raymarcher.
   */
  pipeline(sceneSource: string, label: string, keep = true): Promise<{ module: GPUShaderModule; pipeline: GPURenderPipeline }> {
    const hit = this.shared ? this.entries.get(sceneSource) : undefined;
    if (hit) return hit;
    const built = this.compile(sceneSource, label);
    // A rest pipeline (values inlined) is for one set of values: kept by its renderer only while they hold.
    if (this.shared && keep) {
      this.entries.set(sceneSource, built);
      // A failure is not kept: the next try compiles again.
      built.catch(() => this.entries.delete(sceneSource));
    }
    return built;
  }

  private async compile(sceneSource: string, label: string): Promise<{ module: GPUShaderModule; pipeline: GPURenderPipeline }> {
    const code = `${sceneSource}\n${raymarchWgsl}`;
    const sceneLines = sceneSource.split('\n').length;
    const module = this.device.createShaderModule({ code, label });
    const info = await module.getCompilationInfo();
    const errors = info.messages.filter((m) => m.type === 'error');
    if (errors.length > 0) {
      const messages = errors.map((m) => ({
        line: m.lineNum <= sceneLines ? m.lineNum : m.lineNum - sceneLines,
        column: m.linePos,
        message: m.message,
        inScene: m.lineNum <= sceneLines,
      }));
      const where = (m: ShaderMessage) => `${m.inScene ? 'scene' : 'raymarcher'} ${m.line}:${m.column}`;
      throw new ShaderCompileError(`WGSL compile error: ${messages.map((m) => `${where(m)} ${m.message}`).join('; ')}`, messages);
    }
    const pipeline = await this.device.createRenderPipelineAsync({
      layout: this.pipelineLayout,
      vertex: { module, entryPoint: 'vs_main' },
      fragment: { module, entryPoint: 'fs_main', targets: [{ format: this.format }] },
      primitive: { topology: 'triangle-list' },
      // The march writes its depth (three.js's convention), so meshes drawn after it meet the field correctly.
      depthStencil: { format: DEPTH_FORMAT, depthWriteEnabled: true, depthCompare: 'always' },
    });
    this.builds++;
    return { module, pipeline };
  }
}
