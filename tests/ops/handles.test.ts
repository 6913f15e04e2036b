/**
 * Parameter handles sit where they say: on the surface they move (checked on
 * the CPU references, which the GPU tests prove equal to the generated code),
 * and a handle dragged to a point reads back the value that put it there.
 */
import { describe, expect, it } from 'vitest';
import {
  defaultParams, expandHandles, getModifier, getOp, handleCurrent, handlePoint, handleValue, isModifierKind, isOpKind, modifierHandles, opHandles,
  opKinds, type DeclaredHandle, type HandleDecl, type ParamDecl, type ParamValues,
} from '../../src/ops/index.ts';
import { primitives3d } from '../reference/primitives3d.ts';
import { shapes2d } from '../reference/shapes2d.ts';
import type { V2, V3 } from '../reference/vec.ts';

/** The defaults, and each length and vec3 a little larger, each angle a little wider (within the limits). */
function parameterSets(decls: readonly ParamDecl[]): ParamValues[] {
  const d = defaultParams({ params: decls });
  const grown: Record<string, ParamValues[string]> = { ...d };
  for (const p of decls) {
    if (p.type === 'float') {
      const g = p.unit === 'degrees' ? p.default + 7 : p.default * 1.15;
      grown[p.name] = Math.min(p.max ?? Infinity, Math.max(p.min ?? -Infinity, g));
    } else if (p.type === 'vec3') {
      grown[p.name] = p.default.map((x, i) => x * 1.15 + (p.unit === 'length' && p.name.length === 1 ? 0.03 * i : 0));
    }
  }
  return [d, grown];
}

function declFor(decls: readonly ParamDecl[], h: HandleDecl): ParamDecl | undefined {
  return decls.find((p) => p.name === h.param);
}

describe('parameter handles', () => {
  it('are declared only for known ops and write parameters of the right type', () => {
    const check = (kind: string, decls: readonly ParamDecl[], handles: readonly DeclaredHandle[]) => {
      for (const h of expandHandles(handles, defaultParams({ params: decls }))) {
        const decl = declFor(decls, h);
        expect(decl, `${kind}: no parameter "${h.param}"`).toBeDefined();
        const wantVec = h.type === 'point' || (h.type === 'linear' && h.component !== undefined);
        expect(decl!.type, `${kind}.${h.param}`).toBe(h.type === 'point' && h.item !== undefined ? 'points' : wantVec ? 'vec3' : 'float');
      }
    };
    for (const [kind, hs] of Object.entries(opHandles)) {
      expect(isOpKind(kind), kind).toBe(true);
      check(kind, getOp(kind).params, hs);
    }
    for (const [kind, hs] of Object.entries(modifierHandles)) {
      expect(isModifierKind(kind), kind).toBe(true);
      check(kind, getModifier(kind).params, hs);
    }
  });

  it('exist for every primitive with a size', () => {
    const sized = opKinds.filter((k) => {
      const op = getOp(k);
      return op.category !== 'combiner' && op.params.some((p) => (p.type === 'float' && p.unit === 'length') || p.type === 'vec3');
    });
    expect(sized.length).toBeGreaterThan(45);
    expect(sized.filter((k) => !(opHandles[k]?.length))).toEqual([]);
  });

  it('sit on the surface they move', () => {
    const off: string[] = [];
    for (const [kind, hs] of Object.entries(opHandles)) {
      const op = getOp(kind);
      if (op.category === 'combiner') continue;
      const ref3 = primitives3d[kind], ref2 = shapes2d[kind];
      const f = ref3 ?? ((p: V3, q: ParamValues) => ref2!([p[0], p[1]] as V2, q));
      expect(ref3 ?? ref2, kind).toBeDefined();
      parameterSets(op.params).forEach((params, set) => {
        for (const h of expandHandles(hs, params)) {
          if (h.onSurface === false) continue;
          const at = handlePoint(h, params) as V3;
          const d = f(at, params);
          if (!(Math.abs(d) < 1e-4)) off.push(`${kind}.${h.param}${h.type === 'linear' && h.component !== undefined ? `[${h.component}]` : ''} (set ${set}) at ${at.map((x) => x.toFixed(3))}: distance ${d.toFixed(5)}`);
        }
      });
    }
    expect(off).toEqual([]);
  });

  it('read back the value that placed them', () => {
    const all: [string, readonly ParamDecl[], readonly DeclaredHandle[]][] = [
      ...Object.entries(opHandles).map(([k, hs]) => [k, getOp(k).params, hs] as [string, readonly ParamDecl[], readonly DeclaredHandle[]]),
      ...Object.entries(modifierHandles).map(([k, hs]) => [k, getModifier(k).params, hs] as [string, readonly ParamDecl[], readonly DeclaredHandle[]]),
    ];
    for (const [kind, decls, hs] of all) {
      for (const params of parameterSets(decls)) {
        for (const h of expandHandles(hs, params)) {
          const back = handleValue(h, params, handlePoint(h, params));
          const want = handleCurrent(h, params);
          if (typeof want === 'number') expect(back as number, `${kind}.${h.param}`).toBeCloseTo(want, 9);
          else expect(back, `${kind}.${h.param}`).toEqual(want);
        }
      }
    }
  });

  it('move linearly: dragging a sphere handle 0.2 further out adds 0.2 to the radius', () => {
    const h = opHandles.sphere![0]! as HandleDecl;
    const params = { radius: 0.5 };
    const k = 1 / Math.sqrt(3);
    handlePoint(h, params).forEach((x, i) => expect(x).toBeCloseTo(i === 2 ? -0.5 * k : 0.5 * k, 12));
    // Off the line, the nearest point along it counts: (0.1, -0.2, -0.1) is at right angles to (1, 1, -1).
    expect(handleValue(h, params, [0.7 * k + 0.1, 0.7 * k - 0.2, -0.7 * k - 0.1])).toBeCloseTo(0.7, 12);
  });
});
