import { describe, expect, it } from 'vitest';
import {
  add, assign, call, construct, div, float, fnDecl, ident, if_, int, intrinsic, let_, lt, member, module, mul, neg,
  param, printWgsl, printWgslExpr, requirement, ret, structDecl, sub, types as t, update, var_, vec3, constDecl,
  RequirementSet, orderRequirements,
} from '../../src/ast/index.ts';
import { tintErrors } from '../helpers/gpu.ts';

const a = ident('a');
const b = ident('b');
const c = ident('c');

describe('printWgslExpr', () => {
  it('adds parentheses only where precedence needs them', () => {
    expect(printWgslExpr(mul(add(a, b), c))).toBe('(a + b) * c');
    expect(printWgslExpr(add(a, mul(b, c)))).toBe('a + b * c');
    expect(printWgslExpr(sub(a, sub(b, c)))).toBe('a - (b - c)');
    expect(printWgslExpr(sub(sub(a, b), c))).toBe('a - b - c');
    expect(printWgslExpr(div(a, mul(b, c)))).toBe('a / (b * c)');
    expect(printWgslExpr(neg(add(a, b)))).toBe('-(a + b)');
    expect(printWgslExpr(neg(float(-1)))).toBe('-(-1.0)');
    expect(printWgslExpr(member(add(a, b), 'x'))).toBe('(a + b).x');
  });

  it('spells literals so WGSL reads them with the intended type', () => {
    expect(printWgslExpr(float(1))).toBe('1.0');
    expect(printWgslExpr(float(0.25))).toBe('0.25');
    expect(printWgslExpr(float(1e-7))).toBe('1e-7');
    expect(printWgslExpr(int(3, true))).toBe('3u');
    expect(() => float(Number.NaN)).toThrow(/finite/);
  });

  it('reorders select arguments from (cond, ifTrue, ifFalse) to WGSL order', () => {
    expect(printWgslExpr(intrinsic('select', lt(a, b), a, b))).toBe('select(b, a, a < b)');
  });
});

describe('printWgsl', () => {
  const m = module([
    structDecl('Pair', [{ name: 'x', type: t.f32 }, { name: 'y', type: t.f32 }]),
    constDecl('scale', t.f32, float(2), 'A constant.'),
    fnDecl('f', [param('p', t.vec3f)], t.f32, [
      let_('q', t.vec3f, mul(ident('p'), ident('scale'))),
      var_('d', t.f32, intrinsic('length', ident('q'))),
      if_(lt(ident('d'), float(0)), [assign(ident('d'), neg(ident('d')))], [assign(ident('d'), add(ident('d'), float(1)))]),
      ret(ident('d')),
    ], 'Doc line.'),
    fnDecl('g', [], t.f32, [ret(call('f', vec3(float(1), float(0), float(0))))]),
  ]);

  it('prints readable, indented code', () => {
    expect(printWgsl(m)).toBe(`struct Pair {
  x: f32,
  y: f32,
}

// A constant.
const scale: f32 = 2.0;

// Doc line.
fn f(p: vec3f) -> f32 {
  let q = p * scale;
  var d: f32 = length(q);
  if (d < 0.0) {
    d = -d;
  } else {
    d = d + 1.0;
  }
  return d;
}

fn g() -> f32 {
  return f(vec3f(1.0, 0.0, 0.0));
}
`);
  });

  it('prints code that Tint accepts', async () => {
    expect(await tintErrors(printWgsl(m))).toEqual([]);
  });

  it('prints matrices, constructors and structs Tint accepts', async () => {
    const code = printWgsl(module([
      fnDecl('h', [param('p', t.vec3f)], t.vec3f, [
        let_('m', t.mat3, construct(t.mat3, vec3(float(1), float(0), float(0)), vec3(float(0), float(1), float(0)), vec3(float(0), float(0), float(1)))),
        ret(mul(ident('m'), sub(ident('p'), vec3(float(-1))))),
      ]),
    ]));
    expect(await tintErrors(code)).toEqual([]);
  });
});

describe('factory', () => {
  it('builds frozen nodes; update returns the same node when nothing changes', () => {
    const e = add(a, b);
    expect(Object.isFrozen(e)).toBe(true);
    expect(update(e, { left: a })).toBe(e);
    const changed = update(e, { left: c });
    expect(changed).not.toBe(e);
    expect(printWgslExpr(changed)).toBe('c + b');
    expect(printWgslExpr(e)).toBe('a + b');
  });
});

describe('requirements', () => {
  const base = requirement('Base', [], () => [structDecl('Base', [{ name: 'v', type: t.f32 }])]);
  const mid = requirement('mid', [base], () => []);
  const top = requirement('top', [mid, base], () => []);

  it('orders dependencies first and emits each once', () => {
    expect(orderRequirements([top, base, mid]).map((r) => r.name)).toEqual(['Base', 'mid', 'top']);
    const set = new RequirementSet();
    set.add(top);
    set.add(top);
    set.add(base);
    expect(set.ordered().map((r) => r.name)).toEqual(['Base', 'mid', 'top']);
  });

  it('refuses two different requirements with one name and reports cycles', () => {
    const set = new RequirementSet();
    set.add(base);
    expect(() => set.add(requirement('Base', [], () => []))).toThrow(/two different/);
    // Requirements are frozen when declared, so a cycle can only be built through a getter.
    const loop = { name: 'loop', build: () => [], get deps() { return [loop]; } };
    expect(() => orderRequirements([loop])).toThrow(/cycle: loop -> loop/);
  });
});
