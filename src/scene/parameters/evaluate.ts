/**
 * Keeping a document's numbers equal to its expressions (version 6). The
 * document holds every number's current value; where a number is an
 * expression (`exprs` on its node, modifier or parameter), these functions
 * compute it again from the parameters in scope: the document's for its
 * tree, each component's for its definition. Edits that change a
 * parameter, an expression or an instance end with `settleDocument`
 * (settle.ts).
 */
import { quote, type ValidationError } from '../file/checker.ts';
import { evaluateIn, evaluateParameters, type Scope } from './parameters.ts';
import { modifierNumberProblem, modifierWithNumberAt, nodeNumberProblem, withNumberAt } from './numberFields.ts';
import { parametersOf, type Component, type ModifierEntry, type SceneDocument, type SceneNode } from '../types.ts';

/** One expression's number in a scope, checked where it goes; `problem` says why it cannot go there. */
function evaluateKey(
  scope: Scope, text: string, path: string, errors: ValidationError[], problem: (v: number) => string | null,
): number | null {
  const r = evaluateIn(scope, text);
  if (!r.ok) { errors.push({ path, message: `${quote(text)}: ${r.error}` }); return null; }
  const p = problem(r.value);
  if (p) { errors.push({ path, message: `${quote(text)} gives ${r.value}, but ${p.replace(/^\S+ is /, 'that is ')}` }); return null; }
  return r.value;
}

/**
 * A subtree with every expression's number computed in `scope` (unchanged
 * nodes are the same objects), and the problems found, by JSON path.
 */
export function evaluateSubtree(node: SceneNode, scope: Scope, path: string, errors: ValidationError[]): SceneNode {
  let out = node;
  if (node.exprs) {
    for (const [key, text] of Object.entries(node.exprs)) {
      const v = evaluateKey(scope, text, `${path}.${key}`, errors, (x) => nodeNumberProblem(out, key, out.params, x));
      if (v !== null) out = withNumberAt(out, key, v);
    }
  }
  let modsChanged = false;
  const modifiers = node.modifiers.map((m, i): ModifierEntry => {
    if (!m.exprs) return m;
    let entry = m;
    for (const [key, text] of Object.entries(m.exprs)) {
      const v = evaluateKey(scope, text, `${path}.modifiers[${i}].${key}`, errors, (x) => modifierNumberProblem(entry, key, x));
      if (v !== null) entry = modifierWithNumberAt(entry, key, v);
    }
    if (entry !== m) modsChanged = true;
    return entry;
  });
  let childrenChanged = false;
  const children = node.children.map((c, i) => {
    const next = evaluateSubtree(c, scope, `${path}.children[${i}]`, errors);
    if (next !== c) childrenChanged = true;
    return next;
  });
  if (!modsChanged && !childrenChanged) return out;
  return { ...out, ...(modsChanged ? { modifiers: Object.freeze(modifiers) } : {}), ...(childrenChanged ? { children: Object.freeze(children) } : {}) };
}

/** A component with its parameters and definition evaluated at its defaults. */
export function evaluateComponent(c: Component, path: string, errors: ValidationError[]): Component {
  const params = evaluateParameters(c.parameters, `${path}.parameters`);
  errors.push(...params.errors);
  const root = evaluateSubtree(c.root, params.scope, `${path}.root`, errors);
  return params.table === c.parameters && root === c.root ? c : Object.freeze({ ...c, parameters: params.table, root });
}

/** The document's parameters evaluated, and the scope its tree reads. */
export function documentScope(doc: SceneDocument, errors: ValidationError[] = []): { scope: Scope; parameters: SceneDocument['parameters'] } {
  const params = evaluateParameters(parametersOf(doc), 'parameters');
  errors.push(...params.errors);
  return { scope: params.scope, parameters: doc.parameters === undefined ? undefined : params.table };
}

