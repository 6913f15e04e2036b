/**
 * The meshes the gallery imports (public/meshes/), made here with
 * manifold-3d so that they are closed and manifold by construction, and
 * checked in as binary STL. Run: node --import tsx scripts/makeMeshes.ts.
 *  - gear.stl: a spur gear of 14 teeth with a hub bore, 1.9 across and 0.36 thick, lying in the xy plane.
 */
import { writeFileSync } from 'node:fs';
import Module from 'manifold-3d';

const wasm = await Module();
wasm.setup();
const { CrossSection, Manifold } = wasm;

function gear(): { positions: Float32Array; triangles: Uint32Array } {
  const teeth = 14;
  let profile = CrossSection.circle(0.8, 96);
  // Each tooth a trapezoid: wide at the root, narrow at the tip.
  const tooth = CrossSection.ofPolygons([[[-0.11, 0.76], [0.11, 0.76], [0.065, 0.95], [-0.065, 0.95]]]);
  for (let i = 0; i < teeth; i++) profile = profile.add(tooth.rotate((i * 360) / teeth));
  const shape = profile.subtract(CrossSection.circle(0.22, 48));
  // Centred by a translation: a number for scaleTop reads as [1, 0] in this binding, flattening the top.
  const solid = Manifold.extrude(shape, 0.36).translate([0, 0, -0.18]);
  if (solid.status() !== 'NoError') throw new Error(`manifold-3d: ${solid.status()}`);
  const mesh = solid.getMesh();
  const n = mesh.numProp;
  const positions = new Float32Array((mesh.vertProperties.length / n) * 3);
  for (let v = 0; v < positions.length / 3; v++) for (let k = 0; k < 3; k++) positions[v * 3 + k] = mesh.vertProperties[v * n + k]!;
  return { positions, triangles: Uint32Array.from(mesh.triVerts) };
}

/** Binary STL: an 80-byte header, the count, then normal, three corners and two spare bytes a triangle. */
function binaryStl(m: { positions: Float32Array; triangles: Uint32Array }, header: string): Uint8Array {
  const count = m.triangles.length / 3;
  const bytes = new Uint8Array(84 + 50 * count);
  bytes.set(new TextEncoder().encode(header.slice(0, 80)));
  const v = new DataView(bytes.buffer);
  v.setUint32(80, count, true);
  for (let t = 0; t < count; t++) {
    for (let k = 0; k < 3; k++) for (let a = 0; a < 3; a++) v.setFloat32(84 + t * 50 + 12 + k * 12 + a * 4, m.positions[m.triangles[t * 3 + k]! * 3 + a]!, true);
  }
  return bytes;
}

const g = gear();
writeFileSync('public/meshes/gear.stl', binaryStl(g, 'Isoform gallery: a spur gear made with manifold-3d (scripts/makeMeshes.ts)'));
console.log(`public/meshes/gear.stl: ${g.triangles.length / 3} triangles`);
