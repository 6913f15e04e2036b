/**
 * A document as the file holds it: every number an expression gives written
 * back as `{ "expr": "..." }` in its place, a parameter's value likewise;
 * everything else as it is. `serializeDocument`, share links, the clipboard
 * and the embed snippet all write this form, and the validator reads it.
 */
import { parseFieldPath } from '../parameters/numberFields.ts';
import type { Component, Exprs, ModifierEntry, Parameters, SceneDocument, SceneNode } from '../types.ts';

type Json = Record<string, unknown>;

/** A group of numbers (params, transform, material) with its expressions put in place. */
function withExprs(group: object, exprs: Exprs | undefined, name: string): Json {
  const out: Json = { ...group };
  if (!exprs) return out;
  for (const [key, text] of Object.entries(exprs)) {
    const p = parseFieldPath(key);
    if (!p || p.group !== name) continue;
    if (p.component === null) out[p.field] = { expr: text };
    else {
      const arr = [...(out[p.field] as unknown[])];
      arr[p.component] = { expr: text };
      out[p.field] = arr;
    }
  }
  return out;
}

function modifierJson(m: ModifierEntry): Json {
  return { kind: m.kind, params: withExprs(m.params, m.exprs, 'params') };
}

/** One node and its subtree in the file's form. */
export function nodeJson(n: SceneNode): Json {
  const { id, kind, name, transform, material, params, modifiers, ...rest } = nodeFieldsJson(n);
  // The file's key order: the optional fields after the children.
  return { id, kind, name, transform, material, params, modifiers, children: n.children.map(nodeJson), ...rest };
}

/** One node's own fields in the file's form, without `children` (the live document mirrors nodes one by one). */
export function nodeFieldsJson(n: SceneNode): Json {
  const out: Json = {
    id: n.id, kind: n.kind, name: n.name,
    transform: withExprs(n.transform, n.exprs, 'transform'),
    material: withExprs(n.material, n.exprs, 'material'),
    params: withExprs(n.params, n.exprs, 'params'),
    modifiers: n.modifiers.map(modifierJson),
  };
  if (n.hidden) out.hidden = true;
  if (n.component !== undefined) out.component = n.component;
  if (n.source !== undefined) out.source = n.source;
  if (n.exactness !== undefined) out.exactness = n.exactness;
  if (n.grid !== undefined) out.grid = n.grid;
  return out;
}

/** A parameter table in the file's form. */
export function parametersJson(table: Parameters): Json {
  return Object.fromEntries(Object.entries(table).map(([name, p]) => {
    const { expr, value, ...range } = p;
    return [name, { value: expr === undefined ? value : { expr }, ...range }];
  }));
}

export function componentJson(c: Component): Json {
  return { id: c.id, name: c.name, parameters: parametersJson(c.parameters), root: nodeJson(c.root) };
}

/** The whole document in the file's form (a plain JSON value). */
export function documentJson(doc: SceneDocument): Json {
  const out: Json = { format: doc.format, version: doc.version, root: nodeJson(doc.root), camera: doc.camera, render: doc.render };
  if (doc.parameters && Object.keys(doc.parameters).length > 0) out.parameters = parametersJson(doc.parameters);
  if (doc.components && doc.components.length > 0) out.components = doc.components.map(componentJson);
  return out;
}
