/** Declares a helper function as a requirement, for op modules. */
import { fnDecl, requirement, type Param, type Requirement, type Stmt, type Type } from '../ast/index.ts';

export function helperFn(
  name: string, deps: Requirement[], params: Param[], returnType: Type, body: Stmt[], doc: string,
): Requirement {
  return requirement(name, deps, () => [fnDecl(name, params, returnType, body, doc)]);
}
