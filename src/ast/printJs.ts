/**
 * The JavaScript printer: a module as an ES module that computes what the
 * WGSL computes, on the CPU, for Node and browsers without WebGPU (mesh
 * export, the command line, tests, bounds). Scalars are numbers rounded to
 * f32 after every operation (`Math.fround`), as the GPU computes them, so
 * lattice hashes and noise agree; vectors are arrays, matrices arrays of
 * columns, structs plain objects. The printer infers each expression's type
 * from the declarations, so scalar arithmetic is plain JavaScript and only
 * vector work goes through the small runtime at the top of the module.
 *
 * Values are copied where WGSL copies them and JavaScript would share:
 * a `var` starts from a copy, and an assignment of a whole value copies it.
 * Modules with bindings (a values buffer) cannot print: inline values first.
 */
import type { Decl, Expr, Intrinsic, Module, Stmt, Type } from './nodes.ts';
import { assertNever } from './nodes.ts';
import { printComment } from './comment.ts';
import { jsReserved } from './reserved.ts';
import { tableLines } from './precedence.ts';

const f32: Type = { kind: 'scalar', name: 'f32' };
const boolT: Type = { kind: 'scalar', name: 'bool' };

/** The runtime every printed module starts with. `$` names cannot clash: no AST identifier holds a `$`. */
const runtime = `const $F = Math.fround;
const $V = Array.isArray;
const $map1 = (a, f) => ($V(a) ? a.map((x) => $F(f(x))) : $F(f(a)));
const $map2 = (a, b, f) => ($V(a) ? ($V(b) ? a.map((x, i) => $F(f(x, b[i]))) : a.map((x) => $F(f(x, b))))
  : ($V(b) ? b.map((y) => $F(f(a, y))) : $F(f(a, b))));
const $map3 = (a, b, c, f) => {
  const n = $V(a) ? a.length : $V(b) ? b.length : $V(c) ? c.length : 0;
  if (n === 0) return $F(f(a, b, c));
  const at = (v, i) => ($V(v) ? v[i] : v);
  return Array.from({ length: n }, (_, i) => $F(f(at(a, i), at(b, i), at(c, i))));
};
const $add = (a, b) => $map2(a, b, (x, y) => x + y);
const $sub = (a, b) => $map2(a, b, (x, y) => x - y);
const $mul = (a, b) => $map2(a, b, (x, y) => x * y);
const $div = (a, b) => $map2(a, b, (x, y) => x / y);
const $mod = (a, b) => $map2(a, b, (x, y) => x % y);
const $cmp = (a, b, f) => ($V(a) ? a.map((x, i) => f(x, $V(b) ? b[i] : b)) : f(a, b));
const $neg = (a) => $map1(a, (x) => -x);
const $clone = (v) => ($V(v) ? v.map($clone) : v !== null && typeof v === 'object' ? Object.fromEntries(Object.entries(v).map(([k, x]) => [k, $clone(x)])) : v);
const $roundEven = (x) => { const r = Math.round(x); return Math.abs(x % 1) === 0.5 && r % 2 !== 0 ? r - 1 : r; };
const $fract = (x) => x - Math.floor(x);
const $clamp = (x, lo, hi) => Math.min(Math.max(x, lo), hi);
const $smooth = (e0, e1, x) => { const t = $F($clamp($F($F(x - e0) / $F(e1 - e0)), 0, 1)); return t * t * (3 - 2 * t); };
const $dot = (a, b) => { let s = 0; for (let i = 0; i < a.length; i++) s = $F(s + $F(a[i] * b[i])); return s; };
const $length = (a) => ($V(a) ? $F(Math.sqrt($dot(a, a))) : Math.abs(a));
const $normalize = (a) => { const l = $length(a); return a.map((x) => $F(x / l)); };
const $cross = (a, b) => [$F(a[1] * b[2] - a[2] * b[1]), $F(a[2] * b[0] - a[0] * b[2]), $F(a[0] * b[1] - a[1] * b[0])];
const $mulMatVec = (m, v) => m[0].map((_, r) => { let s = 0; for (let c = 0; c < m.length; c++) s = $F(s + $F(m[c][r] * v[c])); return s; });
const $select = (c, t, f) => ($V(c) ? c.map((x, i) => (x ? ($V(t) ? t[i] : t) : ($V(f) ? f[i] : f))) : c ? t : f);
const $flat = (args) => args.flatMap((a) => ($V(a) ? a : [a]));
const $vec = (n, args) => { const xs = $flat(args); return xs.length === 1 ? Array(n).fill(xs[0]) : xs; };
const $mat = (cols, rows, args) => { const xs = $flat(args); return Array.from({ length: cols }, (_, c) => xs.slice(c * rows, c * rows + rows)); };
const $u32 = (x) => (x < 0 ? 0 : Math.min(Math.trunc(x), 4294967295)) >>> 0;
const $i32 = (x) => (Number.isFinite(x) ? Math.trunc(x) | 0 : 0);
// Trilinear between texel centres, clamped to the edge (a GPU's linear filter); no closures, so it inlines.
const $lerp = (a, b, t) => a + (b - a) * t;
const $sampleGrid = (g, uvw) => {
  const nx = g.size[0], ny = g.size[1], nz = g.size[2], d = g.data;
  const fx = uvw[0] * nx - 0.5, fy = uvw[1] * ny - 0.5, fz = uvw[2] * nz - 0.5;
  const x0 = Math.floor(fx), y0 = Math.floor(fy), z0 = Math.floor(fz);
  const tx = fx - x0, ty = fy - y0, tz = fz - z0;
  const xa = $clamp(x0, 0, nx - 1), xb = $clamp(x0 + 1, 0, nx - 1);
  const ya = $clamp(y0, 0, ny - 1) * nx, yb = $clamp(y0 + 1, 0, ny - 1) * nx;
  const za = $clamp(z0, 0, nz - 1) * nx * ny, zb = $clamp(z0 + 1, 0, nz - 1) * nx * ny;
  const v = $lerp($lerp($lerp(d[xa + ya + za], d[xb + ya + za], tx), $lerp(d[xa + yb + za], d[xb + yb + za], tx), ty),
    $lerp($lerp(d[xa + ya + zb], d[xb + ya + zb], tx), $lerp(d[xa + yb + zb], d[xb + yb + zb], tx), ty), tz);
  return $F(v / 255);
};
`;

/**
 * Helpers of a known size, generated: `$add3vs(a, b)` adds scalar b to vec3 a, `$max2vv`, `$clamp3vss`,
 * `$dot3`, `$mmv3` (mat3 x vec3), `$sw2(v, i, j)` (a swizzle). No closures and no loops: the JIT
 * inlines them, which the generic `$map` forms above cannot be.
 */
function sized(): string {
  const out: string[] = [];
  const idx = (n: number) => Array.from({ length: n }, (_, i) => i);
  const at = (shape: string, k: number, name: string, i: number) => (shape[k] === 'v' ? `${name}[${i}]` : name);
  const shapes = (arity: number): string[] => (arity === 1 ? ['v'] : arity === 2 ? ['vv', 'vs', 'sv'] : ['vvv', 'vvs', 'vsv', 'vss', 'svv', 'svs', 'ssv']);
  const args = ['a', 'b', 'c'];
  for (const n of [2, 3, 4]) {
    const def = (name: string, arity: number, body: (x: string[]) => string) => {
      for (const shape of shapes(arity)) {
        const params = args.slice(0, arity);
        out.push(`const $${name}${n}${arity === 1 ? '' : shape} = (${params.join(', ')}) => [${idx(n).map((i) => body(params.map((p, k) => at(shape, k, p, i)))).join(', ')}];`);
      }
    };
    for (const [name, op] of [['add', '+'], ['sub', '-'], ['mul', '*'], ['div', '/'], ['mod', '%']] as const) def(name, 2, ([x, y]) => `$F(${x} ${op} ${y})`);
    for (const [name, fn] of Object.entries(componentwise)) def(name, 1, ([x]) => `$F(${fn}(${x}))`);
    for (const [name, fn] of Object.entries(componentwise2)) def(name, 2, ([x, y]) => `$F(${fn}(${x}, ${y}))`);
    def('neg', 1, ([x]) => `-${x}`);
    def('clamp', 3, ([x, lo, hi]) => `$F(Math.min(Math.max(${x}, ${lo}), ${hi}))`);
    def('mix', 3, ([x, y, t]) => `$F(${x} + $F($F(${y} - ${x}) * ${t}))`);
    def('smoothstep', 3, ([e0, e1, x]) => `$F($smooth(${e0}, ${e1}, ${x}))`);
    out.push(`const $dot${n} = (a, b) => ${idx(n).map((i) => `$F(a[${i}] * b[${i}])`).reduce((acc, t) => `$F(${acc} + ${t})`)};`);
    out.push(`const $length${n} = (a) => $F(Math.sqrt($dot${n}(a, a)));`);
    out.push(`const $normalize${n} = (a) => { const l = $length${n}(a); return [${idx(n).map((i) => `$F(a[${i}] / l)`).join(', ')}]; };`);
    out.push(`const $splat${n} = (x) => [${idx(n).map(() => 'x').join(', ')}];`);
    out.push(`const $sw${n} = (v, ${idx(n).map((i) => `i${i}`).join(', ')}) => [${idx(n).map((i) => `v[i${i}]`).join(', ')}];`);
    out.push(`const $mmv${n} = (m, v) => [${idx(n).map((r) => idx(n).map((c) => `$F(m[${c}][${r}] * v[${c}])`).reduce((acc, t) => `$F(${acc} + ${t})`)).join(', ')}];`);
  }
  return out.join('\n');
}

/** Component-wise intrinsics: the function each component goes through. */
const componentwise: Partial<Record<Intrinsic, string>> = {
  abs: 'Math.abs', sqrt: 'Math.sqrt', sin: 'Math.sin', cos: 'Math.cos', tan: 'Math.tan', acos: 'Math.acos', asin: 'Math.asin',
  exp: 'Math.exp', log: 'Math.log', floor: 'Math.floor', ceil: 'Math.ceil', trunc: 'Math.trunc', sign: 'Math.sign',
  round: '$roundEven', fract: '$fract', inverseSqrt: '((x) => 1 / Math.sqrt(x))',
};
const componentwise2: Partial<Record<Intrinsic, string>> = {
  min: 'Math.min', max: 'Math.max', pow: 'Math.pow', atan2: 'Math.atan2', step: '((e, x) => (x >= e ? 1 : 0))',
};

interface Scope {
  readonly vars: Map<string, Type>;
  readonly parent: Scope | null;
}

const lookup = (s: Scope | null, name: string): Type | null => {
  for (let x = s; x; x = x.parent) { const t = x.vars.get(name); if (t) return t; }
  return null;
};

const isVec = (t: Type | null) => t?.kind === 'vec';
const isScalar = (t: Type | null) => t === null || t.kind === 'scalar';
const isInt = (t: Type | null) => t?.kind === 'scalar' && (t.name === 'i32' || t.name === 'u32');
const swizzleIndex = (c: string) => 'xyzw'.indexOf(c) >= 0 ? 'xyzw'.indexOf(c) : 'rgba'.indexOf(c);

function checkName(name: string): string {
  if (jsReserved.has(name) || name.includes('$')) throw new Error(`"${name}" is reserved in JavaScript; rename it in the op`);
  return name;
}

const sizedRuntime = sized();
const vecSize = (t: Type | null): number => (t?.kind === 'vec' ? t.size : 0);
/** The shape letters of a sized helper: v for a vector, s for a scalar. */
const shapeOf = (ts: readonly (Type | null)[]): string => ts.map((t) => (t?.kind === 'vec' ? 'v' : 's')).join('');

class JsPrinter {
  private readonly structs = new Map<string, readonly { name: string; type: Type }[]>();
  private readonly fns = new Map<string, Type | null>();
  private readonly globals: Scope = { vars: new Map(), parent: null };
  /** Exported grid holders (`<name>Grid`) the host fills before calling (gridTexture declarations). */
  private readonly grids: string[] = [];

  constructor(private readonly m: Module) {
    for (const d of m.decls) {
      if (d.kind === 'struct') this.structs.set(d.name, d.fields);
      else if (d.kind === 'fn') this.fns.set(d.name, d.returnType);
      else if (d.kind === 'const' || d.kind === 'private') this.globals.vars.set(d.name, d.type);
      else if (d.kind === 'binding') throw new Error('JavaScript output needs the values inlined (compile with values: "inline")');
      else if (d.kind === 'gridTexture') { this.fns.set(d.name, f32); this.grids.push(`${d.name}Grid`); }
      else if (d.kind === 'table') this.fns.set(d.name, { kind: 'vec', size: 4, elem: 'f32' });
    }
  }

  typeOf(e: Expr, s: Scope): Type | null {
    switch (e.kind) {
      case 'float': return f32;
      case 'int': return { kind: 'scalar', name: e.unsigned ? 'u32' : 'i32' };
      case 'bool': return boolT;
      case 'ident': return lookup(s, e.name);
      case 'binary': {
        const a = this.typeOf(e.left, s), b = this.typeOf(e.right, s);
        if (['==', '!=', '<', '<=', '>', '>='].includes(e.op)) return isVec(a) ? { kind: 'vec', size: (a as { size: 2 | 3 | 4 }).size, elem: 'bool' } : boolT;
        if (e.op === '&&' || e.op === '||') return boolT;
        return isVec(a) ? a : isVec(b) ? b : a ?? b;
      }
      case 'unary': return e.op === '!' ? boolT : this.typeOf(e.operand, s);
      case 'intrinsic': {
        const args = e.args.map((x) => this.typeOf(x, s));
        switch (e.fn) {
          case 'length': case 'dot': return f32;
          case 'all': case 'any': return boolT;
          case 'cross': return { kind: 'vec', size: 3, elem: 'f32' };
          case 'select': return args[1]!;
          case 'mulMatVec': { const m = args[0]; return m?.kind === 'mat' ? { kind: 'vec', size: m.rows, elem: 'f32' } : args[1]!; }
          default: return args.find(isVec) ?? args[0] ?? f32;
        }
      }
      case 'call': return this.fns.get(e.callee) ?? null;
      case 'construct': return e.type;
      case 'member': {
        const t = this.typeOf(e.target, s);
        if (t?.kind === 'struct') return this.structs.get(t.name)?.find((f) => f.name === e.member)?.type ?? null;
        if (t?.kind === 'vec') return e.member.length === 1 ? { kind: 'scalar', name: t.elem } : { kind: 'vec', size: e.member.length as 2 | 3 | 4, elem: t.elem };
        return null;
      }
      case 'index': {
        const t = this.typeOf(e.target, s);
        if (t?.kind === 'vec') return { kind: 'scalar', name: t.elem };
        if (t?.kind === 'mat') return { kind: 'vec', size: t.rows, elem: 'f32' };
        if (t?.kind === 'array') return t.elem;
        return null;
      }
      case 'bitcast': return e.type;
      default: return assertNever(e);
    }
  }

  expr(e: Expr, s: Scope): string {
    switch (e.kind) {
      case 'float': return Object.is(e.value, -0) ? '-0' : String(Math.fround(e.value));
      case 'int': return String(e.value);
      case 'bool': return e.value ? 'true' : 'false';
      case 'ident': return checkName(e.name);
      case 'binary': {
        const a = this.expr(e.left, s), b = this.expr(e.right, s);
        const ta = this.typeOf(e.left, s), tb = this.typeOf(e.right, s);
        const vector = isVec(ta) || isVec(tb);
        switch (e.op) {
          case '&&': case '||': return `(${a} ${e.op} ${b})`;
          case '==': case '!=': case '<': case '<=': case '>': case '>=': {
            const op = e.op === '==' ? '===' : e.op === '!=' ? '!==' : e.op;
            return vector ? `$cmp(${a}, ${b}, (x, y) => x ${op} y)` : `(${a} ${op} ${b})`;
          }
          default: {
            const name = ({ '+': 'add', '-': 'sub', '*': 'mul', '/': 'div', '%': 'mod' } as const)[e.op];
            if (vector) {
              const n = vecSize(ta) || vecSize(tb);
              const known = (ta !== null && tb !== null) && (!isVec(ta) || !isVec(tb) || vecSize(ta) === vecSize(tb));
              return known ? `$${name}${n}${shapeOf([ta, tb])}(${a}, ${b})` : `$${name}(${a}, ${b})`;
            }
            if (isInt(ta) && isInt(tb)) {
              const wrap = (ta as { name: string }).name === 'u32' ? '>>> 0' : '| 0';
              if (e.op === '/') return `(Math.trunc(${a} / ${b}) ${wrap})`;
              if (e.op === '*') return `(Math.imul(${a}, ${b}) ${wrap})`;
              return `((${a} ${e.op} ${b}) ${wrap})`;
            }
            return `$F(${a} ${e.op} ${b})`;
          }
        }
      }
      case 'unary': {
        const a = this.expr(e.operand, s);
        if (e.op === '!') return isVec(this.typeOf(e.operand, s)) ? `${a}.map((x) => !x)` : `(!${a})`;
        const tn = vecSize(this.typeOf(e.operand, s));
        return tn ? `$neg${tn}(${a})` : `(-(${a}))`;
      }
      case 'intrinsic': return this.intrinsic(e.fn, e.args, s);
      case 'call': return `${checkName(e.callee)}(${e.args.map((x) => this.expr(x, s)).join(', ')})`;
      case 'construct': {
        const args = e.args.map((x) => this.expr(x, s));
        const t = e.type;
        switch (t.kind) {
          case 'scalar':
            return t.name === 'f32' ? `$F(Number(${args[0]}))` : t.name === 'u32' ? `$u32(${args[0]})` : t.name === 'i32' ? `$i32(${args[0]})` : `Boolean(${args[0]})`;
          case 'vec': {
            const argTypes = e.args.map((x) => this.typeOf(x, s));
            if (argTypes.every((x) => x?.kind === 'scalar')) {
              if (args.length === t.size) return `[${args.join(', ')}]`;
              if (args.length === 1) return `$splat${t.size}(${args[0]})`;
            }
            return `$vec(${t.size}, [${args.join(', ')}])`;
          }
          case 'mat': return `$mat(${t.cols}, ${t.rows}, [${args.join(', ')}])`;
          case 'struct': {
            const fields = this.structs.get(t.name);
            if (!fields) throw new Error(`unknown struct ${t.name}`);
            return `{ ${fields.map((f, i) => `${checkName(f.name)}: ${args[i]}`).join(', ')} }`;
          }
          case 'array': return `[${args.join(', ')}]`;
          default: return assertNever(t);
        }
      }
      case 'member': {
        const t = this.typeOf(e.target, s);
        const target = this.expr(e.target, s);
        if (t?.kind === 'vec') {
          const idx = [...e.member].map(swizzleIndex);
          if (idx.length === 1) return `${target}[${idx[0]}]`;
          if (e.target.kind === 'ident') return `[${idx.map((i) => `${target}[${i}]`).join(', ')}]`;
          return `$sw${idx.length}(${target}, ${idx.join(', ')})`;
        }
        return `${target}.${checkName(e.member)}`;
      }
      case 'index': return `${this.expr(e.target, s)}[${this.expr(e.index, s)}]`;
      case 'bitcast': throw new Error('JavaScript output has no bitcast (print an inlined module)');
      default: return assertNever(e);
    }
  }

  private intrinsic(fn: Intrinsic, args: readonly Expr[], s: Scope): string {
    const a = args.map((x) => this.expr(x, s));
    const types = args.map((x) => this.typeOf(x, s));
    const scalar = types.every(isScalar);
    // A vector form of known size, where every argument's type is known and the vectors agree.
    const sizes = types.map(vecSize).filter((n) => n > 0);
    const n = sizes.length > 0 && sizes.every((x) => x === sizes[0]) && types.every((x) => x !== null) ? sizes[0]! : 0;
    const sizedCall = (name: string, arity: number) => `$${name}${n}${arity === 1 ? '' : shapeOf(types)}(${a.join(', ')})`;
    const one = componentwise[fn];
    if (one) return scalar ? `$F(${one}(${a[0]}))` : n ? sizedCall(fn, 1) : `$map1(${a[0]}, ${one})`;
    const two = componentwise2[fn];
    if (two) return scalar ? `$F(${two}(${a[0]}, ${a[1]}))` : n ? sizedCall(fn, 2) : `$map2(${a[0]}, ${a[1]}, ${two})`;
    if (!scalar && n) {
      if (fn === 'clamp' || fn === 'mix' || fn === 'smoothstep') return sizedCall(fn, 3);
      if (fn === 'length' || fn === 'normalize') return `$${fn}${n}(${a[0]})`;
      if (fn === 'dot') return `$dot${n}(${a[0]}, ${a[1]})`;
      if (fn === 'mulMatVec' && types[0]?.kind === 'mat' && types[0].cols === types[0].rows) return `$mmv${types[0].cols}(${a[0]}, ${a[1]})`;
    }
    switch (fn) {
      case 'clamp': return scalar ? `$F($clamp(${a.join(', ')}))` : `$map3(${a.join(', ')}, $clamp)`;
      case 'mix': return scalar ? `$F(${a[0]} + $F($F(${a[1]} - ${a[0]}) * ${a[2]}))` : `$map3(${a.join(', ')}, (x, y, t) => x + $F($F(y - x) * t))`;
      case 'smoothstep': return scalar ? `$F($smooth(${a.join(', ')}))` : `$map3(${a.join(', ')}, $smooth)`;
      case 'length': return `$length(${a[0]})`;
      case 'dot': return `$dot(${a[0]}, ${a[1]})`;
      case 'cross': return `$cross(${a[0]}, ${a[1]})`;
      case 'normalize': return `$normalize(${a[0]})`;
      case 'select': return isScalar(types[0]!) ? `(${a[0]} ? ${a[1]} : ${a[2]})` : `$select(${a.join(', ')})`;
      case 'all': return `${a[0]}.every(Boolean)`;
      case 'any': return `${a[0]}.some(Boolean)`;
      case 'mulMatVec': return `$mulMatVec(${a[0]}, ${a[1]})`;
      default: throw new Error(`no JavaScript for intrinsic ${fn}`);
    }
  }

  /** An expression that may name a value other code holds: copied before a `var` or an assignment keeps it. */
  private owned(e: Expr, s: Scope): string {
    const text = this.expr(e, s);
    const t = this.typeOf(e, s);
    const shared = e.kind === 'ident' || e.kind === 'member' || e.kind === 'index' || e.kind === 'call';
    return shared && t !== null && t.kind !== 'scalar' ? `$clone(${text})` : text;
  }

  stmt(st: Stmt, s: Scope, depth: number, out: string[]): void {
    const pad = '  '.repeat(depth);
    switch (st.kind) {
      case 'let':
        s.vars.set(st.name, st.type);
        out.push(`${pad}const ${checkName(st.name)} = ${this.expr(st.init, s)};`);
        return;
      case 'var':
        s.vars.set(st.name, st.type);
        out.push(`${pad}let ${checkName(st.name)} = ${this.owned(st.init, s)};`);
        return;
      case 'assign': {
        const target = st.target;
        const value = this.owned(st.value, s);
        if (target.kind === 'member' && this.typeOf(target.target, s)?.kind === 'vec') {
          const idx = [...target.member].map(swizzleIndex);
          const base = this.expr(target.target, s);
          if (idx.length === 1) out.push(`${pad}${base}[${idx[0]}] = ${value};`);
          else out.push(`${pad}{ const v = ${value}; ${idx.map((i, k) => `${base}[${i}] = v[${k}];`).join(' ')} }`);
        } else out.push(`${pad}${this.expr(target, s)} = ${value};`);
        return;
      }
      case 'return':
        out.push(st.value === null ? `${pad}return;` : `${pad}return ${this.expr(st.value, s)};`);
        return;
      case 'if': {
        out.push(`${pad}if (${this.expr(st.cond, s)}) {`);
        const inner: Scope = { vars: new Map(), parent: s };
        for (const x of st.then) this.stmt(x, inner, depth + 1, out);
        if (st.else.length > 0) {
          out.push(`${pad}} else {`);
          const other: Scope = { vars: new Map(), parent: s };
          for (const x of st.else) this.stmt(x, other, depth + 1, out);
        }
        out.push(`${pad}}`);
        return;
      }
      case 'exprStmt':
        out.push(`${pad}${this.expr(st.expr, s)};`);
        return;
      case 'for': {
        const inner: Scope = { vars: new Map([[st.counter, st.type]]), parent: s };
        const c = checkName(st.counter);
        out.push(`${pad}for (let ${c} = ${this.expr(st.from, inner)}; ${c} < ${this.expr(st.to, inner)}; ${c}++) {`);
        for (const x of st.body) this.stmt(x, inner, depth + 1, out);
        out.push(`${pad}}`);
        return;
      }
      case 'comment':
        out.push(...printComment(st.text, pad, false));
        return;
      default:
        assertNever(st);
    }
  }

  decl(d: Decl, out: string[]): void {
    switch (d.kind) {
      case 'fn': {
        if (d.doc) out.push(...printComment(d.doc, '', false));
        const scope: Scope = { vars: new Map(d.params.map((p) => [p.name, p.type])), parent: this.globals };
        out.push(`function ${checkName(d.name)}(${d.params.map((p) => checkName(p.name)).join(', ')}) {`);
        for (const st of d.body) this.stmt(st, scope, 1, out);
        out.push('}');
        return;
      }
      case 'const':
        if (d.doc) out.push(...printComment(d.doc, '', false));
        out.push(`const ${checkName(d.name)} = ${this.expr(d.value, this.globals)};`);
        return;
      case 'private':
        out.push(`let ${checkName(d.name)} = ${d.type.kind === 'scalar' ? '0' : 'null'};`);
        return;
      case 'struct':
        out.push(`// struct ${d.name} { ${d.fields.map((f) => f.name).join(', ')} }`);
        return;
      case 'comment':
        out.push(...printComment(d.text, '', false));
        return;
      case 'binding':
        throw new Error('JavaScript output needs the values inlined (compile with values: "inline")');
      case 'table': {
        const n = checkName(d.name);
        if (d.data.length === 0) throw new Error(`the table ${n} has no words (the live module reads them from the values buffer)`);
        const lines = tableLines(d.data);
        out.push(`const ${n}Table = new Float32Array([`, ...lines.map((l, i) => `  ${l}${i < lines.length - 1 ? ',' : ''}`), ']);');
        out.push(`function ${n}(i) {`, `  const k = 4 * i;`, `  return [${n}Table[k] ?? 0, ${n}Table[k + 1] ?? 0, ${n}Table[k + 2] ?? 0, ${n}Table[k + 3] ?? 0];`, '}');
        return;
      }
      case 'gridTexture': {
        const n = checkName(d.name);
        out.push(`// An imported mesh's distance grid: set ${n}Grid.size ([x, y, z] texels) and ${n}Grid.data (a Uint8Array, x fastest)`);
        out.push(`// before calling; ${n}(uvw) filters it as a GPU does (trilinear between texel centres, clamped to the edge).`);
        out.push(`const ${n}Grid = { size: [1, 1, 1], data: new Uint8Array([255]) };`);
        out.push(`function ${n}(uvw) {`, `  return $sampleGrid(${n}Grid, uvw);`, '}');
        return;
      }
      default:
        assertNever(d);
    }
  }

  module(exports: readonly string[]): string {
    const out: string[] = [runtime, sizedRuntime];
    for (const d of this.m.decls) {
      this.decl(d, out);
      out.push('');
    }
    const present = [...exports.filter((x) => this.fns.has(x)), ...this.grids];
    if (present.length) out.push(`export { ${present.join(', ')} };`);
    return `${out.join('\n')}\n`;
  }
}

/**
 * Prints a module (values inlined) as an ES module exporting the functions
 * named in `exports` (default: sceneDistance and sceneSample, where present).
 */
export function printJs(m: Module, exports: readonly string[] = ['sceneDistance', 'sceneSample']): string {
  return new JsPrinter(m).module(exports);
}
