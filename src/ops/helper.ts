/** Declares helper functions as requirements, for op modules. */
import { fnDecl, parseFunctions, requirement, type Param, type Requirement, type Stmt, type Type } from '../ast/index.ts';

export function helperFn(
  name: string, deps: Requirement[], params: Param[], returnType: Type, body: Stmt[], doc: string,
): Requirement {
  return requirement(name, deps, () => [fnDecl(name, params, returnType, body, doc)]);
}

/**
 * A helper written in the WGSL subset of `ast/parse.ts` (one function). It is
 * parsed once, at declaration, so a typo fails when the op module loads.
 */
export function wgslHelper(doc: string, source: string, deps: Requirement[] = []): Requirement {
  const decls = parseFunctions(source, ['Sample']);
  const fn = decls[0];
  if (decls.length !== 1 || fn?.kind !== 'fn') throw new Error(`a helper must be exactly one function: ${source.slice(0, 60)}`);
  const withDoc = Object.freeze({ ...fn, doc });
  return requirement(fn.name, deps, () => [withDoc]);
}
