/**
 * The expression language of number fields and parameters: `2*0.5`,
 * `width / 2 + 0.1`, `-pi/4`, `clamp(height, 0, 1)`, `(1+2)^2`. Numbers,
 * `+ - * / % ^`, parentheses, unary minus, the constants pi, tau and e, the
 * functions in `EXPRESSION_FUNCTIONS`, and names of parameters; nothing else
 * is read (no names from the page, no eval). One parser serves the
 * inspector's arithmetic, the document's expressions and the exports, which
 * lower the tree to shader AST (codegen/expressions.ts). An error says what
 * was expected and where.
 */
export type Evaluated = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly error: string };

export type BinaryOperator = '+' | '-' | '*' | '/' | '%' | '^';

/** A parsed expression: plain immutable data. `at` is the character index of a name in the text. */
export type ExprTree =
  | { readonly kind: 'number'; readonly value: number }
  | { readonly kind: 'constant'; readonly name: ConstantName }
  | { readonly kind: 'parameter'; readonly name: string; readonly at: number }
  | { readonly kind: 'negate'; readonly operand: ExprTree }
  | { readonly kind: 'binary'; readonly op: BinaryOperator; readonly left: ExprTree; readonly right: ExprTree }
  | { readonly kind: 'call'; readonly fn: FunctionName; readonly args: readonly ExprTree[] };

export const EXPRESSION_CONSTANTS = { pi: Math.PI, tau: 2 * Math.PI, e: Math.E } as const;
export type ConstantName = keyof typeof EXPRESSION_CONSTANTS;

/** Rounds half to even, as WGSL's and HLSL's round do (GLSL prints roundEven), so every target agrees. */
export function roundHalfEven(x: number): number {
  const r = Math.round(x);
  return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r;
}

/** Functions an expression may call: arity (least, most) and meaning. Angles are in radians, as in shaders. */
export const EXPRESSION_FUNCTIONS = {
  sqrt: { arity: [1, 1], f: Math.sqrt },
  abs: { arity: [1, 1], f: Math.abs },
  sin: { arity: [1, 1], f: Math.sin },
  cos: { arity: [1, 1], f: Math.cos },
  tan: { arity: [1, 1], f: Math.tan },
  atan2: { arity: [2, 2], f: Math.atan2 },
  floor: { arity: [1, 1], f: Math.floor },
  ceil: { arity: [1, 1], f: Math.ceil },
  round: { arity: [1, 1], f: roundHalfEven },
  min: { arity: [1, 16], f: Math.min },
  max: { arity: [1, 16], f: Math.max },
  clamp: { arity: [3, 3], f: (x: number, lo: number, hi: number) => Math.min(Math.max(x, lo), hi) },
  mix: { arity: [3, 3], f: (a: number, b: number, t: number) => a * (1 - t) + b * t },
  radians: { arity: [1, 1], f: (d: number) => (d * Math.PI) / 180 },
  degrees: { arity: [1, 1], f: (r: number) => (r * 180) / Math.PI },
} as const satisfies Readonly<Record<string, { arity: readonly [number, number]; f: (...a: number[]) => number }>>;
export type FunctionName = keyof typeof EXPRESSION_FUNCTIONS;

/** Longest expression text, in characters, and deepest nesting the document accepts (limits.ts re-exports them). */
export const MAX_EXPRESSION_LENGTH = 500;
export const MAX_EXPRESSION_DEPTH = 32;

/** A word the language owns (a function or constant, in any case): no parameter may take it as its name. */
export function isBuiltinName(name: string): boolean {
  const lower = name.toLowerCase();
  return lower in EXPRESSION_FUNCTIONS || lower in EXPRESSION_CONSTANTS;
}

class ParseError extends Error {}

type Token =
  | { kind: 'num'; value: number; at: number; length: number }
  | { kind: 'id'; name: string; at: number; length: number }
  | { kind: 'op'; op: string; at: number; length: number }
  | { kind: 'end'; at: number; length: 0 };

function tokenize(text: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const c = text[i]!;
    if (/\s/.test(c)) { i++; continue; }
    const num = /^(\d+\.?\d*|\.\d+)(e[-+]?\d+)?/i.exec(text.slice(i));
    if (num) { out.push({ kind: 'num', value: Number(num[0]), at: i, length: num[0].length }); i += num[0].length; continue; }
    const id = /^[a-z_][a-z0-9_]*/i.exec(text.slice(i));
    if (id) { out.push({ kind: 'id', name: id[0], at: i, length: id[0].length }); i += id[0].length; continue; }
    if ('+-*/%^(),'.includes(c)) { out.push({ kind: 'op', op: c, at: i, length: 1 }); i++; continue; }
    throw new ParseError(`unexpected "${c}" at character ${i + 1}`);
  }
  out.push({ kind: 'end', at: text.length, length: 0 });
  return out;
}

export type Parsed = { readonly ok: true; readonly tree: ExprTree } | { readonly ok: false; readonly error: string };

/**
 * Parses an expression. `parameters` says whether names other than the
 * constants and functions are read (as parameters) or refused (the
 * inspector's plain arithmetic).
 */
export function parseExpression(text: string, parameters = true): Parsed {
  if (text.length > MAX_EXPRESSION_LENGTH) return { ok: false, error: `is ${text.length} characters long; an expression holds at most ${MAX_EXPRESSION_LENGTH}` };
  let tokens: Token[];
  try {
    tokens = tokenize(text);
  } catch (e) {
    return { ok: false, error: (e as Error).message };
  }
  let k = 0;
  const peek = () => tokens[k]!;
  const isOp = (op: string) => { const t = peek(); return t.kind === 'op' && t.op === op; };
  const where = (t: Token) => (t.kind === 'end' ? 'at the end' : `at character ${t.at + 1}`);
  const expect = (op: string) => {
    if (!isOp(op)) throw new ParseError(`expected "${op}" ${where(peek())}`);
    k++;
  };
  let depth = 0;
  const nest = <T>(f: () => T): T => {
    if (++depth > MAX_EXPRESSION_DEPTH) throw new ParseError(`is nested more than ${MAX_EXPRESSION_DEPTH} deep`);
    try { return f(); } finally { depth--; }
  };

  const expr = (): ExprTree => nest(() => {
    let v = term();
    while (isOp('+') || isOp('-')) {
      const op = (tokens[k++] as { op: BinaryOperator }).op;
      v = { kind: 'binary', op, left: v, right: term() };
    }
    return v;
  });
  const term = (): ExprTree => {
    let v = unary();
    while (isOp('*') || isOp('/') || isOp('%')) {
      const op = (tokens[k++] as { op: BinaryOperator }).op;
      v = { kind: 'binary', op, left: v, right: unary() };
    }
    return v;
  };
  const unary = (): ExprTree => nest(() => {
    if (isOp('-')) { k++; return { kind: 'negate', operand: unary() }; }
    if (isOp('+')) { k++; return unary(); }
    return power();
  });
  const power = (): ExprTree => {
    const base = atom();
    if (isOp('^')) { k++; return { kind: 'binary', op: '^', left: base, right: unary() }; }
    return base;
  };
  const atom = (): ExprTree => {
    const t = peek();
    if (t.kind === 'num') { k++; return { kind: 'number', value: t.value }; }
    if (isOp('(')) { k++; const v = expr(); expect(')'); return v; }
    if (t.kind === 'id') {
      k++;
      const lower = t.name.toLowerCase();
      if (!isOp('(')) {
        if (lower in EXPRESSION_CONSTANTS) return { kind: 'constant', name: lower as ConstantName };
        if (parameters && !(lower in EXPRESSION_FUNCTIONS)) return { kind: 'parameter', name: t.name, at: t.at };
        throw new ParseError(lower in EXPRESSION_FUNCTIONS ? `${lower} needs its arguments in parentheses` : `unknown name "${t.name}" at character ${t.at + 1}`);
      }
      if (!(lower in EXPRESSION_FUNCTIONS)) throw new ParseError(`unknown function "${t.name}" at character ${t.at + 1}`);
      const fn = lower as FunctionName;
      const spec = EXPRESSION_FUNCTIONS[fn];
      expect('(');
      const args = [expr()];
      while (isOp(',')) { k++; args.push(expr()); }
      expect(')');
      if (args.length < spec.arity[0] || args.length > spec.arity[1]) {
        const [lo, hi] = spec.arity;
        throw new ParseError(`${fn} takes ${lo === hi ? lo : `${lo} or more`} argument${hi === 1 ? '' : 's'}`);
      }
      return { kind: 'call', fn, args };
    }
    throw new ParseError(t.kind === 'end' ? 'the expression is incomplete' : `expected a number ${where(t)}`);
  };

  try {
    if (peek().kind === 'end') return { ok: false, error: 'empty' };
    const tree = expr();
    if (peek().kind !== 'end') throw new ParseError(`unexpected ${describeToken(peek())} ${where(peek())}`);
    return { ok: true, tree };
  } catch (e) {
    if (e instanceof ParseError) return { ok: false, error: e.message };
    throw e;
  }
}

function describeToken(t: Token): string {
  return t.kind === 'num' ? `number ${t.value}` : t.kind === 'id' ? `"${t.name}"` : t.kind === 'op' ? `"${t.op}"` : 'end';
}

/** One operator on two numbers; `%` as WGSL and JavaScript define it, with the sign of a (a - b * trunc(a / b)). */
function applyBinary(op: BinaryOperator, a: number, b: number): number {
  switch (op) {
    case '+': return a + b;
    case '-': return a - b;
    case '*': return a * b;
    case '/': return a / b;
    case '%': return a % b;
    case '^': return a ** b;
  }
}

/**
 * Evaluates a tree; `lookup` gives a parameter's value (undefined: unknown).
 * A non-finite result, or a power no shader can compute (a negative base to
 * a power that is not a whole number), is an error.
 */
export function evaluateTree(tree: ExprTree, lookup: (name: string) => number | undefined = () => undefined): Evaluated {
  let error: string | null = null;
  const ev = (t: ExprTree): number => {
    switch (t.kind) {
      case 'number': return t.value;
      case 'constant': return EXPRESSION_CONSTANTS[t.name];
      case 'parameter': {
        const v = lookup(t.name);
        if (v === undefined) { error ??= `unknown parameter "${t.name}" at character ${t.at + 1}`; return NaN; }
        return v;
      }
      case 'negate': return -ev(t.operand);
      case 'binary': {
        const a = ev(t.left), b = ev(t.right);
        if (t.op === '^' && a < 0 && !Number.isInteger(b)) error ??= `${a} ^ ${b}: a negative number has no power that is not a whole number`;
        return applyBinary(t.op, a, b);
      }
      case 'call': {
        const args = t.args.map(ev);
        return (EXPRESSION_FUNCTIONS[t.fn].f as (...a: number[]) => number)(...args);
      }
    }
  };
  const value = ev(tree);
  if (error !== null) return { ok: false, error };
  if (!Number.isFinite(value)) return { ok: false, error: 'the result is not a finite number' };
  return { ok: true, value };
}

/**
 * Evaluates expression text (the inspector's number fields). Without
 * `lookup`, names are refused: plain arithmetic.
 */
export function evaluateExpression(text: string, lookup?: (name: string) => number | undefined): Evaluated {
  const parsed = parseExpression(text, lookup !== undefined);
  return parsed.ok ? evaluateTree(parsed.tree, lookup) : parsed;
}

/** The parameters a tree names, each once, in the order they first appear. */
export function treeParameters(tree: ExprTree): string[] {
  const out: string[] = [];
  const visit = (t: ExprTree): void => {
    if (t.kind === 'parameter') { if (!out.includes(t.name)) out.push(t.name); }
    else if (t.kind === 'negate') visit(t.operand);
    else if (t.kind === 'binary') { visit(t.left); visit(t.right); }
    else if (t.kind === 'call') t.args.forEach(visit);
  };
  visit(tree);
  return out;
}

/** The parameters expression text names (none when it does not parse). */
export function parametersIn(text: string): string[] {
  const parsed = parseExpression(text);
  return parsed.ok ? treeParameters(parsed.tree) : [];
}

/** The parameter an expression is, when it is nothing but one name (`width`, ` width `), else null. */
export function singleParameter(text: string): string | null {
  const parsed = parseExpression(text);
  return parsed.ok && parsed.tree.kind === 'parameter' ? parsed.tree.name : null;
}

/**
 * The text with every use of parameter `from` spelled `to`, the rest as
 * written (spacing, other names, the way numbers are written).
 */
export function renameInExpression(text: string, from: string, to: string): string {
  let tokens: Token[];
  try {
    tokens = tokenize(text);
  } catch {
    return text;
  }
  let out = '';
  let last = 0;
  tokens.forEach((t, i) => {
    const called = tokens[i + 1]?.kind === 'op' && (tokens[i + 1] as { op: string }).op === '(';
    if (t.kind === 'id' && t.name === from && !called) {
      out += text.slice(last, t.at) + to;
      last = t.at + t.length;
    }
  });
  return out + text.slice(last);
}
