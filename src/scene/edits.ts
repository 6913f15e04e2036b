/**
 * Edits: pure functions from a document to a new document. Each checks its
 * input and returns either the new document or a message saying what is
 * wrong; the old document is never modified and is kept on failure.
 */
import { DEFAULT_CODE_PARAMS, DEFAULT_CODE_SOURCE, defaultParams, getOp, isOpKind, type OpKind, type ParamValue } from '../ops/index.ts';
import { checkParamValue, rangeProblem } from './paramCheck.ts';
import { nodeParamDecls, reconcileExprs } from './parameters/numberFields.ts';
import { nameProblem, repairName } from './limits.ts';
import type { MeshGrid } from './meshGrid.ts';
import { findNode, findParent, mapNode, nextNodeId } from './tree.ts';
import { identityTransform, type RenderSettings, type SceneDocument, type SceneNode, type Transform, type Vec3 } from './types.ts';
import { validateRender } from './file/validate.ts';

export type EditResult =
  | { readonly ok: true; readonly doc: SceneDocument }
  | { readonly ok: false; readonly error: string };

export const fail = (error: string): EditResult => ({ ok: false, error });

/**
 * Applies `f` to one node. A number the edit changed without touching its
 * expression loses the expression (typing a number over `=width/2` makes it
 * a number again): `reconcileExprs`.
 */
export function withNode(doc: SceneDocument, id: string, f: (n: SceneNode) => SceneNode | string): EditResult {
  const node = findNode(doc.root, id);
  if (!node) return fail(`no node with id "${id}"`);
  const next = f(node);
  if (typeof next === 'string') return fail(next);
  if (next === node) return { ok: true, doc };
  const reconciled = reconcileExprs(node, next);
  return { ok: true, doc: { ...doc, root: mapNode(doc.root, id, () => reconciled) } };
}

/** Sets one parameter of a node. */
export function setParam(doc: SceneDocument, id: string, name: string, value: ParamValue): EditResult {
  return withNode(doc, id, (n) => {
    const decl = nodeParamDecls(n).find((d) => d.name === name);
    if (!decl) return `${n.kind} has no parameter "${name}"`;
    const problem = checkParamValue(decl, value);
    if (problem) return `${decl.label}: ${problem}`;
    return { ...n, params: { ...n.params, [name]: Array.isArray(value) ? Object.freeze([...value]) : value } };
  });
}

function checkVec3(label: string, v: Vec3): string | null {
  if (v.length !== 3 || !v.every((c) => Number.isFinite(c))) return `${label} must be 3 finite numbers`;
  const problem = v.map((c) => rangeProblem(c, undefined, undefined)).find((p) => p !== null);
  return problem ? `${label}: ${problem}` : null;
}

/** Replaces some fields of a node's transform. */
export function setTransform(doc: SceneDocument, id: string, changes: Partial<Transform>): EditResult {
  return withNode(doc, id, (n) => {
    const t = { ...n.transform, ...changes };
    const problem = checkVec3('Position', t.position) ?? checkVec3('Rotation', t.rotation)
      ?? (Number.isFinite(t.scale) && t.scale >= 1e-4 && t.scale <= 1e4 ? null : `Scale must be a number from 0.0001 to 10000, got ${t.scale}`);
    return problem ?? { ...n, transform: t };
  });
}

export function setColor(doc: SceneDocument, id: string, color: Vec3): EditResult {
  return withNode(doc, id, (n) => {
    const problem = checkVec3('Colour', color);
    if (problem) return problem;
    if (!color.every((c) => c >= 0 && c <= 1)) return 'Colour components must be between 0 and 1';
    return { ...n, material: { ...n.material, color } };
  });
}

/**
 * Sets a node's roughness and/or metalness (each 0..1; a value, no rebuild).
 * A combiner has none of its own: it passes its children's through.
 */
export function setFinish(doc: SceneDocument, id: string, finish: { roughness?: number; metalness?: number }): EditResult {
  return withNode(doc, id, (n) => {
    for (const [key, label] of [['roughness', 'Roughness'], ['metalness', 'Metalness']] as const) {
      const v = finish[key];
      if (v === undefined) continue;
      if (!Number.isFinite(v)) return `${label} must be a number, got ${String(v)}`;
      if (v < 0 || v > 1) return `${label} must be between 0 and 1, got ${v}`;
    }
    if (getOp(n.kind).category === 'combiner') return `${n.name} is a combiner: its children's finishes show through it`;
    return { ...n, material: { ...n.material, ...finish } };
  });
}

/** Changes render settings (values only: no rebuild); a value out of range is refused with its reason. */
export function setRender(doc: SceneDocument, changes: Partial<RenderSettings>): EditResult {
  const r = validateRender({ ...doc.render, ...changes });
  if (!r.ok) return fail(r.errors.map((e) => `${e.path.replace(/^render\./, '')}: ${e.message}`).join('; '));
  if (JSON.stringify(r.render) === JSON.stringify(doc.render)) return { ok: true, doc };
  return { ok: true, doc: { ...doc, render: r.render } };
}

/** Hides or shows nodes (and so their subtrees) as one edit; the root is always shown. */
export function setHidden(doc: SceneDocument, ids: readonly string[], hidden: boolean): EditResult {
  if (ids.includes(doc.root.id)) return fail('the scene root is always shown; hide its children instead');
  let root = doc.root;
  for (const id of ids) {
    if (!findNode(root, id)) return fail(`no node with id "${id}"`);
    root = mapNode(root, id, (n) => {
      if (!!n.hidden === hidden) return n;
      const { hidden: _, ...rest } = n;
      return hidden ? { ...rest, hidden: true } : rest;
    });
  }
  return { ok: true, doc: root === doc.root ? doc : { ...doc, root } };
}

export function renameNode(doc: SceneDocument, id: string, name: string): EditResult {
  const trimmed = name.trim();
  if (trimmed === '') return fail('A name cannot be empty');
  const problem = nameProblem(trimmed);
  if (problem) return fail(`The name ${problem}`);
  return withNode(doc, id, (n) => ({ ...n, name: trimmed }));
}

/**
 * Changes a node's kind (sphere -> box, union -> smooth union). Parameters the
 * two kinds share by name and type are kept; others take the new defaults.
 */
export function changeKind(doc: SceneDocument, id: string, kind: string): EditResult {
  if (!isOpKind(kind)) return fail(`unknown op kind "${kind}"`);
  const op = getOp(kind);
  return withNode(doc, id, (n) => {
    if (n.kind === kind) return n;
    if (op.category !== getOp(n.kind).category) return `a ${n.kind} cannot become a ${kind}: they are of different categories`;
    // A code node's field is its source, an instance's its component: neither is a kind among others.
    if (kind === 'code' || n.kind === 'code') return 'a code node and a catalogue primitive do not turn into each other: add a code node, or replace it';
    if (kind === 'mesh' || n.kind === 'mesh') return 'an imported mesh comes from its file: import one (Import mesh…), or replace it';
    const params = defaultParams(op);
    for (const decl of op.params) {
      const old = n.params[decl.name];
      if (old !== undefined && checkParamValue(decl, old) === null) params[decl.name] = old;
    }
    return { ...n, kind, params };
  });
}

/**
 * Makes a new node of a kind with default parameters (not yet in any
 * document); a code node starts with a source that draws a sphere.
 */
export function makeNode(doc: SceneDocument, kind: OpKind, name?: string, transform: Transform = identityTransform): SceneNode {
  const op = getOp(kind);
  return {
    id: nextNodeId(doc),
    kind,
    name: name ?? op.label,
    transform,
    material: { color: op.category === 'primitive' || op.category === 'primitive2d' ? [0.8, 0.55, 0.35] : [1, 1, 1] },
    params: kind === 'code' ? { ...DEFAULT_CODE_PARAMS } : defaultParams(op),
    modifiers: [],
    children: [],
    ...(kind === 'code' ? { source: DEFAULT_CODE_SOURCE } : {}),
  };
}

/** A new imported-mesh node holding `grid` (not yet in any document), named after its file. */
export function makeMeshNode(doc: SceneDocument, grid: MeshGrid, name?: string): SceneNode {
  const base = name ?? grid.file?.replace(/\.[^.]*$/, '') ?? 'Imported mesh';
  return { ...makeNode(doc, 'mesh', repairName(base)), grid };
}

/** Inserts a node as a child of a combiner, at `index` (default: last). */
export function addNode(doc: SceneDocument, parentId: string, node: SceneNode, index?: number): EditResult {
  if (findNode(doc.root, node.id)) return fail(`the id "${node.id}" is already in use`);
  return withNode(doc, parentId, (parent) => {
    if (getOp(parent.kind).category !== 'combiner') return `${parent.name} is a primitive and cannot hold children`;
    const children = [...parent.children];
    const at = index === undefined ? children.length : Math.max(0, Math.min(index, children.length));
    children.splice(at, 0, node);
    return { ...parent, children };
  });
}

/** Removes a node and its subtree. The root cannot be deleted. */
export function deleteNode(doc: SceneDocument, id: string): EditResult {
  if (doc.root.id === id) return fail('the scene root cannot be deleted');
  const parent = findParent(doc.root, id);
  if (!parent) return fail(`no node with id "${id}"`);
  return withNode(doc, parent.id, (p) => ({ ...p, children: p.children.filter((c) => c.id !== id) }));
}

/**
 * Moves a node (with its subtree) to be child `index` of `parentId` (default:
 * last). Refused for the root, into the node itself or its own subtree, and
 * into a primitive.
 */
export function moveNode(doc: SceneDocument, id: string, parentId: string, index?: number): EditResult {
  if (doc.root.id === id) return fail('the scene root cannot be moved');
  const node = findNode(doc.root, id);
  if (!node) return fail(`no node with id "${id}"`);
  if (findNode(node, parentId)) return fail(`${node.name} cannot go inside itself`);
  const target = findNode(doc.root, parentId);
  if (!target) return fail(`no node with id "${parentId}"`);
  if (getOp(target.kind).category !== 'combiner') return fail(`${target.name} is a primitive and cannot hold children`);
  const from = findParent(doc.root, id)!;
  let at = index ?? target.children.length;
  // Moving later within the same parent: the node's own slot closes up first.
  if (from.id === parentId && from.children.findIndex((c) => c.id === id) < at) at -= 1;
  const removed = deleteNode(doc, id);
  if (!removed.ok) return removed;
  const r = addNode(removed.doc, parentId, node, at);
  if (r.ok && JSON.stringify(r.doc.root) === JSON.stringify(doc.root)) return { ok: true, doc };
  return r;
}

/**
 * Puts sibling nodes into a new combiner of `kind` (default union) where the
 * first of them was, keeping their order; `group` is the new node (its id
 * must be free). Refused for the root and for nodes of different parents,
 * whose frames differ.
 */
export function groupNodes(doc: SceneDocument, ids: readonly string[], group: SceneNode): EditResult {
  if (ids.length === 0) return fail('nothing to group');
  if (ids.includes(doc.root.id)) return fail('the scene root cannot be grouped');
  const parents = new Set(ids.map((id) => findParent(doc.root, id)?.id ?? null));
  if (parents.size !== 1 || parents.has(null)) return fail('only nodes with the same parent can be grouped');
  const parentId = [...parents][0]!;
  if (getOp(group.kind).category !== 'combiner') return fail(`${group.name} is not a combiner`);
  if (findNode(doc.root, group.id)) return fail(`the id "${group.id}" is already in use`);
  return withNode(doc, parentId, (p) => {
    const members = p.children.filter((c) => ids.includes(c.id));
    const at = p.children.findIndex((c) => ids.includes(c.id));
    const rest = p.children.filter((c) => !ids.includes(c.id));
    rest.splice(at, 0, { ...group, children: members });
    return { ...p, children: rest };
  });
}
