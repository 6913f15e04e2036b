/**
 * After an edit that changes a parameter, an expression, an instance or a
 * component: the document made consistent again (every number an
 * expression gives computed anew, every instance checked against its
 * component), or why it cannot be. An expression that gives NaN, infinity
 * or a value out of its field's range refuses the edit, with the path of
 * the number, and the last good document stays.
 */
import type { ValidationError } from '../file/checker.ts';
import { fail, type EditResult } from '../edits.ts';
import { expansionProblems } from '../components/components.ts';
import { documentScope, evaluateComponent, evaluateSubtree } from './evaluate.ts';
import { componentsOf, type SceneDocument } from '../types.ts';

export type Settled = { readonly ok: true; readonly doc: SceneDocument } | { readonly ok: false; readonly errors: readonly ValidationError[] };

/**
 * The document with every number that an expression gives computed again,
 * its instances checked against their components (values in range, and the
 * definitions valid with them), or the problems, each with its path.
 */
export function settleDocument(doc: SceneDocument): Settled {
  const errors: ValidationError[] = [];
  const { scope, parameters } = documentScope(doc, errors);
  const root = evaluateSubtree(doc.root, scope, 'root', errors);
  let componentsChanged = false;
  const components = componentsOf(doc).map((c, i) => {
    const next = evaluateComponent(c, `components[${i}]`, errors);
    if (next !== c) componentsChanged = true;
    return next;
  });
  if (errors.length > 0) return { ok: false, errors };
  const next: SceneDocument = root === doc.root && parameters === doc.parameters && !componentsChanged ? doc
    : Object.freeze({ ...doc, root, ...(parameters ? { parameters } : {}), ...(componentsChanged ? { components: Object.freeze(components) } : {}) });
  const expansion = expansionProblems(next);
  if (expansion.length > 0) return { ok: false, errors: expansion };
  return { ok: true, doc: next };
}

/** An edit's document settled (`settleDocument`), or refused with the first problem as its message. */
export function settledEdit(doc: SceneDocument): EditResult {
  const r = settleDocument(doc);
  return r.ok ? r : fail(settledMessage(r.errors));
}

/** The first problem of a settle, as an edit's message. */
export function settledMessage(errors: readonly ValidationError[]): string {
  const e = errors[0]!;
  return `${e.path}: ${e.message}${errors.length > 1 ? ` (and ${errors.length - 1} more)` : ''}`;
}

