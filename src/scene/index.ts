/** Public surface of the scene document module. */
export * from './types.ts';
export * from './validate.ts';
export * from './edits.ts';
export * from './tree.ts';
export * from './history.ts';
export { createDefaultScene, createEmptyScene, defaultSceneJson } from './defaultScene.ts';
export { checkParamValue } from './paramCheck.ts';
export * from './typecheck.ts';
export * from './modifierEdits.ts';
export * from './shareLink.ts';
export { sceneSchema } from './schema.ts';
export * from './clipboard.ts';
