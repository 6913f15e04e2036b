/**
 * Reference meshes: a glTF (.glb, .gltf with embedded buffers) or OBJ file
 * loaded with three.js's loaders, flattened into world-space triangles for
 * the renderer, which draws them in the raymarch's depth buffer (for scale,
 * or to trace over). They belong to the session, not to the document.
 */
import { Mesh, type BufferGeometry, type Object3D } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OBJLoader } from 'three/addons/loaders/OBJLoader.js';
import type { ReferenceMesh } from '../../renderer/index.ts';

/** The colour reference meshes are drawn in: a neutral clay, apart from any scene colour. */
export const REFERENCE_COLOR: [number, number, number] = [0.35, 0.75, 0.45];

/** Every mesh under `root` as world-space triangles with normals. */
export function meshesFromObject(root: Object3D, color = REFERENCE_COLOR): ReferenceMesh[] {
  root.updateMatrixWorld(true);
  const out: ReferenceMesh[] = [];
  root.traverse((o) => {
    if (!(o instanceof Mesh)) return;
    let g = (o.geometry as BufferGeometry).clone();
    if (g.index) g = g.toNonIndexed();
    g.applyMatrix4(o.matrixWorld);
    if (!g.getAttribute('normal')) g.computeVertexNormals();
    const positions = g.getAttribute('position'), normals = g.getAttribute('normal');
    if (!positions || !normals) return;
    out.push({ positions: Float32Array.from(positions.array as ArrayLike<number>), normals: Float32Array.from(normals.array as ArrayLike<number>), color });
  });
  return out;
}

/** Reads a reference file; rejects with a message that says what is wrong with it. */
export async function loadReferenceFile(file: File): Promise<ReferenceMesh[]> {
  const name = file.name.toLowerCase();
  let root: Object3D;
  try {
    if (name.endsWith('.obj')) root = new OBJLoader().parse(await file.text());
    else if (name.endsWith('.glb') || name.endsWith('.gltf')) root = (await new GLTFLoader().parseAsync(await file.arrayBuffer(), '')).scene;
    else throw new Error('it is neither glTF (.glb, .gltf) nor OBJ (.obj)');
  } catch (e) {
    throw new Error(`${file.name} could not be read as a mesh: ${(e as Error).message}`);
  }
  const meshes = meshesFromObject(root);
  if (meshes.length === 0) throw new Error(`${file.name} has no triangle meshes in it`);
  return meshes;
}
