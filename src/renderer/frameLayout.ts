/**
 * The `Frame` uniform block that the raymarcher and the mesh pass share: its
 * WGSL struct, the float offsets the renderer writes at, and the packing of
 * the pick-id ranges it highlights (the selection, and others' in a room).
 */

/** Byte size of the `Frame` uniform block (`frameStruct`). */
export const FRAME_UNIFORM_BYTES = 560;
/** Float offsets in `Frame`. */
export const FRAME_HIGHLIGHT_OFFSET = 36;
export const FRAME_SHADING_OFFSET = 52;
export const FRAME_OVERLAY_OFFSET = 56;
export const FRAME_SLICE_OFFSET = 60;
export const FRAME_VIEW_PROJ_OFFSET = 64;
export const FRAME_ENVIRONMENT_OFFSET = 80;
export const FRAME_FOOTPRINT_OFFSET = 84;
export const FRAME_IRRADIANCE_OFFSET = 88;
export const HIGHLIGHT_RANGES = 8;
/** Others' selections in a room: four pick-id ranges, each with its person's colour. */
export const FRAME_PEERS_OFFSET = 124;
export const PEER_RANGES = 4;

/** The selection's pick-id ranges (inclusive; at most `HIGHLIGHT_RANGES`, the rest are not shown), as the block holds them. */
export function highlightData(ranges: readonly (readonly [number, number])[]): Float32Array {
  const data = new Float32Array(HIGHLIGHT_RANGES * 2);
  for (let i = 0; i < HIGHLIGHT_RANGES; i++) {
    const r = ranges[i];
    data[i * 2] = r ? r[0] : 1;
    data[i * 2 + 1] = r ? r[1] : 0;
  }
  return data;
}

/** Others' selections: a pick-id range and its person's colour (0xRRGGBB), at most `PEER_RANGES`. */
export function peerData(ranges: readonly { readonly first: number; readonly last: number; readonly color: number }[]): Float32Array {
  const data = new Float32Array(PEER_RANGES * 4);
  for (let i = 0; i < PEER_RANGES; i++) {
    const r = ranges[i];
    data.set(r ? [r.first, r.last, r.color, 0] : [1, 0, 0, 0], i * 4);
  }
  return data;
}

/** The `Frame` uniform block, shared by the raymarcher and the mesh pass. */
export const frameStruct = /* wgsl */ `
struct Frame {
  invViewProj: mat4x4f,
  cameraPosition: vec4f,
  lightDirection: vec4f,
  background: vec4f,
  // x: width, y: height, z: 1/width, w: 1/height
  resolution: vec4f,
  // x: max steps, y: max distance, z: hit threshold in pixels, w: debug view
  march: vec4f,
  // Selected pick-id ranges, two per vec4 (first, last); an empty range has first > last.
  highlight: array<vec4f, 4>,
  // x: shadow softness k (0: no shadows), y: occlusion strength (0: none), z: exposure, w: fog density (0: none)
  shading: vec4f,
  // x: grid on (1) or off (0), y: grid spacing, z: slice contour spacing,
  // w: the march's step as a share of the field (less than 1 where an approximate field is declared; 0 reads as 1)
  overlay: vec4f,
  // The distance-slice plane: unit normal, offset along it.
  slice: vec4f,
  // Projection * view (the inverse of invViewProj), for depth: three.js's OpenGL clip range, mapped to WebGPU's 0..1.
  viewProj: mat4x4f,
  // x: 1 when an environment image lights the scene (0: the background colour's gradient),
  // y: the environment light's intensity, z: the image's last mip level, w: the Thickness view's min wall
  environment: vec4f,
  // A pixel's size at distance t along a ray is x * t + y (perspective: x, orthographic: y).
  footprint: vec4f,
  // The environment's irradiance over pi, nine SH coefficients (rgb).
  irradiance: array<vec4f, 9>,
  // Others' selections in a room: x..y a pick-id range (empty: x > y), z its colour as 0xRRGGBB.
  peers: array<vec4f, 4>,
}
`;
