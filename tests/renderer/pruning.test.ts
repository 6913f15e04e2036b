/**
 * Region pruning changes no picture: every example, and random scenes built
 * to be pruned, drawn by the editor's raymarcher with the live module pruned
 * and unpruned, give the same pixels within the reference images' tolerance;
 * distances near the surfaces agree.
 */
import { latticeKinds } from '../../src/ops/primitives/tpms.ts';
import { describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import { getOp, opKinds, type OpKind } from '../../src/ops/index.ts';
import { validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { evaluateScene, renderPicture } from '../helpers/gpu.ts';
import { differingPixels, frameUniforms } from '../helpers/render.ts';
import { makeDoc, type NodeSpec } from '../helpers/scenes.ts';
import { randomParams, rng } from '../ops/cases.ts';

const W = 64, H = 48;
/** As the reference images: a pixel differs when a channel is off by more than 0.1; at most 2 % may. */
const TOLERANCE = 26;
const MAX_SHARE = 0.02;

const sameValues = (a: Float32Array, b: Float32Array) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));

async function compare(doc: SceneDocument, lit = true): Promise<{ differing: number; pruned: boolean }> {
  const pruned = compileScene(doc);
  const whole = compileScene(doc, { prune: false });
  const [va, vb] = [packValues(doc, pruned.layout), packValues(doc, whole.layout)];
  // An ordered fold (a smooth union) has the same code both ways: unpruned, its lists hold every child.
  if (pruned.wgsl === whole.wgsl && sameValues(va, vb)) return { differing: 0, pruned: false };
  const frame = frameUniforms(doc, W, H, lit ? {} : { shadows: false, ao: false });
  const a = await renderPicture(pruned.wgsl, va, frame, W, H);
  const b = await renderPicture(whole.wgsl, vb, frame, W, H);
  return { differing: differingPixels(a, b, TOLERANCE), pruned: true };
}

/**
 * Clay: one smooth union of many brushes of alternating kinds (so the fold
 * order matters and the groups interleave), some scaled and turned, a few
 * smooth-subtracted pairs among them, in a union with a ground plane.
 */
function brushes(seed: number, count = 48): SceneDocument {
  const r = rng(seed);
  const kinds: OpKind[] = ['sphere', 'box', 'roundBox', 'capsule', 'ellipsoid'];
  const children: NodeSpec[] = [];
  for (let i = 0; i < count; i++) {
    const kind = kinds[i % kinds.length]!;
    const at: [number, number, number] = [r() * 3 - 1.5, r() * 1.2, r() * 3 - 1.5];
    const style = { id: `b${i}`, position: at, rotation: [r() * 60, r() * 360, 0] as [number, number, number], scale: 0.25 + r() * 0.3, color: [r(), r(), r()] as [number, number, number] };
    if (i % 16 === 7) {
      children.push({ kind: 'smoothSubtraction', ...style, params: { k: 0.05 }, children: [
        { kind: 'sphere', id: `b${i}a`, params: { radius: 0.8 } }, { kind: 'box', id: `b${i}b`, position: [0.5, 0.4, 0], params: { halfExtents: [0.4, 0.4, 0.4] } }] });
    } else children.push({ kind, ...style, params: randomParams(getOp(kind).params, r) });
  }
  const clay: NodeSpec = { kind: 'smoothUnion', id: 'clay', params: { k: 0.08 + r() * 0.1 }, children };
  const doc = makeDoc({ kind: 'union', id: 'root', children: [{ kind: 'plane', id: 'ground', position: [0, -0.3, 0], color: [0.4, 0.4, 0.4] }, clay] });
  return { ...doc, camera: { ...doc.camera, position: [3, 2.5, 4], target: [0, 0.4, 0] } };
}

/** A union of many children of a few kinds (so it is pruned), some rotated and scaled, over a plane, with a subtree and a twisted one. */
function prunable(seed: number): SceneDocument {
  const r = rng(seed);
  const kinds = opKinds.filter((k) => getOp(k).category === 'primitive' && k !== 'plane' && k !== 'code' && k !== 'mesh' && !latticeKinds.includes(k) && k !== 'infiniteCylinder' && k !== 'infiniteCone');
  const pick = Array.from({ length: 4 }, () => kinds[Math.floor(r() * kinds.length)]!);
  const children: NodeSpec[] = [{ kind: 'plane', id: 'ground', position: [0, -0.6, 0], color: [0.4, 0.4, 0.4] }];
  for (let i = 0; i < 40; i++) {
    const kind = pick[i % pick.length]! as OpKind;
    children.push({
      kind, id: `c${i}`, params: randomParams(getOp(kind).params, r), color: [r(), r(), r()],
      position: [r() * 6 - 3, r() * 1.5 - 0.5, r() * 6 - 3], rotation: [r() * 60, r() * 360, 0], scale: 0.3 + r() * 0.4,
      modifiers: i % 9 === 4 ? [{ kind: 'twist', params: { amount: 40 } }] : [],
    });
  }
  children.push({ kind: 'smoothUnion', id: 'blob', position: [0.5, 0.3, 0.5], params: { k: 0.2 }, children: [
    { kind: 'sphere', id: 'b1', position: [-0.3, 0, 0], params: { radius: 0.3 } }, { kind: 'sphere', id: 'b2', position: [0.3, 0, 0], params: { radius: 0.3 } }] });
  const doc = makeDoc({ kind: 'union', id: 'root', children });
  return { ...doc, camera: { ...doc.camera, position: [4, 3.5, 6], target: [0, 0, 0] } };
}

describe('region pruning changes no picture', () => {
  it('on every example (those with a pruned union drawn both ways)', async () => {
    const results: string[] = [];
    let drawn = 0;
    // The boulder unpruned evaluates a thousand brushes at every step of every ray: too slow to draw
    // here (SwiftShader loses the GPU process); its distances are compared below.
    for (const e of examples().filter((x) => x.id !== 'clay-boulder')) {
      const checked = validateDocument(e.doc);
      if (!checked.ok) throw new Error(`${e.id} is invalid`);
      const { differing, pruned } = await compare(checked.doc);
      if (pruned) drawn++;
      if (differing > MAX_SHARE * W * H) results.push(`${e.id}: ${differing} of ${W * H} pixels differ`);
    }
    expect(results).toEqual([]);
    // The thousand shapes at least.
    expect(drawn).toBeGreaterThanOrEqual(1);
  }, 240_000);

  it('on random scenes built to be pruned, and their distances near the surfaces agree', async () => {
    for (const seed of [3, 17]) {
      const doc = prunable(seed);
      const { differing, pruned } = await compare(doc);
      expect(pruned, `scene ${seed}`).toBe(true);
      expect(differing, `scene ${seed}`).toBeLessThanOrEqual(MAX_SHARE * W * H);
      const a = compileScene(doc), b = compileScene(doc, { prune: false });
      const r = rng(seed);
      const points = Array.from({ length: 400 }, () => [r() * 8 - 4, r() * 2.5 - 0.8, r() * 8 - 4] as [number, number, number]);
      const [x, y] = [await evaluateScene(a.wgsl, packValues(doc, a.layout), points), await evaluateScene(b.wgsl, packValues(doc, b.layout), points)];
      let near = 0;
      x.forEach((s, i) => {
        if (Math.abs(y[i]!.d) > 0.05) return;
        near++;
        expect(s.d, `scene ${seed} at ${points[i]}`).toBeCloseTo(y[i]!.d, 4);
        expect(s.id, `scene ${seed} at ${points[i]}`).toBe(y[i]!.id);
      });
      expect(near).toBeGreaterThan(5);
    }
  }, 240_000);

  it('on the clay boulder (1,000 brushes in one smooth union): distances near its surface', async () => {
    const checked = validateDocument(examples().find((x) => x.id === 'clay-boulder')!.doc);
    if (!checked.ok) throw new Error('clay-boulder is invalid');
    const doc = checked.doc;
    const a = compileScene(doc), b = compileScene(doc, { prune: false });
    expect(a.wgsl).toContain('cellTable');
    // Points on rays from above the rock down to its core: many lie near the surface.
    const r = rng(9);
    const points: [number, number, number][] = [];
    for (let i = 0; i < 60; i++) {
      const x = r() * 3.6 - 1.8, z = r() * 2.8 - 1.4;
      for (let j = 0; j < 12; j++) points.push([x, 1.9 - j * 0.12, z]);
    }
    const [x, y] = [await evaluateScene(a.wgsl, packValues(doc, a.layout), points), await evaluateScene(b.wgsl, packValues(doc, b.layout), points)];
    let near = 0;
    x.forEach((s, i) => {
      if (Math.abs(y[i]!.d) > 0.05) return;
      near++;
      expect(Math.abs(s.d - y[i]!.d), `at ${points[i]}`).toBeLessThan(1e-4);
    });
    expect(near).toBeGreaterThan(20);
  }, 120_000);

  it('on random smooth unions of many brushes: pictures, distances near the surfaces, and the document-order fold', async () => {
    for (const seed of [5, 23]) {
      const doc = brushes(seed);
      // Unpruned, the fold also blends far clusters of brushes into the field away from the surfaces
      // (where shadow and occlusion rays go, darkening them); pruned, it does not: compared unlit.
      const { differing, pruned } = await compare(doc, false);
      expect(pruned, `scene ${seed}`).toBe(true);
      expect(differing, `scene ${seed}`).toBeLessThanOrEqual(MAX_SHARE * W * H);
      // Unpruned live, pruned live, and the export (every child folded in document order, constants inlined).
      const a = compileScene(doc), b = compileScene(doc, { prune: false }), e = compileScene(doc, { values: 'inline' });
      expect(a.wgsl).toContain('cellTable');
      const r = rng(seed);
      const points = Array.from({ length: 600 }, () => [r() * 4 - 2, r() * 2 - 0.3, r() * 4 - 2] as [number, number, number]);
      const [x, y, z] = [
        await evaluateScene(a.wgsl, packValues(doc, a.layout), points), await evaluateScene(b.wgsl, packValues(doc, b.layout), points),
        await evaluateScene(e.wgsl, new Float32Array(4), points)];
      let near = 0;
      x.forEach((s, i) => {
        expect(y[i]!.d, `unpruned against the export, scene ${seed} at ${points[i]}`).toBeCloseTo(z[i]!.d, 4);
        if (Math.abs(y[i]!.d) > 0.05) return;
        near++;
        expect(Math.abs(s.d - y[i]!.d), `scene ${seed} at ${points[i]}`).toBeLessThan(1e-4);
        s.color.forEach((c, k) => expect(c, `colour, scene ${seed} at ${points[i]}`).toBeCloseTo(y[i]!.color[k]!, 3));
      });
      expect(near).toBeGreaterThan(5);
    }
  }, 240_000);
});
