/** Public surface of the op library. */
export * from './types.ts';
export * from './registry.ts';
export { sampleStruct, sampleType } from './sample.ts';
export { wgslHelper } from './helper.ts';
export * from './handles.ts';
export { extentOf, EXTENT_UNBOUNDED } from './modifiers/define.ts';
export {
  code, codeInputsOf, codeOutput, codeParamDecls, compileCode, DEFAULT_CODE_PARAMS, DEFAULT_CODE_SOURCE, MAX_CODE_INPUTS, MAX_SOURCE_LENGTH,
  type CodeInput, type CodeProgram, type CodeResult,
} from './code.ts';
export { MESH_ATLAS, MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING, MESH_DERIVED, meshAtlasRequirement } from './primitives/mesh.ts';
export { insertionAt, pathSegments, pointsOf, MAX_PATH_POINTS, type PathMode, type V3 } from './curvePath.ts';
export { pathModeOf } from './pathParams.ts';
