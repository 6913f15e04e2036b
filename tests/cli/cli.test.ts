import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { runCli } from '../../src/cli/main.ts';
import { defaultSceneJson } from '../../src/scene/index.ts';
import { tintErrors } from '../helpers/gpu.ts';

const dir = mkdtempSync(join(tmpdir(), 'isoform-cli-'));
const file = (name: string, content: unknown) => {
  const p = join(dir, name);
  writeFileSync(p, typeof content === 'string' ? content : JSON.stringify(content));
  return p;
};

function run(...args: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const code = runCli(args, { out: (t) => out.push(t), err: (t) => err.push(t) });
  return { code, out: out.join('\n'), err: err.join('\n') };
}

describe('isoform validate', () => {
  it('accepts a valid scene', () => {
    const r = run('validate', file('ok.json', defaultSceneJson));
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/valid isoform-scene v1/);
  });

  it('lists errors with JSON paths and exits 1', () => {
    const bad = JSON.parse(JSON.stringify(defaultSceneJson));
    bad.root.children[2].params.minorRadius = -3;
    const r = run('validate', file('bad.json', bad));
    expect(r.code).toBe(1);
    expect(r.err).toContain('root.children[2].params.minorRadius: -3 is below the minimum 0');
  });

  it('reports unreadable and malformed files', () => {
    expect(run('validate', join(dir, 'missing.json')).err).toMatch(/cannot read the file/);
    const r = run('validate', file('broken.json', '{ nope'));
    expect(r.code).toBe(1);
    expect(r.err).toMatch(/\$: is not valid JSON/);
  });
});

describe('isoform compile', () => {
  it('prints WGSL that Tint accepts, with and without inlined values', async () => {
    const p = file('scene.json', defaultSceneJson);
    const buffer = run('compile', p, '--target', 'wgsl');
    const inline = run('compile', p, '--inline-values');
    expect(buffer.code).toBe(0);
    expect(buffer.out).toContain('var<storage, read> values');
    expect(inline.out).not.toContain('values[');
    expect(inline.out).toContain('const n4_radius: f32 = 0.55;');
    expect(await tintErrors(buffer.out)).toEqual([]);
    expect(await tintErrors(inline.out)).toEqual([]);
  });

  it('refuses unknown targets and options', () => {
    const p = file('scene2.json', defaultSceneJson);
    expect(run('compile', p, '--target', 'hlsl').code).toBe(2);
    expect(run('compile', p, '--fast').code).toBe(2);
    expect(run('frobnicate').code).toBe(2);
  });

  it('lists the ops as JSON', () => {
    const list = JSON.parse(run('ops', '--json').out) as { kind: string }[];
    expect(list.map((o) => o.kind)).toContain('smoothUnion');
  });
});
