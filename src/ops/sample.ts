/**
 * The `Sample` every node function returns: a distance, a surface colour, the
 * id of the primitive that owns the surface there (for picking and debug
 * views) and its finish (x: roughness, y: metalness, both 0..1). Combiner
 * helpers blend colours and finishes with the same weight as distances.
 */
import { requirement, structDecl, structType, types, type Requirement } from '../ast/index.ts';

export const sampleType = structType('Sample');

export const sampleStruct: Requirement = requirement('Sample', [], () => [
  structDecl('Sample', [
    { name: 'd', type: types.f32 },
    { name: 'color', type: types.vec3f },
    { name: 'id', type: types.u32 },
    { name: 'finish', type: types.vec2f },
  ]),
]);
