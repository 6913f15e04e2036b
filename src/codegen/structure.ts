/**
 * The structure/values split. `structureKey` captures exactly what the
 * generated code depends on in buffer mode: node ids, kinds, structural
 * parameters and the tree's shape. Every runtime value is left out, so two
 * documents with one key share one shader and one pipeline.
 */
import { getOp } from '../ops/index.ts';
import type { SceneDocument, SceneNode } from '../scene/index.ts';

function nodeKey(n: SceneNode): string {
  const options = getOp(n.kind).params
    .filter((p) => p.structural)
    .map((p) => `${p.name}=${JSON.stringify(n.params[p.name])}`)
    .join(',');
  const children = n.children.length > 0 ? `[${n.children.map(nodeKey).join(';')}]` : '';
  return `${n.id}:${n.kind}${options ? `{${options}}` : ''}${children}`;
}

export function structureKey(doc: SceneDocument): string {
  return `v${doc.version}|${nodeKey(doc.root)}`;
}
