/**
 * Parameter tables (version 6): the document's, and each component's. A
 * parameter's value is a number or an expression over the other parameters
 * of its table; they are evaluated in dependency order, and a cycle is
 * refused with the paths of its members. Expressions in nodes then read the
 * table's values (`Scope`).
 */
import { evaluateTree, isBuiltinName, parseExpression, treeParameters, type ExprTree } from './expression.ts';
import { keyPath, quote, type ValidationError } from '../file/checker.ts';
import { MAX_PARAMETERS, NUMBER_LIMIT } from '../limits.ts';
import type { Parameter, Parameters } from '../types.ts';

/** What a parameter may be called: a letter, then letters, digits and _, at most 64 in all. */
export const PARAMETER_NAME = /^[A-Za-z][A-Za-z0-9_]{0,63}$/;

/** Why a parameter name is refused, or null. */
export function parameterNameProblem(name: string): string | null {
  if (!PARAMETER_NAME.test(name)) return `${quote(name)} is not a parameter name: a letter, then letters, digits or _ (at most 64)`;
  if (isBuiltinName(name)) return `${quote(name)} is the name of a function or constant of expressions; choose another`;
  if (/^gl_/i.test(name) || name.includes('__')) return `${quote(name)} is reserved: names may not start with gl_ or hold __`;
  return null;
}

/** The values an expression may name, and where they are declared (for messages). */
export interface Scope {
  readonly values: ReadonlyMap<string, number>;
  /** Where the table is, for messages: `parameters` or `components[0].parameters`. */
  readonly path: string;
}

export const emptyScope = (path = 'parameters'): Scope => ({ values: new Map(), path });

/** Evaluates expression text in a scope. */
export function evaluateIn(scope: Scope, text: string): { ok: true; value: number } | { ok: false; error: string } {
  const parsed = parseExpression(text);
  if (!parsed.ok) return parsed;
  const unknown = treeParameters(parsed.tree).find((n) => !scope.values.has(n));
  if (unknown !== undefined) {
    const known = [...scope.values.keys()];
    return { ok: false, error: `names ${quote(unknown)}, which is not a parameter in ${scope.path}${known.length ? ` (there: ${known.slice(0, 12).join(', ')}${known.length > 12 ? ', ...' : ''})` : ' (it has none)'}` };
  }
  return evaluateTree(parsed.tree, (n) => scope.values.get(n));
}

/** A parameter's slider range and step, only the parts it declares. */
export function rangeOf(p: Pick<Parameter, 'min' | 'max' | 'step'>): Pick<Parameter, 'min' | 'max' | 'step'> {
  return { ...(p.min !== undefined ? { min: p.min } : {}), ...(p.max !== undefined ? { max: p.max } : {}), ...(p.step !== undefined ? { step: p.step } : {}) };
}

/** Why a value does not fit a parameter's declared range, or null. */
export function parameterRangeProblem(p: Pick<Parameter, 'min' | 'max'>, value: number): string | null {
  if (Math.abs(value) > NUMBER_LIMIT) return `${value} is beyond ±${NUMBER_LIMIT}`;
  if (p.min !== undefined && value < p.min) return `${value} is below the parameter's minimum ${p.min}`;
  if (p.max !== undefined && value > p.max) return `${value} is above the parameter's maximum ${p.max}`;
  return null;
}

/**
 * Names in dependency order: each after those it depends on (`deps`). The
 * names on a cycle are left out; `onCycle` hears each cycle found, as its
 * members with the first repeated at the end.
 */
export function dependencyOrder(names: readonly string[], deps: (name: string) => readonly string[], onCycle: (cycle: string[]) => void = () => {}): string[] {
  const order: string[] = [];
  const state = new Map<string, 'open' | 'done'>();
  const visit = (name: string, trail: string[]): boolean => {
    if (state.get(name) === 'done') return true;
    if (state.get(name) === 'open') {
      onCycle([...trail.slice(trail.indexOf(name)), name]);
      return false;
    }
    state.set(name, 'open');
    const ok = deps(name).every((dep) => visit(dep, [...trail, name]));
    state.set(name, 'done');
    if (ok) order.push(name);
    return ok;
  };
  for (const name of names) if (state.get(name) !== 'done') visit(name, []);
  return order;
}

/**
 * Evaluates a table: each parameter's expression (if any) after those it
 * names, the values checked against their ranges. Returns the table with
 * its values brought up to date (the same object when nothing changed) and
 * the scope it gives, or the problems, each with its path.
 */
export function evaluateParameters(table: Parameters, path: string): { table: Parameters; scope: Scope; errors: ValidationError[] } {
  const errors: ValidationError[] = [];
  const names = Object.keys(table);
  if (names.length > MAX_PARAMETERS) errors.push({ path, message: `has ${names.length} parameters; a table holds at most ${MAX_PARAMETERS}` });
  const trees = new Map<string, ExprTree>();
  for (const name of names) {
    const p = table[name]!;
    if (p.expr === undefined) continue;
    const parsed = parseExpression(p.expr);
    if (!parsed.ok) { errors.push({ path: `${keyPath(path, name)}.value`, message: `${quote(p.expr)}: ${parsed.error}` }); continue; }
    const missing = treeParameters(parsed.tree).find((n) => !(n in table));
    if (missing !== undefined) { errors.push({ path: `${keyPath(path, name)}.value`, message: `${quote(p.expr)} names ${quote(missing)}, which is not a parameter here` }); continue; }
    trees.set(name, parsed.tree);
  }
  // Dependency order; a cycle names every member's path.
  const order = dependencyOrder(names, (name) => { const tree = trees.get(name); return tree ? treeParameters(tree) : []; }, (cycle) => {
    errors.push({ path: `${keyPath(path, cycle[0]!)}.value`, message: `the parameters ${cycle.slice(0, -1).join(', ')} are defined in a cycle: ${cycle.map((n) => `${keyPath(path, n)}.value`).join(' → ')}` });
  });
  const values = new Map<string, number>();
  const next: Record<string, Parameter> = {};
  let changed = false;
  for (const name of order) {
    const p = table[name]!;
    let value = p.value;
    const tree = trees.get(name);
    if (tree) {
      const r = evaluateTree(tree, (n) => values.get(n));
      if (!r.ok) { errors.push({ path: `${keyPath(path, name)}.value`, message: `${quote(p.expr!)}: ${r.error}` }); continue; }
      value = r.value;
    }
    const problem = parameterRangeProblem(p, value);
    if (problem) { errors.push({ path: `${keyPath(path, name)}.value`, message: p.expr ? `${quote(p.expr)} gives ${problem}` : problem }); continue; }
    values.set(name, value);
    if (value !== p.value) changed = true;
    next[name] = value === p.value ? p : Object.freeze({ ...p, value });
  }
  const out = changed && errors.length === 0 ? Object.freeze(Object.fromEntries(names.map((n) => [n, next[n] ?? table[n]!]))) : table;
  return { table: out, scope: { values, path }, errors };
}
