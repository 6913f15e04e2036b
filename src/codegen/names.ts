/**
 * Identifiers made from a document. Every name the export module gives a
 * node's functions and constants is built here, from the node's id, with its
 * name only as a hint (ASCII letters and digits, lower case, capped), so no
 * text a document holds can become code. Lowering writes a placeholder per
 * node (`NodeNames.of`) and appends fixed suffixes (`_d`, `_shape`, `_m0`) or
 * a constant's field (`constant`); `resolve` then picks, node by node in
 * document order, the first spelling whose every name is free: not used by
 * anything else in the module (helpers, parameters, locals of any op), not
 * taken by an earlier node, and reserved in no target. A clash adds `_2`,
 * `_3`, ... to the node's id part. So the module is collision-free by
 * construction, and the same module prints to WGSL, GLSL and HLSL.
 */
import { identifiersOf, isBuiltinSpelling, renameIdentifiers, reservedInAnyTarget, type Module } from '../ast/index.ts';
import type { SceneNode } from '../scene/index.ts';

const OPEN = '\u0001';
const CLOSE = '\u0002';
const PLACEHOLDER = /^\u0001(\d+)\u0002(.*)$/s;
/** A parameter's placeholder: spelled as the parameter is named wherever that is free. */
const PARAM_OPEN = '\u0003';
const PARAM_CLOSE = '\u0004';
const PARAM_PLACEHOLDER = /^\u0003(\d+)\u0004$/;
/** Longest hint taken from a name, and longest id part. */
const HINT_LENGTH = 20;
const ID_LENGTH = 24;

/** A name as an identifier hint: ASCII letters and digits in lower case, words joined by one `_`. */
export function nameHint(name: string, fallback: string): string {
  const ascii = name.normalize('NFKD').replace(/[\u0300-\u036f]/g, '');
  const s = ascii.replace(/[^A-Za-z0-9]+/g, '_').toLowerCase().slice(0, HINT_LENGTH).replace(/^_+|_+$/g, '');
  if (s === '') return fallback;
  return /^[0-9]/.test(s) ? `n${s}` : safeStart(s);
}

/**
 * Names start with the hint or the id part, so neither may start with a
 * reserved prefix (GLSL's `gl_`; the others' `__` and `_X` cannot occur, as
 * both start with a letter and hold no `__`): a suffix would never cure that.
 */
const safeStart = (s: string): string => (/^gl(_|$)/.test(s) ? `n${s}` : s);

const idPart = (id: string): string => safeStart(id.replace(/_+/g, '_').slice(0, ID_LENGTH).replace(/_+$/, '') || 'n');

export class NodeNames {
  private readonly nodes: SceneNode[] = [];
  private readonly hints = new Map<number, string>();
  private readonly index = new Map<SceneNode, number>();
  private readonly params: string[] = [];
  private readonly paramIndex = new Map<string, number>();
  private resolved: ReadonlyMap<string, string> | null = null;

  /**
   * The node's placeholder: the base of its function names (append `_d`,
   * `_shape`, ...). `hint` replaces the node's name as the hint (a
   * component's root is named after the component).
   */
  of(n: SceneNode, hint?: string): string {
    let i = this.index.get(n);
    if (i === undefined) { i = this.nodes.push(n) - 1; this.index.set(n, i); }
    if (hint !== undefined) this.hints.set(i, hint);
    return `${OPEN}${i}${CLOSE}`;
  }

  /**
   * A parameter's placeholder (`scope`: '' for the document's, a component's
   * id for its own). Parameters are spelled first, as they are named (a
   * parameter name is a letter, letters, digits and _), with `_2`, `_3` where
   * that is taken or reserved, so that a person finds `width` in the code.
   */
  parameter(scope: string, name: string): string {
    const key = `${scope}\n${name}`;
    let i = this.paramIndex.get(key);
    if (i === undefined) { i = this.params.push(name) - 1; this.paramIndex.set(key, i); }
    return `${PARAM_OPEN}${i}${PARAM_CLOSE}`;
  }

  /** The placeholder of one of the node's constants (`radius`, `m0.radius`, `position`). */
  constant(n: SceneNode, field: string): string {
    return `${this.of(n)}:${field.replace(/\./g, '_')}`;
  }

  /** Gives every placeholder in the module its final spelling. */
  resolve(m: Module, kindHint: (n: SceneNode) => string): Module {
    const all = identifiersOf(m);
    const taken = new Set<string>();
    const byNode = new Map<number, Set<string>>();
    const usedParams = new Set<number>();
    for (const name of all) {
      const hit = PLACEHOLDER.exec(name);
      const param = PARAM_PLACEHOLDER.exec(name);
      if (param) usedParams.add(Number(param[1]));
      else if (!hit) taken.add(name);
      else {
        const i = Number(hit[1]);
        if (!byNode.has(i)) byNode.set(i, new Set());
        byNode.get(i)!.add(hit[2]!);
      }
    }
    const spelling = new Map<string, string>();
    // A parameter need only be free where it is read: among the module's own declarations, and in the
    // functions that read it (a local of the same name elsewhere is another scope).
    const moduleNames = new Set(m.decls.flatMap((d) => ('name' in d ? [d.name] : [])));
    const perDecl = m.decls.map((d) => identifiersOf({ kind: 'module', decls: [d] }));
    const paramSpellings = new Set<string>();
    for (const i of [...usedParams].sort((a, b) => a - b)) {
      const placeholder = `${PARAM_OPEN}${i}${PARAM_CLOSE}`;
      const near = new Set(moduleNames);
      for (const ids of perDecl) if (ids.has(placeholder)) for (const x of ids) near.add(x);
      const base = safeStart(this.params[i]!.replace(/_+$/, '') || 'param');
      for (let k = 1; ; k++) {
        const s = k === 1 ? base : `${base}_${k}`;
        // Not a built-in's name either: a component's `length` would hide GLSL's length() in its functions.
        if (!near.has(s) && !paramSpellings.has(s) && !reservedInAnyTarget(s) && !isBuiltinSpelling(s)) { paramSpellings.add(s); taken.add(s); spelling.set(placeholder, s); break; }
      }
    }
    for (const [i, rests] of [...byNode].sort((a, b) => a[0] - b[0])) {
      const n = this.nodes[i]!;
      const hint = nameHint(this.hints.get(i) ?? n.name, kindHint(n));
      const id = idPart(n.id);
      for (let k = 1; ; k++) {
        const tag = k === 1 ? id : `${id}_${k}`;
        const names = [...rests].map((rest) => [rest, rest.startsWith(':') ? `${tag}_${rest.slice(1)}` : `${hint}_${tag}${rest}`] as const);
        const free = names.every(([, s]) => !taken.has(s) && !reservedInAnyTarget(s)) && new Set(names.map(([, s]) => s)).size === names.length;
        if (free) {
          for (const [rest, s] of names) { taken.add(s); spelling.set(`${OPEN}${i}${CLOSE}${rest}`, s); }
          break;
        }
        if (k > 10_000) throw new Error(`no free identifier for node ${n.id}`);
      }
    }
    this.resolved = spelling;
    return renameIdentifiers(m, (name) => spelling.get(name) ?? name);
  }

  /** The final name of a node's sample function, after `resolve`; undefined for a node never lowered. */
  spelledFor(n: SceneNode): string | undefined {
    const i = this.index.get(n);
    return i === undefined ? undefined : this.resolved?.get(`${OPEN}${i}${CLOSE}`);
  }
}
