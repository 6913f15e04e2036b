/**
 * Text: the layout follows the font (advances, kerning, alignment, lines);
 * the field is the distance to the outlines (on the GPU and in the
 * JavaScript target, against a dense reference), 1-Lipschitz everywhere;
 * every text edit is a values edit until the words outgrow the buffer; the
 * exports carry the words and compile; and an extruded word meshes to one
 * closed piece per glyph with its holes.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { compileJs, compileScene, exportShader, packValues, prepareScene } from '../../src/codegen/index.ts';
import { importSceneModule, meshScene } from '../../src/mesh/index.ts';
import type { ParamValue } from '../../src/ops/index.ts';
import { textSpecOf } from '../../src/ops/shapes2d/text.ts';
import { documentJson, parseDocument, setParam, validateDocument, valueDiagnostics, type SceneDocument } from '../../src/scene/index.ts';
import { textBlock, textGridOf } from '../../src/text/block.ts';
import { fontOf } from '../../src/text/fonts.ts';
import { layoutText } from '../../src/text/layout.ts';
import { closeGpu, evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { makeDoc } from '../helpers/scenes.ts';
import { textDistance } from '../reference/text.ts';
import { rng } from './cases.ts';

afterAll(closeGpu);

const spec = (text: string, extra: Partial<ReturnType<typeof textSpecOf>> = {}) => ({ text, font: 'sans' as const, size: 1, align: 'centre' as const, spacing: 0, ...extra });

/** A flat text extruded far both ways: at z = 0 its field is the 2D field. */
const deep = [{ kind: 'extrude', params: { halfHeight: 100 } }];
const textDoc = (params: Record<string, unknown>, modifiers: { kind: string; params?: Record<string, ParamValue> }[] = deep) =>
  makeDoc({ kind: 'text', id: 'words', params: params as never, modifiers });

const ok = (r: ReturnType<typeof setParam>): SceneDocument => {
  if (!r.ok) throw new Error(r.error);
  return r.doc;
};

describe('text layout', () => {
  it('takes advances and kerning from the font, aligns each line, and stacks lines upwards to the last baseline', () => {
    const font = fontOf('sans')!;
    const line = layoutText(spec('AVATAR', { align: 'left' }));
    // opentype.js's own measure of the same string with kerning, in em.
    const width = font.getAdvanceWidth('AVATAR', 1, { kerning: true });
    const last = line.glyphs.at(-1)!.box[2];
    expect(last).toBeLessThan(width + 1e-9);
    const av = layoutText(spec('AV', { align: 'left' })), a = layoutText(spec('A', { align: 'left' }));
    const vAlone = layoutText(spec('V', { align: 'left' })).glyphs[0]!.box[0];
    // Kerned: the V sits closer to the A than the A's advance.
    expect(av.glyphs[1]!.box[0] - vAlone).toBeLessThan((font.charToGlyph('A').advanceWidth! / font.unitsPerEm) - 0.01);
    expect(a.glyphs.length).toBe(1);
    const centre = layoutText(spec('HOH')).box!, right = layoutText(spec('HOH', { align: 'right' })).box!;
    expect(Math.abs(centre[0] + centre[2])).toBeLessThan(0.05);
    expect(right[2]).toBeLessThan(0.001);
    const two = layoutText(spec('H\nH')), one = layoutText(spec('H'));
    expect(two.glyphs[1]!.box[1]).toBeCloseTo(one.glyphs[0]!.box[1], 9);
    expect(two.glyphs[0]!.box[1]).toBeGreaterThan(1);
    const spaced = layoutText(spec('HH', { align: 'left', spacing: 0.5 })), tight = layoutText(spec('HH', { align: 'left' }));
    expect(spaced.glyphs[1]!.box[0] - tight.glyphs[1]!.box[0]).toBeCloseTo(0.5, 9);
    expect(layoutText(spec('a\u0378b')).missing).toEqual(['\u0378']);
    // The editor and isoform validate say so, as a warning on the node.
    const lacking = textDoc({ text: 'a\u0378b' });
    expect(valueDiagnostics(lacking)).toEqual([{ nodeId: 'words', severity: 'warning', message: expect.stringMatching(/has no glyph for one character \(U\+0378\); it shows as the font's missing-glyph box/) }]);
    expect(valueDiagnostics(textDoc({ text: 'ab' }))).toEqual([]);
  });

  it('splits every quadratic where it turns in x or y, so each segment is monotonic in both', () => {
    for (const font of ['sans', 'serif', 'mono'] as const) {
      const l = layoutText(spec('Ag@&Bo8%', { font }));
      for (const g of l.glyphs) {
        for (let i = 0; i < g.segments.length; i += 6) {
          for (const axis of [0, 1]) {
            const [a, b, c] = [g.segments[i + axis]!, g.segments[i + 2 + axis]!, g.segments[i + 4 + axis]!];
            expect(Math.min(a, c) - 1e-12 <= b && b <= Math.max(a, c) + 1e-12, `${font} ${g.char} axis ${axis}`).toBe(true);
          }
        }
      }
    }
  });
});

describe('the text field', () => {
  it('"Ag" at 2,000 points within its grid: the GPU and the JavaScript target within 1e-3 em of a dense reference', async () => {
    const doc = textDoc({ text: 'Ag', size: 1 });
    const layout = layoutText(textSpecOf(doc.root.params));
    const g = textGridOf(layout, 1);
    const r = rng(5);
    // Half over the glyphs' box, half over the whole grid (the box and an em around it).
    const b = layout.box!;
    const points: [number, number, number][] = Array.from({ length: 2000 }, (_, i) => (i % 2 === 0
      ? [b[0] + r() * (b[2] - b[0]), b[1] + r() * (b[3] - b[1]), 0]
      : [g.lo[0] + r() * g.cell * g.dims[0], g.lo[1] + r() * g.cell * g.dims[1], 0]));
    const want = points.map((p) => textDistance(layout, [p[0], p[1]]));
    const compiled = compileScene(doc);
    const gpu = await evaluateScene(compiled.wgsl, packValues(doc, compiled.layout), points);
    const js = await importSceneModule(compileJs(doc));
    let worstGpu = 0, worstJs = 0, inside = 0;
    points.forEach((p, i) => {
      worstGpu = Math.max(worstGpu, Math.abs(gpu[i]!.d - want[i]!));
      worstJs = Math.max(worstJs, Math.abs(js.sceneDistance(p) - want[i]!));
      if (want[i]! < 0) inside++;
    });
    console.log(`"Ag": worst error GPU ${worstGpu.toExponential(2)}, JavaScript ${worstJs.toExponential(2)} em over 2,000 points (${inside} inside)`);
    expect(inside).toBeGreaterThan(200);
    expect(worstGpu).toBeLessThan(1e-3);
    expect(worstJs).toBeLessThan(1e-3);
  }, 60_000);

  it('is 1-Lipschitz at random pairs, near the glyphs and far outside their grid', async () => {
    const js = await importSceneModule(compileJs(textDoc({ text: 'Bake 8%\nsign', size: 0.8, font: 'serif' })));
    const r = rng(9);
    let worst = 0;
    for (let i = 0; i < 4000; i++) {
      const span = i % 2 === 0 ? 3 : 12;
      const a = [(r() - 0.5) * span, (r() - 0.3) * span, 0], b = [a[0]! + (r() - 0.5) * 0.2, a[1]! + (r() - 0.5) * 0.2, 0];
      const dist = Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);
      if (dist < 1e-4) continue;
      worst = Math.max(worst, Math.abs(js.sceneDistance(a) - js.sceneDistance(b)) / dist);
    }
    expect(worst).toBeLessThanOrEqual(1 + 1e-3);
  });

  it('gives the empty text and text of spaces a field far away, and no NaN', async () => {
    for (const text of ['', '   ', '\n\n']) {
      const js = await importSceneModule(compileJs(textDoc({ text })));
      const d = js.sceneDistance([0.1, 0.2, 0]);
      expect(Number.isFinite(d) && d > 1e3, `${JSON.stringify(text)}: ${d}`).toBe(true);
    }
    // The same field, not the scene's far value: a text beside a sphere leaves the sphere's distance.
    const js = await importSceneModule(compileJs(textDoc({ text: 'I', size: 1 })));
    const box = layoutText(spec('I')).box!;
    expect(js.sceneDistance([(box[0] + box[2]) / 2, (box[1] + box[3]) / 2, 0])).toBeLessThan(0);
  });
});

describe('text edits', () => {
  it('typing, resizing, realigning, spacing and another font build nothing, up to the longest text', () => {
    let doc = textDoc({ text: 'H' }, [{ kind: 'extrude', params: { halfHeight: 0.1 } }]);
    const first = compileScene(doc);
    let program = first;
    for (const [name, value] of [['text', 'He'], ['text', 'Hello'], ['text', 'Hello\nthere'], ['size', 0.7], ['align', 'left'], ['spacing', 0.1], ['font', 'mono'], ['font', 'serif'], ['text', '']] as const) {
      doc = ok(setParam(doc, 'words', name, value));
      const prepared = prepareScene(doc, program);
      expect(prepared.compiled, `${name} = ${JSON.stringify(value)}`).toBe(first);
      program = prepared.compiled;
    }
    // The program keeps room for about a thousand characters' words: the longest text a node may hold is a values edit too.
    doc = ok(setParam(doc, 'words', 'text', 'A much longer text than the buffer was made for.\n'.repeat(25).slice(0, 1000)));
    const longest = prepareScene(doc, program);
    expect(longest.compiled).toBe(first);
    expect(longest.values.length).toBeGreaterThan(textBlock(layoutText(textSpecOf(doc.root.params)), 0.7).length);
  });

  it('a text survives a save and a load, line breaks and any script included; bad strings are refused with the reason', () => {
    const doc = textDoc({ text: 'Line one\n\tÄpfel — “quoted” 日本\nthird', font: 'serif', align: 'right', size: 0.3, spacing: 0.05 });
    const back = parseDocument(JSON.stringify(documentJson(doc)));
    expect(back.ok && back.doc.root.params).toEqual(doc.root.params);
    const refuse = (text: unknown) => {
      const json = documentJson(doc) as { root: { params: Record<string, unknown> } };
      json.root.params.text = text;
      const r = validateDocument(json);
      return r.ok ? 'accepted' : r.errors.map((e) => `${e.path}: ${e.message}`).join('; ');
    };
    expect(refuse('x'.repeat(1001))).toMatch(/root\.params\.text: has 1001 characters; the most is 1000/);
    expect(refuse('a\u0000b')).toMatch(/root\.params\.text: holds the control character U\+0000 at character 2/);
    expect(refuse(12)).toMatch(/root\.params\.text: must be a string/);
    expect(refuse('😀'.repeat(1000))).toBe('accepted');
  });
});

describe('text in exports', () => {
  it('every target carries the words as a constant table that its compiler accepts, and the JavaScript one draws the same field', async () => {
    const doc = textDoc({ text: 'Hi!', size: 0.5 }, [{ kind: 'extrude', params: { halfHeight: 0.05 } }]);
    const wgsl = exportShader(doc, 'wgsl').text;
    expect(wgsl).toMatch(/const dataQuadTable = array<vec4f, \d+>\(/);
    expect(wgsl).not.toMatch(/Hi!/);
    expect(await tintErrors(wgsl)).toEqual([]);
    const glsl = exportShader(doc, 'glsl').text;
    expect(glsl).toMatch(/const float dataQuadTable\[\d+\] = float\[\d+\]\(/);
    expect(glslErrors(`#version 300 es\nprecision highp float;\n${glsl}\nout vec4 o;\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`)).toEqual([]);
    const hlsl = exportShader(doc, 'hlsl').text;
    expect(hlslErrors(`${hlsl}\nfloat4 main(float4 pos : SV_Position) : SV_Target { Sample s = sceneSample(pos.xyz); return float4(s.d, s.color); }`)).toEqual([]);
    const compiled = compileScene(doc);
    const js = await importSceneModule(compileJs(doc));
    const points: [number, number, number][] = [[0, 0.2, 0], [0.3, 0.1, 0.02], [-0.5, 0.3, 0.3], [2, 2, 2]];
    const gpu = await evaluateScene(compiled.wgsl, packValues(doc, compiled.layout), points);
    points.forEach((p, i) => expect(js.sceneDistance(p)).toBeCloseTo(gpu[i]!.d, 4));
  }, 60_000);
});

describe('long texts in exports', () => {
  // Eight serif capitals take some 80 KiB: two arrays. (SwiftShader's compiler gives up on much longer ones: a GPU takes them.)
  it('an 8-character text\'s exported WGSL (its table in arrays of 64 KiB) builds on the GPU and draws the live field', async () => {
    const doc = textDoc({ text: 'ISOFORM!', size: 0.3, font: 'serif' }, [{ kind: 'extrude', params: { halfHeight: 0.05 } }]);
    const inline = compileScene(doc, { values: 'inline' }).wgsl;
    expect(inline.match(/const dataQuadTable\d+ = array<vec4f, \d+>/g)?.length).toBeGreaterThan(1);
    const live = compileScene(doc);
    const points: [number, number, number][] = [[0, 0.1, 0], [0.5, 0.3, 0.02], [-1, 0.5, 0.2], [3, 1, 1]];
    const [a, b] = [await evaluateScene(inline, new Float32Array(4), points), await evaluateScene(live.wgsl, packValues(doc, live.layout), points)];
    points.forEach((_, i) => expect(a[i]!.d).toBeCloseTo(b[i]!.d, 5));
  }, 120_000);
});

describe('text meshes', () => {
  it('"HELLO" extruded meshes to 5 closed pieces, the O with its hole (Euler characteristic 2 per piece, 0 for the O)', async () => {
    const doc = textDoc({ text: 'HELLO', size: 1 }, [{ kind: 'extrude', params: { halfHeight: 0.15 } }]);
    const { mesh, report } = await meshScene(doc, { resolution: 96, sharp: false });
    expect(report.watertight && report.manifold).toBe(true);
    const pieces = componentsOf(mesh.indices, mesh.positions.length / 3);
    expect(pieces.map((p) => p.euler).sort((a, b) => a - b)).toEqual([0, 2, 2, 2, 2]);
  }, 120_000);
});

/** Connected pieces of an indexed mesh, each with its Euler characteristic V - E + F. */
function componentsOf(indices: Uint32Array, vertices: number): { triangles: number; euler: number }[] {
  const parent = Int32Array.from({ length: vertices }, (_, i) => i);
  const find = (x: number): number => { while (parent[x] !== x) { parent[x] = parent[parent[x]!]!; x = parent[x]!; } return x; };
  for (let t = 0; t < indices.length; t += 3) {
    const a = find(indices[t]!), b = find(indices[t + 1]!), c = find(indices[t + 2]!);
    parent[b] = a; parent[find(c)] = a;
  }
  const pieces = new Map<number, { v: Set<number>; e: Set<string>; f: number }>();
  for (let t = 0; t < indices.length; t += 3) {
    const tri = [indices[t]!, indices[t + 1]!, indices[t + 2]!];
    const root = find(tri[0]!);
    let p = pieces.get(root);
    if (!p) { p = { v: new Set(), e: new Set(), f: 0 }; pieces.set(root, p); }
    p.f++;
    for (let k = 0; k < 3; k++) {
      const a = tri[k]!, b = tri[(k + 1) % 3]!;
      p.v.add(a);
      p.e.add(a < b ? `${a},${b}` : `${b},${a}`);
    }
  }
  return [...pieces.values()].map((p) => ({ triangles: p.f, euler: p.v.size - p.e.size + p.f }));
}
