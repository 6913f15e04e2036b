/**
 * Document expressions (scene/parameters/expression.ts) as shader AST, for exports:
 * a parameter becomes the identifier its scope gives it (a named constant,
 * or a component function's argument), and every operator and function the
 * language has becomes what every target computes the same way. The text of
 * an expression never reaches an output: only its parsed tree, through the
 * AST and its printers.
 */
import { binary, construct, float, intrinsic, neg, types as t, type Expr } from '../ast/index.ts';
import { EXPRESSION_CONSTANTS, parseExpression, type ExprTree } from '../scene/index.ts';

/** A constant as it reads best: eight significant digits (beyond f32's seven) and no negative zero. */
export const tidy = (x: number): Expr => float(Number(x.toPrecision(8)) + 0);

/** Whole powers up to this are written as products (a shader's pow is undefined for a negative base). */
const MAX_PRODUCT_POWER = 8;

/** The AST of a parsed expression; `parameter` gives the expression a parameter's name stands for. */
export function expressionAst(tree: ExprTree, parameter: (name: string) => Expr): Expr {
  const go = (e: ExprTree): Expr => {
    switch (e.kind) {
      case 'number': return tidy(e.value);
      case 'constant': return tidy(EXPRESSION_CONSTANTS[e.name]);
      case 'parameter': return parameter(e.name);
      case 'negate': return neg(go(e.operand));
      case 'binary': {
        const a = go(e.left), b = go(e.right);
        switch (e.op) {
          case '+': case '-': case '*': case '/': return binary(e.op, a, b);
          // The sign of a, as the CPU computes it (JavaScript's %, WGSL's): a - b * trunc(a / b).
          case '%': return binary('-', a, binary('*', b, intrinsic('trunc', binary('/', a, b))));
          case '^': {
            const n = e.right.kind === 'number' ? e.right.value : e.right.kind === 'negate' && e.right.operand.kind === 'number' ? -e.right.operand.value : NaN;
            if (Number.isInteger(n) && Math.abs(n) <= MAX_PRODUCT_POWER) {
              if (n === 0) return float(1);
              let p = a;
              for (let i = 1; i < Math.abs(n); i++) p = binary('*', p, a);
              return n > 0 ? p : binary('/', float(1), p);
            }
            return intrinsic('pow', a, b);
          }
        }
      }
      // falls through: every operator returned above
      case 'call': {
        const args = e.args.map(go);
        switch (e.fn) {
          case 'min': case 'max': return args.slice(1).reduce((acc, x) => intrinsic(e.fn as 'min' | 'max', acc, x), args[0]!);
          case 'radians': return binary('*', args[0]!, tidy(Math.PI / 180));
          case 'degrees': return binary('*', args[0]!, tidy(180 / Math.PI));
          default: return intrinsic(e.fn, ...args);
        }
      }
    }
  };
  return go(tree);
}

/** Expression text as AST (the text was validated with its document, so it parses). */
export function expressionTextAst(text: string, parameter: (name: string) => Expr): Expr {
  const parsed = parseExpression(text);
  if (!parsed.ok) throw new Error(`an expression the validator accepted does not parse: ${parsed.error}`);
  return expressionAst(parsed.tree, parameter);
}

/** A vec3f of three components, each a number or an expression. */
export const vec3Of = (components: readonly Expr[]): Expr => construct(t.vec3f, ...components);
