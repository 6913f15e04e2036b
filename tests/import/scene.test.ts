/**
 * Imported meshes in the document and in every target: a scene file holds
 * the grid and survives a save and load; the validator refuses a bad grid
 * with its path; a move is a values edit; the live module on the GPU
 * computes what the JavaScript target does; the exports compile.
 */
import { describe, expect, it } from 'vitest';
import { IcosahedronGeometry, TorusKnotGeometry, type BufferGeometry } from 'three';
import { meshField, weld } from '../../src/import/index.ts';
import {
  addNode, createEmptyScene, documentJson, makeMeshNode, parseDocument, sceneSchema, setTransform, validateDocument, type MeshGrid, type SceneDocument,
} from '../../src/scene/index.ts';
import { compileJs, compileScene, exportShader, meshAtlasData, packValues, prepareScene } from '../../src/codegen/index.ts';
import { examples } from '../../scripts/examples.ts';
import { frameUniforms } from '../helpers/render.ts';
import { CURRENT_VERSION, shownScene } from '../../src/scene/index.ts';
import { importSceneModule } from '../../src/mesh/index.ts';
import { atlasRequest, evaluateScene, renderPicture, tintErrors } from '../helpers/gpu.ts';
import Ajv2020 from 'ajv/dist/2020.js';

const gridOf = (g: BufferGeometry, resolution: number, file: string): MeshGrid =>
  meshField(weld(new Float32Array(g.toNonIndexed().getAttribute('position').array)), { resolution, file }).grid;

const ball = gridOf(new IcosahedronGeometry(0.6, 12), 28, 'ball.stl');
const knot = gridOf(new TorusKnotGeometry(0.5, 0.15, 96, 16), 32, 'knot.obj');

function sceneWith(grids: readonly MeshGrid[]): SceneDocument {
  let doc = createEmptyScene();
  grids.forEach((g, i) => {
    const n = makeMeshNode(doc, g);
    const r = addNode(doc, doc.root.id, { ...n, transform: { ...n.transform, position: [i * 1.5 - 0.7, 0, 0] } });
    if (!r.ok) throw new Error(r.error);
    doc = r.doc;
  });
  return doc;
}

describe('imported meshes in the document', () => {
  it('a scene with two imports survives a save and load, and its file passes the JSON Schema', () => {
    const doc = sceneWith([ball, knot]);
    const json = JSON.parse(JSON.stringify(documentJson(doc)));
    expect(json.version).toBe(CURRENT_VERSION);
    expect(json.root.children[0].grid.encoding).toBe('u8-deflate-base64');
    const back = validateDocument(json);
    if (!back.ok) throw new Error(JSON.stringify(back.errors));
    expect(back.doc.root.children.map((n) => n.grid)).toEqual([ball, knot]);
    expect(documentJson(back.doc)).toEqual(documentJson(doc));
    const ajv = new Ajv2020({ allErrors: true, strict: false });
    expect(ajv.validate(sceneSchema(), json), JSON.stringify(ajv.errors)).toBe(true);
  });

  it('refuses a bad grid with its path and keeps the rest of the message clear', () => {
    const json = JSON.parse(JSON.stringify(documentJson(sceneWith([ball]))));
    const at = (mutate: (g: Record<string, unknown>, n: Record<string, unknown>) => void): string[] => {
      const copy = JSON.parse(JSON.stringify(json));
      mutate(copy.root.children[0].grid, copy.root.children[0]);
      const r = validateDocument(copy);
      return r.ok ? [] : r.errors.map((e) => `${e.path}: ${e.message}`);
    };
    expect(at((g) => { g.data = `${(g.data as string).slice(0, 40)}`; })[0]).toMatch(/^root\.children\[0\]\.grid\.data: the grid's data (is not base64 of deflated bytes|holds \d+ samples)/);
    expect(at((g) => { g.size = [600, 4, 4]; })[0]).toMatch(/grid\.size: each axis holds 4 to 512 samples, got 600 × 4 × 4/);
    expect(at((g) => { g.size = [400, 400, 400]; })[0]).toMatch(/grid\.size: 400 × 400 × 400 is 64000000 samples; a grid holds at most 16777216/);
    expect(at((g) => { g.band = Number.NaN; })[0]).toMatch(/grid\.band: must be a positive number/);
    expect(at((g) => { g.encoding = 'raw'; })[0]).toMatch(/grid\.encoding: must be "u8-deflate-base64"/);
    expect(at((_g, n) => { delete n.grid; })[0]).toBe('root.children[0].grid: an imported mesh holds its grid (import the file again)');
    expect(at((g, n) => { n.kind = 'sphere'; n.params = { radius: 1 }; void g; })[0]).toBe('root.children[0].grid: only an imported mesh holds a grid');
  });

  it('a version-6 file reads as it is', () => {
    const json = JSON.parse(JSON.stringify(documentJson(createEmptyScene())));
    const r = parseDocument(JSON.stringify({ ...json, version: 6 }));
    expect(r.ok && r.doc.version).toBe(CURRENT_VERSION);
  });
});

describe('imported meshes in the targets', () => {
  it('moving or scaling an imported mesh is a values edit; a second import adds to the atlas, not a binding', () => {
    const one = sceneWith([ball]);
    const first = prepareScene(one, null);
    const moved = setTransform(one, one.root.children[0]!.id, { position: [0.2, 0.3, 0], scale: 1.5 });
    if (!moved.ok) throw new Error(moved.error);
    const again = prepareScene(moved.doc, first.compiled);
    expect(again.compiled).toBe(first.compiled);
    expect(again.atlas.key).toBe(first.atlas.key);
    const two = prepareScene(sceneWith([ball, knot]), first.compiled);
    const bindings = (wgsl: string) => wgsl.split('\n').filter((l) => l.startsWith('@group'));
    expect(bindings(two.compiled.wgsl)).toEqual(bindings(first.compiled.wgsl));
    expect(two.atlas.size[2]).toBe(ball.size[2] + knot.size[2]);
    expect(two.atlas.key).not.toBe(first.atlas.key);
  });

  it('the live module on the GPU gives the JavaScript target\'s distances, and every export compiles', async () => {
    const doc = sceneWith([ball, knot]);
    const moved = setTransform(doc, doc.root.children[1]!.id, { rotation: [30, 10, 0], scale: 1.3 });
    if (!moved.ok) throw new Error(moved.error);
    const { compiled, values } = prepareScene(moved.doc, null);
    const js = await importSceneModule(compileJs(moved.doc));
    const points: [number, number, number][] = [];
    for (let i = 0; i < 256; i++) points.push([Math.sin(i * 1.7) * 1.8, Math.cos(i * 0.9) * 0.9, Math.sin(i * 0.37) * 0.9]);
    const gpu = await evaluateScene(compiled.wgsl, values, points, atlasRequest(meshAtlasData(shownScene(moved.doc))));
    let worst = 0;
    points.forEach((p, i) => { worst = Math.max(worst, Math.abs(gpu[i]!.d - js.sceneDistance(p))); });
    // The GPU filters with fixed-point weights (SwiftShader: 8 bits); a texel step is 2 band / 255.
    expect(worst).toBeLessThan(0.01);
    expect(gpu.some((s) => s.d < 0)).toBe(true);
    expect(await tintErrors(compileScene(moved.doc, { values: 'inline' }).wgsl)).toEqual([]);
    const wgsl = exportShader(moved.doc, 'wgsl');
    expect(wgsl.atlas?.bytes.length).toBe(wgsl.atlas!.size[0] * wgsl.atlas!.size[1] * wgsl.atlas!.size[2]);
    expect(wgsl.text).toMatch(/bind the grid atlas scene\.atlas\.bin \(\d+ x \d+ x \d+ texels/);
    expect(() => exportShader(moved.doc, 'shadertoy')).toThrow(/Shadertoy takes none of one's own/);
  });

  it('round, onion and twist on an imported mesh: every export compiles, and the GPU gives the JavaScript target\'s distances', async () => {
    let doc = sceneWith([ball, knot]);
    const [a, b] = doc.root.children;
    doc = { ...doc, root: { ...doc.root, children: [
      { ...a!, modifiers: [{ kind: 'round', params: { radius: 0.05 } }, { kind: 'onion', params: { thickness: 0.04, layers: 1 } }] },
      { ...b!, modifiers: [{ kind: 'twist', params: { amount: 60 } }] },
    ] } };
    const r = validateDocument(JSON.parse(JSON.stringify(documentJson(doc))));
    if (!r.ok) throw new Error(JSON.stringify(r.errors));
    const { compiled, values } = prepareScene(r.doc, null);
    const js = await importSceneModule(compileJs(r.doc));
    const points: [number, number, number][] = [];
    for (let i = 0; i < 256; i++) points.push([Math.sin(i * 1.3) * 1.6, Math.cos(i * 0.7) * 0.8, Math.sin(i * 0.41) * 0.8]);
    const gpu = await evaluateScene(compiled.wgsl, values, points, atlasRequest(meshAtlasData(shownScene(r.doc))));
    let worst = 0;
    points.forEach((p, i) => { worst = Math.max(worst, Math.abs(gpu[i]!.d - js.sceneDistance(p))); });
    expect(worst).toBeLessThan(1e-3);
    expect(await tintErrors(exportShader(r.doc, 'wgsl').text)).toEqual([]);
  });

  it('the Overstep view of the Imported gear example has no red: the march never passes the mesh', async () => {
    const e = examples().find((x) => x.id === 'imported-gear')!;
    const r = validateDocument(e.doc);
    if (!r.ok) throw new Error('invalid');
    const c = compileScene(r.doc);
    const px = await renderPicture(c.wgsl, packValues(r.doc, c.layout), frameUniforms(r.doc, 96, 72, { debugView: 8 }), 96, 72, meshAtlasData(shownScene(r.doc)));
    let red = 0, lit = 0;
    for (let i = 0; i < px.length; i += 4) {
      if (px[i]! > 240 && px[i + 1]! < 40 && px[i + 2]! < 40) red++;
      if (px[i]! + px[i + 1]! + px[i + 2]! > 30) lit++;
    }
    expect(lit).toBeGreaterThan(1000);
    expect(red).toBe(0);
  });
});
