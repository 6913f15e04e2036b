/**
 * A property test: random scene trees (depth at least 4, every op and
 * modifier used somewhere, random valid parameters and transforms, now and
 * then a modifier that does not type-check) always give a module that Tint
 * accepts, in both value modes, never a NaN at sample points, and the same
 * numbers in both.
 */
import { describe, expect, it } from 'vitest';
import { compileScene, packValues } from '../../src/codegen/index.ts';
import { modifierKinds, opKinds } from '../../src/ops/index.ts';
import { evaluateScene, tintErrors } from '../helpers/gpu.ts';
import { randomScenes } from '../helpers/randomScenes.ts';
import { rng } from '../ops/cases.ts';

describe('random scene trees', () => {
  it('always compile with Tint and never give NaN', async () => {
    const used = new Set<string>();
    const problems: string[] = [];
    const scenes = randomScenes(12);
    for (let s = 0; s < scenes.length; s++) {
      const doc = scenes[s]!;
      const walk = (n: typeof doc.root, depth: number): number => {
        used.add(n.kind);
        n.modifiers.forEach((m) => used.add(m.kind));
        return Math.max(depth, ...n.children.map((c) => walk(c, depth + 1)));
      };
      expect(walk(doc.root, 0)).toBeGreaterThanOrEqual(4);
      const c = compileScene(doc);
      // The export form (values as named constants) must compile too.
      const errors = [...await tintErrors(c.wgsl), ...(await tintErrors(compileScene(doc, { values: 'inline' }).wgsl)).map((e) => `inline: ${e}`)];
      if (errors.length > 0) { problems.push(`scene ${s}: ${errors.slice(0, 3).join('; ')}`); continue; }
      const pr = rng(s);
      const points = Array.from({ length: 64 }, () => [0, 1, 2].map(() => pr() * 4 - 2) as [number, number, number]);
      const samples = await evaluateScene(c.wgsl, packValues(doc, c.layout), points);
      const bad = samples.findIndex((x) => !Number.isFinite(x.d) || x.color.some((v) => !Number.isFinite(v)));
      if (bad >= 0) problems.push(`scene ${s}: ${JSON.stringify(samples[bad])} at ${points[bad]}`);
      // The live module (frames composed on the CPU, groups, scale folded into lengths) computes what
      // the export module (each node's own frame, one function per node, constants) computes.
      const whole = compileScene(doc, { prune: false });
      const [live, exported] = [await evaluateScene(whole.wgsl, packValues(doc, whole.layout), points), await evaluateScene(compileScene(doc, { values: 'inline' }).wgsl, new Float32Array(4), points)];
      live.forEach((x, i) => {
        const want = exported[i]!;
        if (Math.abs(x.d - want.d) > 2e-3 * Math.max(1, Math.abs(want.d)) || (Math.abs(want.d) < 1 && x.id !== want.id)) {
          problems.push(`scene ${s} at ${points[i]}: live ${x.d} (id ${x.id}), export ${want.d} (id ${want.id})`);
        }
      });
    }
    expect(problems).toEqual([]);
    // Code nodes and instances are not drawn at random: tests/ops/code.test.ts and tests/codegen/instances.test.ts build them.
    const unused = [...opKinds, ...modifierKinds].filter((k) => !used.has(k) && k !== 'code' && k !== 'mesh' && k !== 'instance');
    expect(unused).toEqual([]);
  }, 300_000);
});
