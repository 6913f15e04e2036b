/**
 * Validation of one node and its subtree (validate.ts checks the document
 * around it). Every number of a node's parameters, transform and material,
 * and of its modifiers' parameters, may be written `{ "expr": "..." }`
 * (version 6): the expression is evaluated in the scope of its tree (the
 * document's parameters, or its component's), its value checked as the
 * number would be, and its text kept in the owner's `exprs`.
 */
import {
  compileCode, codeInputsOf, defaultParams, findParam, getModifier, getOp, isModifierKind, isOpKind, modifierKinds, opKinds,
  type Exactness, type ParamDecl, type ParamValue,
} from '../../ops/index.ts';
import { declaredNameProblem } from '../../ast/index.ts';
import { checkMeshGrid, type MeshGrid } from '../meshGrid.ts';
import { keyPath, quote, type Checker } from './checker.ts';
import { MAX_ID_LENGTH, MAX_SOURCE_LENGTH, nameProblem } from '../limits.ts';
import { structuralRefusal } from '../parameters/numberFields.ts';
import { checkParamValue, describe } from '../paramCheck.ts';
import { evaluateIn, PARAMETER_NAME, type Scope } from '../parameters/parameters.ts';
import type { Exprs, Material, ModifierEntry, SceneNode, Transform } from '../types.ts';

/** Longest node chain accepted; deeper trees would overflow the shader compiler anyway. */
export const MAX_DEPTH = 64;

const nodeFields = ['id', 'kind', 'name', 'transform', 'material', 'params', 'modifiers', 'children', 'hidden', 'component', 'source', 'exactness', 'grid'];
const EXACTNESS: readonly Exactness[] = ['exact', 'bound', 'approximate'];

type Json = Record<string, unknown>;
const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

/**
 * Replaces each `{ "expr": ... }` in a group of numbers (a node's params,
 * transform or material, a modifier's params) with its value in `scope`,
 * recording the text in `exprs` under `group.field[i]`. `allowed` says
 * whether a field may hold expressions (a structural parameter may not).
 */
function substitute(
  c: Checker, scope: Scope, group: unknown, groupName: string, path: string, exprs: Record<string, string>,
  allowed: (field: string) => string | null,
): unknown {
  if (!isObject(group)) return group;
  const out: Json = {};
  for (const [field, v] of Object.entries(group)) {
    const one = (x: unknown, component: number | null): unknown => {
      if (!isObject(x)) return x;
      const at = `${keyPath(path, field)}${component === null ? '' : `[${component}]`}`;
      if (Object.keys(x).length !== 1 || typeof x.expr !== 'string') {
        c.fail(at, 'an expression is written { "expr": "..." }, with nothing else in the object');
        c.failed.add(at);
        return NaN;
      }
      const refused = allowed(field);
      if (refused) { c.fail(at, refused); c.failed.add(at); return NaN; }
      const r = evaluateIn(scope, x.expr);
      if (!r.ok) { c.fail(at, `${quote(x.expr)}: ${r.error}`); c.failed.add(at); return NaN; }
      exprs[`${groupName}.${field}${component === null ? '' : `[${component}]`}`] = x.expr;
      c.fromExpr.set(at, { text: x.expr, value: r.value });
      return r.value;
    };
    out[field] = Array.isArray(v) ? v.map((x, i) => one(x, i)) : one(v, null);
  }
  return out;
}

const frozenExprs = (e: Record<string, string>): Exprs | undefined => (Object.keys(e).length ? Object.freeze(e) : undefined);

function checkTransform(c: Checker, v: unknown, path: string): Transform | null {
  const o = c.object(v, path);
  if (!o) return null;
  c.unknownKeys(o, ['position', 'rotation', 'scale'], path);
  const position = c.vec3(o.position, `${path}.position`);
  const rotation = c.vec3(o.rotation, `${path}.rotation`);
  const scale = c.number(o.scale, `${path}.scale`, 1e-4, 1e4);
  if (!position || !rotation || scale === null) return null;
  return Object.freeze({ position, rotation, scale });
}

function checkMaterial(c: Checker, v: unknown, path: string): Material | null {
  const o = c.object(v, path);
  if (!o) return null;
  c.unknownKeys(o, ['color', 'roughness', 'metalness'], path);
  const color = c.vec3(o.color, `${path}.color`, 0, 1);
  const roughness = o.roughness === undefined ? undefined : c.number(o.roughness, `${path}.roughness`, 0, 1);
  const metalness = o.metalness === undefined ? undefined : c.number(o.metalness, `${path}.metalness`, 0, 1);
  if (!color || roughness === null || metalness === null) return null;
  return Object.freeze({
    color, ...(roughness === undefined ? {} : { roughness }), ...(metalness === undefined ? {} : { metalness }),
  });
}

/** Checks a params object against declarations; missing parameters take their defaults. */
function checkParams(c: Checker, v: unknown, decls: readonly ParamDecl[], path: string, kind: string): Record<string, ParamValue> | null {
  const p = c.object(v, path);
  if (!p) return null;
  // Missing parameters take their defaults, so documents stay readable when ops gain parameters.
  const params = defaultParams({ params: decls });
  for (const [pname, pvalue] of Object.entries(p)) {
    const decl = findParam({ params: decls }, pname);
    if (!decl) {
      c.fail(keyPath(path, pname), `is not a parameter of ${kind} (it has: ${decls.map((x) => x.name).join(', ') || 'none'})`);
      continue;
    }
    const problem = checkParamValue(decl, pvalue);
    if (problem) c.fail(`${path}.${pname}`, problem);
    else params[pname] = Array.isArray(pvalue) ? Object.freeze([...pvalue]) : (pvalue as ParamValue);
  }
  return params;
}

/** An instance's or code node's own params: names it chooses, each a number (a code node's may be [x, y, z]). */
function checkFreeParams(c: Checker, v: unknown, path: string, vectors: boolean): Record<string, ParamValue> | null {
  const p = c.object(v ?? {}, path);
  if (!p) return null;
  const out: Record<string, ParamValue> = {};
  for (const [name, value] of Object.entries(p)) {
    const at = keyPath(path, name);
    const bad = !PARAMETER_NAME.test(name) ? `${quote(name)} is not a name: a letter, then letters, digits or _` : vectors ? declaredNameProblem(name) : null;
    if (bad) { c.fail(at, bad); continue; }
    if (Array.isArray(value) && vectors) {
      const vec = c.vec3(value, at);
      if (vec) out[name] = vec;
    } else {
      const n = c.number(value, at);
      if (n !== null) out[name] = n;
    }
  }
  return out;
}

/** What a node's tree reads: the parameters in scope, and whether it is a component's definition. */
export interface NodeContext {
  readonly scope: Scope;
}

export function checkNode(c: Checker, v: unknown, path: string, depth: number, ctx: NodeContext): SceneNode | null {
  const raw = c.object(v, path);
  if (!raw) return null;
  if (depth > MAX_DEPTH) {
    c.fail(path, `the tree is deeper than ${MAX_DEPTH} levels`);
    return null;
  }
  c.unknownKeys(raw, nodeFields, path);
  const id = c.string(raw.id, `${path}.id`);
  if (id !== null) {
    if (!/^[A-Za-z][A-Za-z0-9_]*$/.test(id)) c.fail(`${path}.id`, `${quote(id)} must start with a letter and use only letters, digits and _`);
    else if (id.length > MAX_ID_LENGTH) c.fail(`${path}.id`, `is ${id.length} characters long; an id holds at most ${MAX_ID_LENGTH}`);
    const other = c.ids.get(id);
    if (other) c.fail(`${path}.id`, `${quote(id)} is already used by ${other}`);
    else c.ids.set(id, path);
  }
  const kind = c.string(raw.kind, `${path}.kind`);
  const known = kind !== null && isOpKind(kind);
  if (kind !== null && !known) c.fail(`${path}.kind`, `unknown op kind ${quote(kind)} (known: ${opKinds.join(', ')})`);
  let name = c.string(raw.name, `${path}.name`);
  const badName = name === null ? null : nameProblem(name);
  if (badName) {
    c.fail(`${path}.name`, badName);
    name = null;
  }
  if (raw.hidden !== undefined && typeof raw.hidden !== 'boolean') c.fail(`${path}.hidden`, `must be true or false, got ${describe(raw.hidden)}`);

  // Expressions become their values here; their texts go to `exprs`.
  const exprs: Record<string, string> = {};
  const decls = known && kind !== 'code' && kind !== 'instance' ? getOp(kind).params : null;
  const o: Json = {
    ...raw,
    params: substitute(c, ctx.scope, raw.params, 'params', `${path}.params`, exprs, structuralRefusal(decls)),
    transform: substitute(c, ctx.scope, raw.transform, 'transform', `${path}.transform`, exprs, () => null),
    material: substitute(c, ctx.scope, raw.material, 'material', `${path}.material`, exprs, () => null),
  };
  const transform = checkTransform(c, o.transform, `${path}.transform`);
  const material = checkMaterial(c, o.material, `${path}.material`);

  let params: Record<string, ParamValue> | null = null;
  const special: { component?: string; source?: string; exactness?: Exactness; grid?: MeshGrid } = {};
  if (kind === 'instance') {
    params = checkFreeParams(c, o.params, `${path}.params`, false);
    const component = c.string(raw.component, `${path}.component`);
    if (component !== null) special.component = component;
  } else if (raw.component !== undefined) c.fail(`${path}.component`, 'only an instance names a component');
  if (kind === 'code') {
    params = checkFreeParams(c, o.params, `${path}.params`, true);
    const source = c.string(raw.source, `${path}.source`);
    if (raw.exactness !== undefined && !EXACTNESS.includes(raw.exactness as Exactness)) {
      c.fail(`${path}.exactness`, `must be "exact", "bound" or "approximate", got ${describe(raw.exactness)}`);
    } else if (raw.exactness !== undefined) special.exactness = raw.exactness as Exactness;
    if (source !== null && params) {
      if (source.length > MAX_SOURCE_LENGTH) c.fail(`${path}.source`, `is ${source.length} characters long; a code node holds at most ${MAX_SOURCE_LENGTH}`);
      else {
        const r = compileCode(source, codeInputsOf(params));
        if (!r.ok) c.fail(`${path}.source`, `${r.line}:${r.column}: ${r.message}`);
        else special.source = source;
      }
    }
  } else {
    if (raw.source !== undefined) c.fail(`${path}.source`, 'only a code node has a source');
    if (raw.exactness !== undefined) c.fail(`${path}.exactness`, 'only a code node declares its exactness (ops declare theirs)');
  }
  if (kind === 'mesh') {
    if (raw.grid === undefined) c.fail(`${path}.grid`, 'an imported mesh holds its grid (import the file again)');
    else {
      const grid = checkMeshGrid(c, raw.grid, `${path}.grid`);
      if (grid) special.grid = grid;
    }
  } else if (raw.grid !== undefined) c.fail(`${path}.grid`, 'only an imported mesh holds a grid');
  if (decls) params = checkParams(c, o.params, decls, `${path}.params`, kind!);

  const modifiers: ModifierEntry[] = [];
  if (!Array.isArray(raw.modifiers)) c.fail(`${path}.modifiers`, `must be an array, got ${describe(raw.modifiers)}`);
  else raw.modifiers.forEach((m, i) => {
    const mpath = `${path}.modifiers[${i}]`;
    const mo = c.object(m, mpath);
    if (!mo) return;
    c.unknownKeys(mo, ['kind', 'params'], mpath);
    const mkind = c.string(mo.kind, `${mpath}.kind`);
    if (mkind === null) return;
    if (!isModifierKind(mkind)) {
      c.fail(`${mpath}.kind`, `unknown modifier kind ${quote(mkind)} (known: ${modifierKinds.join(', ')})`);
      return;
    }
    const mdecls = getModifier(mkind).params;
    const mexprs: Record<string, string> = {};
    const mparamsRaw = substitute(c, ctx.scope, mo.params ?? {}, 'params', `${mpath}.params`, mexprs, structuralRefusal(mdecls));
    const mparams = checkParams(c, mparamsRaw, mdecls, `${mpath}.params`, mkind);
    const me = frozenExprs(mexprs);
    if (mparams) modifiers.push(Object.freeze({ kind: mkind, params: Object.freeze(mparams), ...(me ? { exprs: me } : {}) }));
  });

  const children: SceneNode[] = [];
  if (!Array.isArray(raw.children)) c.fail(`${path}.children`, `must be an array, got ${describe(raw.children)}`);
  else {
    const category = known ? getOp(kind).category : null;
    if (category !== null && category !== 'combiner' && raw.children.length > 0) {
      c.fail(`${path}.children`, category === 'instance' ? 'an instance has no children: its component defines its shape' : `a ${kind} is a primitive and cannot have children`);
    }
    raw.children.forEach((child, i) => {
      const n = checkNode(c, child, `${path}.children[${i}]`, depth + 1, ctx);
      if (n) children.push(n);
    });
  }

  if (id === null || kind === null || !known || name === null || !transform || !material || !params) return null;
  if (kind === 'instance' && special.component === undefined) return null;
  if (kind === 'code' && special.source === undefined) return null;
  if (kind === 'mesh' && special.grid === undefined) return null;
  const e = frozenExprs(exprs);
  return Object.freeze({
    id, kind, name, transform, material, params: Object.freeze(params),
    modifiers: Object.freeze(modifiers), children: Object.freeze(children),
    ...(raw.hidden === true ? { hidden: true as const } : {}),
    ...(e ? { exprs: e } : {}),
    ...special,
  });
}
