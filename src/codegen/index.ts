/**
 * Codegen's public surface: document -> { AST, layout } -> WGSL text.
 */
import { printWgsl } from '../ast/index.ts';
import type { SceneDocument } from '../scene/index.ts';
import { lowerScene, type CompileOptions, type SceneModule } from './compile.ts';
import { structureKey } from './structure.ts';

export { lowerScene, FAR, type CompileOptions, type Diagnostic, type SceneModule } from './compile.ts';
export { buildLayout, nodeBounds, packValues, rotationRows, type NodeLayout, type ValueLayout } from './layout.ts';
export { structureKey } from './structure.ts';

export interface CompiledScene extends SceneModule {
  readonly structureKey: string;
  readonly wgsl: string;
}

/** Lowers and prints a scene as a WGSL module. */
export function compileScene(doc: SceneDocument, options: CompileOptions = {}): CompiledScene {
  const lowered = lowerScene(doc, options);
  return { ...lowered, structureKey: structureKey(doc), wgsl: printWgsl(lowered.ast) };
}

/**
 * Compiles only when the structure changed since `previous`; otherwise
 * returns `previous` itself, so callers can tell by identity that the code
 * (and the pipeline) can stay.
 */
export function compileIfChanged(doc: SceneDocument, previous: CompiledScene | null, options: CompileOptions = {}): CompiledScene {
  if (previous && previous.structureKey === structureKey(doc)) return previous;
  return compileScene(doc, options);
}
export { exportShader, exportTargets, type ExportedShader, type ExportTarget } from './export.ts';
