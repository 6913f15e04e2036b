/**
 * The module a renderer draws with at rest (Renderer.setRestSource): the
 * scene with its values inlined, as exported, so frames while nothing
 * changes cost what a hand-written shader would. The editor and the viewer
 * element both use it; it needs the inline lowering, not the export printers.
 */
import { printWgsl } from '../ast/index.ts';
import { readsData } from './plan.ts';
import type { SceneDocument } from '../scene/index.ts';
import { lowerScene } from './compile.ts';
import type { CompiledScene } from './live.ts';

/** Most lines an inlined module may have and still be built at rest (a build grows with its size). */
export const REST_MAX_LINES = 4000;

/**
 * The inlined module for `doc`, drawn by the program `compiled`, or null
 * where it would not pay: a program with a pruned union keeps its buffer
 * module (the inlined one has no grid, so it evaluates every child
 * everywhere: on the thousand shapes, many times slower), and a module past
 * REST_MAX_LINES costs more to build than a few frames save. A text keeps
 * its buffer module too: its words inlined are a constant array read at
 * run-time indices, which a GPU compiler may copy into every invocation.
 */
export function restModule(doc: SceneDocument, compiled: CompiledScene): string | null {
  if (compiled.layout.plan.plans.some((p) => p.grid !== null || readsData(p))) return null;
  const wgsl = printWgsl(lowerScene(doc, { values: 'inline' }).ast);
  return wgsl.split('\n').length > REST_MAX_LINES ? null : wgsl;
}
