/**
 * Edits of parameters and expressions (version 6). A parameter table is the
 * document's (`scope` ''), or a component's (`scope` its id). Every edit ends
 * in `settleDocument`, so what follows a parameter follows it at once, and
 * an edit that would make any number NaN, infinite or out of range is
 * refused with that number's path.
 */
import { parseExpression, renameInExpression, singleParameter, treeParameters } from './expression.ts';
import { fail, withNode, type EditResult } from '../edits.ts';
import { findComponent } from '../components/components.ts';
import {
  modifierExpressionProblem, modifierValueProblem, modifierWithNumberAt, nodeExpressionProblem, nodeValueProblem, numberAt, parseFieldPath, withExpr, withNumberAt,
} from './numberFields.ts';
import { findNode } from '../tree.ts';
import { parameterNameProblem, parameterRangeProblem, rangeOf } from './parameters.ts';
import { MAX_PARAMETERS } from '../limits.ts';
import { settledEdit as settled } from './settle.ts';
import { componentsOf, parametersOf, type Component, type Parameter, type Parameters, type SceneDocument, type SceneNode } from '../types.ts';

/** The table of a scope, or why there is none. */
function tableOf(doc: SceneDocument, scope: string): Parameters | string {
  if (scope === '') return parametersOf(doc);
  const c = findComponent(doc, scope);
  return c ? c.parameters : `no component with id "${scope}"`;
}

/** The document with a scope's table replaced. */
function withTable(doc: SceneDocument, scope: string, table: Parameters): SceneDocument {
  if (scope === '') return { ...doc, parameters: Object.freeze(table) };
  return { ...doc, components: componentsOf(doc).map((c) => (c.id === scope ? { ...c, parameters: Object.freeze(table) } : c)) };
}

/** Adds a parameter (at the end of the list). */
export function addParameter(doc: SceneDocument, name: string, p: Parameter, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  const bad = parameterNameProblem(name);
  if (bad) return fail(bad);
  if (name in table) return fail(`there is already a parameter named ${name}`);
  if (Object.keys(table).length >= MAX_PARAMETERS) return fail(`a table holds at most ${MAX_PARAMETERS} parameters`);
  return settled(withTable(doc, scope, { ...table, [name]: Object.freeze({ ...p }) }));
}

/** A name for a new parameter that is free in the scope: `base`, `base2`, `base3`, ... */
export function freeParameterName(doc: SceneDocument, base = 'param', scope = ''): string {
  const table = tableOf(doc, scope);
  const taken = typeof table === 'string' ? {} : table;
  const clean = parameterNameProblem(base) ? 'param' : base;
  for (let i = 1; ; i++) {
    const name = i === 1 ? clean : `${clean}${i}`;
    if (!(name in taken)) return name;
  }
}

/** Sets a parameter to a number (it stops being an expression, if it was one). */
export function setParameterValue(doc: SceneDocument, name: string, value: number, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  const p = table[name];
  if (!p) return fail(`no parameter named ${name}`);
  if (!Number.isFinite(value)) return fail(`${name} must be a finite number, got ${value}`);
  const problem = parameterRangeProblem(p, value);
  if (problem) return fail(`${name}: ${problem}`);
  if (p.value === value && p.expr === undefined) return { ok: true, doc };
  const { expr: _, ...rest } = p;
  return settled(withTable(doc, scope, { ...table, [name]: Object.freeze({ ...rest, value }) }));
}

/** Makes a parameter an expression over the others of its table (null: keep its value as a number). */
export function setParameterExpression(doc: SceneDocument, name: string, text: string | null, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  const p = table[name];
  if (!p) return fail(`no parameter named ${name}`);
  if (text === null) {
    const { expr: _, ...rest } = p;
    return settled(withTable(doc, scope, { ...table, [name]: Object.freeze(rest) }));
  }
  const parsed = parseExpression(text);
  if (!parsed.ok) return fail(`${name}: ${parsed.error}`);
  return settled(withTable(doc, scope, { ...table, [name]: Object.freeze({ ...p, expr: text.trim() }) }));
}

/** Changes a parameter's slider range and step (undefined: none); its value must fit. */
export function setParameterRange(doc: SceneDocument, name: string, range: Pick<Parameter, 'min' | 'max' | 'step'>, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  const p = table[name];
  if (!p) return fail(`no parameter named ${name}`);
  for (const [k, v] of Object.entries(range)) if (v !== undefined && !Number.isFinite(v)) return fail(`${name}: ${k} must be a finite number`);
  if (range.min !== undefined && range.max !== undefined && range.min > range.max) return fail(`${name}: the minimum ${range.min} is above the maximum ${range.max}`);
  if (range.step !== undefined && range.step <= 0) return fail(`${name}: the step must be above 0`);
  const { min: _a, max: _b, step: _c, ...rest } = p;
  const next: Parameter = { ...rest, ...rangeOf(range) };
  return settled(withTable(doc, scope, { ...table, [name]: Object.freeze(next) }));
}

/** Every expression of a scope, with where it is: parameters' values and the numbers of its tree's nodes. */
interface Use {
  readonly path: string;
  readonly where: string;
  readonly text: string;
}

/** The trees a scope's expressions live in: the document's tree, or one component's definition. */
function treesOf(doc: SceneDocument, scope: string): { root: SceneNode; path: string }[] {
  if (scope === '') return [{ root: doc.root, path: 'root' }];
  const i = componentsOf(doc).findIndex((c) => c.id === scope);
  return i < 0 ? [] : [{ root: componentsOf(doc)[i]!.root, path: `components[${i}].root` }];
}

function usesIn(doc: SceneDocument, scope: string): Use[] {
  const out: Use[] = [];
  const table = tableOf(doc, scope);
  const tablePath = scope === '' ? 'parameters' : `components[${componentsOf(doc).findIndex((c) => c.id === scope)}].parameters`;
  if (typeof table !== 'string') {
    for (const [name, p] of Object.entries(table)) if (p.expr) out.push({ path: `${tablePath}.${name}.value`, where: `the parameter ${name}`, text: p.expr });
  }
  for (const { root, path } of treesOf(doc, scope)) {
    const visit = (n: SceneNode, at: string): void => {
      for (const [key, text] of Object.entries(n.exprs ?? {})) out.push({ path: `${at}.${key}`, where: n.name, text });
      n.modifiers.forEach((m, i) => { for (const [key, text] of Object.entries(m.exprs ?? {})) out.push({ path: `${at}.modifiers[${i}].${key}`, where: n.name, text }); });
      n.children.forEach((c, i) => visit(c, `${at}.children[${i}]`));
    };
    visit(root, path);
  }
  return out;
}

/** Where a parameter is used: expressions that name it, and for a component's, the instances that set it. */
export function parameterUses(doc: SceneDocument, name: string, scope = ''): { path: string; where: string }[] {
  const out: { path: string; where: string }[] = usesIn(doc, scope).filter((u) => {
    const parsed = parseExpression(u.text);
    return parsed.ok && treeParameters(parsed.tree).includes(name);
  });
  if (scope !== '') for (const inst of instancesSetting(doc, scope, name)) out.push({ path: inst.path, where: inst.node.name });
  return out;
}

/** Instances of a component (anywhere: the tree and every definition) that set one of its parameters. */
function instancesSetting(doc: SceneDocument, componentId: string, name: string): { node: SceneNode; path: string }[] {
  const out: { node: SceneNode; path: string }[] = [];
  const visit = (n: SceneNode, at: string): void => {
    if (n.kind === 'instance' && n.component === componentId && name in n.params) out.push({ node: n, path: `${at}.params.${name}` });
    n.children.forEach((c, i) => visit(c, `${at}.children[${i}]`));
  };
  visit(doc.root, 'root');
  componentsOf(doc).forEach((c, i) => visit(c.root, `components[${i}].root`));
  return out;
}

/** Deletes a parameter; refused while anything uses it, with where. */
export function deleteParameter(doc: SceneDocument, name: string, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  if (!(name in table)) return fail(`no parameter named ${name}`);
  const uses = parameterUses(doc, name, scope);
  if (uses.length > 0) {
    const list = uses.slice(0, 6).map((u) => `${u.where} (${u.path})`).join(', ');
    return fail(`${name} is still used by ${list}${uses.length > 6 ? ` and ${uses.length - 6} more` : ''}: change those first`);
  }
  const { [name]: _, ...rest } = table;
  return settled(withTable(doc, scope, rest));
}

/** A tree with every expression passed through `f` (nodes without expressions are kept). */
function mapExprs(n: SceneNode, f: (text: string) => string): SceneNode {
  const exprs = n.exprs ? Object.freeze(Object.fromEntries(Object.entries(n.exprs).map(([k, v]) => [k, f(v)]))) : undefined;
  const modifiers = n.modifiers.map((m) => (m.exprs ? { ...m, exprs: Object.freeze(Object.fromEntries(Object.entries(m.exprs).map(([k, v]) => [k, f(v)]))) } : m));
  const children = n.children.map((c) => mapExprs(c, f));
  return { ...n, ...(exprs ? { exprs } : {}), modifiers, children };
}

/** Every instance of a component with a parameter's key renamed (in its params and its expressions' keys). */
function renameInstanceKey(n: SceneNode, componentId: string, from: string, to: string): SceneNode {
  let out = n;
  if (n.kind === 'instance' && n.component === componentId && from in n.params) {
    const params = Object.fromEntries(Object.entries(n.params).map(([k, v]) => [k === from ? to : k, v]));
    const exprs = n.exprs ? Object.fromEntries(Object.entries(n.exprs).map(([k, v]) => [k === `params.${from}` ? `params.${to}` : k, v])) : undefined;
    out = { ...n, params, ...(exprs ? { exprs } : {}) };
  }
  return { ...out, children: out.children.map((c) => renameInstanceKey(c, componentId, from, to)) };
}

/** Renames a parameter and rewrites every expression that names it (and, for a component's, every instance that sets it). */
export function renameParameter(doc: SceneDocument, from: string, to: string, scope = ''): EditResult {
  const table = tableOf(doc, scope);
  if (typeof table === 'string') return fail(table);
  if (!(from in table)) return fail(`no parameter named ${from}`);
  if (from === to) return { ok: true, doc };
  const bad = parameterNameProblem(to);
  if (bad) return fail(bad);
  if (to in table) return fail(`there is already a parameter named ${to}`);
  const rename = (text: string) => renameInExpression(text, from, to);
  const renamedTable = Object.fromEntries(Object.entries(table).map(([k, p]) => [k === from ? to : k, p.expr ? Object.freeze({ ...p, expr: rename(p.expr) }) : p]));
  let next = withTable(doc, scope, renamedTable);
  if (scope === '') next = { ...next, root: mapExprs(next.root, rename) };
  else {
    next = { ...next, components: componentsOf(next).map((c): Component => (c.id === scope ? { ...c, root: mapExprs(c.root, rename) } : c)) };
    next = {
      ...next,
      root: renameInstanceKey(next.root, scope, from, to),
      components: componentsOf(next).map((c) => ({ ...c, root: renameInstanceKey(c.root, scope, from, to) })),
    };
  }
  return settled(next);
}

/** A node key or a modifier key (`modifiers[0].params.k`), split. */
function splitKey(key: string): { modifier: number | null; key: string } {
  const m = /^modifiers\[(\d+)\]\.(.*)$/.exec(key);
  return m ? { modifier: Number(m[1]), key: m[2]! } : { modifier: null, key };
}

/**
 * Gives a number of a node an expression (text), or makes it a plain number
 * again (null, keeping its value). `key` is the number's path in the node:
 * `params.radius`, `transform.position[1]`, `modifiers[0].params.k`.
 */
export function setExpression(doc: SceneDocument, id: string, fullKey: string, text: string | null): EditResult {
  const { modifier, key } = splitKey(fullKey);
  if (!parseFieldPath(key)) return fail(`${fullKey} is not a number of a node`);
  if (text !== null) {
    const parsed = parseExpression(text);
    if (!parsed.ok) return fail(parsed.error);
  }
  const r = withNode(doc, id, (n) => {
    if (modifier === null) {
      if (numberAt(n, key) === undefined) return `${n.name} has no number ${key}`;
      const problem = text === null ? null : nodeExpressionProblem(n, key);
      if (problem) return `${key}: ${problem}`;
      const exprs = withExpr(n.exprs, key, text === null ? null : text.trim());
      const { exprs: _, ...rest } = n;
      return exprs ? { ...rest, exprs } : rest;
    }
    const m = n.modifiers[modifier];
    if (!m) return `${n.name} has no modifier number ${modifier + 1}`;
    const p = parseFieldPath(key)!;
    const current = m.params[p.field];
    if (current === undefined) return `${m.kind} has no parameter ${p.field}`;
    const value = p.component === null ? current : (current as readonly number[])[p.component];
    if (typeof value !== 'number') return `${fullKey} is not a number`;
    const problem = text === null ? null : modifierExpressionProblem(m, key);
    if (problem) return `${fullKey}: ${problem}`;
    const exprs = withExpr(m.exprs, key, text === null ? null : text.trim());
    const { exprs: _, ...rest } = m;
    const modifiers = [...n.modifiers];
    modifiers[modifier] = exprs ? { ...rest, exprs } : rest;
    return { ...n, modifiers };
  });
  return r.ok ? settled(r.doc) : r;
}

/**
 * What a drag (the gizmo, a handle) does to numbers of a node: a number with
 * no expression takes the value; one whose expression is a single parameter
 * moves that parameter (so everything it drives follows); any other
 * expression refuses the drag, saying why.
 */
export function dragNumbers(doc: SceneDocument, id: string, values: Readonly<Record<string, number>>, scope = ''): EditResult {
  const n = findNode(doc.root, id);
  if (!n) return fail(`no node with id "${id}"`);
  let next = doc;
  const plain: Record<string, number> = {};
  for (const [fullKey, value] of Object.entries(values)) {
    const { modifier, key } = splitKey(fullKey);
    const exprs = modifier === null ? n.exprs : n.modifiers[modifier]?.exprs;
    const text = exprs?.[key];
    if (text === undefined) { plain[fullKey] = value; continue; }
    const before = modifier === null ? numberAt(n, key) : undefined;
    if (before === value) continue;
    const name = singleParameter(text);
    if (name === null) return fail(`${describeKey(fullKey)} of ${n.name} is the expression "${text}": a drag cannot change it; edit the expression or the parameters it names`);
    const table = tableOf(next, scope);
    const p = typeof table === 'string' ? undefined : table[name];
    if (!p) return fail(`${describeKey(fullKey)} of ${n.name} names ${name}, which is not a parameter here`);
    if (p.expr !== undefined) return fail(`${describeKey(fullKey)} of ${n.name} is the parameter ${name}, itself the expression "${p.expr}": a drag cannot change it`);
    const r = setParameterValue(next, name, value, scope);
    if (!r.ok) return r;
    next = r.doc;
  }
  if (Object.keys(plain).length === 0) return { ok: true, doc: next };
  const r = withNode(next, id, (m) => {
    let out = m;
    for (const [fullKey, value] of Object.entries(plain)) {
      const { modifier, key } = splitKey(fullKey);
      if (modifier === null) {
        const problem = nodeValueProblem(out, key, out.params, value);
        if (problem) return `${describeKey(fullKey)}: ${problem}`;
        out = withNumberAt(out, key, value);
      } else {
        const entry = out.modifiers[modifier];
        if (!entry) return `${m.name} has no modifier number ${modifier + 1}`;
        const problem = modifierValueProblem(entry, key, value);
        if (problem) return `${describeKey(fullKey)}: ${problem}`;
        const modifiers = [...out.modifiers];
        modifiers[modifier] = modifierWithNumberAt(entry, key, value);
        out = { ...out, modifiers };
      }
    }
    return out;
  });
  return r;
}

/** A number's path as a person reads it: "Position Y", "the radius", "the first modifier's k". */
export function describeKey(fullKey: string): string {
  const { modifier, key } = splitKey(fullKey);
  const p = parseFieldPath(key);
  if (!p) return fullKey;
  const axis = p.component === null ? '' : ` ${p.field === 'color' ? 'RGB'[p.component] : 'XYZ'[p.component]}`;
  const field = p.group === 'params' ? p.field : `${p.field[0]!.toUpperCase()}${p.field.slice(1)}`;
  return `${modifier === null ? '' : `modifier ${modifier + 1}'s `}${field}${axis}`;
}
