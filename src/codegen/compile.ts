/**
 * Scene -> AST, two ways from one document:
 *  - `buffer` (the editor, the viewer): the live module of a program plan
 *    (plan.ts, lowerLive.ts, live.ts), every value read from the values
 *    buffer, so a values edit never changes the code;
 *  - `inline` (exports): named constants and one function pair per node
 *    (lowerInline.ts), so the module stands alone and reads by hand.
 */
import { visibleScene, walk, type SceneDocument, type SceneNode } from '../scene/index.ts';
import { lowerInline } from './lowerInline.ts';
import { lowerLiveScene, planScene, type CompileOptions, type SceneModule } from './live.ts';
import { Bounds } from './pack.ts';
import { Shapes } from './plan.ts';

export type { Diagnostic } from '../scene/index.ts';
export { FAR } from './lowerLive.ts';
export { capacityFor, type CompileOptions, type SceneModule } from './live.ts';

/** Lowers a validated document to a WGSL-ready AST module. */
export function lowerScene(input: SceneDocument, options: CompileOptions = {}): SceneModule {
  if (options.values !== 'inline') return lowerLiveScene(input, options);
  const { doc: drawn, shapes: drawnShapes, plan, layout, pickIds, diagnostics } = planScene(input, options);
  // The export keeps instances (one function per component); boxes and pick ids come from what is drawn.
  const visible = visibleScene(input);
  const nodes = new Map<string, SceneNode>();
  walk(drawn.root, (n) => { nodes.set(n.id, n); });
  const facts = { bounds: new Bounds(drawnShapes), nodes, pickIds: new Map(pickIds.map((id, i) => [id, i + 1])) };
  const { ast, functionNames } = lowerInline(visible, visible === drawn ? drawnShapes : new Shapes(visible), facts);
  return { ast, layout, diagnostics, pickIds, functionNames, nodeEntries: new Map(), shape: plan.shape };
}
