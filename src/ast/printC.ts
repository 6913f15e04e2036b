/**
 * The printer for C-family shading languages (GLSL, HLSL). It knows their
 * shared syntax (typed declarations, `T name(T p) { ... }` functions, C
 * structs); everything that differs between them is in a `CTarget` table
 * (printGlsl.ts, printHlsl.ts).
 */
import { binary } from './factory.ts';
import type { Decl, Expr, Intrinsic, Module, ScalarName, Stmt, Type } from './nodes.ts';
import { assertNever } from './nodes.ts';
import { printComment } from './comment.ts';
import { binaryPrecedence, formatFloat, needsParensAlways, postfixPrecedence, tableLines, unaryPrecedence } from './precedence.ts';

export interface IntrinsicSpelling {
  readonly name: string;
  /** Permutes the neutral argument order. */
  readonly order?: readonly number[];
  /** Printed as `a OP b`. */
  readonly infix?: '*';
  /** Printed as `(c ? t : f)` from the neutral (condition, ifTrue, ifFalse). */
  readonly ternary?: true;
}

export interface CTarget {
  readonly name: string;
  readonly scalar: Readonly<Record<ScalarName, string>>;
  /** Vector type for an element type and size (`vec3`, `float3`, `uvec2`). */
  readonly vector: (elem: ScalarName, size: 2 | 3 | 4) => string;
  readonly matrix: (cols: 2 | 3 | 4, rows: 2 | 3 | 4) => string;
  readonly intrinsics: Readonly<Record<Intrinsic, IntrinsicSpelling>>;
  /** How a struct value is built: `Sample(...)` in GLSL, a generated `make_Sample(...)` in HLSL. */
  readonly structConstructor: (name: string) => string;
  /** How a vector built from one scalar is written, where `vec3(x)` is not allowed. */
  readonly vectorSplat?: (type: string, arg: string) => string;
  /** Extra declarations after a struct (HLSL's constructor functions). */
  readonly afterStruct?: (name: string, fields: readonly { name: string; type: string }[]) => string[];
  /** What precedes a module-level variable private to an invocation: '' in GLSL, `static ` in HLSL. */
  readonly privateKeyword: string;
  /** Spelling of a module-level constant: `const float x = 1.0;` / `static const float x = 1.0;`. */
  readonly constKeyword: string;
  /** Bindings (buffers) have no spelling in exported modules: they must be inlined first. */
  readonly bindingError: string;
  /**
   * A 3D float texture and its sampling function `name(uvw)` (the `gridTexture` declaration), as
   * lines; null where the target has no 3D texture to bind (the message says so).
   */
  readonly gridTexture: (name: string) => string[] | string;
  /** What opens and closes a constant array's values: `float[12](` `)` in GLSL, `{` `}` in HLSL. */
  readonly arrayInitialiser: (elem: string, length: number) => readonly [string, string];
  /** The function that reinterprets bits as the element type (`floatBitsToUint`, `asuint`). */
  readonly bitcast: Readonly<Record<ScalarName, string>>;
  /** Words the target reserves that generated names must not use (reserved.ts). */
  readonly reserved: ReadonlySet<string>;
  /** Prefixes or infixes the target reserves (`gl_`, `__`). */
  readonly reservedPattern: RegExp;
}

const indentUnit = '  ';

export function printCType(t: CTarget, type: Type): string {
  switch (type.kind) {
    case 'scalar':
      return t.scalar[type.name];
    case 'vec':
      return t.vector(type.elem, type.size);
    case 'mat':
      return t.matrix(type.cols, type.rows);
    case 'struct':
      return type.name;
    case 'array':
      throw new Error(`${t.name} modules here have no array types (values must be inlined)`);
    default:
      return assertNever(type);
  }
}

function elementOf(type: Type): ScalarName {
  if (type.kind === 'scalar') return type.name;
  if (type.kind === 'vec') return type.elem;
  throw new Error(`cannot reinterpret bits as ${type.kind}`);
}

function precedenceOf(t: CTarget, e: Expr): number {
  switch (e.kind) {
    case 'binary':
      return binaryPrecedence[e.op];
    case 'unary':
      return unaryPrecedence;
    case 'float':
    case 'int':
      return e.value < 0 || Object.is(e.value, -0) ? unaryPrecedence : postfixPrecedence;
    case 'intrinsic': {
      const s = t.intrinsics[e.fn];
      return s.infix ? binaryPrecedence[s.infix] : s.ternary ? 0 : postfixPrecedence;
    }
    default:
      return postfixPrecedence;
  }
}

function checkName(t: CTarget, name: string): string {
  if (t.reserved.has(name) || t.reservedPattern.test(name)) throw new Error(`"${name}" is reserved in ${t.name}; rename it in the op`);
  return name;
}

export function printCExpr(t: CTarget, e: Expr): string {
  const wrapped = (child: Expr, min: number): string => {
    const text = printCExpr(t, child);
    return precedenceOf(t, child) < min ? `(${text})` : text;
  };
  switch (e.kind) {
    case 'float':
      return formatFloat(e.value);
    case 'int':
      return `${e.value}${e.unsigned ? 'u' : ''}`;
    case 'bool':
      return e.value ? 'true' : 'false';
    case 'ident':
      return checkName(t, e.name);
    case 'binary': {
      const p = binaryPrecedence[e.op];
      const side = (child: Expr, right: boolean): string => {
        const cp = precedenceOf(t, child);
        const forced = child.kind === 'binary' && needsParensAlways(e.op, child.op);
        const text = printCExpr(t, child);
        return forced || cp < p || (right && cp === p) ? `(${text})` : text;
      };
      return `${side(e.left, false)} ${e.op} ${side(e.right, true)}`;
    }
    case 'unary': {
      const text = printCExpr(t, e.operand);
      return precedenceOf(t, e.operand) <= unaryPrecedence ? `${e.op}(${text})` : `${e.op}${text}`;
    }
    case 'intrinsic': {
      const s = t.intrinsics[e.fn];
      const args = s.order ? s.order.map((i) => e.args[i]!) : e.args;
      if (s.infix) return printCExpr(t, binary(s.infix, args[0]!, args[1]!));
      if (s.ternary) return `(${wrapped(args[0]!, 1)} ? ${printCExpr(t, args[1]!)} : ${printCExpr(t, args[2]!)})`;
      return `${s.name}(${args.map((a) => printCExpr(t, a)).join(', ')})`;
    }
    case 'call':
      return `${checkName(t, e.callee)}(${e.args.map((a) => printCExpr(t, a)).join(', ')})`;
    case 'construct': {
      const args = e.args.map((a) => printCExpr(t, a)).join(', ');
      if (e.type.kind === 'struct') return `${t.structConstructor(e.type.name)}(${args})`;
      if (e.type.kind === 'vec' && e.args.length === 1 && t.vectorSplat) return t.vectorSplat(printCType(t, e.type), args);
      return `${printCType(t, e.type)}(${args})`;
    }
    case 'bitcast':
      return `${t.bitcast[elementOf(e.type)]}(${printCExpr(t, e.value)})`;
    case 'member':
    case 'index': {
      const target = wrapped(e.target, postfixPrecedence);
      return e.kind === 'member' ? `${target}.${e.member}` : `${target}[${printCExpr(t, e.index)}]`;
    }
    default:
      return assertNever(e);
  }
}

function printStmt(t: CTarget, s: Stmt, depth: number, out: string[]): void {
  const pad = indentUnit.repeat(depth);
  switch (s.kind) {
    case 'let':
    case 'var':
      out.push(`${pad}${printCType(t, s.type)} ${checkName(t, s.name)} = ${printCExpr(t, s.init)};`);
      return;
    case 'assign':
      out.push(`${pad}${printCExpr(t, s.target)} = ${printCExpr(t, s.value)};`);
      return;
    case 'return':
      out.push(s.value === null ? `${pad}return;` : `${pad}return ${printCExpr(t, s.value)};`);
      return;
    case 'if':
      out.push(`${pad}if (${printCExpr(t, s.cond)}) {`);
      for (const x of s.then) printStmt(t, x, depth + 1, out);
      if (s.else.length > 0) {
        out.push(`${pad}} else {`);
        for (const x of s.else) printStmt(t, x, depth + 1, out);
      }
      out.push(`${pad}}`);
      return;
    case 'exprStmt':
      out.push(`${pad}${printCExpr(t, s.expr)};`);
      return;
    case 'for': {
      const c = checkName(t, s.counter);
      out.push(`${pad}for (${printCType(t, s.type)} ${c} = ${printCExpr(t, s.from)}; ${c} < ${printCExpr(t, s.to)}; ${c}++) {`);
      for (const x of s.body) printStmt(t, x, depth + 1, out);
      out.push(`${pad}}`);
      return;
    }
    case 'comment':
      out.push(...printComment(s.text, pad, true));
      return;
    default:
      assertNever(s);
  }
}

function printDecl(t: CTarget, d: Decl, out: string[]): void {
  switch (d.kind) {
    case 'fn': {
      if (d.doc) out.push(...printComment(d.doc, '', true));
      const params = d.params.map((p) => `${printCType(t, p.type)} ${checkName(t, p.name)}`).join(', ');
      out.push(`${d.returnType ? printCType(t, d.returnType) : 'void'} ${checkName(t, d.name)}(${params}) {`);
      for (const s of d.body) printStmt(t, s, 1, out);
      out.push('}');
      return;
    }
    case 'struct': {
      out.push(`struct ${d.name} {`);
      const fields = d.fields.map((f) => ({ name: f.name, type: printCType(t, f.type) }));
      for (const f of fields) out.push(`${indentUnit}${f.type} ${checkName(t, f.name)};`);
      out.push('};');
      if (t.afterStruct) out.push('', ...t.afterStruct(d.name, fields));
      return;
    }
    case 'const':
      if (d.doc) out.push(...printComment(d.doc, '', true));
      out.push(`${t.constKeyword} ${printCType(t, d.type)} ${checkName(t, d.name)} = ${printCExpr(t, d.value)};`);
      return;
    case 'binding':
      throw new Error(t.bindingError);
    case 'table': {
      const n = checkName(t, d.name);
      if (d.data.length === 0) throw new Error(`the table ${n} has no words (the live module reads them from the values buffer)`);
      const lines = tableLines(d.data);
      const f = t.scalar.f32, u = t.scalar.u32, v4 = printCType(t, { kind: 'vec', size: 4, elem: 'f32' });
      out.push(`${t.constKeyword} ${f} ${n}Table[${d.data.length}] = ${t.arrayInitialiser(f, d.data.length)[0]}`,
        ...lines.map((l, i) => `${indentUnit}${l}${i < lines.length - 1 ? ',' : ''}`), `${t.arrayInitialiser(f, d.data.length)[1]};`);
      out.push(`${v4} ${n}(${u} i) {`, `${indentUnit}return ${v4}(${n}Table[4u * i], ${n}Table[4u * i + 1u], ${n}Table[4u * i + 2u], ${n}Table[4u * i + 3u]);`, '}');
      return;
    }
    case 'gridTexture': {
      const lines = t.gridTexture(checkName(t, d.name));
      if (typeof lines === 'string') throw new Error(lines);
      out.push(...lines);
      return;
    }
    case 'private':
      out.push(`${t.privateKeyword}${printCType(t, d.type)} ${checkName(t, d.name)};`);
      return;
    case 'comment':
      out.push(...printComment(d.text, '', true));
      return;
    default:
      assertNever(d);
  }
}

/** Prints a module; declarations are separated by a blank line, consecutive constants sit together. */
export function printCModule(t: CTarget, m: Module): string {
  let text = '';
  m.decls.forEach((d, i) => {
    const lines: string[] = [];
    printDecl(t, d, lines);
    if (i > 0) text += m.decls[i - 1]!.kind === 'const' && d.kind === 'const' ? '\n' : '\n\n';
    text += lines.join('\n');
  });
  return `${text}\n`;
}
