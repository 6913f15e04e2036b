/**
 * Fuzzing with a fixed seed: 2,500 documents (FUZZ_DOCUMENTS=100000 for a long run) mutated from the examples with
 * hostile names, ids and numbers and broken structure. The validator never
 * throws and every error has a path; every document it accepts compiles in
 * both value modes and exports to all five targets, and no output holds text
 * from a name outside its comments (nor any character that is not printable
 * ASCII). A sample of the accepted ones passes Tint and glslang.
 */
import { afterAll, describe, expect, it } from 'vitest';
import { examples } from '../../scripts/examples.ts';
import { exportShader } from '../../src/codegen/index.ts';
import { opKinds } from '../../src/ops/index.ts';
import { validateDocument, type SceneDocument } from '../../src/scene/index.ts';
import { closeGpu, tintErrors } from '../helpers/gpu.ts';
import { glslErrors, hlslErrors } from '../helpers/glslang.ts';
import { mutate, outputProblems, outputsOf } from './hostile.ts';

const DOCUMENTS = Number(process.env.FUZZ_DOCUMENTS ?? 2_500);
afterAll(closeGpu);

describe('fuzzing hostile documents', () => {
  it(`${DOCUMENTS.toLocaleString('en')} mutated documents: no throw, paths on every error, accepted ones compile and export clean`, async () => {
    // The thousand-shape examples are left out for time: they are the others' kinds, a thousand times.
    const bases = examples().filter((e) => e.id !== 'thousand' && e.id !== 'clay-boulder').map((e) => e.doc as unknown as Record<string, unknown>);
    const figures = { tried: 0, accepted: 0, refused: 0, crashes: 0, injected: 0 };
    const problems: string[] = [];
    const accepted: SceneDocument[] = [];
    for (let i = 0; i < DOCUMENTS; i++) {
      const json = mutate(bases[i % bases.length]!, 1000 + i, opKinds);
      figures.tried++;
      let r: ReturnType<typeof validateDocument>;
      try {
        r = validateDocument(json);
      } catch (e) {
        figures.crashes++;
        problems.push(`#${i}: validator threw ${(e as Error).message}`);
        continue;
      }
      if (!r.ok) {
        figures.refused++;
        const bad = r.errors.find((e) => typeof e.path !== 'string' || e.path === '' || typeof e.message !== 'string' || e.message === '');
        if (r.errors.length === 0 || bad) problems.push(`#${i}: an error without a path or message: ${JSON.stringify(bad)}`);
        continue;
      }
      figures.accepted++;
      try {
        const found = outputsOf(r.doc).flatMap((o) => outputProblems(`#${i} ${o.label}`, o.text));
        if (found.length > 0) figures.injected++;
        problems.push(...found);
      } catch (e) {
        figures.crashes++;
        problems.push(`#${i}: compiling or exporting threw ${(e as Error).message}`);
      }
      if (accepted.length < 40 && i % 7 === 0) accepted.push(r.doc);
    }
    // A sample through the real compilers.
    const compilers = { tint: 0, glslang: 0 };
    for (const [k, doc] of accepted.entries()) {
      if (k % 2 === 0) {
        const errors = await tintErrors(exportShader(doc, 'wgsl').text);
        if (errors.length) { compilers.tint++; problems.push(`Tint: ${errors[0]}`); }
      }
      const glsl = glslErrors(`#version 300 es\nprecision highp float;\nout vec4 o;\n${exportShader(doc, 'glsl').text}\nvoid main() { o = vec4(sceneDistance(vec3(0.0))); }\n`);
      const hlsl = k % 4 === 1 ? hlslErrors(`${exportShader(doc, 'hlsl').text}\nfloat4 main() : SV_Target { return sceneDistance(float3(0.0, 0.0, 0.0)); }\n`) : [];
      if (glsl.length || hlsl.length) { compilers.glslang++; problems.push(`glslang: ${[...glsl, ...hlsl][0]}`); }
    }
    console.log(`fuzz: ${JSON.stringify({ ...figures, sampled: accepted.length, tintFailures: compilers.tint, glslangFailures: compilers.glslang })}`);
    expect(problems.slice(0, 20)).toEqual([]);
    expect(figures.accepted).toBeGreaterThan(DOCUMENTS / 10);
    expect(figures.refused).toBeGreaterThan(DOCUMENTS / 10);
  }, 600_000);
});
