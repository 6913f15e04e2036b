/**
 * The data table: where the words of ops that lay their parameters out on
 * the CPU (`dataBlock`: a text's glyphs, a curve's or a sweep's path) are
 * read, one vec4 at a time by `dataQuad(i)`. The live module reads them from
 * the values buffer; an export declares them as one constant array (the ast
 * `table` declaration, filled by codegen/lowerInline.ts).
 */
import { requirement, tableDecl, type Requirement } from '../ast/index.ts';

/** The function every target gives for reading quad i (words 4i..4i+3) of the data. */
export const DATA_QUAD = 'dataQuad';
export const dataQuadRequirement: Requirement = requirement(DATA_QUAD, [], () => [tableDecl(DATA_QUAD, [])]);
