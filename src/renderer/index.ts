/** Public surface of the renderer. */
export * from './renderer.ts';
export * from './pipelineCache.ts';
export * from './gpu.ts';
export * from './environment.ts';
export { raymarchWgsl, FRAME_UNIFORM_BYTES, DEBUG_VIEWS, SHADOW_STEPS, AO_TAPS, COST_VIEW_PRIMITIVES } from './raymarchShader.ts';
