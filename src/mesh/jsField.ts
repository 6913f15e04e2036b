/**
 * The field on the CPU: the scene's JavaScript module (src/ast/printJs.ts)
 * loaded as an ES module from its text, as a FieldBatch. Works in Node and
 * in browsers (a `data:` URL import; no DOM).
 */
import type { FieldBatch } from './extract.ts';

export interface SceneModule {
  sceneDistance(p: number[]): number;
  sceneSample(p: number[]): { d: number; color: number[]; id: number };
}

/** Imports a printed scene module. */
export async function importSceneModule(source: string): Promise<SceneModule> {
  const url = `data:text/javascript;base64,${btoa(unescape(encodeURIComponent(source)))}`;
  return (await import(/* @vite-ignore */ url)) as SceneModule;
}

/** Each vertex's colour (linear RGB) from the module's sceneSample. */
export function vertexColors(m: SceneModule, positions: Float32Array): Float32Array {
  const colors = new Float32Array(positions.length);
  const p = [0, 0, 0];
  for (let v = 0; v < positions.length / 3; v++) {
    p[0] = positions[v * 3]!; p[1] = positions[v * 3 + 1]!; p[2] = positions[v * 3 + 2]!;
    const c = m.sceneSample(p).color;
    colors[v * 3] = c[0]!; colors[v * 3 + 1] = c[1]!; colors[v * 3 + 2] = c[2]!;
  }
  return colors;
}

/** A FieldBatch over a loaded module's sceneDistance. */
export function batchOf(m: SceneModule): FieldBatch {
  return (points, out, count) => {
    const p = [0, 0, 0];
    for (let i = 0; i < count; i++) {
      p[0] = points[i * 3]!; p[1] = points[i * 3 + 1]!; p[2] = points[i * 3 + 2]!;
      out[i] = m.sceneDistance(p);
    }
  };
}
