/**
 * `isoform` as a library (built to lib/index.mjs by scripts/buildLib.mjs):
 * read and check scene documents, compile them to WGSL, export shader code
 * for other targets, evaluate the field in JavaScript, and mesh it. The
 * editor and the viewer element are separate entry points (the browser
 * bundles); this one runs anywhere, Node included.
 *
 *   import { parseDocumentJson, compileScene, exportShader } from 'isoform';
 */
export {
  validateDocument, serializeDocument, createDefaultScene, createEmptyScene, typecheckScene, CURRENT_VERSION, FORMAT,
  type SceneDocument, type SceneNode, type ValidationResult,
} from './scene/index.ts';
export {
  compileScene, compileJs, exportShader, exportTargets, packValues, contentBounds, structureKey,
  type CompiledScene, type CompileOptions, type ExportTarget, type ExportedShader,
} from './codegen/index.ts';
export { extractSurface, checkMesh, writeMesh, meshFormats, importSceneModule, batchOf, surfaceOf, type Mesh, type MeshFormat } from './mesh/index.ts';
export { opKinds, getOp, modifierKinds, getModifier } from './ops/index.ts';
