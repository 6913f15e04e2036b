/**
 * The `mesh` primitive: an imported triangle mesh (STL, OBJ, PLY, glTF) as a
 * sampled signed distance grid (docs/import.md). The node holds the grid
 * (scene/meshGrid.ts); the shader reads it from the grid atlas, a 3D texture
 * every imported node shares (codegen/atlas.ts), through `meshAtlas(uvw)`.
 *
 * Inside the grid's box the field is the trilinear interpolation of the
 * samples (each the exact distance to the triangles, clamped to ±band,
 * rounded down). Outside it the field is max(s - e, e + min(s, 0)), with e
 * the distance to the box and s the sample at the nearest point of the box:
 * both are below the true distance (the box holds the mesh, and the field
 * is 1-Lipschitz), so the march never steps past the mesh from outside; at
 * e = 0 it is s, so the two sides meet without a seam, even where the
 * point is rounded onto the box.
 */
import { call, gridTextureDecl, requirement, type Requirement } from '../../ast/index.ts';
import { wgslHelper } from '../helper.ts';
import type { Aabb, GridInfo, ParamDecl, PrimitiveOp } from '../types.ts';

/** The atlas's sampling function in every module (its texture `meshAtlasTexture`, its sampler `meshAtlasSampler`). */
export const MESH_ATLAS = 'meshAtlas';
/** Where the live module binds the atlas: group 0, texture at 7, its linear sampler at 8. */
export const MESH_ATLAS_BINDING = 7;
export const MESH_ATLAS_SAMPLER_BINDING = 8;

/** The atlas declaration, at the live module's bindings (exports print their own spelling of it). */
export const meshAtlasRequirement: Requirement = requirement(MESH_ATLAS, [], () => [
  gridTextureDecl(MESH_ATLAS, 0, MESH_ATLAS_BINDING, MESH_ATLAS_SAMPLER_BINDING),
]);

const sdMeshGrid = wgslHelper(
  'An imported mesh: its distance grid inside the box lo..hi, sampled from the atlas at p * scale + offset '
  + '(stored 0..1 for -band..band); outside the box a bound from the box and the nearest sample.',
  `
fn sdMeshGrid(p: vec3f, lo: vec3f, hi: vec3f, scale: vec3f, offset: vec3f, band: f32) -> f32 {
  let q: vec3f = clamp(p, lo, hi);
  let e: f32 = length(p - q);
  let s: f32 = (meshAtlas(q * scale + offset) * 2.0 - 1.0) * band;
  return max(s - e, e + min(s, 0.0));
}`,
  [meshAtlasRequirement],
);

const derived = (name: string, label: string, size: 1 | 3): ParamDecl => (size === 3
  ? { name, label, help: `${label} (computed from the grid and the atlas, not set by hand).`, type: 'vec3', structural: false, default: [0, 0, 0], unit: 'none' }
  : { name, label, help: `${label} (computed from the grid, not set by hand).`, type: 'float', structural: false, default: 0, unit: 'none' });

/** The values the field reads, computed by codegen/atlas.ts `meshValues`. */
export const MESH_DERIVED: readonly ParamDecl[] = [
  derived('gridLo', 'Grid box, low corner', 3),
  derived('gridHi', 'Grid box, high corner', 3),
  derived('gridScale', 'Atlas coordinates per unit', 3),
  derived('gridOffset', 'Atlas coordinates at the origin', 3),
  derived('gridBand', 'Largest distance stored', 1),
];

/** The box an imported grid spans, which holds the mesh with a margin. */
export function gridBox(grid: GridInfo): Aabb {
  return { min: grid.min, max: grid.max };
}

export const mesh: PrimitiveOp = {
  kind: 'mesh',
  category: 'primitive',
  label: 'Imported mesh',
  description: 'A triangle mesh from a file (STL, OBJ, PLY, glTF), as a sampled signed distance grid in its own coordinates.',
  signature: { children: 'none', output: 'sdf3' },
  params: [],
  exactness: 'bound',
  exactnessNote: 'Exact at the grid samples (to the triangles, clamped to the band); between them the trilinear interpolation '
    + 'is at most √3/2 of a cell above the exact distance, and outside the grid box a lower bound (docs/import.md).',
  citation: 'Jacobson, Kavan and Sorkine-Hornung, "Robust inside-outside segmentation using generalized winding numbers" (2013); '
    + 'Barill, Dickson, Schmidt, Levin and Jacobson, "Fast winding numbers for soups and clouds" (2018)',
  emit: (ctx) => {
    ctx.require(sdMeshGrid);
    return call('sdMeshGrid', ctx.p, ctx.param('gridLo'), ctx.param('gridHi'), ctx.param('gridScale'), ctx.param('gridOffset'), ctx.param('gridBand'));
  },
  // Without its grid a mesh node has no box; validation refuses such a node, so this is never drawn.
  bounds: () => ({ min: [0, 0, 0], max: [0, 0, 0] }),
  nodeBounds: (node) => (node.grid ? gridBox(node.grid) : null),
  // Outside the box the field is at least the distance to it (max(e, s - e) >= e).
  outsideFactor: () => 1,
  derivedParams: MESH_DERIVED,
  fromFile: true,
};
