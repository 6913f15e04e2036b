/**
 * Scene -> AST, two ways from one document:
 *  - `buffer` (the editor, the viewer): the live module of a program plan
 *    (plan.ts, lowerLive.ts, live.ts), every value read from the values
 *    buffer, so a values edit never changes the code;
 *  - `inline` (exports): named constants and one function pair per node
 *    (lowerInline.ts), so the module stands alone and reads by hand.
 */
import type { SceneDocument } from '../scene/index.ts';
import { lowerInline } from './lowerInline.ts';
import { lowerLiveScene, planScene, type CompileOptions, type SceneModule } from './live.ts';

export type { Diagnostic } from '../scene/index.ts';
export { FAR } from './lowerLive.ts';
export { capacityFor, type CompileOptions, type SceneModule } from './live.ts';

/** Lowers a validated document to a WGSL-ready AST module. */
export function lowerScene(input: SceneDocument, options: CompileOptions = {}): SceneModule {
  if (options.values !== 'inline') return lowerLiveScene(input, options);
  const { doc, shapes, plan, layout, pickIds, diagnostics } = planScene(input, options);
  const { ast, functionNames } = lowerInline(doc, shapes);
  return { ast, layout, diagnostics, pickIds, functionNames, nodeEntries: new Map(), shape: plan.shape };
}
