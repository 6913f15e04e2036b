/**
 * Edits of components and instances (version 6): make a component from a
 * subtree, place, set and unlink instances, rename, delete and import
 * components, and the view a person edits a definition through (`Open`).
 */
import { fail, withNode, type EditResult } from '../edits.ts';
import { evaluateSubtree } from '../parameters/evaluate.ts';
import { findComponent, instanceScope, instancesOf } from './components.ts';
import { MAX_COMPONENTS, nameProblem } from '../limits.ts';
import { parametersIn } from '../parameters/expression.ts';
import { expressionTexts, nodeNumberProblem, numberAt, withExpr } from '../parameters/numberFields.ts';
import { parameterNameProblem, rangeOf } from '../parameters/parameters.ts';
import { settledEdit as settled, settleDocument, settledMessage } from '../parameters/settle.ts';
import { findNode, mapNode, nextNodeId, walk } from '../tree.ts';
import {
  componentsOf, identityTransform, parametersOf, type Component, type Parameter, type SceneDocument, type SceneNode, type Transform,
} from '../types.ts';

/** A number inside a subtree that becomes a parameter of the new component. */
export interface ComponentParameterChoice {
  /** The parameter's name (a letter, letters, digits, _). */
  readonly name: string;
  /** The numbers it gives: a node id and a key (`params.radius`, `transform.position[1]`). */
  readonly uses: readonly { readonly nodeId: string; readonly key: string }[];
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
}

/** A fresh component id: `c` and one more than the largest number in use. */
export function nextComponentId(doc: SceneDocument): string {
  let max = 0;
  for (const c of componentsOf(doc)) { const m = /^c(\d+)$/.exec(c.id); if (m) max = Math.max(max, Number(m[1])); }
  return `c${max + 1}`;
}

/** Every number in a subtree a person might make a parameter of: node params and transforms, with their values. */
export function numbersIn(root: SceneNode): { nodeId: string; nodeName: string; key: string; value: number }[] {
  const out: { nodeId: string; nodeName: string; key: string; value: number }[] = [];
  walk(root, (n) => {
    const add = (key: string, value: number) => out.push({ nodeId: n.id, nodeName: n.name, key, value });
    // Parameters that take an expression (not structural ones); the root's frame moves to the instance.
    const param = (key: string, value: number) => { if (nodeNumberProblem(n, key, n.params, value) === null) add(key, value); };
    for (const [name, v] of Object.entries(n.params)) {
      if (typeof v === 'number') param(`params.${name}`, v);
      else if (Array.isArray(v)) v.forEach((x, i) => param(`params.${name}[${i}]`, x as number));
    }
    if (n !== root) {
      n.transform.position.forEach((x, i) => add(`transform.position[${i}]`, x));
      add('transform.scale', n.transform.scale);
    }
  });
  return out;
}

/**
 * Makes the subtree at `nodeId` a component: its definition is the subtree
 * (at the origin: the node's transform moves to the instance), its
 * parameters the chosen numbers (each becomes an expression of its
 * parameter) and every document parameter the subtree's expressions name
 * (the instance passes them on, so they still drive it). The instance takes
 * the subtree's place. `instanceId` and `componentId` default to fresh ones.
 */
export function makeComponent(
  doc: SceneDocument, nodeId: string, name: string, choices: readonly ComponentParameterChoice[] = [],
  ids: { instanceId?: string; componentId?: string } = {},
): EditResult {
  if (nodeId === doc.root.id) return fail('the scene root cannot become a component; make one of its children a component');
  const node = findNode(doc.root, nodeId);
  if (!node) return fail(`no node with id "${nodeId}"`);
  const bad = nameProblem(name.trim());
  if (bad || !name.trim()) return fail(bad ? `The name ${bad}` : 'A component needs a name');
  if (componentsOf(doc).length >= MAX_COMPONENTS) return fail(`a document defines at most ${MAX_COMPONENTS} components`);
  const componentId = ids.componentId ?? nextComponentId(doc);
  if (findComponent(doc, componentId)) return fail(`the component id "${componentId}" is already in use`);

  // Document parameters the subtree's expressions name become the component's, passed on by the instance.
  const named = new Set<string>();
  walk(node, (n) => { for (const t of expressionTexts(n)) parametersIn(t).forEach((x) => named.add(x)); });
  const parameters: Record<string, Parameter> = {};
  const instanceParams: Record<string, number> = {};
  let instanceExprs: Readonly<Record<string, string>> | undefined;
  for (const p of named) {
    const outer = parametersOf(doc)[p];
    if (!outer) continue;
    parameters[p] = { value: outer.value, ...rangeOf(outer) };
    instanceParams[p] = outer.value;
    instanceExprs = withExpr(instanceExprs, `params.${p}`, p);
  }
  // The chosen numbers: each a parameter, and an expression of it where it was.
  let root: SceneNode = { ...node, transform: identityTransform };
  for (const choice of choices) {
    const problem = parameterNameProblem(choice.name);
    if (problem) return fail(problem);
    if (choice.name in parameters) return fail(`two parameters are named ${choice.name}`);
    if (choice.uses.length === 0) return fail(`${choice.name} gives no number`);
    let value: number | undefined;
    for (const use of choice.uses) {
      const target = findNode(root, use.nodeId);
      const v = target ? numberAt(target, use.key) : undefined;
      if (v === undefined) return fail(`${use.nodeId} has no number ${use.key}`);
      value ??= v;
      root = mapNode(root, use.nodeId, (n) => {
        const exprs = withExpr(n.exprs, use.key, choice.name);
        const { exprs: _, ...rest } = n;
        return exprs ? { ...rest, exprs } : rest;
      });
    }
    parameters[choice.name] = { value: value!, ...rangeOf(choice) };
  }
  const component: Component = { id: componentId, name: name.trim(), parameters, root };
  const instance: SceneNode = {
    id: ids.instanceId ?? nextNodeId(doc),
    kind: 'instance', name: node.name, transform: node.transform, material: { color: [1, 1, 1] }, params: instanceParams,
    modifiers: [], children: [], component: componentId, ...(instanceExprs ? { exprs: instanceExprs } : {}),
  };
  if (findNode(doc.root, instance.id) && instance.id !== nodeId) return fail(`the id "${instance.id}" is already in use`);
  const next: SceneDocument = { ...doc, root: mapNode(doc.root, nodeId, () => instance), components: [...componentsOf(doc), component] };
  return settled(next);
}

/** A new instance of a component (not yet in the tree), with the component's defaults. */
export function makeInstance(doc: SceneDocument, componentId: string, transform: Transform = identityTransform): SceneNode | string {
  const c = findComponent(doc, componentId);
  if (!c) return `no component with id "${componentId}"`;
  return { id: nextNodeId(doc), kind: 'instance', name: c.name, transform, material: { color: [1, 1, 1] }, params: {}, modifiers: [], children: [], component: componentId };
}

/** Sets one of an instance's values for its component's parameters (null: back to the default). */
export function setInstanceParam(doc: SceneDocument, id: string, name: string, value: number | null): EditResult {
  const r = withNode(doc, id, (n) => {
    if (n.kind !== 'instance') return `${n.name} is not an instance`;
    const c = findComponent(doc, n.component ?? '');
    if (!c) return `${n.name} names a component this document does not define`;
    if (!(name in c.parameters)) return `${c.name} has no parameter ${name}`;
    if (value === null) {
      const { [name]: _, ...params } = n.params;
      const exprs = withExpr(n.exprs, `params.${name}`, null);
      const { exprs: _e, ...rest } = n;
      return { ...rest, params, ...(exprs ? { exprs } : {}) };
    }
    if (!Number.isFinite(value)) return `${name} must be a finite number`;
    return { ...n, params: { ...n.params, [name]: value } };
  });
  return r.ok ? settled(r.doc) : r;
}

/** Places a copy of the subtree an instance stands for, with its values, in its place: no longer linked. */
export function unlinkInstance(doc: SceneDocument, id: string): EditResult {
  const inst = findNode(doc.root, id);
  if (!inst || inst.kind !== 'instance') return fail(inst ? `${inst.name} is not an instance` : `no node with id "${id}"`);
  const c = findComponent(doc, inst.component ?? '');
  if (!c) return fail(`${inst.name} names a component this document does not define`);
  const errors: { path: string; message: string }[] = [];
  const scope = instanceScope(c, inst, 'instance', errors);
  const evaluated = scope ? evaluateSubtree(c.root, scope, 'root', errors) : c.root;
  if (errors.length > 0) return fail(settledMessage(errors));
  // Its numbers stay as they are now: the component's parameters are not this document's.
  let counter = Number(nextNodeId(doc).slice(1));
  const copy = (n: SceneNode): SceneNode => {
    const { exprs: _, ...rest } = n;
    return { ...rest, id: `n${counter++}`, modifiers: n.modifiers.map(({ exprs: _m, ...m }) => m), children: n.children.map(copy) };
  };
  const plainLook = inst.material.color.every((x) => x === 1) && inst.material.roughness === undefined && inst.material.metalness === undefined;
  const rootPlain = evaluated.transform.position.every((x) => x === 0) && evaluated.transform.rotation.every((x) => x === 0) && evaluated.transform.scale === 1;
  const body = copy(evaluated);
  const placed: SceneNode = plainLook && rootPlain && inst.modifiers.length === 0 && !inst.exprs
    ? { ...body, name: inst.name, transform: inst.transform, ...(inst.hidden ? { hidden: true as const } : {}) }
    : { ...inst, kind: 'union', component: undefined, params: {}, children: [body] };
  const { component: _, ...clean } = placed;
  return settled({ ...doc, root: mapNode(doc.root, id, () => clean) });
}

export function renameComponent(doc: SceneDocument, componentId: string, name: string): EditResult {
  const trimmed = name.trim();
  if (!trimmed) return fail('A component needs a name');
  const bad = nameProblem(trimmed);
  if (bad) return fail(`The name ${bad}`);
  if (!findComponent(doc, componentId)) return fail(`no component with id "${componentId}"`);
  return { ok: true, doc: { ...doc, components: componentsOf(doc).map((c) => (c.id === componentId ? { ...c, name: trimmed } : c)) } };
}

/** Deletes a component no instance uses. */
export function deleteComponent(doc: SceneDocument, componentId: string): EditResult {
  const c = findComponent(doc, componentId);
  if (!c) return fail(`no component with id "${componentId}"`);
  const users = [...instancesOf(doc.root, componentId), ...componentsOf(doc).flatMap((o) => instancesOf(o.root, componentId))];
  if (users.length > 0) return fail(`${c.name} is used by ${users.slice(0, 5).map((u) => u.name).join(', ')}${users.length > 5 ? ` and ${users.length - 5} more` : ''}: delete or unlink those first`);
  return { ok: true, doc: { ...doc, components: componentsOf(doc).filter((x) => x.id !== componentId) } };
}

/**
 * Adds components brought from elsewhere (the library, a file): each gets a
 * fresh component id and fresh node ids here, the instances among them
 * pointing at the new ids. Returns the document and the new id of each.
 */
export function importComponents(doc: SceneDocument, incoming: readonly Component[]): { ok: true; doc: SceneDocument; ids: ReadonlyMap<string, string> } | { ok: false; error: string } {
  if (componentsOf(doc).length + incoming.length > MAX_COMPONENTS) return { ok: false, error: `a document defines at most ${MAX_COMPONENTS} components` };
  const ids = new Map<string, string>();
  let next = doc;
  let serial = Number(nextComponentId(doc).slice(1));
  for (const c of incoming) ids.set(c.id, `c${serial++}`);
  let counter = Number(nextNodeId(doc).slice(1));
  const renumber = (n: SceneNode): SceneNode => ({
    ...n, id: `n${counter++}`, ...(n.component !== undefined ? { component: ids.get(n.component) ?? n.component } : {}), children: n.children.map(renumber),
  });
  const added = incoming.map((c) => ({ ...c, id: ids.get(c.id)!, root: renumber(c.root) }));
  next = { ...next, components: [...componentsOf(next), ...added] };
  const r = settleDocument(next);
  return r.ok ? { ok: true, doc: r.doc, ids } : { ok: false, error: settledMessage(r.errors) };
}

/**
 * The document a person edits while a component is open: the definition as
 * its root, the component's parameters as its parameters (at their
 * defaults), the rest as the document has it.
 */
export function componentView(doc: SceneDocument, componentId: string): SceneDocument | null {
  const c = findComponent(doc, componentId);
  if (!c) return null;
  return { ...doc, root: c.root, parameters: c.parameters };
}

/** Writes an edited view (componentView) back into the document: the definition and its parameters, and the components it changed. */
export function fromComponentView(doc: SceneDocument, componentId: string, view: SceneDocument): SceneDocument {
  const components = componentsOf(view).map((c) => (c.id === componentId ? { ...c, root: view.root, parameters: view.parameters ?? {} } : c));
  return { ...doc, components, camera: view.camera, render: view.render };
}
