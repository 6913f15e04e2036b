/** Small scene builders for tests. */
import { defaultParams, getOp, type OpKind, type ParamValue } from '../../src/ops/index.ts';
import { CURRENT_VERSION, validateDocument, type SceneDocument } from '../../src/scene/index.ts';

export interface NodeSpec {
  kind: OpKind;
  id: string;
  name?: string;
  params?: Record<string, ParamValue>;
  position?: [number, number, number];
  rotation?: [number, number, number];
  scale?: number;
  color?: [number, number, number];
  roughness?: number;
  metalness?: number;
  children?: NodeSpec[];
  modifiers?: { kind: string; params?: Record<string, ParamValue> }[];
}

export function nodeJson(s: NodeSpec): Record<string, unknown> {
  return {
    id: s.id, kind: s.kind, name: s.name ?? s.id,
    transform: { position: s.position ?? [0, 0, 0], rotation: s.rotation ?? [0, 0, 0], scale: s.scale ?? 1 },
    material: {
      color: s.color ?? (getOp(s.kind).category === 'combiner' ? [1, 1, 1] : [0.5, 0.5, 0.5]),
      ...(s.roughness === undefined ? {} : { roughness: s.roughness }), ...(s.metalness === undefined ? {} : { metalness: s.metalness }),
    },
    params: { ...defaultParams(getOp(s.kind)), ...s.params },
    modifiers: (s.modifiers ?? []).map((m) => ({ kind: m.kind, params: m.params ?? {} })),
    children: (s.children ?? []).map(nodeJson),
  };
}

export function docJson(root: NodeSpec): Record<string, unknown> {
  return { format: 'isoform-scene', version: CURRENT_VERSION, root: nodeJson(root) };
}

/** A validated document; throws with the validation errors otherwise. */
export function makeDoc(root: NodeSpec): SceneDocument {
  const r = validateDocument(docJson(root));
  if (!r.ok) throw new Error(r.errors.map((e) => `${e.path}: ${e.message}`).join('\n'));
  return r.doc;
}

/** A union of n primitives cycling through every primitive kind, for size tests. */
export function sceneOfSize(n: number): SceneDocument {
  const kinds: OpKind[] = ['sphere', 'box', 'roundBox', 'torus', 'capsule', 'cylinder'];
  const children: NodeSpec[] = [];
  for (let i = 0; i < n - 1; i++) {
    children.push({ kind: kinds[i % kinds.length]!, id: `n${i + 2}`, position: [(i % 10) * 1.5, 0.5, Math.floor(i / 10) * 1.5] });
  }
  return makeDoc({ kind: 'union', id: 'n1', children });
}
