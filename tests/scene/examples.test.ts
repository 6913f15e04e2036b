import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { examples, examplesIndex } from '../../scripts/examples.ts';
import { compileScene } from '../../src/codegen/index.ts';
import { validateDocument } from '../../src/scene/index.ts';
import { tintErrors } from '../helpers/gpu.ts';

const read = (f: string) => JSON.parse(readFileSync(`public/examples/${f}`, 'utf8'));

describe('the example gallery', () => {
  const list = examples();

  it('has at least ten examples, each with a thumbnail, listed in index.json as generated', () => {
    expect(list.length).toBeGreaterThanOrEqual(10);
    expect(read('index.json')).toEqual(examplesIndex(list));
    const files = readdirSync('public/examples');
    for (const e of list) expect(files).toContain(`${e.id}.png`);
  });

  it('commits each example as generated, in the current format (npm run docs:examples)', () => {
    for (const e of list) expect(read(`${e.id}.json`), e.id).toEqual(e.doc);
  });

  it('each example validates, type-checks without diagnostics and compiles to WGSL that Tint accepts', async () => {
    for (const e of list) {
      const r = validateDocument(read(`${e.id}.json`));
      expect(r.ok, e.id).toBe(true);
      if (!r.ok) continue;
      const c = compileScene(r.doc);
      expect(c.diagnostics, e.id).toEqual([]);
      expect(await tintErrors(c.wgsl), e.id).toEqual([]);
    }
  });
});
