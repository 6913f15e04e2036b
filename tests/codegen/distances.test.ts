/**
 * The generated code computes the right numbers: scenes run on SwiftShader
 * (in Chromium) and are compared with the formulas written out in JS.
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues, PRUNE_MIN } from '../../src/codegen/index.ts';
import type { SceneDocument } from '../../src/scene/index.ts';
import { evaluateNodes, evaluateScene } from '../helpers/gpu.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { rng } from '../ops/cases.ts';
import { smin } from '../reference/combiners.ts';

type V = [number, number, number];
const len = (v: readonly number[]) => Math.hypot(...v);
const sub = (a: V, b: V): V => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

const points: V[] = [
  [0, 0, 0], [1, 0, 0], [0.3, 0.9, -0.2], [-1.2, 0.4, 0.7], [2, -1, 0.5], [0.1, 0.1, 0.1], [0, 3, 0], [-0.5, -0.5, -0.5],
];

async function distances(doc: SceneDocument, inline = false) {
  const c = compileScene(doc, { values: inline ? 'inline' : 'buffer' });
  return evaluateScene(c.wgsl, packValues(doc, c.layout), points);
}

const single = (spec: Omit<NodeSpec, 'id'>) => makeDoc({ kind: 'union', id: 'n1', children: [{ ...spec, id: 'n2' }] });

const references: [string, Omit<NodeSpec, 'id'>, (p: V) => number][] = [
  ['sphere', { kind: 'sphere', params: { radius: 0.7 } }, (p) => len(p) - 0.7],
  ['box', { kind: 'box', params: { halfExtents: [0.5, 0.3, 0.8] } }, (p) => {
    const q = [Math.abs(p[0]) - 0.5, Math.abs(p[1]) - 0.3, Math.abs(p[2]) - 0.8];
    return len(q.map((x) => Math.max(x, 0))) + Math.min(Math.max(...q), 0);
  }],
  ['round box', { kind: 'roundBox', params: { halfExtents: [0.5, 0.5, 0.5], radius: 0.1 } }, (p) => {
    const q = p.map((x) => Math.abs(x) - 0.4);
    return len(q.map((x) => Math.max(x, 0))) + Math.min(Math.max(...q), 0) - 0.1;
  }],
  ['torus', { kind: 'torus', params: { majorRadius: 0.6, minorRadius: 0.2 } }, (p) => Math.hypot(Math.hypot(p[0], p[2]) - 0.6, p[1]) - 0.2],
  ['capsule', { kind: 'capsule', params: { a: [0, -0.5, 0], b: [0.5, 0.5, 0], radius: 0.2 } }, (p) => {
    const a: V = [0, -0.5, 0], ba: V = [0.5, 1, 0], pa = sub(p, a);
    const h = Math.min(1, Math.max(0, (pa[0] * ba[0] + pa[1] * ba[1]) / (ba[0] ** 2 + ba[1] ** 2)));
    return len(sub(pa, [ba[0] * h, ba[1] * h, 0])) - 0.2;
  }],
  ['cylinder', { kind: 'cylinder', params: { radius: 0.4, halfHeight: 0.6 } }, (p) => {
    const d = [Math.abs(Math.hypot(p[0], p[2])) - 0.4, Math.abs(p[1]) - 0.6];
    return Math.min(Math.max(d[0]!, d[1]!), 0) + Math.hypot(Math.max(d[0]!, 0), Math.max(d[1]!, 0));
  }],
  ['plane', { kind: 'plane', params: { normal: [0, 2, 0], height: 0.25 } }, (p) => p[1] - 0.25],
];

describe('primitive distances on the GPU match the formulas', () => {
  for (const [name, spec, f] of references) {
    it(name, async () => {
      const got = await distances(single(spec));
      got.forEach((s, i) => expect(s.d, `at ${points[i]}`).toBeCloseTo(f(points[i]!), 4));
    });
  }
});

describe('transforms', () => {
  it('moves, rotates and scales with the distance corrected for scale', async () => {
    const doc = single({ kind: 'box', params: { halfExtents: [1, 0.2, 0.2] }, position: [0.5, 0, 0], rotation: [0, 0, 90], scale: 2 });
    const got = await distances(doc);
    // The long axis turns from X to Y; the box doubles in size.
    const ref = (p: V) => {
      const l = sub(p, [0.5, 0, 0]);
      const q = [Math.abs(l[0]) - 0.4, Math.abs(l[1]) - 2, Math.abs(l[2]) - 0.4];
      return len(q.map((x) => Math.max(x, 0))) + Math.min(Math.max(...q), 0);
    };
    got.forEach((s, i) => expect(s.d, `at ${points[i]}`).toBeCloseTo(ref(points[i]!), 4));
  });

  it('gives the same numbers with values inlined as constants', async () => {
    const doc = single({ kind: 'torus', position: [0.2, -0.1, 0.3], rotation: [30, 10, -20], scale: 1.3 });
    const a = await distances(doc);
    const b = await distances(doc, true);
    a.forEach((s, i) => expect(b[i]!.d).toBeCloseTo(s.d, 5));
  });
});

describe('combiners', () => {
  const two = (kind: NodeSpec['kind'], k?: number) => makeDoc({
    kind, id: 'n1', params: k === undefined ? {} : { k }, children: [
      { kind: 'sphere', id: 'n2', params: { radius: 0.5 }, position: [-0.3, 0, 0], color: [1, 0, 0], roughness: 0.1, metalness: 1 },
      { kind: 'sphere', id: 'n3', params: { radius: 0.5 }, position: [0.3, 0, 0], color: [0, 0, 1], roughness: 0.9 },
    ],
  });
  const da = (p: V) => len(sub(p, [-0.3, 0, 0])) - 0.5;
  const db = (p: V) => len(sub(p, [0.3, 0, 0])) - 0.5;
  const smin = (a: number, b: number, k: number) => {
    const h = 1 - Math.min(Math.abs(a - b) / (4 * k), 1);
    return Math.min(a, b) - h * h * k;
  };

  it('union, intersection and subtraction', async () => {
    const u = await distances(two('union'));
    const x = await distances(two('intersection'));
    const s = await distances(two('subtraction'));
    points.forEach((p, i) => {
      expect(u[i]!.d).toBeCloseTo(Math.min(da(p), db(p)), 4);
      expect(x[i]!.d).toBeCloseTo(Math.max(da(p), db(p)), 4);
      expect(s[i]!.d).toBeCloseTo(Math.max(da(p), -db(p)), 4);
    });
  });

  it('smooth union: k is the blend thickness, colours blend with the same weight', async () => {
    const k = 0.3;
    const doc = two('smoothUnion', k);
    const got = await distances(doc);
    points.forEach((p, i) => expect(got[i]!.d).toBeCloseTo(smin(da(p), db(p), k), 4));
    // Midway between equal shapes the blend digs exactly k below both and mixes the colours half and half.
    const c = compileScene(doc);
    const [mid] = await evaluateScene(c.wgsl, packValues(doc, c.layout), [[0, 0, 0]]);
    expect(mid!.d).toBeCloseTo(da([0, 0, 0]) - k, 4);
    expect(mid!.color[0]).toBeCloseTo(0.5, 3);
    expect(mid!.color[2]).toBeCloseTo(0.5, 3);
    // The finish blends with the same weight: half the polished metal, half the rough paint.
    expect(mid!.finish[0]).toBeCloseTo(0.5, 3);
    expect(mid!.finish[1]).toBeCloseTo(0.5, 3);
    // Away from the seam each side keeps its own, in both value sources.
    const narrow = two('smoothUnion', 0.05);
    for (const values of ['buffer', 'inline'] as const) {
      const cc = compileScene(narrow, { values });
      const [left, right] = await evaluateScene(cc.wgsl, packValues(narrow, cc.layout), [[-0.9, 0, 0], [0.9, 0, 0]]);
      expect(left!.finish[0]).toBeCloseTo(0.1, 3);
      expect(left!.finish[1]).toBeCloseTo(1, 3);
      expect(right!.finish[0]).toBeCloseTo(0.9, 3);
      expect(right!.finish[1]).toBeCloseTo(0, 3);
    }
  });

  it('smooth intersection and subtraction', async () => {
    const k = 0.2;
    const x = await distances(two('smoothIntersection', k));
    const s = await distances(two('smoothSubtraction', k));
    points.forEach((p, i) => {
      expect(x[i]!.d).toBeCloseTo(-smin(-da(p), -db(p), k), 4);
      expect(s[i]!.d).toBeCloseTo(-smin(-da(p), db(p), k), 4);
    });
  });

  it('hard union reports the nearer primitive\'s id and colour', async () => {
    const doc = two('union');
    const c = compileScene(doc);
    const [left, right] = await evaluateScene(c.wgsl, packValues(doc, c.layout), [[-1, 0, 0], [1, 0, 0]]);
    expect(c.pickIds[left!.id - 1]).toBe('n2');
    expect(left!.color).toEqual([1, 0, 0]);
    expect(c.pickIds[right!.id - 1]).toBe('n3');
    // A hard union takes the whole sample, finish included; a default finish is 0.5 rough, not metal.
    expect(left!.finish[0]).toBeCloseTo(0.1, 5);
    expect(right!.finish[0]).toBeCloseTo(0.9, 5);
    const plain = makeDoc({ kind: 'sphere', id: 'n1' });
    const pc = compileScene(plain);
    const [p0] = await evaluateScene(pc.wgsl, packValues(plain, pc.layout), [[0, 0, 0]]);
    expect(p0!.finish).toEqual([0.5, 0]);
  });
});

describe('region pruning', () => {
  it('a pruned union gives the distance, colour and id of the whole fold, inside its grid and out', async () => {
    const kinds: NodeSpec['kind'][] = ['sphere', 'box', 'torus', 'cylinder', 'octahedron', 'roundBox'];
    const r = rng(11);
    const children: NodeSpec[] = [{ kind: 'plane', id: 'ground', position: [0, -1.5, 0] }];
    for (let i = 0; i < 2 * PRUNE_MIN; i++) {
      children.push({
        kind: kinds[i % kinds.length]!, id: `c${i}`, position: [r() * 8 - 4, r() * 2 - 1, r() * 8 - 4],
        rotation: [r() * 90, r() * 90, 0], scale: 0.5 + r() * 0.5, color: [r(), r(), r()],
      });
    }
    // A subtree child (smooth union) and a rotated, scaled union frame above them all.
    children.push({ kind: 'smoothUnion', id: 'blob', position: [1, 1, 1], children: [
      { kind: 'sphere', id: 'b1', position: [-0.3, 0, 0] }, { kind: 'sphere', id: 'b2', position: [0.3, 0, 0] }] });
    const doc = makeDoc({ kind: 'union', id: 'n1', rotation: [0, 20, 0], scale: 1.2, children });
    const live = compileScene(doc);
    expect(live.wgsl).toContain('cellTable');
    const exported = compileScene(doc, { values: 'inline' });
    expect(exported.wgsl).not.toContain('cellTable');
    const pts = Array.from({ length: 512 }, () => [r() * 14 - 7, r() * 6 - 3, r() * 14 - 7] as V);
    const values = packValues(doc, live.layout);
    const [a, b] = [await evaluateScene(live.wgsl, values, pts), await evaluateScene(exported.wgsl, new Float32Array(4), pts)];
    a.forEach((s, i) => {
      expect(s.d, `at ${pts[i]}`).toBeCloseTo(b[i]!.d, 4);
      expect(s.id, `at ${pts[i]}`).toBe(b[i]!.id);
      s.color.forEach((c, k) => expect(c).toBeCloseTo(b[i]!.color[k]!, 5));
    });
  });
});

describe('smooth kernels are normalised', () => {
  it('every kernel drops by exactly k where two shapes coincide', async () => {
    const kernels = ['quadratic', 'cubic', 'quartic', 'exponential', 'root', 'circular', 'circularGeometric'];
    const k = 0.2;
    // Where a = b the smooth minimum drops by k, so the blend of a sphere with itself is the sphere grown by k.
    const doc = makeDoc({ kind: 'union', id: 'n1', children: kernels.map((kernel, i) => ({
      kind: 'smoothUnion', id: `s${i}`, params: { k, kernel }, position: [i * 3, 0, 0],
      children: [{ kind: 'sphere', id: `a${i}`, params: { radius: 0.5 } }, { kind: 'sphere', id: `b${i}`, params: { radius: 0.5 } }],
    })) });
    const c = compileScene(doc, { nodeEntries: true });
    const r = rng(3);
    const pts = kernels.map(() => Array.from({ length: 64 }, () => [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1]));
    const calls = kernels.map((_, i) => ({ fn: c.nodeEntries.get(`s${i}`)!, dim: 3 as const }));
    const shifted = pts.map((ps, i) => ps.map((p) => [p[0]! + i * 3, p[1]!, p[2]!]));
    const got = await evaluateNodes(c.wgsl, packValues(doc, c.layout), calls, shifted);
    kernels.forEach((kernel, i) => got[i]!.forEach((s, j) => {
      const d = Math.hypot(...pts[i]![j]!) - 0.5;
      if (kernel !== 'circularGeometric') expect(s.d, `${kernel} at ${pts[i]![j]}`).toBeCloseTo(d - k, 4);
    }));
    // The circular-geometric kernel is not a function of a - b alone: where a = b = 0 it drops by √2 k (Quilez's normalisation).
    const onSurface = [[0.5, 0, 0], [0, 0.5, 0], [0, 0, -0.5], [0.3, 0.4, 0]].map((p) => [p[0]! + 18, p[1]!, p[2]!]);
    const [geo] = await evaluateNodes(c.wgsl, packValues(doc, c.layout), [calls[6]!], [onSurface]);
    geo!.forEach((s) => expect(s.d).toBeCloseTo(-Math.SQRT2 * k, 4));
  });

  it('every kernel crosses zero where a = b = k, as Quilez publishes them', async () => {
    // Two planes x = 0 and y = 0 in a smooth union: at (k, k, 0) both children are k, and every normalised kernel gives 0.
    const kernels = ['quadratic', 'cubic', 'quartic', 'exponential', 'root', 'circular', 'circularGeometric'];
    const k = 0.25;
    const doc = makeDoc({ kind: 'union', id: 'n1', children: kernels.map((kernel, i) => ({
      kind: 'smoothUnion', id: `s${i}`, params: { k, kernel }, position: [0, 0, i * 10],
      children: [{ kind: 'plane', id: `a${i}`, params: { normal: [1, 0, 0], height: 0 } }, { kind: 'plane', id: `b${i}`, params: { normal: [0, 1, 0], height: 0 } }],
    })) });
    const c = compileScene(doc, { nodeEntries: true });
    const calls = kernels.map((_, i) => ({ fn: c.nodeEntries.get(`s${i}`)!, dim: 3 as const }));
    const got = await evaluateNodes(c.wgsl, packValues(doc, c.layout), calls, kernels.map((_, i) => [[k, k, i * 10], [2 * k, k, i * 10]]));
    kernels.forEach((kernel, i) => {
      expect(got[i]![0]!.d, `${kernel} at a = b = k`).toBeCloseTo(0, 5);
      // And it agrees with the reference form away from the crossing.
      expect(got[i]![1]!.d, `${kernel} at a = 2k, b = k`).toBeCloseTo(smin[kernel]!(2 * k, k, k).d, 5);
    });
  });
});
