/**
 * The live module on its own: what the editor and the viewer need to draw a
 * document (a program plan, its WGSL, the values packed for it), without the
 * export lowering, so the viewer element ships none of it.
 */
import { printWgsl, shortHash, type Module } from '../ast/index.ts';
import { shownScene, walk, type Diagnostic, type SceneDocument, type SceneTyping } from '../scene/index.ts';
import { meshAtlasData, type MeshAtlasData } from './atlas.ts';
import { lowerLive } from './lowerLive.ts';
import { LayoutMismatchError, packDocument, packValues, pickIdsOf, type NodePlace, type ValueLayout } from './pack.ts';
import { MIN_CAPACITY, planProgram, readsData, Shapes, type ProgramPlan } from './plan.ts';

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

export interface CompiledScene extends SceneModule {
  /**
   * The program's identity: equal keys, the same WGSL and the same layout.
   * (The document's shape, which decides whether an edit is structural, is `shape`.)
   */
  readonly structureKey: string;
  readonly wgsl: string;
}

/**
 * The values array's capacity: room for the document and half as much again,
 * in powers of two from MIN_CAPACITY, so that adding nodes rarely outgrows it
 * (outgrowing it builds a new program).
 */
export function capacityFor(slots: number, reserve = 0): number {
  let c = MIN_CAPACITY;
  while (c < slots * 1.5 + reserve) c *= 2;
  return c;
}

/**
 * Room a program with a text keeps for its words (in slots, four words
 * each): 4 MB, what about a thousand characters take, so that typing stays
 * a values edit however the text grows (text/block.ts).
 */
export const TEXT_RESERVE = 1 << 18;

/** What both lowerings start from: the shown document, its shapes, the plan, and where each node's record goes. */
export function planScene(input: SceneDocument, options: CompileOptions = {}, known?: Shapes): {
  doc: SceneDocument; shapes: Shapes; plan: ProgramPlan; layout: ValueLayout; places: Map<string, NodePlace>; pickIds: string[]; diagnostics: Diagnostic[];
} {
  // Hidden nodes are not drawn, picked or exported: codegen never sees them.
  const shapes = known ?? new Shapes(shownScene(input));
  const doc = shapes.doc;
  const plan = planProgram(shapes, { prune: options.prune });
  const packed = packDocument(doc, { plan, slotCount: Number.MAX_SAFE_INTEGER }, true, shapes);
  const texts = plan.plans.some(readsData);
  const layout: ValueLayout = { plan, slotCount: capacityFor(packed.values.length / 4, texts ? TEXT_RESERVE : 0) };
  return { doc, shapes, plan, layout, places: packed.nodes, pickIds: pickIdsOf(doc), diagnostics: [...shapes.typing.diagnostics] };
}

/** The live module's AST for a document. */
export function lowerLiveScene(input: SceneDocument, options: CompileOptions = {}, known?: Shapes): SceneModule {
  const { plan, layout, places, pickIds, diagnostics } = planScene(input, options, known);
  const live = lowerLive(plan, layout.slotCount, options.valuesGroup ?? 0, options.valuesBinding ?? 1, options.nodeEntries ? places : null);
  const functionNames = new Map<string, string>();
  for (const [id, at] of places) functionNames.set(id, live.functionOf.get(at.plan.key)!);
  return { ast: live.ast, layout, diagnostics, pickIds, functionNames, nodeEntries: live.nodeEntries, shape: plan.shape };
}

/** Prints a lowered module and names the program. */
export function printScene(lowered: SceneModule): CompiledScene {
  const wgsl = printWgsl(lowered.ast);
  return { ...lowered, structureKey: `${shortHash(lowered.shape)}-${shortHash(wgsl)}-${wgsl.length}`, wgsl };
}

/** The march's step where a scene holds a field declared approximate (a code node's default): shorter, so it rarely oversteps. */
export const APPROXIMATE_STEP = 0.6;

const stepCache = new WeakMap<SceneDocument, number>();

/** The share of the field's distance the march steps for a document: APPROXIMATE_STEP where a shown code node declares itself approximate, else 1. */
export function marchStepOf(doc: SceneDocument): number {
  const shown = shownScene(doc);
  const hit = stepCache.get(shown);
  if (hit !== undefined) return hit;
  let approximate = false;
  walk(shown.root, (n) => { if (n.source !== undefined && (n.exactness ?? 'approximate') === 'approximate') approximate = true; });
  const step = approximate ? APPROXIMATE_STEP : 1;
  stepCache.set(shown, step);
  return step;
}

/**
 * The program to draw `doc` with and its values. The program on screen
 * (`previous`) is kept whenever the document fits it: the same shape, and
 * room in its values array. Callers tell by identity (`compiled ===
 * previous`) that no pipeline needs building. `typing` is the shown
 * document's type check, done once here for every use of this edit.
 */
export function prepareScene(doc: SceneDocument, previous: CompiledScene | null, options: CompileOptions = {}): { compiled: CompiledScene; values: Float32Array; typing: SceneTyping; atlas: MeshAtlasData } {
  const shapes = new Shapes(shownScene(doc));
  const atlas = meshAtlasData(shapes.doc);
  if (previous && previous.shape === shapes.shape()) {
    try {
      return { compiled: previous, values: packValues(doc, previous.layout, shapes), typing: shapes.typing, atlas };
    } catch (e) {
      if (!(e instanceof LayoutMismatchError)) throw e;
      // Outgrew the program's values array: build one with more room.
    }
  }
  const compiled = printScene(lowerLiveScene(doc, options, shapes));
  return { compiled, values: packValues(doc, compiled.layout, shapes), typing: shapes.typing, atlas };
}

/**
 * Compiles only when `doc` does not fit `previous` (see prepareScene);
 * otherwise returns `previous` itself.
 */
export function compileIfChanged(doc: SceneDocument, previous: CompiledScene | null, options: CompileOptions = {}): CompiledScene {
  return prepareScene(doc, previous, options).compiled;
}
