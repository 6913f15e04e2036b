/**
 * Codegen's public surface: document -> { AST, plan, layout } -> WGSL text,
 * and the values packed for a program.
 */
import { printWgsl } from '../ast/index.ts';
import type { SceneDocument } from '../scene/index.ts';
import { lowerScene, type CompileOptions, type SceneModule } from './compile.ts';
import { LayoutMismatchError, packValues } from './pack.ts';
import { structureKey } from './structure.ts';

export { lowerScene, capacityFor, FAR, type CompileOptions, type Diagnostic, type SceneModule } from './compile.ts';
export { nodeBounds, packValues, packDocument, pickIdsOf, LayoutMismatchError, type ValueLayout, type NodePlace } from './pack.ts';
export { planProgram, Shapes, STATIC_MAX, PRUNE_MIN, type NodePlan, type GroupPlan, type ProgramPlan } from './plan.ts';
export { rotationRows } from './lowerInline.ts';
export { structureKey } from './structure.ts';

export interface CompiledScene extends SceneModule {
  /**
   * The program's identity: equal keys, the same WGSL and the same layout.
   * (The document's shape, which decides whether an edit is structural, is `shape`.)
   */
  readonly structureKey: string;
  readonly wgsl: string;
}

/** FNV-1a, 32 bits, as hex: a short name for a long text. */
function hash(text: string): string {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h.toString(16).padStart(8, '0');
}

/** Lowers and prints a scene as a WGSL module. */
export function compileScene(doc: SceneDocument, options: CompileOptions = {}): CompiledScene {
  const lowered = lowerScene(doc, options);
  const wgsl = printWgsl(lowered.ast);
  return { ...lowered, structureKey: `${hash(lowered.shape)}-${hash(wgsl)}-${wgsl.length}`, wgsl };
}

/**
 * The program to draw `doc` with and its values. The program on screen
 * (`previous`) is kept whenever the document fits it: the same shape, and
 * room in its values array. Callers tell by identity (`compiled ===
 * previous`) that no pipeline needs building.
 */
export function prepareScene(doc: SceneDocument, previous: CompiledScene | null, options: CompileOptions = {}): { compiled: CompiledScene; values: Float32Array } {
  if (previous && previous.shape === structureKey(doc)) {
    try {
      return { compiled: previous, values: packValues(doc, previous.layout) };
    } catch (e) {
      if (!(e instanceof LayoutMismatchError)) throw e;
      // Outgrew the program's values array: build one with more room.
    }
  }
  const compiled = compileScene(doc, options);
  return { compiled, values: packValues(doc, compiled.layout) };
}

/**
 * Compiles only when `doc` does not fit `previous` (see prepareScene);
 * otherwise returns `previous` itself.
 */
export function compileIfChanged(doc: SceneDocument, previous: CompiledScene | null, options: CompileOptions = {}): CompiledScene {
  return prepareScene(doc, previous, options).compiled;
}
export { exportShader, exportTargets, type ExportedShader, type ExportTarget } from './export.ts';
