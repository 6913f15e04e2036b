/**
 * The structure/values split. `structureKey` captures exactly what the
 * generated code depends on in buffer mode: node ids, kinds, structural
 * parameters, modifier stacks (kinds and structural parameters) and the
 * tree's shape. Every runtime value is left out, so two
 * documents with one key share one shader and one pipeline.
 */
import { getModifier, getOp, type ParamDecl, type ParamValues } from '../ops/index.ts';
import { shownScene, type SceneDocument, type SceneNode } from '../scene/index.ts';

function optionsKey(decls: readonly ParamDecl[], params: ParamValues): string {
  const options = decls.filter((p) => p.structural).map((p) => `${p.name}=${JSON.stringify(params[p.name])}`).join(',');
  return options ? `{${options}}` : '';
}

function nodeKey(n: SceneNode): string {
  const mods = n.modifiers.map((m) => `${m.kind}${optionsKey(getModifier(m.kind).params, m.params)}`).join('|');
  const children = n.children.length > 0 ? `[${n.children.map(nodeKey).join(';')}]` : '';
  return `${n.id}:${n.kind}${optionsKey(getOp(n.kind).params, n.params)}${mods ? `<${mods}>` : ''}${children}`;
}

export function structureKey(doc: SceneDocument): string {
  // Hiding or showing a node changes the code; hidden nodes' own edits do not.
  return `v${doc.version}|${nodeKey(shownScene(doc).root)}`;
}
