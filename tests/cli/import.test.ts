/**
 * `isoform import` as a person runs it: a real process on a real STL file;
 * what it writes validates, renders through the JavaScript target, and goes
 * into another scene with --into. A bad file is one line and exit 1.
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { TorusKnotGeometry } from 'three';
import { parseDocument } from '../../src/scene/index.ts';

const dir = mkdtempSync(join(tmpdir(), 'isoform-import-'));
const cli = (...args: string[]) => spawnSync(process.execPath, ['bin/isoform.mjs', ...args], { encoding: 'utf8', timeout: 120_000 });

function knotStl(): string {
  const p = new TorusKnotGeometry(1, 0.3, 128, 24).toNonIndexed().getAttribute('position').array;
  const n = p.length / 9;
  const bytes = new Uint8Array(84 + 50 * n);
  const v = new DataView(bytes.buffer);
  v.setUint32(80, n, true);
  for (let t = 0; t < n; t++) for (let k = 0; k < 9; k++) v.setFloat32(84 + t * 50 + 12 + k * 4, p[t * 9 + k]!, true);
  const path = join(dir, 'knot.stl');
  writeFileSync(path, bytes);
  return path;
}

describe('isoform import', () => {
  it('an STL becomes a scene that validates, in the file\'s coordinates; --into adds it to another', () => {
    const stl = knotStl();
    const out = join(dir, 'knot.isoform.json');
    const r = cli('import', stl, '--out', out, '--resolution', '48');
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    expect(r.stdout).toMatch(/STL .*knot\.stl as the node "knot"/);
    expect(r.stdout).toMatch(/triangles: 6,144; closed: yes/);
    expect(r.stdout).toMatch(/grid: \d+ x 48 x \d+ samples of/);
    expect(r.stdout).toMatch(/time: [\d.]+ s/);
    expect(cli('validate', out).stdout).toMatch(/valid isoform-scene v10/);
    const parsed = parseDocument(readFileSync(out, 'utf8'));
    if (!parsed.ok) throw new Error('invalid');
    const grid = parsed.doc.root.children[0]!.grid!;
    // No recentring, no scaling: the knot's box (about ±1.6 in x and y) with the margin.
    expect(grid.min[0]).toBeLessThan(-1.6);
    expect(grid.max[1]).toBeGreaterThan(1.6);
    expect(parsed.doc.root.children[0]!.transform.position).toEqual([0, 0, 0]);

    const both = join(dir, 'both.json');
    const again = cli('import', stl, '--into', out, '--out', both, '--resolution', '24');
    expect(again.status).toBe(0);
    const two = parseDocument(readFileSync(both, 'utf8'));
    expect(two.ok && two.doc.root.children.map((n) => n.kind)).toEqual(['mesh', 'mesh']);
    // The JavaScript target draws it: a mesh of the imported scene.
    const mesh = cli('mesh', out, '--out', join(dir, 'knot.stl.out.stl'), '--resolution', '40');
    expect(mesh.stderr).toBe('');
    expect(mesh.stdout).toMatch(/watertight: yes/);
  });

  it('a broken file is one line and exit 1; a bad option exit 2', () => {
    const bad = join(dir, 'bad.stl');
    const bytes = new Uint8Array(184);
    new DataView(bytes.buffer).setUint32(80, 100_000_000, true);
    writeFileSync(bad, bytes);
    const r = cli('import', bad, '--out', join(dir, 'x.json'));
    expect(r.status).toBe(1);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expect(r.stderr).toMatch(/bad\.stl: its header claims 100,000,000 triangles/);
    expect(cli('import', bad, '--out', join(dir, 'x.json'), '--resolution', '4').status).toBe(2);
    expect(cli('import', bad).status).toBe(2);
    void execFileSync;
  });
});
