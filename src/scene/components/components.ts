/**
 * Components and instances (version 6). A component is a definition: a root
 * node and its own parameters. An `instance` node names one and sets values
 * for some of its parameters; the rest keep their defaults, and defaults
 * given by expressions follow the values set.
 *
 * What is drawn, picked and meshed is the *expanded* document
 * (`expandedScene`): each instance becomes a union of one child, the
 * component's root evaluated with the instance's values, carrying the
 * instance's id, name, transform, material, modifiers and `component`. The
 * ids inside are the component's, prefixed with the instance's and a dot
 * (`n7.n3`; a dot is in no document id, so they cannot clash), so a pick
 * names the instance (`sourceId`). All instances of one component share a
 * signature, so codegen evaluates them with one function, in a loop over
 * their values: adding one builds nothing.
 */
import { keyPath, quote, type ValidationError } from '../file/checker.ts';
import { evaluateSubtree } from '../parameters/evaluate.ts';
import { MAX_COMPONENT_DEPTH, MAX_EXPANDED_NODES, MAX_INSTANCES } from '../limits.ts';
import { evaluateParameters, parameterRangeProblem, type Scope } from '../parameters/parameters.ts';
import { componentsOf, type Component, type Parameter, type Parameters, type SceneDocument, type SceneNode } from '../types.ts';

/** The separator between an instance's id and the ids of its component's nodes in the expanded scene. */
export const INSTANCE_SEPARATOR = '.';

/** The document node an expanded id belongs to: the outermost instance, or the node itself. */
export const sourceId = (expandedId: string): string => expandedId.split(INSTANCE_SEPARATOR)[0]!;

export function findComponent(doc: Pick<SceneDocument, 'components'>, id: string): Component | null {
  return componentsOf(doc).find((c) => c.id === id) ?? null;
}

/**
 * The component's parameters as an instance sets them: its values replace
 * the defaults (and their expressions); the others are evaluated after them.
 */
export function instanceScope(c: Component, instance: SceneNode, path: string, errors: ValidationError[], componentPath = 'the component'): Scope | null {
  const table: Record<string, Parameter> = {};
  for (const [name, p] of Object.entries(c.parameters)) {
    const set = instance.params[name];
    if (typeof set === 'number') {
      const { expr: _, ...rest } = p;
      table[name] = { ...rest, value: set };
    } else table[name] = p;
  }
  const before = errors.length;
  for (const [name, v] of Object.entries(instance.params)) {
    const decl = c.parameters[name];
    const at = keyPath(`${path}.params`, name);
    if (!decl) { errors.push({ path: at, message: `is not a parameter of the component ${quote(c.name)} (it has: ${Object.keys(c.parameters).join(', ') || 'none'})` }); continue; }
    if (typeof v !== 'number' || !Number.isFinite(v)) { errors.push({ path: at, message: 'must be a finite number' }); continue; }
    const problem = parameterRangeProblem(decl, v);
    if (problem) errors.push({ path: at, message: problem });
  }
  if (errors.length > before) return null;
  const evaluated = evaluateParameters(table as Parameters, `${componentPath}.parameters`);
  for (const e of evaluated.errors) errors.push({ path, message: `with its values, ${e.path}: ${e.message}` });
  return evaluated.errors.length > 0 ? null : evaluated.scope;
}

interface Expansion {
  readonly doc: SceneDocument;
  readonly errors: readonly ValidationError[];
}

const cache = new WeakMap<SceneDocument, Expansion>();
/** Expanded definitions, by component object and the instance's place and values. */
const definitions = new WeakMap<Component, Map<string, SceneNode>>();

function prefixIds(n: SceneNode, prefix: string): SceneNode {
  return { ...n, id: `${prefix}${n.id}`, children: n.children.map((c) => prefixIds(c, prefix)) };
}

function expand(doc: SceneDocument): Expansion {
  const hit = cache.get(doc);
  if (hit) return hit;
  const errors: ValidationError[] = [];
  const byId = new Map(componentsOf(doc).map((c, i) => [c.id, { c, path: `components[${i}]` }]));
  let instances = 0;
  let nodes = 0;
  let stopped = false;

  const tree = (n: SceneNode, path: string, prefix: string, stack: readonly string[]): SceneNode => {
    nodes++;
    if (stopped) return n;
    if (nodes > MAX_EXPANDED_NODES) {
      errors.push({ path, message: `the scene draws more than ${MAX_EXPANDED_NODES} nodes once its instances are expanded` });
      stopped = true;
      return n;
    }
    if (n.kind === 'instance') return instance(n, path, prefix, stack);
    let changed = prefix !== '';
    const children = n.children.map((c, i) => {
      const next = tree(c, `${path}.children[${i}]`, prefix, stack);
      if (next !== c) changed = true;
      return next;
    });
    return changed ? { ...n, id: `${prefix}${n.id}`, children } : n;
  };

  const instance = (n: SceneNode, path: string, prefix: string, stack: readonly string[]): SceneNode => {
    const id = n.component ?? '';
    const found = byId.get(id);
    const wrapper = (children: readonly SceneNode[]): SceneNode => ({
      ...n, id: `${prefix}${n.id}`, kind: 'union', params: {}, exprs: undefined, children, component: id,
    });
    if (!found) {
      errors.push({ path: `${path}.component`, message: `${quote(id)} is not a component of this document` });
      return wrapper([]);
    }
    if (stack.includes(id)) {
      errors.push({ path: `${path}.component`, message: `the component ${quote(id)} contains an instance of itself (${[...stack.slice(stack.indexOf(id)), id].join(' → ')})` });
      return wrapper([]);
    }
    if (stack.length >= MAX_COMPONENT_DEPTH) {
      errors.push({ path: `${path}.component`, message: `components are nested more than ${MAX_COMPONENT_DEPTH} deep here (${[...stack, id].join(' → ')})` });
      return wrapper([]);
    }
    if (++instances > MAX_INSTANCES) {
      if (instances === MAX_INSTANCES + 1) errors.push({ path, message: `the scene draws more than ${MAX_INSTANCES} instances (counting those inside components once per use)` });
      return wrapper([]);
    }
    const { c, path: cpath } = found;
    const inner = `${prefix}${n.id}${INSTANCE_SEPARATOR}`;
    const key = `${inner}|${Object.entries(n.params).map(([k, v]) => `${k}=${v as number}`).join(',')}`;
    let byKey = definitions.get(c);
    if (!byKey) { byKey = new Map(); definitions.set(c, byKey); }
    let root = byKey.get(key);
    if (!root) {
      const before = errors.length;
      const scope = instanceScope(c, n, path, errors, cpath);
      if (!scope) return wrapper([]);
      const local: ValidationError[] = [];
      const evaluated = evaluateSubtree(c.root, scope, `${cpath}.root`, local);
      for (const e of local) errors.push({ path, message: `with its values, ${e.path}: ${e.message}` });
      root = tree(evaluated, `${cpath}.root`, inner, [...stack, id]);
      // Only a definition expanded without a problem (its nested instances too) is kept for reuse.
      if (errors.length === before) {
        if (byKey.size > 4096) byKey.clear();
        byKey.set(key, root);
      }
    }
    return wrapper([root]);
  };

  const root = tree(doc.root, 'root', '', []);
  // Every definition is checked too, with its defaults (its instances, cycles and depth), but not counted as drawn.
  const drawn = { instances, nodes };
  for (const c of componentsOf(doc)) {
    tree(c.root, `${byId.get(c.id)!.path}.root`, `${c.id}${INSTANCE_SEPARATOR}`, [c.id]);
    instances = drawn.instances;
    nodes = drawn.nodes;
  }
  const out: Expansion = { doc: root === doc.root ? doc : Object.freeze({ ...doc, root }), errors };
  cache.set(doc, out);
  return out;
}

/** The document with its instances expanded (see the top of this file); the same document when it has none. */
export function expandedScene(doc: SceneDocument): SceneDocument {
  return expand(doc).doc;
}

/** What is wrong with the document's instances and components, by path (none for a consistent document). */
export function expansionProblems(doc: SceneDocument): readonly ValidationError[] {
  const errors = expand(doc).errors;
  // One problem reported once, however many instances meet it.
  const seen = new Set<string>();
  return errors.filter((e) => { const k = `${e.path}\n${e.message}`; if (seen.has(k)) return false; seen.add(k); return true; });
}

/** The instances of a component in a tree (the root's, or a component's), depth first. */
export function instancesOf(root: SceneNode, componentId: string): SceneNode[] {
  const out: SceneNode[] = [];
  const visit = (n: SceneNode) => { if (n.kind === 'instance' && n.component === componentId) out.push(n); n.children.forEach(visit); };
  visit(root);
  return out;
}
