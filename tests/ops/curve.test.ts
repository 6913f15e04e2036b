/**
 * Curves and sweeps: the curve's field is the distance to its path (a dense
 * polyline reference, on the GPU and in the JavaScript target); a cubic's is
 * a bound within 1e-4; moving, adding and deleting points, and every other
 * path setting, are values edits; documents with paths survive a save and a
 * load and bad points are refused with their place; exports compile; a
 * sweep is a bound (Lipschitz at random pairs) and a circle swept along a
 * path is the curve's tube; a spring meshes closed.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compileJs, compileScene, exportShader, packValues, prepareScene } from '../../src/codegen/index.ts';
import { importSceneModule, meshScene } from '../../src/mesh/index.ts';
import { cubicAsQuadratics, insertionAt, pathSegments, segmentAt, type V3 } from '../../src/ops/curvePath.ts';
import type { ParamValue } from '../../src/ops/index.ts';
import { documentJson, parseDocument, setModifierParam, setParam, validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { makeDoc } from '../helpers/scenes.ts';
import { curveRef } from '../reference/curve.ts';
import { rng } from './cases.ts';

afterAll(closeGpu);

const WIGGLE: V3[] = [[-0.8, -0.2, 0.1], [-0.4, 0.5, -0.3], [0, -0.4, 0.2], [0.4, 0.45, 0.3], [0.8, -0.1, -0.2], [0.9, 0.5, 0.4], [0.5, 0.7, -0.1]];
const curveDoc = (params: Record<string, ParamValue>) => makeDoc({ kind: 'curve', id: 'c', params });
const ok = (r: ReturnType<typeof setParam>): SceneDocument => {
  if (!r.ok) throw new Error(r.error);
  return r.doc;
};
const near = (count: number, seed: number, spread = 1.1): [number, number, number][] => {
  const r = rng(seed);
  return Array.from({ length: count }, () => [0, 1, 2].map(() => (r() * 2 - 1) * spread) as [number, number, number]);
};

describe('the curve primitive', () => {
  it('is the distance to its path: smooth, straight, quadratic and closed paths exact, a cubic one a bound within 1e-4 (GPU and JavaScript, 1,000 points each)', async () => {
    const lines: string[] = [];
    for (const [mode, closed] of [['smooth', false], ['polyline', false], ['quadratic', false], ['cubic', false], ['smooth', true]] as const) {
      const params = { points: WIGGLE, mode, closed, radius: 0.05 };
      const doc = curveDoc(params);
      const points = near(1000, mode.length + (closed ? 7 : 0));
      const want = points.map((p) => curveRef(p, params));
      const compiled = compileScene(doc);
      const gpu = await evaluateScene(compiled.wgsl, packValues(doc, compiled.layout), points);
      const js = await importSceneModule(compileJs(doc));
      let worst = 0, over = 0;
      points.forEach((p, i) => {
        for (const got of [gpu[i]!.d, js.sceneDistance(p)]) {
          worst = Math.max(worst, Math.abs(got - want[i]!));
          over = Math.max(over, got - want[i]!);
        }
      });
      lines.push(`${mode}${closed ? ' closed' : ''}: worst ${worst.toExponential(1)}, most above ${over.toExponential(1)}`);
      // The reference's chords are within about 1e-5 of the quadratics; a cubic's quadratics within 1e-4 of it, below it.
      expect(worst, `${mode} ${closed}`).toBeLessThan(mode === 'cubic' ? 2.2e-4 : 3e-5);
      expect(over, `${mode} ${closed}`).toBeLessThan(3e-5);
    }
    console.log(`curve vs a dense polyline: ${lines.join('; ')}`);
  }, 90_000);

  it('follows a cubic by quadratics within the error it stores, measured densely', () => {
    const c: V3[] = [[0, 0, 0], [1, 2, 0], [2, -1, 1], [3, 1, 0]];
    const cubicAt = (t: number): V3 => {
      const u = 1 - t;
      return [0, 1, 2].map((k) => u * u * u * c[0]![k]! + 3 * u * u * t * c[1]![k]! + 3 * u * t * t * c[2]![k]! + t * t * t * c[3]![k]!) as unknown as V3;
    };
    const pieces = cubicAsQuadratics(c[0]!, c[1]!, c[2]!, c[3]!);
    expect(pieces.length).toBeGreaterThan(4);
    pieces.forEach((s, i) => {
      expect(s.err).toBeLessThanOrEqual(1e-4);
      // Piece i covers [i, i + 1] / n of the cubic's parameter (halved evenly).
      for (let k = 0; k <= 50; k++) {
        const t = k / 50;
        const q = segmentAt(s, t), w = cubicAt((i + t) / pieces.length);
        expect(Math.hypot(q[0] - w[0], q[1] - w[1], q[2] - w[2])).toBeLessThanOrEqual(s.err + 1e-12);
      }
    });
  });

  it('dragging, adding and deleting points, the radius, the mode and closing the path build nothing', () => {
    let doc = curveDoc({ points: WIGGLE.slice(0, 4), mode: 'smooth', closed: false, radius: 0.05 });
    const first = compileScene(doc);
    let program = first;
    const many = Array.from({ length: 256 }, (_, i) => [Math.cos(i / 10), i / 256, Math.sin(i / 10)] as V3);
    const edits: [string, ParamValue][] = [
      ['points', [[-0.8, -0.1, 0.1], ...WIGGLE.slice(1, 4)]], ['points', WIGGLE], ['points', WIGGLE.slice(0, 2)], ['radius', 0.2],
      ['mode', 'cubic'], ['points', many], ['mode', 'polyline'], ['closed', true], ['mode', 'quadratic'],
    ];
    for (const [name, value] of edits) {
      doc = ok(setParam(doc, 'c', name, value));
      const prepared = prepareScene(doc, program);
      expect(prepared.compiled, `${name} = ${JSON.stringify(value).slice(0, 40)}`).toBe(first);
      program = prepared.compiled;
    }
  });

  it('adds a point (Alt+click) between the two control points the click lies between, on the path', () => {
    const pts: V3[] = [[0, 0, 0], [1, 0, 0], [2, 0, 0]];
    expect(insertionAt(pts, 'polyline', false, [1.5, 0.2, 0])).toEqual({ index: 2, point: [1.5, 0, 0] });
    expect(insertionAt(pts, 'polyline', false, [0.25, -0.3, 0]).index).toBe(1);
    const square: V3[] = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]];
    // Closed: the side from the last point back to the first.
    expect(insertionAt(square, 'polyline', true, [-0.1, 0.5, 0])).toEqual({ index: 4, point: [0, 0.5, 0] });
    const smooth = insertionAt(WIGGLE, 'smooth', false, [0.02, -0.2, 0.1]);
    const segs = pathSegments([...WIGGLE.slice(0, smooth.index), smooth.point, ...WIGGLE.slice(smooth.index)], 'smooth', false);
    expect(segs.length).toBe(WIGGLE.length - 1);
  });

  it('survives a save and a load; bad points are refused with where they are', () => {
    const doc = curveDoc({ points: WIGGLE, mode: 'cubic', closed: true, radius: 0.1 });
    const back = parseDocument(JSON.stringify(documentJson(doc)));
    expect(back.ok && back.doc.root.params).toEqual(doc.root.params);
    const refuse = (points: unknown) => {
      const json = documentJson(doc) as { root: { params: Record<string, unknown> } };
      json.root.params.points = points;
      const r = validateDocument(json);
      return r.ok ? 'accepted' : r.errors.map((e) => `${e.path}: ${e.message}`).join('; ');
    };
    expect(refuse([[0, 0, 0]])).toMatch(/root\.params\.points: has 1 point; the fewest is 2/);
    expect(refuse([[0, 0, 0], [1, 2]])).toMatch(/root\.params\.points: point 2 must be an array of 3 numbers/);
    expect(refuse([[0, 0, 0], [1, null, 2]])).toMatch(/root\.params\.points: point 2, component 1 must be a finite number/);
    expect(refuse(Array.from({ length: 257 }, () => [0, 0, 0]))).toMatch(/has 257 points; the most is 256/);
    expect(refuse('0,0,0')).toMatch(/must be a list of points/);
  });

  it('exports carry the path as the data table, which every compiler accepts, and the JavaScript export draws the GPU\'s field', async () => {
    const doc = makeDoc({
      kind: 'union', id: 'u', children: [
        { kind: 'curve', id: 'c', params: { points: WIGGLE, mode: 'cubic', closed: false, radius: 0.05 } },
        { kind: 'circle', id: 's', params: { radius: 0.05 }, modifiers: [{ kind: 'sweep', params: { points: WIGGLE, mode: 'smooth', closed: false, twist: 180, up: [0, 1, 0] } }] },
      ],
    });
    const wgsl = exportShader(doc, 'wgsl').text;
    expect(wgsl).toMatch(/const dataQuadTable = array<vec4f, \d+>\(/);
    expect(await tintErrors(wgsl)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const hlsl = exportShader(doc, 'hlsl').text;
    expect(hlslErrors(`${hlsl}\nfloat4 main(float4 pos : SV_Position) : SV_Target { Sample s = sceneSample(pos.xyz); return float4(s.d, s.color); }`)).toEqual([]);
    const compiled = compileScene(doc);
    const js = await importSceneModule(compileJs(doc));
    const points = near(200, 5);
    const gpu = await evaluateScene(compiled.wgsl, packValues(doc, compiled.layout), points);
    points.forEach((p, i) => expect(js.sceneDistance(p)).toBeCloseTo(gpu[i]!.d, 4));
  }, 60_000);
});

describe('the sweep modifier', () => {
  const HELIX: V3[] = Array.from({ length: 25 }, (_, i) => {
    const a = (i / 8) * 2 * Math.PI, r = i === 0 || i === 24 ? 0.4 : 0.4 / Math.cos(Math.PI / 8);
    return [r * Math.cos(a), 0.1 + i * 0.03, r * Math.sin(a)];
  });
  const sweepDoc = (profile: { kind: 'circle' | 'rectangle'; params: Record<string, ParamValue> }, sweep: Record<string, ParamValue>) =>
    makeDoc({ kind: profile.kind, id: 's', params: profile.params, modifiers: [{ kind: 'sweep', params: { points: HELIX, mode: 'smooth', closed: false, twist: 0, up: [0, 1, 0], ...sweep } }] });

  const ends = (p: readonly number[]) => Math.min(...[HELIX[0]!, HELIX.at(-1)!].map((e) => Math.hypot(p[0]! - e[0], p[1]! - e[1], p[2]! - e[2])));
  it('of a circle is the tube the curve makes of the same path, within 1e-4 near it (its ends are flat, the tube\'s round)', async () => {
    const swept = await importSceneModule(compileJs(sweepDoc({ kind: 'circle', params: { radius: 0.06 } }, {})));
    const tube = await importSceneModule(compileJs(curveDoc({ points: HELIX, mode: 'smooth', closed: false, radius: 0.06 })));
    let worst = 0, count = 0;
    for (const p of near(4000, 11, 0.7).map((q) => [q[0], q[1] + 0.4, q[2]] as [number, number, number])) {
      const t = tube.sceneDistance(p);
      if (Math.abs(t) > 0.12 || ends(p) < 0.25) continue;
      count++;
      worst = Math.max(worst, Math.abs(swept.sceneDistance(p) - t));
    }
    expect(count).toBeGreaterThan(200);
    expect(worst).toBeLessThan(1e-4);
  });

  it('is a bound where one part of the path is nearest: 1-Lipschitz at random pairs between the turns of a spring, twisted or not', async () => {
    const problems: string[] = [];
    const segs = pathSegments(HELIX, 'smooth', false);
    for (const [twist, frame] of [[0, 'up'], [720, 'up'], [0, 'carried']] as const) {
      const doc = sweepDoc({ kind: 'rectangle', params: { halfWidth: 0.08, halfHeight: 0.03 } }, { twist, frame });
      const js = await importSceneModule(compileJs(doc));
      const r = rng(twist + frame.length);
      let worst = 0;
      for (let i = 0; i < 3000; i++) {
        // Within 0.11 of the path (the turns are 0.24 apart), away from its ends.
        const on = segmentAt(segs[2 + Math.floor(r() * (segs.length - 4))]!, r());
        const a = on.map((x) => x + (r() * 2 - 1) * 0.11 / Math.sqrt(3)) as [number, number, number];
        const step = 0.002 + 0.02 * r();
        const dir = [r() - 0.5, r() - 0.5, r() - 0.5];
        const l = Math.hypot(...dir);
        const b = a.map((x, k) => x + (dir[k]! / l) * step) as [number, number, number];
        worst = Math.max(worst, Math.abs(js.sceneDistance(a) - js.sceneDistance(b)) / step);
      }
      if (worst > 1.001) problems.push(`twist ${twist}, ${frame}: Lipschitz ${worst.toFixed(4)}`);
    }
    expect(problems).toEqual([]);
  });

  it('edits of its path, twist and up direction build nothing', () => {
    let doc = sweepDoc({ kind: 'circle', params: { radius: 0.05 } }, {});
    const first = compileScene(doc);
    let program = first;
    for (const [name, value] of [['points', HELIX.slice(0, 9)], ['twist', 90], ['up', [0, 0, 1]], ['closed', true], ['mode', 'polyline'], ['points', HELIX]] as [string, ParamValue][]) {
      const r = setModifierParam(doc, 's', 0, name, value);
      if (!r.ok) throw new Error(r.error);
      doc = r.doc;
      const prepared = prepareScene(doc, program);
      expect(prepared.compiled, name).toBe(first);
      program = prepared.compiled;
    }
  });

  it('a spring meshes to one closed, manifold piece', async () => {
    const { report } = await meshScene(sweepDoc({ kind: 'circle', params: { radius: 0.05 } }, {}), { resolution: 80, sharp: false });
    expect(report.watertight && report.manifold).toBe(true);
  }, 120_000);
});
