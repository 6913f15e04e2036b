/**
 * The numbers of a node that an expression may give (version 6), by their
 * path relative to the node: `params.radius`, `params.size[1]`,
 * `transform.position[0]`, `transform.rotation[2]`, `transform.scale`,
 * `material.color[1]`, `material.roughness`, `material.metalness`; in a
 * modifier entry, `params.k`. Reading, writing and range-checking them is
 * done here once, for the validator, the edits and the evaluation after a
 * parameter changes.
 */
import { codeParamDecls, getModifier, getOp, isOpKind, type ParamDecl, type ParamValues } from '../../ops/index.ts';
import { checkParamValue, rangeProblem } from '../paramCheck.ts';
import type { ModifierEntry, SceneNode, Transform, Material } from '../types.ts';

/** A number's path within a node or modifier: its group, field and (for a vector) component. */
export interface FieldPath {
  readonly group: 'params' | 'transform' | 'material';
  readonly field: string;
  readonly component: number | null;
}

const PATH = /^(params|transform|material)\.([A-Za-z_][A-Za-z0-9_]{0,63})(?:\[(\d)\])?$/;

export function parseFieldPath(key: string): FieldPath | null {
  const m = PATH.exec(key);
  if (!m) return null;
  return { group: m[1] as FieldPath['group'], field: m[2]!, component: m[3] === undefined ? null : Number(m[3]) };
}

export const fieldKey = (group: FieldPath['group'], field: string, component: number | null = null): string =>
  `${group}.${field}${component === null ? '' : `[${component}]`}`;

/** The parameter declarations of a node: its op's, or a code node's inputs, or none for an instance (its component's). */
export function nodeParamDecls(node: Pick<SceneNode, 'kind' | 'params'>): readonly ParamDecl[] {
  if (node.kind === 'code') return codeParamDecls(node.params);
  return isOpKind(node.kind) ? getOp(node.kind).params : [];
}

/** Whether a declaration takes expressions: only runtime numbers do (a structural one changes the shader). */
export const takesExpressions = (d: ParamDecl): boolean => d.type === 'float' || d.type === 'vec3';

function withComponent(v: unknown, component: number | null, value: number): unknown {
  if (component === null) return value;
  const arr = Array.isArray(v) ? [...v] : [0, 0, 0];
  arr[component] = value;
  return Object.freeze(arr);
}

function readComponent(v: unknown, component: number | null): number | undefined {
  const x = component === null ? v : Array.isArray(v) ? v[component] : undefined;
  return typeof x === 'number' ? x : undefined;
}

/** The number at a path of a node (undefined where there is none). */
export function numberAt(node: SceneNode, key: string): number | undefined {
  const p = parseFieldPath(key);
  if (!p) return undefined;
  const group = node[p.group] as unknown as Record<string, unknown>;
  return readComponent(group[p.field], p.component);
}

const STRUCTURAL = 'is structural (it changes the shader), so it takes a number, not an expression';

/** Why a declared parameter cannot be given by an expression at `component` (null: the whole value), or null. */
function expressionShapeProblem(decl: ParamDecl, component: number | null): string | null {
  if (!takesExpressions(decl)) return STRUCTURAL;
  if ((decl.type === 'vec3') !== (component !== null)) return decl.type === 'vec3' ? 'is a vector: give each component its own expression' : 'is a single number';
  return null;
}

/** For the validator: why a field of these declarations takes no expression (a structural one), or null. */
export const structuralRefusal = (decls: readonly ParamDecl[] | null) => (field: string): string | null => {
  const d = decls?.find((x) => x.name === field);
  return d && !takesExpressions(d) ? STRUCTURAL : null;
};

/** The parsed path of a node's number and its declaration (none for an instance's or a transform's), or why there is none. */
function nodeTarget(node: Pick<SceneNode, 'kind' | 'params'>, key: string, params: ParamValues): { p: FieldPath; decl: ParamDecl | null } | string {
  const p = parseFieldPath(key);
  if (!p) return `${key} is not a number of a node`;
  if (p.group !== 'params') return { p, decl: null };
  const decl = nodeParamDecls({ kind: node.kind, params }).find((d) => d.name === p.field);
  if (!decl) return node.kind === 'instance' ? { p, decl: null } : `is not a parameter of ${node.kind}`;
  return { p, decl };
}

/** Why a number of a node cannot be given by an expression (a structural parameter, a vector as a whole), or null. */
export function nodeExpressionProblem(node: Pick<SceneNode, 'kind' | 'params'>, key: string): string | null {
  const t = nodeTarget(node, key, node.params);
  if (typeof t === 'string') return t;
  return t.decl ? expressionShapeProblem(t.decl, t.p.component) : null;
}

/** Why a value cannot go at a path of a node as a number (its range), or null. `params` are checked against the node's declarations. */
export function nodeValueProblem(node: Pick<SceneNode, 'kind' | 'params'>, key: string, params: ParamValues, value: number): string | null {
  const t = nodeTarget(node, key, params);
  if (typeof t === 'string') return t;
  if (t.p.group !== 'params') return transformOrMaterialProblem(t.p, value);
  return t.decl ? checkParamValue(t.decl, withComponent(params[t.p.field], t.p.component, value)) : null;
}

/** Why an expression's value cannot go at a path of a node, or null: it must take an expression, and the value must fit. */
export function nodeNumberProblem(node: Pick<SceneNode, 'kind' | 'params'>, key: string, params: ParamValues, value: number): string | null {
  const t = nodeTarget(node, key, params);
  if (typeof t === 'string') return t;
  return (t.decl ? expressionShapeProblem(t.decl, t.p.component) : null) ?? nodeValueProblem(node, key, params, value);
}

/** The limits of transform and material numbers (the validator states the same). */
export function transformOrMaterialProblem(p: FieldPath, value: number): string | null {
  if (p.group === 'transform') {
    if (p.field === 'scale' && p.component === null) return rangeProblem(value, 1e-4, 1e4);
    if ((p.field === 'position' || p.field === 'rotation') && p.component !== null && p.component < 3) return rangeProblem(value, undefined, undefined);
    return `transform.${p.field} is not a number a transform has`;
  }
  if (p.group === 'material') {
    if (p.field === 'color' && p.component !== null && p.component < 3) return rangeProblem(value, 0, 1);
    if ((p.field === 'roughness' || p.field === 'metalness') && p.component === null) return rangeProblem(value, 0, 1);
    return `material.${p.field} is not a number a material has`;
  }
  return null;
}

/** The node with a number written at a path (the same node when it is already there). */
export function withNumberAt(node: SceneNode, key: string, value: number): SceneNode {
  const p = parseFieldPath(key)!;
  if (numberAt(node, key) === value) return node;
  if (p.group === 'params') return { ...node, params: Object.freeze({ ...node.params, [p.field]: withComponent(node.params[p.field], p.component, value) as number }) };
  if (p.group === 'transform') {
    const t = node.transform as unknown as Record<string, unknown>;
    return { ...node, transform: Object.freeze({ ...node.transform, [p.field]: withComponent(t[p.field], p.component, value) }) as Transform };
  }
  const m = node.material as unknown as Record<string, unknown>;
  return { ...node, material: Object.freeze({ ...node.material, [p.field]: withComponent(m[p.field], p.component, value) }) as Material };
}

/** A modifier entry with a parameter number written at a path (`params.k`, `params.period[1]`). */
export function modifierWithNumberAt(entry: ModifierEntry, key: string, value: number): ModifierEntry {
  const p = parseFieldPath(key)!;
  const current = readComponent(entry.params[p.field], p.component);
  if (current === value) return entry;
  return { ...entry, params: Object.freeze({ ...entry.params, [p.field]: withComponent(entry.params[p.field], p.component, value) as number }) };
}

/** The parsed path of a modifier's number and its declaration, or why there is none. */
function modifierTarget(entry: ModifierEntry, key: string): { p: FieldPath; decl: ParamDecl } | string {
  const p = parseFieldPath(key);
  if (!p || p.group !== 'params') return `${key} is not a parameter of a modifier`;
  const decl = getModifier(entry.kind).params.find((d) => d.name === p.field);
  return decl ? { p, decl } : `is not a parameter of ${entry.kind}`;
}

/** Why a number of a modifier entry cannot be given by an expression, or null. */
export function modifierExpressionProblem(entry: ModifierEntry, key: string): string | null {
  const t = modifierTarget(entry, key);
  return typeof t === 'string' ? t : expressionShapeProblem(t.decl, t.p.component);
}

/** Why a value cannot go at a path of a modifier entry as a number (its range), or null. */
export function modifierValueProblem(entry: ModifierEntry, key: string, value: number): string | null {
  const t = modifierTarget(entry, key);
  return typeof t === 'string' ? t : checkParamValue(t.decl, withComponent(entry.params[t.p.field], t.p.component, value));
}

/** Why an expression's value cannot go at a path of a modifier entry, or null. */
export function modifierNumberProblem(entry: ModifierEntry, key: string, value: number): string | null {
  return modifierExpressionProblem(entry, key) ?? modifierValueProblem(entry, key, value);
}

/** Every expression text of a node and its modifiers (not its children's). */
export function expressionTexts(n: SceneNode): string[] {
  return [...Object.values(n.exprs ?? {}), ...n.modifiers.flatMap((m) => Object.values(m.exprs ?? {}))];
}

/** The exprs map with a key set (text) or removed (null); undefined when empty. */
export function withExpr(exprs: Readonly<Record<string, string>> | undefined, key: string, text: string | null): Readonly<Record<string, string>> | undefined {
  const next: Record<string, string> = { ...exprs };
  if (text === null) delete next[key]; else next[key] = text;
  return Object.keys(next).length === 0 ? undefined : Object.freeze(next);
}

/** The numbers a modifier entry's expressions give that an edit changed without changing the expression lose it. */
function reconcileModifier(before: ModifierEntry | undefined, after: ModifierEntry): ModifierEntry {
  if (!after.exprs || before === after) return after;
  let exprs: Readonly<Record<string, string>> | undefined = after.exprs;
  for (const key of Object.keys(after.exprs)) {
    const p = parseFieldPath(key);
    const now = p ? readComponent(after.params[p.field], p.component) : undefined;
    const was = p && before && before.kind === after.kind ? readComponent(before.params[p.field], p.component) : undefined;
    if (now === undefined || (before?.exprs?.[key] === after.exprs[key] && was !== now)) exprs = withExpr(exprs, key, null);
  }
  if (exprs === after.exprs) return after;
  const { exprs: _, ...rest } = after;
  return exprs ? { ...rest, exprs } : rest;
}

/**
 * The node after an edit, its expressions made true again: a number the edit
 * changed without changing its expression (a typed value, a changed kind
 * that dropped the parameter) is a number now.
 */
export function reconcileExprs(before: SceneNode, after: SceneNode): SceneNode {
  let out = after;
  if (after.exprs) {
    let exprs: Readonly<Record<string, string>> | undefined = after.exprs;
    for (const key of Object.keys(after.exprs)) {
      const now = numberAt(after, key);
      if (now === undefined || (before.exprs?.[key] === after.exprs[key] && numberAt(before, key) !== now)) exprs = withExpr(exprs, key, null);
    }
    if (exprs !== after.exprs) {
      const { exprs: _, ...rest } = after;
      out = exprs ? { ...rest, exprs } : rest;
    }
  }
  if (after.modifiers !== before.modifiers && after.modifiers.some((m) => m.exprs)) {
    const modifiers = after.modifiers.map((m, i) => reconcileModifier(before.modifiers[i], m));
    if (modifiers.some((m, i) => m !== after.modifiers[i])) out = { ...out, modifiers };
  }
  return out;
}
