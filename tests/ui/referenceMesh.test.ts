/** Reference meshes flatten to world-space triangles; a bad file says what is wrong with it. */
import { BoxGeometry, Group, Mesh } from 'three';
import { describe, expect, it } from 'vitest';
import { loadReferenceFile, meshesFromObject } from '../../src/ui/viewport/referenceMesh.ts';

describe('reference meshes', () => {
  it('flatten a three.js scene into world-space triangles with normals', () => {
    const group = new Group();
    group.position.set(1, 0, 0);
    const box = new Mesh(new BoxGeometry(2, 2, 2));
    box.position.set(0, 3, 0);
    group.add(box);
    const [m] = meshesFromObject(group);
    expect(m!.positions.length).toBe(36 * 3);
    expect(m!.normals.length).toBe(36 * 3);
    const xs = [...m!.positions].filter((_, i) => i % 3 === 0), ys = [...m!.positions].filter((_, i) => i % 3 === 1);
    expect([Math.min(...xs), Math.max(...xs)]).toEqual([0, 2]);
    expect([Math.min(...ys), Math.max(...ys)]).toEqual([2, 4]);
  });

  it('reads OBJ, and refuses other files with the reason', async () => {
    const obj = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
    const meshes = await loadReferenceFile(new File([obj], 'tri.obj'));
    expect(meshes).toHaveLength(1);
    expect(Array.from(meshes[0]!.positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    await expect(loadReferenceFile(new File(['hello'], 'notes.txt'))).rejects.toThrow('notes.txt could not be read as a mesh: it is neither glTF (.glb, .gltf) nor OBJ (.obj)');
    await expect(loadReferenceFile(new File(['not a glb'], 'broken.glb'))).rejects.toThrow(/broken\.glb could not be read as a mesh/);
    await expect(loadReferenceFile(new File(['# nothing\n'], 'empty.obj'))).rejects.toThrow('empty.obj has no triangle meshes in it');
  });
});
