/**
 * WebGPU in Node through the `webgpu` package (Dawn): Tint validation with no
 * GPU (backend=null) and real compute on SwiftShader's Vulkan driver, which
 * Debian's chromium package ships (it also needs libvulkan1). Dawn runs in a
 * fresh child process per call (`dawnServer.mjs`, see why there).
 */
import { runDawn } from './dawnClient.ts';

export interface WgslMessage {
  readonly type: string;
  readonly line: number;
  readonly column: number;
  readonly message: string;
}

/** Compiles WGSL with Tint and returns its messages (errors and warnings). */
export async function tintMessages(code: string): Promise<WgslMessage[]> {
  const [messages] = await runDawn<WgslMessage[]>([{ op: 'validate', code }]);
  return messages!;
}

const errorLines = (ms: readonly WgslMessage[]): string[] =>
  ms.filter((m) => m.type === 'error').map((m) => `${m.line}:${m.column} ${m.message}`);

export async function tintErrors(code: string): Promise<string[]> {
  return errorLines(await tintMessages(code));
}

export interface EvaluatedSample {
  d: number;
  color: [number, number, number];
  id: number;
}

/**
 * Runs `sceneSample` of a scene module at each point on the GPU (SwiftShader)
 * and returns the distance, colour and picking id per point.
 */
export async function evaluateScene(
  sceneWgsl: string, values: Float32Array, points: readonly (readonly [number, number, number])[],
): Promise<EvaluatedSample[]> {
  const code = `${sceneWgsl}
@group(0) @binding(2) var<storage, read> points: array<vec4f>;
@group(0) @binding(3) var<storage, read_write> results: array<vec4f>;
@compute @workgroup_size(1)
fn main(@builtin(global_invocation_id) gid: vec3u) {
  let s = sceneSample(points[gid.x].xyz);
  results[gid.x * 2u] = vec4f(s.d, s.color);
  results[gid.x * 2u + 1u] = vec4f(f32(s.id), 0.0, 0.0, 0.0);
}
`;
  const pointData = points.flatMap((p) => [p[0], p[1], p[2], 0]);
  const buffers = [{ binding: 2, data: pointData }];
  if (sceneWgsl.includes('> values:')) buffers.push({ binding: 1, data: Array.from(values) });
  const [out] = await runDawn<number[]>([{ op: 'compute', code, buffers, dispatch: points.length, resultBinding: 3, resultBytes: points.length * 32 }]);
  if (!out) throw new Error('no result from the Dawn helper');
  return points.map((_, i) => ({
    d: out[i * 8]!,
    color: [out[i * 8 + 1]!, out[i * 8 + 2]!, out[i * 8 + 3]!],
    id: out[i * 8 + 4]!,
  }));
}
