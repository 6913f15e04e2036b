/** The scene a new document starts with: a ground plane and a few blended shapes. */
import { validateDocument } from './file/validate.ts';
import { CURRENT_VERSION, FORMAT, defaultCamera, defaultRender, type SceneDocument } from './types.ts';

const t = (position: number[], rotation: number[] = [0, 0, 0], scale = 1) => ({ position, rotation, scale });

export const defaultSceneJson = {
  format: FORMAT,
  version: CURRENT_VERSION,
  root: {
    id: 'n1', kind: 'union', name: 'Scene', transform: t([0, 0, 0]), material: { color: [1, 1, 1] },
    params: {}, modifiers: [],
    children: [
      {
        id: 'n2', kind: 'plane', name: 'Ground', transform: t([0, 0, 0]), material: { color: [0.3, 0.32, 0.35] },
        params: { normal: [0, 1, 0], height: 0 }, modifiers: [], children: [],
      },
      {
        id: 'n3', kind: 'smoothUnion', name: 'Blob', transform: t([0, 0, 0]), material: { color: [1, 1, 1] },
        params: { k: 0.25 }, modifiers: [],
        children: [
          {
            id: 'n4', kind: 'sphere', name: 'Ball', transform: t([-0.45, 0.7, 0]), material: { color: [0.8, 0.18, 0.1] },
            params: { radius: 0.55 }, modifiers: [], children: [],
          },
          {
            id: 'n5', kind: 'roundBox', name: 'Block', transform: t([0.5, 0.5, 0], [0, 30, 0]), material: { color: [0.08, 0.3, 0.75] },
            params: { halfExtents: [0.4, 0.4, 0.4], radius: 0.08 }, modifiers: [], children: [],
          },
        ],
      },
      {
        id: 'n6', kind: 'torus', name: 'Ring', transform: t([0, 0.2, 1.1], [0, 0, 0]), material: { color: [0.9, 0.55, 0.05] },
        params: { majorRadius: 0.45, minorRadius: 0.14 }, modifiers: [], children: [],
      },
    ],
  },
  camera: defaultCamera,
  render: defaultRender,
};

/** A scene with nothing in it but its root union, for building from scratch. */
export function createEmptyScene(): SceneDocument {
  const r = validateDocument({ ...defaultSceneJson, root: { ...defaultSceneJson.root, children: [] } });
  if (!r.ok) throw new Error('the empty scene is invalid');
  return r.doc;
}

export function createDefaultScene(): SceneDocument {
  const r = validateDocument(defaultSceneJson);
  if (!r.ok) throw new Error(`the default scene is invalid: ${r.errors.map((e) => `${e.path}: ${e.message}`).join('; ')}`);
  return r.doc;
}
