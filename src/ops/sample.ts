/**
 * The `Sample` every node function returns: a distance, a surface colour and
 * the id of the primitive that owns the surface there (for picking and debug
 * views). Combiner helpers blend colours with the same weight as distances.
 */
import { requirement, structDecl, structType, types, type Requirement } from '../ast/index.ts';

export const sampleType = structType('Sample');

export const sampleStruct: Requirement = requirement('Sample', [], () => [
  structDecl('Sample', [
    { name: 'd', type: types.f32 },
    { name: 'color', type: types.vec3f },
    { name: 'id', type: types.u32 },
  ]),
]);
