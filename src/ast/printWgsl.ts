/**
 * The WGSL printer. Knows WGSL syntax and nothing about SDFs; all spelling
 * differences from other targets are in the tables at the top.
 */
import type { Decl, Expr, Intrinsic, Module, ScalarName, Stmt, Type } from './nodes.ts';
import { assertNever } from './nodes.ts';
import { printComment } from './comment.ts';
import { reservedPatterns, wgslReserved } from './reserved.ts';
import { binary } from './factory.ts';
import { binaryPrecedence, formatFloat, needsParensAlways, postfixPrecedence, tableLines, unaryPrecedence } from './precedence.ts';

/** Most quads in one constant array of a data table (see `table` below): 64 KiB. */
const TABLE_CHUNK = 4096;

/** How a target spells an intrinsic; `order` permutes the neutral argument order. */
interface IntrinsicSpelling {
  readonly name: string;
  readonly order?: readonly number[];
  /** Printed as this binary operator between its two arguments. */
  readonly infix?: '*';
}

const scalarNames: Readonly<Record<ScalarName, string>> = { f32: 'f32', i32: 'i32', u32: 'u32', bool: 'bool' };
const vecSuffix: Readonly<Record<ScalarName, string>> = { f32: 'f', i32: 'i', u32: 'u', bool: '' };

const intrinsics: Readonly<Record<Intrinsic, IntrinsicSpelling>> = {
  abs: { name: 'abs' }, min: { name: 'min' }, max: { name: 'max' }, clamp: { name: 'clamp' },
  mix: { name: 'mix' }, step: { name: 'step' }, smoothstep: { name: 'smoothstep' },
  length: { name: 'length' }, dot: { name: 'dot' }, cross: { name: 'cross' },
  normalize: { name: 'normalize' }, sqrt: { name: 'sqrt' }, inverseSqrt: { name: 'inverseSqrt' },
  sin: { name: 'sin' }, cos: { name: 'cos' }, tan: { name: 'tan' }, atan2: { name: 'atan2' },
  acos: { name: 'acos' }, asin: { name: 'asin' }, exp: { name: 'exp' }, log: { name: 'log' },
  pow: { name: 'pow' }, floor: { name: 'floor' }, ceil: { name: 'ceil' }, fract: { name: 'fract' },
  round: { name: 'round' }, trunc: { name: 'trunc' }, sign: { name: 'sign' },
  // Neutral order is (condition, ifTrue, ifFalse); WGSL wants (ifFalse, ifTrue, condition).
  select: { name: 'select', order: [2, 1, 0] },
  all: { name: 'all' }, any: { name: 'any' },
  mulMatVec: { name: '*', infix: '*' },
};

const indentUnit = '  ';

/** Prints a WGSL type. */
export function printWgslType(type: Type): string {
  switch (type.kind) {
    case 'scalar':
      return scalarNames[type.name];
    case 'vec':
      return type.elem === 'bool' ? `vec${type.size}<bool>` : `vec${type.size}${vecSuffix[type.elem]}`;
    case 'mat':
      return `mat${type.cols}x${type.rows}f`;
    case 'struct':
      return type.name;
    case 'array':
      return type.length === null
        ? `array<${printWgslType(type.elem)}>`
        : `array<${printWgslType(type.elem)}, ${type.length}>`;
    default:
      return assertNever(type);
  }
}

function precedenceOf(e: Expr): number {
  switch (e.kind) {
    case 'binary':
      return binaryPrecedence[e.op];
    case 'intrinsic':
      return intrinsics[e.fn].infix ? binaryPrecedence[intrinsics[e.fn].infix!] : postfixPrecedence;
    case 'unary':
      return unaryPrecedence;
    case 'float':
    case 'int':
      return e.value < 0 || Object.is(e.value, -0) ? unaryPrecedence : postfixPrecedence;
    default:
      return postfixPrecedence;
  }
}

/** Prints an expression, adding only the parentheses precedence requires. */
export function printWgslExpr(e: Expr): string {
  switch (e.kind) {
    case 'float':
      return formatFloat(e.value);
    case 'int':
      return `${e.value}${e.unsigned ? 'u' : ''}`;
    case 'bool':
      return e.value ? 'true' : 'false';
    case 'ident':
      return checkName(e.name);
    case 'binary': {
      const p = binaryPrecedence[e.op];
      const side = (child: Expr, right: boolean): string => {
        const cp = precedenceOf(child);
        const forced = child.kind === 'binary' && needsParensAlways(e.op, child.op);
        // Left-associative: an equal-precedence child on the right needs parentheses.
        const wrap = forced || cp < p || (right && cp === p);
        const text = printWgslExpr(child);
        return wrap ? `(${text})` : text;
      };
      return `${side(e.left, false)} ${e.op} ${side(e.right, true)}`;
    }
    case 'unary': {
      const text = printWgslExpr(e.operand);
      return precedenceOf(e.operand) <= unaryPrecedence ? `${e.op}(${text})` : `${e.op}${text}`;
    }
    case 'intrinsic': {
      const spelling = intrinsics[e.fn];
      if (spelling.infix) return printWgslExpr(binary(spelling.infix, e.args[0]!, e.args[1]!));
      const args = spelling.order ? spelling.order.map((i) => e.args[i]!) : e.args;
      return `${spelling.name}(${args.map(printWgslExpr).join(', ')})`;
    }
    case 'call':
      return `${checkName(e.callee)}(${e.args.map(printWgslExpr).join(', ')})`;
    case 'construct':
      return `${printWgslType(e.type)}(${e.args.map(printWgslExpr).join(', ')})`;
    case 'bitcast':
      return `bitcast<${printWgslType(e.type)}>(${printWgslExpr(e.value)})`;
    case 'member':
    case 'index': {
      const t = printWgslExpr(e.target);
      const target = precedenceOf(e.target) < postfixPrecedence ? `(${t})` : t;
      return e.kind === 'member' ? `${target}.${e.member}` : `${target}[${printWgslExpr(e.index)}]`;
    }
    default:
      return assertNever(e);
  }
}

function checkName(name: string): string {
  if (wgslReserved.has(name) || reservedPatterns.wgsl.test(name)) throw new Error(`"${name}" is reserved in WGSL; rename it in the op`);
  return name;
}

function printStmt(s: Stmt, depth: number, out: string[]): void {
  const pad = indentUnit.repeat(depth);
  switch (s.kind) {
    case 'let':
      out.push(`${pad}let ${checkName(s.name)} = ${printWgslExpr(s.init)};`);
      return;
    case 'var':
      out.push(`${pad}var ${checkName(s.name)}: ${printWgslType(s.type)} = ${printWgslExpr(s.init)};`);
      return;
    case 'assign':
      out.push(`${pad}${printWgslExpr(s.target)} = ${printWgslExpr(s.value)};`);
      return;
    case 'return':
      out.push(s.value === null ? `${pad}return;` : `${pad}return ${printWgslExpr(s.value)};`);
      return;
    case 'if':
      out.push(`${pad}if (${printWgslExpr(s.cond)}) {`);
      for (const t of s.then) printStmt(t, depth + 1, out);
      if (s.else.length > 0) {
        out.push(`${pad}} else {`);
        for (const t of s.else) printStmt(t, depth + 1, out);
      }
      out.push(`${pad}}`);
      return;
    case 'exprStmt':
      out.push(`${pad}${printWgslExpr(s.expr)};`);
      return;
    case 'for': {
      checkName(s.counter);
      const one = s.type.kind === 'scalar' && s.type.name === 'u32' ? '1u' : '1';
      out.push(`${pad}for (var ${s.counter}: ${printWgslType(s.type)} = ${printWgslExpr(s.from)}; ${s.counter} < ${printWgslExpr(s.to)}; ${s.counter} = ${s.counter} + ${one}) {`);
      for (const t of s.body) printStmt(t, depth + 1, out);
      out.push(`${pad}}`);
      return;
    }
    case 'comment':
      out.push(...printComment(s.text, pad, false));
      return;
    default:
      assertNever(s);
  }
}

function docLines(doc: string | null, out: string[]): void {
  if (doc) out.push(...printComment(doc, '', false));
}

function printDecl(d: Decl, out: string[]): void {
  switch (d.kind) {
    case 'fn': {
      docLines(d.doc, out);
      const params = d.params.map((p) => `${checkName(p.name)}: ${printWgslType(p.type)}`).join(', ');
      const ret = d.returnType ? ` -> ${printWgslType(d.returnType)}` : '';
      out.push(`fn ${checkName(d.name)}(${params})${ret} {`);
      for (const s of d.body) printStmt(s, 1, out);
      out.push('}');
      return;
    }
    case 'struct':
      out.push(`struct ${checkName(d.name)} {`);
      for (const f of d.fields) out.push(`${indentUnit}${f.name}: ${printWgslType(f.type)},`);
      out.push('}');
      return;
    case 'const':
      docLines(d.doc, out);
      out.push(`const ${checkName(d.name)}: ${printWgslType(d.type)} = ${printWgslExpr(d.value)};`);
      return;
    case 'binding': {
      const space = d.space === 'uniform' ? 'uniform' : 'storage, read';
      out.push(`@group(${d.group}) @binding(${d.binding}) var<${space}> ${checkName(d.name)}: ${printWgslType(d.type)};`);
      return;
    }
    case 'comment':
      out.push(...printComment(d.text, '', false));
      return;
    case 'private':
      out.push(`var<private> ${checkName(d.name)}: ${printWgslType(d.type)};`);
      return;
    case 'table': {
      const n = checkName(d.name);
      if (d.data.length === 0) throw new Error(`the table ${n} has no words (the live module reads them from the values buffer)`);
      // Quads, in arrays of at most TABLE_CHUNK: an array read at a run-time index may be at most 64 KiB where WGSL becomes
      // SPIR-V (Dawn's Vulkan backend on SwiftShader refuses more), so a long text's table is several arrays, read by range.
      const quads = Math.ceil(d.data.length / 4);
      const chunks = Math.ceil(quads / TABLE_CHUNK);
      for (let c = 0; c < chunks; c++) {
        const count = Math.min(TABLE_CHUNK, quads - c * TABLE_CHUNK);
        const rows: string[] = [];
        for (let q = 0; q < count; q += 3) {
          rows.push(Array.from({ length: Math.min(3, count - q) }, (_, k) => {
            const at = 4 * (c * TABLE_CHUNK + q + k);
            return `vec4f(${tableLines([0, 1, 2, 3].map((j) => d.data[at + j] ?? 0), 4)[0]})`;
          }).join(', '));
        }
        out.push(`const ${n}Table${chunks > 1 ? c : ''} = array<vec4f, ${count}>(`, ...rows.map((l, i) => `${indentUnit}${l}${i < rows.length - 1 ? ',' : ''}`), ');');
      }
      const body = chunks === 1 ? [`${indentUnit}return ${n}Table[i];`]
        : [...Array.from({ length: chunks - 1 }, (_, c) => `${indentUnit}if (i < ${(c + 1) * TABLE_CHUNK}u) { return ${n}Table${c}[i - ${c * TABLE_CHUNK}u]; }`),
          `${indentUnit}return ${n}Table${chunks - 1}[i - ${(chunks - 1) * TABLE_CHUNK}u];`];
      out.push(`fn ${n}(i: u32) -> vec4f {`, ...body, '}');
      return;
    }
    case 'gridTexture': {
      const n = checkName(d.name);
      out.push(`@group(${d.group}) @binding(${d.binding}) var ${n}Texture: texture_3d<f32>;`);
      out.push(`@group(${d.group}) @binding(${d.samplerBinding}) var ${n}Sampler: sampler;`);
      out.push('', `// Trilinear, clamped to the edge: a grid sample between texel centres.`);
      out.push(`fn ${n}(uvw: vec3f) -> f32 {`, `${indentUnit}return textureSampleLevel(${n}Texture, ${n}Sampler, uvw, 0.0).x;`, '}');
      return;
    }
    default:
      assertNever(d);
  }
}

/** Prints a whole module; declarations are separated by one blank line. */
export function printWgsl(m: Module): string {
  const chunks = m.decls.map((d) => {
    const lines: string[] = [];
    printDecl(d, lines);
    return lines.join('\n');
  });
  // Consecutive consts sit together; everything else gets a blank line between.
  let text = '';
  m.decls.forEach((d, i) => {
    if (i > 0) text += m.decls[i - 1]!.kind === 'const' && d.kind === 'const' ? '\n' : '\n\n';
    text += chunks[i];
  });
  return `${text}\n`;
}
