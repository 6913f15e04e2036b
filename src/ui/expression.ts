/**
 * Arithmetic in number fields: `2*0.5`, `1/3`, `(1+2)^2`, `-pi/4`,
 * `sqrt(2)/2`, `max(0.1, 0.2)`. Numbers, + - * / % ^, parentheses, the
 * constants pi, tau and e, and a few functions; nothing else is read (no
 * names from the page, no eval). An error says what was expected and where.
 */
export type Evaluated = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly error: string };

const constants: Readonly<Record<string, number>> = { pi: Math.PI, tau: 2 * Math.PI, e: Math.E };
const functions: Readonly<Record<string, { arity: [number, number]; f: (...a: number[]) => number }>> = {
  sqrt: { arity: [1, 1], f: Math.sqrt },
  abs: { arity: [1, 1], f: Math.abs },
  sin: { arity: [1, 1], f: Math.sin },
  cos: { arity: [1, 1], f: Math.cos },
  tan: { arity: [1, 1], f: Math.tan },
  floor: { arity: [1, 1], f: Math.floor },
  ceil: { arity: [1, 1], f: Math.ceil },
  round: { arity: [1, 1], f: Math.round },
  min: { arity: [1, 16], f: Math.min },
  max: { arity: [1, 16], f: Math.max },
};

class ParseError extends Error {}

type Token = { kind: 'num'; value: number; at: number } | { kind: 'id'; name: string; at: number } | { kind: 'op'; op: string; at: number } | { kind: 'end'; at: number };

function tokenize(text: string): Token[] {
  const out: Token[] = [];
  let i = 0;
  while (i < text.length) {
    const c = text[i]!;
    if (/\s/.test(c)) { i++; continue; }
    const num = /^(\d+\.?\d*|\.\d+)(e[-+]?\d+)?/i.exec(text.slice(i));
    if (num) { out.push({ kind: 'num', value: Number(num[0]), at: i }); i += num[0].length; continue; }
    const id = /^[a-z_][a-z0-9_]*/i.exec(text.slice(i));
    if (id) { out.push({ kind: 'id', name: id[0].toLowerCase(), at: i }); i += id[0].length; continue; }
    if ('+-*/%^(),'.includes(c)) { out.push({ kind: 'op', op: c, at: i }); i++; continue; }
    throw new ParseError(`unexpected "${c}" at character ${i + 1}`);
  }
  out.push({ kind: 'end', at: text.length });
  return out;
}

/** Evaluates an arithmetic expression; a plain number is the simplest one. */
export function evaluateExpression(text: string): Evaluated {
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

  const expr = (): number => {
    let v = term();
    while (isOp('+') || isOp('-')) {
      const op = (tokens[k++] as { op: string }).op;
      v = op === '+' ? v + term() : v - term();
    }
    return v;
  };
  const term = (): number => {
    let v = unary();
    while (isOp('*') || isOp('/') || isOp('%')) {
      const op = (tokens[k++] as { op: string }).op;
      const r = unary();
      v = op === '*' ? v * r : op === '/' ? v / r : v % r;
    }
    return v;
  };
  const unary = (): number => {
    if (isOp('-')) { k++; return -unary(); }
    if (isOp('+')) { k++; return unary(); }
    return power();
  };
  const power = (): number => {
    const base = atom();
    if (isOp('^')) { k++; return base ** unary(); }
    return base;
  };
  const atom = (): number => {
    const t = peek();
    if (t.kind === 'num') { k++; return t.value; }
    if (isOp('(')) { k++; const v = expr(); expect(')'); return v; }
    if (t.kind === 'id') {
      k++;
      if (t.name in constants && !isOp('(')) return constants[t.name]!;
      const fn = functions[t.name];
      if (!fn) throw new ParseError(`unknown name "${t.name}" at character ${t.at + 1}`);
      expect('(');
      const args = [expr()];
      while (isOp(',')) { k++; args.push(expr()); }
      expect(')');
      if (args.length < fn.arity[0] || args.length > fn.arity[1]) throw new ParseError(`${t.name} takes ${fn.arity[0] === fn.arity[1] ? fn.arity[0] : `${fn.arity[0]} or more`} argument${fn.arity[1] === 1 ? '' : 's'}`);
      return fn.f(...args);
    }
    throw new ParseError(t.kind === 'end' ? 'the expression is incomplete' : `expected a number ${where(t)}`);
  };

  try {
    if (peek().kind === 'end') return { ok: false, error: 'empty' };
    const value = expr();
    if (peek().kind !== 'end') throw new ParseError(`unexpected ${describeToken(peek())} ${where(peek())}`);
    if (!Number.isFinite(value)) return { ok: false, error: 'the result is not a finite number' };
    return { ok: true, value };
  } catch (e) {
    if (e instanceof ParseError) return { ok: false, error: e.message };
    throw e;
  }
}

function describeToken(t: Token): string {
  return t.kind === 'num' ? `number ${t.value}` : t.kind === 'id' ? `"${t.name}"` : t.kind === 'op' ? `"${t.op}"` : 'end';
}
