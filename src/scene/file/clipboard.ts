/**
 * Copying and pasting subtrees as JSON text ({"format": "isoform-nodes",
 * "version": 6, "nodes": [...], "parameters": {...}, "components": [...]}),
 * so they travel through the system clipboard, between tabs and between
 * documents. The copy carries what its nodes need: the parameters their
 * expressions name and the components their instances stand for. Pasted
 * nodes are validated like a file (errors name their JSON path) and get
 * fresh ids, so a paste never collides with what is there; parameters the
 * document lacks are added, and components come in with fresh ids.
 */
import { addNode, fail, type EditResult } from '../edits.ts';
import { componentClosure } from '../components/componentFile.ts';
import { importComponents } from '../components/componentEdits.ts';
import { parametersIn } from '../parameters/expression.ts';
import { findNode, findParent, nextNodeId, walk } from '../tree.ts';
import { CURRENT_VERSION, FORMAT, componentsOf, identityTransform, parametersOf, type Component, type Parameters, type SceneDocument, type SceneNode } from '../types.ts';
import { formatErrors, validateDocument } from './validate.ts';
import { componentJson, nodeJson, parametersJson } from './documentJson.ts';
import { settleDocument, settledMessage } from '../parameters/settle.ts';
import { expressionTexts } from '../parameters/numberFields.ts';

export const CLIPBOARD_FORMAT = 'isoform-nodes';

/** The selected subtrees as clipboard text; a node inside another selected one is not copied twice. */
export function copyNodes(doc: SceneDocument, ids: readonly string[]): string | null {
  const nodes = ids
    .map((id) => findNode(doc.root, id))
    .filter((n): n is SceneNode => n !== null)
    .filter((n, _i, all) => !all.some((other) => other !== n && other.id !== n.id && findNode(other, n.id)));
  if (nodes.length === 0) return null;
  // What the nodes need: the parameters their expressions name (and those those name), the components they use.
  const table = parametersOf(doc);
  const wanted = new Set<string>();
  const want = (text: string): void => { for (const p of parametersIn(text)) if (!wanted.has(p) && p in table) { wanted.add(p); if (table[p]!.expr) want(table[p]!.expr!); } };
  const used = new Set<string>();
  for (const n of nodes) walk(n, (x) => {
    for (const t of expressionTexts(x)) want(t);
    if (x.kind === 'instance' && x.component) used.add(x.component);
  });
  const components: Component[] = [];
  for (const id of used) for (const c of componentClosure(doc, id)) if (!components.some((k) => k.id === c.id)) components.push(c);
  const parameters = Object.fromEntries(Object.entries(table).filter(([k]) => wanted.has(k)));
  return JSON.stringify({
    format: CLIPBOARD_FORMAT, version: CURRENT_VERSION, nodes: nodes.map(nodeJson),
    ...(wanted.size > 0 ? { parameters: parametersJson(parameters) } : {}),
    ...(components.length > 0 ? { components: components.map(componentJson) } : {}),
  });
}

export type ParsedClipboard =
  | { readonly ok: true; readonly nodes: readonly SceneNode[]; readonly parameters: Parameters; readonly components: readonly Component[] }
  | { readonly ok: false; readonly error: string };

/** Reads clipboard text as nodes, checked with the document validator. */
export function parseClipboard(text: string): ParsedClipboard {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch {
    return { ok: false, error: 'the clipboard does not hold Isoform nodes' };
  }
  const top = json as { format?: unknown; version?: unknown; nodes?: unknown; parameters?: unknown; components?: unknown };
  if (typeof json !== 'object' || json === null || top.format !== CLIPBOARD_FORMAT || !Array.isArray(top.nodes)) {
    return { ok: false, error: 'the clipboard does not hold Isoform nodes' };
  }
  const holder = {
    id: 'clipboardHolder', kind: 'union', name: 'Clipboard', transform: identityTransform,
    material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: top.nodes,
  };
  const r = validateDocument({
    format: FORMAT, version: top.version, root: holder,
    ...(top.parameters !== undefined ? { parameters: top.parameters } : {}), ...(top.components !== undefined ? { components: top.components } : {}),
  });
  if (!r.ok) {
    const errors = r.errors.map((e) => ({ ...e, path: e.path.replace(/^root\.children/, 'nodes') }));
    return { ok: false, error: `the copied nodes are not valid: ${formatErrors(errors)}` };
  }
  return { ok: true, nodes: r.doc.root.children, parameters: parametersOf(r.doc), components: componentsOf(r.doc) };
}

/**
 * Inserts pasted nodes with what they need: the parameters the document
 * lacks (one it has by the name keeps its own value), the components they
 * use, brought in with fresh ids and the instances pointed at them.
 */
export function pasteParsed(doc: SceneDocument, parsed: Extract<ParsedClipboard, { ok: true }>, parentId: string, index?: number): EditResult & { readonly ids?: readonly string[] } {
  let current = doc;
  const missing = Object.entries(parsed.parameters).filter(([k]) => !(k in parametersOf(doc)));
  if (missing.length > 0) current = { ...current, parameters: { ...parametersOf(current), ...Object.fromEntries(missing) } };
  let ids: ReadonlyMap<string, string> = new Map();
  if (parsed.components.length > 0) {
    const r = importComponents(current, parsed.components);
    if (!r.ok) return fail(r.error);
    current = r.doc;
    ids = r.ids;
  }
  const point = (n: SceneNode): SceneNode => ({ ...n, ...(n.component !== undefined ? { component: ids.get(n.component) ?? n.component } : {}), children: n.children.map(point) });
  const nodes = withFreshIds(current, parsed.nodes.map(point));
  const r = insertNodes(current, parentId, nodes, index);
  if (!r.ok) return r;
  const s = settleDocument(r.doc);
  return s.ok ? { ok: true, doc: s.doc, ids: nodes.map((n) => n.id) } : fail(settledMessage(s.errors));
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
