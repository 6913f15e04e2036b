/**
 * Groups: children of one combiner that share a signature are evaluated by one
 * function, their number is a value, and the fold order is defined by the
 * groups (codegen/plan.ts).
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues, prepareScene, PRUNE_MIN, STATIC_MAX, structureKey } from '../../src/codegen/index.ts';
import { addNode, deleteNode, duplicateNodes, makeNode, setTransform, type EditResult, type SceneDocument } from '../../src/scene/index.ts';
import { evaluateScene } from '../helpers/gpu.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { smin } from '../reference/combiners.ts';
import { primitives3d } from '../reference/primitives3d.ts';
import { rng } from '../ops/cases.ts';

type V = [number, number, number];
const ok = (r: EditResult): SceneDocument => {
  if (!r.ok) throw new Error(r.error);
  return r.doc;
};
/** The module without the line that sizes its values array (the one thing the number of nodes may change). */
const code = (wgsl: string) => wgsl.replace(/array<vec4f, \d+>/, 'array<vec4f, N>');

function field(n: number, kind: 'union' | 'smoothUnion' = 'union'): SceneDocument {
  const r = rng(n);
  const children: NodeSpec[] = [{ kind: 'box', id: 'b0', position: [0, -1, 0] }];
  for (let i = 0; i < n; i++) children.push({ kind: 'sphere', id: `s${i}`, position: [r() * 6 - 3, r() * 2, r() * 6 - 3], params: { radius: 0.2 + 0.3 * r() }, color: [r(), r(), r()] });
  return makeDoc({ kind: 'union', id: 'root', children: [{ kind, id: 'g', children }] });
}

async function sameField(a: { wgsl: string; values: Float32Array }, b: { wgsl: string; values: Float32Array }, points: V[]): Promise<void> {
  const [x, y] = [await evaluateScene(a.wgsl, a.values, points), await evaluateScene(b.wgsl, b.values, points)];
  x.forEach((s, i) => {
    expect(s.d, `at ${points[i]}`).toBeCloseTo(y[i]!.d, 5);
    expect(s.id, `at ${points[i]}`).toBe(y[i]!.id);
    s.color.forEach((c, k) => expect(c).toBeCloseTo(y[i]!.color[k]!, 5));
  });
}

const randomPoints = (seed: number, count = 128): V[] => {
  const r = rng(seed);
  return Array.from({ length: count }, () => [r() * 8 - 4, r() * 4 - 1.5, r() * 8 - 4] as V);
};

describe('groups of one signature', () => {
  it('share one function, so the module does not grow with their number', () => {
    // Up to STATIC_MAX members get static slots (and a union of PRUNE_MIN is pruned): past that, nothing changes.
    const base = compileScene(field(30));
    for (const n of [3, 300, 3000]) expect(structureKey(field(n))).toBe(base.shape);
    for (const n of [300, 3000]) expect(code(compileScene(field(n)).wgsl)).toBe(code(base.wgsl));
    expect(base.wgsl.match(/fn sphere_\d+_d\(/g)).toHaveLength(1);
    expect(compileScene(field(3)).wgsl.match(/fn sphere_\d+_d\(/g)).toHaveLength(1);
  });

  // A smooth union of PRUNE_MIN children or more is an ordered fold pruned by region (one loop over
  // its cell's list in document order): reaching that size builds once; past it, as below it, edits do not.
  const cases: [string, 'union' | 'smoothUnion', number, number][] = [
    ['union', 'union', 4, 4 + STATIC_MAX + 6],
    ['smoothUnion', 'smoothUnion', 4, PRUNE_MIN - 2],
    ['smoothUnion of PRUNE_MIN children or more', 'smoothUnion', PRUNE_MIN + 4, PRUNE_MIN + 10],
  ];
  for (const [label, kind, size, grown] of cases) {
    it(`in a ${label}: adding, duplicating and deleting members keep the program and draw what a fresh compile draws`, async () => {
      const base = field(size, kind);
      const program = compileScene(base);
      const edits: [string, SceneDocument][] = [
        ['an added sphere', ok(addNode(base, 'g', { ...makeNode(base, 'sphere'), transform: { position: [1, 0.5, 1], rotation: [0, 0, 0], scale: 1 } }))],
        ['a duplicated sphere, moved', ok(setTransform(ok(duplicateNodes(base, ['s1'])), 's1', { position: [-1, 0, 0] }))],
        ['a deleted sphere', ok(deleteNode(base, 's2'))],
        [`${grown - size} more spheres`, field(grown, kind)],
      ];
      for (const [what, doc] of edits) {
        const prepared = prepareScene(doc, program);
        expect(prepared.compiled, what).toBe(program);
        const fresh = compileScene(doc);
        await sameField({ wgsl: program.wgsl, values: prepared.values }, { wgsl: fresh.wgsl, values: packValues(doc, fresh.layout) }, randomPoints(what.length));
      }
    });
  }

  it('outgrowing the values array builds a program with more room, of the same shape', () => {
    const small = compileScene(field(3));
    const doc = field(3000);
    const prepared = prepareScene(doc, small);
    expect(prepared.compiled).not.toBe(small);
    expect(prepared.compiled.shape).toBe(small.shape);
    expect(prepared.compiled.layout.slotCount).toBeGreaterThan(small.layout.slotCount);
    expect(prepared.values.length / 4).toBeLessThanOrEqual(prepared.compiled.layout.slotCount);
  });
});

describe('frames composed on the CPU', () => {
  it('a combiner moved, turned and scaled keeps its blend: its lengths are scaled with its frame, its counts are not', async () => {
    const pair = (kind: NodeSpec['kind'], id: string, params: Record<string, number>): NodeSpec => ({
      kind, id, params, position: [0, 0, 0], rotation: [10, 35, 0], scale: 1.7, children: [
        { kind: 'sphere', id: `${id}a`, position: [-0.25, 0, 0], params: { radius: 0.35 } },
        { kind: 'box', id: `${id}b`, position: [0.25, 0.05, 0], params: { halfExtents: [0.3, 0.3, 0.3] } },
      ],
    });
    const doc = makeDoc({ kind: 'union', id: 'root', scale: 0.8, position: [0.1, 0.2, 0], children: [
      { ...pair('smoothUnion', 's', { k: 0.2 }), position: [-2, 0, 0] },
      pair('chamferUnion', 'c', { r: 0.15 }),
      { ...pair('stairsUnion', 't', { r: 0.2, steps: 3 }), position: [2, 0, 0] },
    ] });
    const live = compileScene(doc);
    const exported = compileScene(doc, { values: 'inline' });
    // Points where the two children meet, in each pair's blend.
    const r = rng(21);
    const points = [-2, 0, 2].flatMap((x0) => Array.from({ length: 40 }, () => [x0 * 0.8 + 0.1 + (r() - 0.5) * 0.6, 0.2 + (r() - 0.5) * 0.8, (r() - 0.5) * 0.8] as V));
    const [a, b] = [await evaluateScene(live.wgsl, packValues(doc, live.layout), points), await evaluateScene(exported.wgsl, new Float32Array(4), points)];
    a.forEach((s, i) => expect(s.d, `at ${points[i]}`).toBeCloseTo(b[i]!.d, 4));
  });
});

describe('fold order', () => {
  const spec = (kind: NodeSpec['kind'], order: string[]): NodeSpec => {
    const kids: Record<string, NodeSpec> = {
      a: { kind: 'sphere', id: 'a', position: [-0.3, 0, 0], params: { radius: 0.5 }, color: [1, 0, 0] },
      b: { kind: 'box', id: 'b', position: [0.2, 0.1, 0], params: { halfExtents: [0.4, 0.4, 0.4] }, color: [0, 1, 0] },
      c: { kind: 'sphere', id: 'c', position: [0.3, -0.2, 0.1], params: { radius: 0.45 }, color: [0, 0, 1] },
      d: { kind: 'box', id: 'd', position: [0, 0.4, -0.2], params: { halfExtents: [0.3, 0.2, 0.3] }, color: [1, 1, 0] },
    };
    return { kind, id: 'root', params: kind.startsWith('smooth') ? { k: 0.3 } : {}, children: order.map((k) => kids[k]!) };
  };

  for (const kind of ['union', 'intersection', 'subtraction'] as const) {
    it(`${kind}: the children's order does not change the field (the subtraction's first child stays first)`, async () => {
      const first = makeDoc(spec(kind, ['a', 'b', 'c', 'd']));
      const shuffled = makeDoc(spec(kind, ['a', 'd', 'c', 'b']));
      expect(structureKey(shuffled)).toBe(structureKey(first));
      const c1 = compileScene(first), c2 = compileScene(shuffled);
      const points = randomPoints(5).map((p) => p.map((x) => x / 3) as V);
      const [x, y] = [await evaluateScene(c1.wgsl, packValues(first, c1.layout), points), await evaluateScene(c2.wgsl, packValues(shuffled, c2.layout), points)];
      x.forEach((s, i) => expect(s.d).toBeCloseTo(y[i]!.d, 6));
    });
  }

  it('smooth union: the fold keeps document order exactly; consecutive children of one signature form one group', async () => {
    expect(structureKey(makeDoc(spec('smoothUnion', ['a', 'c', 'b', 'd'])))).toContain('[sphere*,box*]');
    expect(structureKey(makeDoc(spec('smoothUnion', ['a', 'b', 'c', 'd'])))).toContain('[sphere,box,sphere,box]');
    const doc = makeDoc(spec('smoothUnion', ['a', 'b', 'c', 'd']));
    const c = compileScene(doc);
    const points = randomPoints(9, 64).map((p) => p.map((x) => x / 3) as V);
    const got = await evaluateScene(c.wgsl, packValues(doc, c.layout), points);
    const sph = (p: V, at: V, radius: number) => primitives3d.sphere!([p[0] - at[0], p[1] - at[1], p[2] - at[2]], { radius });
    const box = (p: V, at: V, halfExtents: V) => primitives3d.box!([p[0] - at[0], p[1] - at[1], p[2] - at[2]], { halfExtents });
    points.forEach((p, i) => {
      const parts = [sph(p, [-0.3, 0, 0], 0.5), box(p, [0.2, 0.1, 0], [0.4, 0.4, 0.4]), sph(p, [0.3, -0.2, 0.1], 0.45), box(p, [0, 0.4, -0.2], [0.3, 0.2, 0.3])];
      const want = parts.slice(1).reduce((acc, d) => smin.quadratic!(acc, d, 0.3).d, parts[0]!);
      expect(got[i]!.d, `at ${p}`).toBeCloseTo(want, 5);
    });
  });

  it('a smooth union of many brushes of alternating kinds is one loop in document order: its module does not grow with them', async () => {
    const brushes = (n: number) => {
      const r = rng(n);
      const children = Array.from({ length: n }, (_, i): NodeSpec => (i % 2
        ? { kind: 'box', id: `c${i}`, position: [r() * 4 - 2, r(), r() * 4 - 2], params: { halfExtents: [0.2, 0.15, 0.2] } }
        : { kind: 'sphere', id: `c${i}`, position: [r() * 4 - 2, r(), r() * 4 - 2], params: { radius: 0.25 } }));
      return makeDoc({ kind: 'smoothUnion', id: 'clay', params: { k: 0.1 }, children });
    };
    const small = compileScene(brushes(16));
    expect(small.shape).toContain('[~box*,sphere*]');
    for (const n of [256, 1024]) expect(code(compileScene(brushes(n)).wgsl), `${n} brushes`).toBe(code(small.wgsl));
    // Below PRUNE_MIN, runs keep their own places, as before.
    expect(compileScene(brushes(PRUNE_MIN - 1)).shape).not.toContain('~');
    // The fold is the document's order, as a plain left fold over every brush computes it.
    const doc = brushes(64);
    const c = compileScene(doc);
    const points = randomPoints(4, 200).map((p) => [p[0] / 2, p[1] / 2 + 0.4, p[2] / 2] as V);
    const got = await evaluateScene(c.wgsl, packValues(doc, c.layout), points);
    const kids = doc.root.children;
    points.forEach((p, i) => {
      const parts = kids.map((k) => {
        const at = k.transform.position as V;
        const q: V = [p[0] - at[0], p[1] - at[1], p[2] - at[2]];
        return k.kind === 'box' ? primitives3d.box!(q, k.params) : primitives3d.sphere!(q, k.params);
      });
      const want = parts.slice(1).reduce((acc, d) => smin.quadratic!(acc, d, 0.1).d, parts[0]!);
      // Pruned, within 1e-4 of the whole fold near the surface (docs/performance.md).
      if (Math.abs(want) < 0.1) expect(Math.abs(got[i]!.d - want), `at ${p}`).toBeLessThan(1e-4);
    });
  });
});
