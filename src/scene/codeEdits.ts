/**
 * Edits of code nodes (version 6): the source, the inputs, the declared
 * exactness. A source that does not check is refused with its line and
 * column, and the node keeps its last good source; so is an input change
 * that the source no longer checks with.
 */
import { codeInputsOf, compileCode, type Exactness, type ParamValues } from '../ops/index.ts';
import { declaredNameProblem } from '../ast/index.ts';
import { withNode, type EditResult } from './edits.ts';
import { MAX_CODE_INPUTS, MAX_SOURCE_LENGTH } from './limits.ts';
import { PARAMETER_NAME } from './parameters/parameters.ts';
import { settledEdit } from './parameters/settle.ts';
import { withExpr } from './parameters/numberFields.ts';
import type { SceneDocument, SceneNode } from './types.ts';

/** Why a source and inputs do not make a code node (`line:column: message`), or null. */
export function codeProblem(source: string, params: ParamValues): string | null {
  if (source.length > MAX_SOURCE_LENGTH) return `1:1: the source is ${source.length} characters long; a code node holds at most ${MAX_SOURCE_LENGTH}`;
  const r = compileCode(source, codeInputsOf(params));
  return r.ok ? null : `${r.line}:${r.column}: ${r.message}`;
}

function codeNode(doc: SceneDocument, id: string, f: (n: SceneNode) => SceneNode | string): EditResult {
  const r = withNode(doc, id, (n) => {
    if (n.kind !== 'code') return `${n.name} is not a code node`;
    const next = f(n);
    if (typeof next === 'string') return next;
    const problem = codeProblem(next.source ?? '', next.params);
    return problem ?? next;
  });
  return r.ok ? settledEdit(r.doc) : r;
}

/** Replaces a code node's source; refused (the old one kept) when it does not check. */
export function setCodeSource(doc: SceneDocument, id: string, source: string): EditResult {
  return codeNode(doc, id, (n) => (n.source === source ? n : { ...n, source }));
}

export function setCodeExactness(doc: SceneDocument, id: string, exactness: Exactness): EditResult {
  return codeNode(doc, id, (n) => (n.exactness === exactness ? n : { ...n, exactness }));
}

function inputNameProblem(name: string): string | null {
  if (!PARAMETER_NAME.test(name)) return `"${name}" is not an input name: a letter, then letters, digits or _`;
  return declaredNameProblem(name);
}

/** Adds an input (a number or [x, y, z]) to a code node. */
export function addCodeInput(doc: SceneDocument, id: string, name: string, value: number | readonly [number, number, number]): EditResult {
  return codeNode(doc, id, (n) => {
    const bad = inputNameProblem(name);
    if (bad) return bad;
    if (name in n.params) return `${n.name} already has an input named ${name}`;
    if (Object.keys(n.params).length >= MAX_CODE_INPUTS) return `a code node has at most ${MAX_CODE_INPUTS} inputs`;
    return { ...n, params: { ...n.params, [name]: Array.isArray(value) ? Object.freeze([...value]) : value } };
  });
}

/** Removes an input; refused while the source reads it. */
export function removeCodeInput(doc: SceneDocument, id: string, name: string): EditResult {
  return codeNode(doc, id, (n) => {
    if (!(name in n.params)) return `${n.name} has no input named ${name}`;
    const { [name]: _, ...params } = n.params;
    let exprs = n.exprs;
    for (const key of Object.keys(exprs ?? {})) if (key === `params.${name}` || key.startsWith(`params.${name}[`)) exprs = withExpr(exprs, key, null);
    const { exprs: _e, ...rest } = n;
    return { ...rest, params, ...(exprs ? { exprs } : {}) };
  });
}

/** Renames an input, and the name in the source where it is read (whole words only, outside comments). */
export function renameCodeInput(doc: SceneDocument, id: string, from: string, to: string): EditResult {
  return codeNode(doc, id, (n) => {
    if (!(from in n.params)) return `${n.name} has no input named ${from}`;
    if (from === to) return n;
    const bad = inputNameProblem(to);
    if (bad) return bad;
    if (to in n.params) return `${n.name} already has an input named ${to}`;
    const params = Object.fromEntries(Object.entries(n.params).map(([k, v]) => [k === from ? to : k, v]));
    const exprs = n.exprs ? Object.fromEntries(Object.entries(n.exprs).map(([k, v]) => [k.replace(new RegExp(`^params\\.${from}(?=$|\\[)`), `params.${to}`), v])) : undefined;
    const source = renameWord(n.source ?? '', from, to);
    return { ...n, params, source, ...(exprs ? { exprs } : {}) };
  });
}

/** A word renamed in source text, leaving comments alone. */
function renameWord(source: string, from: string, to: string): string {
  return source.split(/(\/\/[^\n]*|\/\*[\s\S]*?\*\/)/).map((part, i) => (i % 2 === 1 ? part : part.replace(new RegExp(`\\b${from}\\b`, 'g'), to))).join('');
}
