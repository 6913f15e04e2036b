/** Public surface of the shader AST. */
export * from './nodes.ts';
export * from './factory.ts';
export * from './requirements.ts';
export { printWgsl, printWgslExpr, printWgslType } from './printWgsl.ts';
export { formatFloat } from './precedence.ts';
export { parseFunctions, WgslParseError } from './parse.ts';
export { printGlsl, printGlslExpr, printGlslType } from './printGlsl.ts';
export { printHlsl, printHlslExpr, printHlslType } from './printHlsl.ts';
export { renameIdentifiers, identifiersOf, rewriteCalls } from './rename.ts';
export { commentLines, printComment, LINE_BREAKS } from './comment.ts';
export { printJs } from './printJs.ts';
export { glslReserved, hlslReserved, jsReserved, wgslReserved, reservedInAnyTarget, reservedPatterns, MAX_IDENTIFIER_LENGTH } from './reserved.ts';
export { parseUserFunctions, INFERRED, MAX_LOOP_COUNT, type SourcePositions, type UserParse } from './parse.ts';
export { checkUserFunctions, typeName, type Global, type CheckedFunctions } from './check.ts';
export { declaredNameProblem, isBuiltinSpelling } from './reserved.ts';
export { shortHash } from './hash.ts';
