/**
 * WebGPU for the unit tests: the system Chromium on SwiftShader, driven by
 * playwright-core, one browser per test worker, reused across calls and
 * closed after the file (see setup.ts). Dawn in Node (the `webgpu` package)
 * did the same job but crashed at random on these 2-core machines, more often
 * the larger the module; Chromium's GPU process compiles the same Tint and
 * runs the same SwiftShader without that.
 */
import { createServer, type Server } from 'node:http';
import { chromium, type Browser, type Page } from 'playwright-core';
import { assertChromium, chromiumArgs, chromiumPath } from '../../e2e/chromium.ts';
import { renderOnPage, type TimingRequest } from './render.ts';

export interface WgslMessage {
  readonly type: string;
  readonly line: number;
  readonly column: number;
  readonly message: string;
}

interface Session { browser: Browser; page: Page; server: Server }
type Api = 'webgpu' | 'webgl';
const sessions = new Map<Api, Promise<Session>>();

/**
 * Chromium's flags for each API: WebGPU on SwiftShader needs ANGLE on Vulkan
 * (e2e/chromium.ts), while WebGL 2 on SwiftShader needs ANGLE's own
 * SwiftShader backend, so each gets its own browser.
 */
const argsFor: Record<Api, string[]> = {
  webgpu: chromiumArgs,
  webgl: [...chromiumArgs.filter((a) => a !== '--use-angle=vulkan'), '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
};

async function open(api: Api): Promise<Session> {
  assertChromium();
  // navigator.gpu needs a secure context: a page served from localhost.
  const server = createServer((_req, res) => { res.setHeader('content-type', 'text/html'); res.end('<!doctype html><title>isoform tests</title>'); });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const port = (server.address() as { port: number }).port;
  const browser = await chromium.launch({ executablePath: chromiumPath, args: argsFor[api], headless: true });
  const page = await browser.newPage();
  // Code compiled with kept function names calls a helper the page does not have.
  await page.addInitScript('globalThis.__name = (f) => f;');
  await page.goto(`http://localhost:${port}/`);
  if (api === 'webgpu') {
    const ok = await page.evaluate(async () => {
      const adapter = await navigator.gpu?.requestAdapter();
      if (!adapter) return false;
      (globalThis as unknown as { device: GPUDevice }).device = await adapter.requestDevice();
      return true;
    });
    if (!ok) throw new Error('Chromium gave no WebGPU adapter: check the SwiftShader flags in e2e/chromium.ts');
  }
  return { browser, page, server };
}

export function page(api: Api = 'webgpu'): Promise<Page> {
  let s = sessions.get(api);
  if (!s) { s = open(api); sessions.set(api, s); }
  return s.then((x) => x.page);
}

/** Closes the browsers (called after each test file). */
export async function closeGpu(): Promise<void> {
  const all = [...sessions.values()];
  sessions.clear();
  for (const s of all) {
    const { browser, server } = await s;
    await browser.close();
    server.close();
  }
}

/** Compiles WGSL with Chromium's Tint and returns its messages (errors and warnings). */
export async function tintMessages(code: string): Promise<WgslMessage[]> {
  return (await page()).evaluate(async (code) => {
    const device = (globalThis as unknown as { device: GPUDevice }).device;
    const info = await device.createShaderModule({ code }).getCompilationInfo();
    return info.messages.map((m) => ({ type: m.type, line: m.lineNum, column: m.linePos, message: m.message }));
  }, code);
}

export async function tintErrors(code: string): Promise<string[]> {
  return (await tintMessages(code)).filter((m) => m.type === 'error').map((m) => `${m.line}:${m.column} ${m.message}`);
}

interface ComputeRequest {
  code: string;
  /** Each buffer's floats as base64 (millions of values cross to the page in a string, not a JSON array), and its size. */
  buffers: { binding: number; data: string; bytes: number }[];
  workgroups: number;
  resultBinding: number;
  resultBytes: number;
  /** Imported meshes' grid atlas (codegen's meshAtlasData), bound at 7 (texture) and 8 (sampler). */
  atlas?: { size: readonly [number, number, number]; data: string };
}

/** An atlas for a compute request (base64 of its texels). */
export function atlasRequest(atlas: { size: readonly [number, number, number]; texels: Uint8Array | null } | undefined): ComputeRequest['atlas'] {
  return atlas?.texels ? { size: atlas.size, data: Buffer.from(atlas.texels).toString('base64') } : undefined;
}

/** Runs a compute shader (entry point `main`) and reads back the result buffer as floats. */
async function compute(req: ComputeRequest): Promise<number[]> {
  const out = await (await page()).evaluate(async (req) => {
    const d = (globalThis as unknown as { device: GPUDevice }).device;
    const module = d.createShaderModule({ code: req.code });
    const errors = (await module.getCompilationInfo()).messages.filter((m) => m.type === 'error');
    if (errors.length > 0) return `WGSL errors: ${errors.map((m) => `${m.lineNum}:${m.linePos} ${m.message}`).join('; ')}`;
    d.pushErrorScope('validation');
    const pipeline = await d.createComputePipelineAsync({ layout: 'auto', compute: { module, entryPoint: 'main' } });
    const entries: GPUBindGroupEntry[] = req.buffers.map(({ binding, data, bytes }) => {
      const raw = atob(data);
      const u8 = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) u8[i] = raw.charCodeAt(i);
      const buffer = d.createBuffer({ size: Math.max(16, Math.ceil(bytes / 16) * 16), usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
      if (u8.byteLength > 0) d.queue.writeBuffer(buffer, 0, u8);
      return { binding, resource: { buffer } };
    });
    const results = d.createBuffer({ size: req.resultBytes, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC });
    const readback = d.createBuffer({ size: req.resultBytes, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST });
    entries.push({ binding: req.resultBinding, resource: { buffer: results } });
    if (req.atlas) {
      const raw = atob(req.atlas.data);
      const u8 = new Uint8Array(raw.length);
      for (let i = 0; i < raw.length; i++) u8[i] = raw.charCodeAt(i);
      const [w, h, z] = req.atlas.size;
      const texture = d.createTexture({ size: { width: w, height: h, depthOrArrayLayers: z }, dimension: '3d', format: 'r8unorm', usage: GPUTextureUsage.TEXTURE_BINDING | GPUTextureUsage.COPY_DST });
      d.queue.writeTexture({ texture }, u8, { bytesPerRow: w, rowsPerImage: h }, { width: w, height: h, depthOrArrayLayers: z });
      entries.push({ binding: 7, resource: texture.createView({ dimension: '3d' }) });
      entries.push({ binding: 8, resource: d.createSampler({ magFilter: 'linear', minFilter: 'linear' }) });
    }
    const enc = d.createCommandEncoder();
    const pass = enc.beginComputePass();
    pass.setPipeline(pipeline);
    pass.setBindGroup(0, d.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries }));
    pass.dispatchWorkgroups(req.workgroups);
    pass.end();
    enc.copyBufferToBuffer(results, 0, readback, 0, req.resultBytes);
    d.queue.submit([enc.finish()]);
    const error = await d.popErrorScope();
    if (error) return `WebGPU error: ${error.message}`;
    await readback.mapAsync(GPUMapMode.READ);
    const floats = Array.from(new Float32Array(readback.getMappedRange()));
    readback.unmap();
    for (const b of [results, readback]) b.destroy();
    return floats;
  }, req);
  if (typeof out === 'string') throw new Error(out);
  return out;
}

export interface EvaluatedSample {
  d: number;
  color: [number, number, number];
  id: number;
  /** Roughness, metalness. */
  finish: [number, number];
}

/** A node function to evaluate: its name and whether it takes a 2D point (p.xy). */
export interface NodeCall {
  readonly fn: string;
  readonly dim: 2 | 3;
}

/**
 * Evaluates node functions of one scene module, each at its own points, in
 * one dispatch: results[c][i] is call c at points[c][i].
 */
export async function evaluateNodes(
  sceneWgsl: string, values: Float32Array, calls: readonly NodeCall[], points: readonly (readonly (readonly number[])[])[],
  atlas?: ComputeRequest['atlas'],
): Promise<EvaluatedSample[][]> {
  const perCase = points[0]!.length;
  if (points.some((p) => p.length !== perCase)) throw new Error('every call needs the same number of points');
  const branches = calls.map((c, i) => `  if (c == ${i}u) { return ${c.fn}(${c.dim === 2 ? 'p.xy' : 'p'}); }`).join('\n');
  const total = calls.length * perCase;
  const code = `${sceneWgsl}
@group(0) @binding(2) var<storage, read> points: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> results: array<vec4f>;
fn evalCase(c: u32, p: vec3f) -> Sample {
${branches}
  return Sample(0.0, vec3f(0.0), 0u, vec2f(0.0));
}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) gid: vec3u) {
  let i = gid.x;
  if (i >= ${total}u) { return; }
  let s = evalCase(i / ${perCase}u, points[i].xyz);
  results[i * 2u] = vec4f(s.d, s.color);
  results[i * 2u + 1u] = vec4f(f32(s.id), s.finish, 0.0);
}
`;
  const base64 = (f: Float32Array) => Buffer.from(f.buffer, f.byteOffset, f.byteLength).toString('base64');
  const pts = Float32Array.from(points.flatMap((ps) => ps.flatMap((p) => [p[0]!, p[1]!, p[2] ?? 0, 0])));
  const buffers = [{ binding: 2, data: base64(pts), bytes: pts.byteLength }];
  // The live module's values array has a fixed size: the buffer bound must hold all of it (the rest is zero).
  const capacity = /values: array<vec4f, (\d+)>/.exec(sceneWgsl);
  if (capacity) {
    const bytes = Number(capacity[1]) * 16;
    buffers.push({ binding: 1, data: base64(values.subarray(0, bytes / 4)), bytes });
  }
  const out = await compute({ code, buffers, workgroups: Math.ceil(total / 64), resultBinding: 3, resultBytes: total * 32, ...(atlas ? { atlas } : {}) });
  return calls.map((_, c) => points[c]!.map((_, i) => {
    const o = (c * perCase + i) * 8;
    return { d: out[o]!, color: [out[o + 1]!, out[o + 2]!, out[o + 3]!] as [number, number, number], id: out[o + 4]!, finish: [out[o + 5]!, out[o + 6]!] as [number, number] };
  }));
}

/** Runs `sceneSample` of a scene module at each point and returns distance, colour and picking id. */
export async function evaluateScene(
  sceneWgsl: string, values: Float32Array, points: readonly (readonly [number, number, number])[], atlas?: ComputeRequest['atlas'],
): Promise<EvaluatedSample[]> {
  const [out] = await evaluateNodes(sceneWgsl, values, [{ fn: 'sceneSample', dim: 3 }], [points], atlas);
  return out!;
}

/**
 * Draws a GLSL ES 3.00 fragment shader over a width x height target in WebGL 2
 * (ANGLE on SwiftShader) and reads it back, bottom row first. `points`, when
 * given, is bound as a one-row RGBA32F texture `points`; `float` renders to
 * RGBA32F instead of bytes. `uniforms` sets float uniforms by name.
 */
async function drawFragment(fragment: string, width: number, height: number, o: {
  points?: readonly (readonly number[])[]; float?: boolean; uniforms?: Record<string, number[]>;
} = {}): Promise<number[]> {
  const out = await (await page('webgl')).evaluate(({ fragment, width, height, data, float, uniforms }) => {
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = height;
    const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true });
    if (!gl) return 'no WebGL 2';
    if (float && !gl.getExtension('EXT_color_buffer_float')) return 'no float render targets';
    // (No named inner functions: the test runners' transforms would wrap them in helpers the page lacks.)
    const shaders = ([
      [gl.VERTEX_SHADER, '#version 300 es\nvoid main() { vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }'],
      [gl.FRAGMENT_SHADER, fragment],
    ] as [number, string][]).map(([type, src]) => {
      const sh = gl.createShader(type)!;
      gl.shaderSource(sh, src);
      gl.compileShader(sh);
      return gl.getShaderParameter(sh, gl.COMPILE_STATUS) ? sh : `GLSL errors: ${gl.getShaderInfoLog(sh)}`;
    });
    const [vs, fs] = shaders as [WebGLShader | string, WebGLShader | string];
    if (typeof vs === 'string') return vs;
    if (typeof fs === 'string') return fs;
    const prog = gl.createProgram()!;
    gl.attachShader(prog, vs);
    gl.attachShader(prog, fs);
    gl.linkProgram(prog);
    if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) return `link: ${gl.getProgramInfoLog(prog)}`;
    gl.useProgram(prog);
    // The render target first: binding it uses texture unit 0, where the points then go.
    if (float) {
      const target = gl.createTexture();
      gl.bindTexture(gl.TEXTURE_2D, target);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, null);
      gl.bindFramebuffer(gl.FRAMEBUFFER, gl.createFramebuffer());
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
    }
    if (data) {
      const tex = gl.createTexture();
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, data.length / 4, 1, 0, gl.RGBA, gl.FLOAT, new Float32Array(data));
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.uniform1i(gl.getUniformLocation(prog, 'points'), 0);
    }
    for (const [name, v] of Object.entries(uniforms)) {
      const at = gl.getUniformLocation(prog, name);
      if (v.length === 1) gl.uniform1fv(at, v);
      else if (v.length === 3) gl.uniform3fv(at, v);
      else gl.uniform4fv(at, v);
    }
    gl.viewport(0, 0, width, height);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const pixels = float ? new Float32Array(width * height * 4) : new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, float ? gl.FLOAT : gl.UNSIGNED_BYTE, pixels);
    return Array.from(pixels);
  }, {
    fragment, width, height, float: !!o.float, uniforms: o.uniforms ?? {},
    data: o.points ? o.points.flatMap((p) => [p[0]!, p[1]!, p[2] ?? 0, 0]) : null,
  });
  if (typeof out === 'string') throw new Error(out);
  return out;
}

/**
 * Runs a GLSL ES 3.00 module's `sceneSample` at each point in WebGL 2, one
 * fragment per point into a float target: the check that exported GLSL
 * computes what the WGSL does.
 */
export async function evaluateGlsl(glslModule: string, points: readonly (readonly number[])[]): Promise<EvaluatedSample[]> {
  const fragment = `#version 300 es
precision highp float;
precision highp int;
${glslModule}
uniform highp sampler2D points;
out vec4 result;
void main() {
  ivec2 at = ivec2(gl_FragCoord.xy);
  Sample s = sceneSample(texelFetch(points, ivec2(at.x, 0), 0).xyz);
  result = at.y == 0 ? vec4(s.d, s.color) : vec4(float(s.id), s.finish, 0.0);
}`;
  const n = points.length;
  const out = await drawFragment(fragment, n, 2, { points, float: true });
  return points.map((_, i) => ({
    d: out[i * 4]!, color: [out[i * 4 + 1]!, out[i * 4 + 2]!, out[i * 4 + 3]!] as [number, number, number], id: out[(n + i) * 4]!,
    finish: [out[(n + i) * 4 + 1]!, out[(n + i) * 4 + 2]!] as [number, number],
  }));
}

/**
 * Renders a Shadertoy image shader (`mainImage`) at width x height in WebGL 2
 * and returns RGBA bytes, bottom row first, as Shadertoy would show it.
 */
export async function renderShadertoy(shader: string, width: number, height: number): Promise<Uint8Array> {
  const fragment = `#version 300 es
precision highp float;
precision highp int;
uniform vec3 iResolution;
uniform vec4 iMouse;
uniform float iTime;
${shader}
out vec4 shadertoyColor;
void main() { mainImage(shadertoyColor, gl_FragCoord.xy); }`;
  return new Uint8Array(await drawFragment(fragment, width, height, { uniforms: { iResolution: [width, height, 1], iMouse: [0, 0, 0, 0] } }));
}

/**
 * Draws one frame of a scene module with the editor's raymarcher, offscreen
 * (tests/helpers/render.ts), and returns its RGBA8 pixels.
 */
export async function renderPicture(
  sceneWgsl: string, values: Float32Array, frame: Float32Array, width: number, height: number, atlas?: TimingRequest['atlas'],
): Promise<Uint8Array> {
  const capacity = /values: array<vec4f, (\d+)>/.exec(sceneWgsl);
  const buffers: Record<number, Float32Array> = {};
  if (capacity) {
    const padded = new Float32Array(Number(capacity[1]) * 4);
    padded.set(values.subarray(0, padded.length));
    buffers[1] = padded;
  }
  const r = await renderOnPage(await page(), { sceneWgsl, buffers, frame, width, height, frames: 0, ...(atlas ? { atlas } : {}) });
  if (r.error) throw new Error(r.error);
  return r.pixels;
}
