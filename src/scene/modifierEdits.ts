/**
 * Edits of a node's modifier stack: add, remove, reorder, set a parameter.
 * Like every edit, each checks its input and leaves the document alone on
 * failure. Whether a stack type-checks is not an edit's business: a stack
 * that does not is a diagnostic (typecheck.ts), so a person can build it in
 * any order.
 */
import { defaultParams, findParam, getModifier, isModifierKind, type ParamValue } from '../ops/index.ts';
import { fail, withNode, type EditResult } from './edits.ts';
import { checkParamValue } from './paramCheck.ts';
import type { SceneDocument } from './types.ts';

/** Appends a modifier with default parameters (or inserts it at `index`). */
export function addModifier(doc: SceneDocument, id: string, kind: string, index?: number): EditResult {
  if (!isModifierKind(kind)) return fail(`unknown modifier kind "${kind}"`);
  return withNode(doc, id, (n) => {
    const modifiers = [...n.modifiers];
    const at = index === undefined ? modifiers.length : Math.max(0, Math.min(index, modifiers.length));
    modifiers.splice(at, 0, Object.freeze({ kind, params: Object.freeze(defaultParams(getModifier(kind))) }));
    return { ...n, modifiers };
  });
}

export function removeModifier(doc: SceneDocument, id: string, index: number): EditResult {
  return withNode(doc, id, (n) => {
    if (!n.modifiers[index]) return `${n.name} has no modifier number ${index + 1}`;
    return { ...n, modifiers: n.modifiers.filter((_, i) => i !== index) };
  });
}

/** Moves a modifier up (delta -1) or down (+1) the stack. */
export function moveModifier(doc: SceneDocument, id: string, index: number, delta: number): EditResult {
  return withNode(doc, id, (n) => {
    const to = index + delta;
    if (!n.modifiers[index]) return `${n.name} has no modifier number ${index + 1}`;
    if (to < 0 || to >= n.modifiers.length) return n;
    const modifiers = [...n.modifiers];
    const [m] = modifiers.splice(index, 1);
    modifiers.splice(to, 0, m!);
    return { ...n, modifiers };
  });
}

export function setModifierParam(doc: SceneDocument, id: string, index: number, name: string, value: ParamValue): EditResult {
  return withNode(doc, id, (n) => {
    const m = n.modifiers[index];
    if (!m) return `${n.name} has no modifier number ${index + 1}`;
    const mod = getModifier(m.kind);
    const decl = findParam(mod, name);
    if (!decl) return `${mod.label} has no parameter "${name}"`;
    const problem = checkParamValue(decl, value);
    if (problem) return `${mod.label} ${decl.label}: ${problem}`;
    const modifiers = [...n.modifiers];
    modifiers[index] = Object.freeze({ ...m, params: Object.freeze({ ...m.params, [name]: Array.isArray(value) ? Object.freeze([...value]) : value }) });
    return { ...n, modifiers };
  });
}
