/**
 * Copying and pasting subtrees as JSON text ({"format": "isoform-nodes",
 * "version": 1, "nodes": [...]}), so they travel through the system clipboard,
 * between tabs and between documents. Pasted nodes are validated like a file
 * (errors name their JSON path) and get fresh ids, so a paste never collides
 * with what is there.
 */
import { addNode, type EditResult } from './edits.ts';
import { findNode, findParent, nextNodeId } from './tree.ts';
import { CURRENT_VERSION, FORMAT, identityTransform, type SceneDocument, type SceneNode } from './types.ts';
import { formatErrors, validateDocument } from './validate.ts';
import { nodeJson } from './documentJson.ts';

export const CLIPBOARD_FORMAT = 'isoform-nodes';

/** The selected subtrees as clipboard text; a node inside another selected one is not copied twice. */
export function copyNodes(doc: SceneDocument, ids: readonly string[]): string | null {
  const nodes = ids
    .map((id) => findNode(doc.root, id))
    .filter((n): n is SceneNode => n !== null)
    .filter((n, _i, all) => !all.some((other) => other !== n && other.id !== n.id && findNode(other, n.id)));
  if (nodes.length === 0) return null;
  return JSON.stringify({ format: CLIPBOARD_FORMAT, version: CURRENT_VERSION, nodes: nodes.map(nodeJson) });
}

export type ParsedClipboard = { readonly ok: true; readonly nodes: readonly SceneNode[] } | { readonly ok: false; readonly error: string };

/** Reads clipboard text as nodes, checked with the document validator. */
export function parseClipboard(text: string): ParsedClipboard {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    return { ok: false, error: 'the clipboard does not hold Isoform nodes' };
  }
  const top = json as { format?: unknown; version?: unknown; nodes?: unknown };
  if (typeof json !== 'object' || json === null || top.format !== CLIPBOARD_FORMAT || !Array.isArray(top.nodes)) {
    return { ok: false, error: 'the clipboard does not hold Isoform nodes' };
  }
  const holder = {
    id: 'clipboardHolder', kind: 'union', name: 'Clipboard', transform: identityTransform,
    material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: top.nodes,
  };
  const r = validateDocument({ format: FORMAT, version: top.version, root: holder });
  if (!r.ok) {
    const errors = r.errors.map((e) => ({ ...e, path: e.path.replace(/^root\.children/, 'nodes') }));
    return { ok: false, error: `the copied nodes are not valid: ${formatErrors(errors)}` };
  }
  return { ok: true, nodes: r.doc.root.children };
}

/** Gives every node of `nodes` a fresh id for `doc` (n<k>, counting up from the largest in use). */
export function withFreshIds(doc: SceneDocument, nodes: readonly SceneNode[]): SceneNode[] {
  let max = Number(nextNodeId(doc).slice(1)) - 1;
  const renumber = (n: SceneNode): SceneNode => ({ ...n, id: `n${++max}`, children: n.children.map(renumber) });
  return nodes.map(renumber);
}

/** Inserts `nodes` (already with fresh ids) into `parentId` at `index`, in order. */
export function insertNodes(doc: SceneDocument, parentId: string, nodes: readonly SceneNode[], index?: number): EditResult {
  let out: EditResult = { ok: true, doc };
  nodes.forEach((n, k) => {
    if (out.ok) out = addNode(out.doc, parentId, n, index === undefined ? undefined : index + k);
  });
  return out;
}

/** Copies of `ids` placed right after each original, named "<name> copy"; returns the copies' ids too. */
export function duplicateNodes(doc: SceneDocument, ids: readonly string[]): EditResult & { readonly ids?: readonly string[] } {
  let current = doc;
  const made: string[] = [];
  for (const id of ids) {
    const node = findNode(current.root, id);
    const parent = findParent(current.root, id);
    if (!node) return { ok: false, error: `no node with id "${id}"` };
    if (!parent) return { ok: false, error: 'the scene root cannot be duplicated' };
    const [copy] = withFreshIds(current, [{ ...node, name: `${node.name} copy` }]);
    const r = addNode(current, parent.id, copy!, parent.children.findIndex((c) => c.id === id) + 1);
    if (!r.ok) return r;
    current = r.doc;
    made.push(copy!.id);
  }
  return { ok: true, doc: current, ids: made };
}
