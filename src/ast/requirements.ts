/**
 * Requirements: helper declarations (functions, structs) that lowered code
 * needs. They are collected while lowering and emitted once each, every one
 * after the requirements it depends on.
 */
import type { Decl } from './nodes.ts';

export interface Requirement {
  /** Unique name; two requirements with one name must be the same object. */
  readonly name: string;
  readonly deps: readonly Requirement[];
  /** The declarations this requirement contributes, built lazily. */
  readonly build: () => readonly Decl[];
}

/** Declares a requirement. */
export function requirement(name: string, deps: Requirement[], build: () => readonly Decl[]): Requirement {
  return Object.freeze({ name, deps: Object.freeze(deps), build });
}

/** A mutable collector used during one lowering pass. */
export class RequirementSet {
  private readonly byName = new Map<string, Requirement>();

  add(req: Requirement): void {
    const existing = this.byName.get(req.name);
    if (existing && existing !== req) {
      throw new Error(`two different requirements are named "${req.name}"`);
    }
    this.byName.set(req.name, req);
  }

  /** All requirements and their transitive dependencies, dependencies first. */
  ordered(): Requirement[] {
    return orderRequirements([...this.byName.values()]);
  }
}

/**
 * Orders requirements depth-first so each appears after its dependencies.
 * Roots keep their first-seen order, which keeps output stable. A cycle is an
 * error in the op library, reported by name.
 */
export function orderRequirements(roots: readonly Requirement[]): Requirement[] {
  const out: Requirement[] = [];
  const state = new Map<string, 'visiting' | 'done'>();
  const visit = (req: Requirement, trail: string[]): void => {
    const s = state.get(req.name);
    if (s === 'done') return;
    if (s === 'visiting') throw new Error(`requirement cycle: ${[...trail, req.name].join(' -> ')}`);
    state.set(req.name, 'visiting');
    for (const dep of req.deps) visit(dep, [...trail, req.name]);
    state.set(req.name, 'done');
    out.push(req);
  };
  for (const r of roots) visit(r, []);
  return out;
}

/** The declarations of all requirements, in dependency order. */
export function requirementDecls(roots: readonly Requirement[]): Decl[] {
  return orderRequirements(roots).flatMap((r) => r.build());
}
