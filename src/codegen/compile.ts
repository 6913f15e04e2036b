/**
 * Scene -> AST, two ways from one document:
 *  - `buffer` (the editor, the viewer): the live module of a program plan
 *    (plan.ts, lowerLive.ts), every value read from the values buffer, so a
 *    values edit never changes the code;
 *  - `inline` (exports): named constants and one function pair per node
 *    (lowerInline.ts), so the module stands alone and reads by hand.
 */
import type { Module } from '../ast/index.ts';
import { shownScene, type Diagnostic, type SceneDocument } from '../scene/index.ts';
import { lowerInline } from './lowerInline.ts';
import { lowerLive } from './lowerLive.ts';
import { packDocument, pickIdsOf, type ValueLayout } from './pack.ts';
import { MIN_CAPACITY, planProgram, Shapes } from './plan.ts';

export type { Diagnostic };
export { FAR } from './lowerLive.ts';

export interface CompileOptions {
  /** `buffer` (default): values from the storage buffer; `inline`: named constants. */
  readonly values?: 'buffer' | 'inline';
  /** Where the values buffer is bound (buffer mode). */
  readonly valuesGroup?: number;
  readonly valuesBinding?: number;
  /**
   * Buffer mode: also emit `node_<i>(p) -> Sample` for every node of this
   * document (its place in the buffer is fixed for it), named in `nodeEntries`.
   * For tests that evaluate one node.
   */
  readonly nodeEntries?: boolean;
  /** Buffer mode: prune unions by region (default). Off, every union evaluates all its children (tests compare the two). */
  readonly prune?: boolean;
}

export interface SceneModule {
  readonly ast: Module;
  readonly layout: ValueLayout;
  readonly diagnostics: readonly Diagnostic[];
  /** Node ids by picking id - 1 (the `id` field of a Sample), for the document compiled. */
  readonly pickIds: readonly string[];
  /** Name of the function that evaluates each node (buffer mode: its plan's distance function). */
  readonly functionNames: ReadonlyMap<string, string>;
  /** With `nodeEntries`: the entry function of each node, by id. */
  readonly nodeEntries: ReadonlyMap<string, string>;
  /** The document's shape (`structureKey`): documents with one shape fit one program. */
  readonly shape: string;
}

/**
 * The values array's capacity: room for the document and half as much again,
 * in powers of two from MIN_CAPACITY, so that adding nodes rarely outgrows it
 * (outgrowing it builds a new program).
 */
export function capacityFor(slots: number): number {
  let c = MIN_CAPACITY;
  while (c < slots * 1.5) c *= 2;
  return c;
}

/** Lowers a validated document to a WGSL-ready AST module. */
export function lowerScene(input: SceneDocument, options: CompileOptions = {}): SceneModule {
  // Hidden nodes are not drawn, picked or exported: codegen never sees them.
  const doc = shownScene(input);
  const shapes = new Shapes(doc);
  const plan = planProgram(shapes, { prune: options.prune });
  const pickIds = pickIdsOf(doc);
  const diagnostics = [...shapes.typing.diagnostics];
  const packed = packDocument(doc, { plan, slotCount: Number.MAX_SAFE_INTEGER }, true);
  const layout: ValueLayout = { plan, slotCount: capacityFor(packed.values.length / 4) };
  if (options.values === 'inline') {
    const { ast, functionNames } = lowerInline(doc, shapes);
    return { ast, layout, diagnostics, pickIds, functionNames, nodeEntries: new Map(), shape: plan.shape };
  }
  const live = lowerLive(plan, layout.slotCount, options.valuesGroup ?? 0, options.valuesBinding ?? 1, options.nodeEntries ? packed.nodes : null);
  const functionNames = new Map<string, string>();
  for (const [id, at] of packed.nodes) functionNames.set(id, live.functionOf.get(at.plan.key)!);
  return { ast: live.ast, layout, diagnostics, pickIds, functionNames, nodeEntries: live.nodeEntries, shape: plan.shape };
}
