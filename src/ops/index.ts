/** Public surface of the op library. */
export * from './types.ts';
export * from './registry.ts';
export { sampleStruct, sampleType } from './sample.ts';
export { wgslHelper } from './helper.ts';
export * from './handles.ts';
export { extentOf, EXTENT_UNBOUNDED } from './modifiers/define.ts';
