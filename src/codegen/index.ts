/**
 * Codegen's public surface: document -> { AST, plan, layout } -> WGSL text,
 * and the values packed for a program.
 */
import { printJs } from '../ast/index.ts';
import { visibleScene, type SceneDocument } from '../scene/index.ts';
import { MESH_ATLAS } from '../ops/index.ts';
import { atlasLayout, atlasTexels } from './atlas.ts';
import { lowerScene, type CompileOptions } from './compile.ts';
import { printScene, type CompiledScene } from './live.ts';

export { lowerScene, capacityFor, FAR, type CompileOptions, type Diagnostic, type SceneModule } from './compile.ts';
export { APPROXIMATE_STEP, compileIfChanged, marchStepOf, prepareScene, type CompiledScene } from './live.ts';
export { contentBounds, nodeBounds, packValues, packDocument, pickIdsOf, LayoutMismatchError, type ValueLayout, type NodePlace } from './pack.ts';
export { planProgram, Shapes, STATIC_MAX, PRUNE_MIN, type NodePlan, type GroupPlan, type ProgramPlan } from './plan.ts';
export { rotationRows } from './lowerInline.ts';
export { structureKey } from './structure.ts';

/** Lowers and prints a scene as a WGSL module (the live module, or with values inline the export one). */
export function compileScene(doc: SceneDocument, options: CompileOptions = {}): CompiledScene {
  return printScene(lowerScene(doc, options));
}

export { exportShader, exportTargets, ExportRefused, type ExportedShader, type ExportTarget } from './export.ts';

export { restModule, REST_MAX_LINES } from './rest.ts';

/**
 * The scene as a JavaScript ES module (values inlined), exporting
 * `sceneDistance(p)` and `sceneSample(p)` with `p` an array [x, y, z]: the
 * field on the CPU, in f32 as the GPU computes it (src/ast/printJs.ts).
 */
export function compileJs(doc: SceneDocument): string {
  const source = printJs(lowerScene(doc, { values: 'inline' }).ast);
  const atlas = atlasLayout(visibleScene(doc));
  if (atlas.entries.length === 0) return source;
  // Imported meshes: the atlas goes in the module (base64, one byte a texel), so it stands alone.
  const texels = atlasTexels(atlas);
  let binary = '';
  for (let i = 0; i < texels.length; i += 0x8000) binary += String.fromCharCode(...texels.subarray(i, i + 0x8000));
  return `${source}
// The grid atlas of the imported meshes: ${atlas.size.join(' x ')} texels.
${MESH_ATLAS}Grid.size = [${atlas.size.join(', ')}];
${MESH_ATLAS}Grid.data = Uint8Array.from(atob('${btoa(binary)}'), (c) => c.charCodeAt(0));
`;
}

export { MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING } from '../ops/index.ts';
export { atlasLayout, atlasTexels, hasMeshes, meshAtlasData, meshValues, sameAtlas, AtlasError, type AtlasLayout, type MeshAtlasData } from './atlas.ts';
