/**
 * The package as a published one: `npm pack`, the tarball installed in an
 * empty folder, and there `npx isoform` validates, compiles and exports
 * without tsx or the TypeScript sources, and the library entry points
 * import. (Here, after `npm run build`, the tarball carries the viewer too.)
 */
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { expect, test } from '@playwright/test';

test('npm pack, installed in an empty folder: isoform validate, compile and export run from plain JavaScript', async () => {
  test.setTimeout(180_000);
  const dir = mkdtempSync(join(tmpdir(), 'isoform-pack-'));
  const packed = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] }));
  const files: string[] = packed[0].files.map((f: { path: string }) => f.path);
  expect(files).toContain('lib/cli/main.mjs');
  expect(files).toContain('dist/viewer/isoform-viewer.js');
  expect(files.some((f) => f.startsWith('src/')), 'the TypeScript sources stay out of the package').toBe(false);
  const app = join(dir, 'app');
  execFileSync('mkdir', ['-p', app]);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', private: true, type: 'module' }));
  // Without install scripts: the sync server's native SQLite binding (only `isoform serve` loads it) would compile for minutes.
  execFileSync('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--omit=peer', '--ignore-scripts', join(dir, packed[0].filename)], { cwd: app, stdio: 'inherit' });
  // Nothing of the dev tool chain came with it.
  expect(spawnSync('node', ['-e', "import('tsx')"], { cwd: app }).status).not.toBe(0);

  const scene = readFileSync('public/examples/hello-sdf.json', 'utf8');
  writeFileSync(join(app, 'scene.json'), scene);
  const isoform = (...args: string[]) => spawnSync('npx', ['--no-install', 'isoform', ...args], { cwd: app, encoding: 'utf8' });
  const valid = isoform('validate', 'scene.json');
  expect(valid.stderr).toBe('');
  expect(valid.stdout).toMatch(/scene\.json: valid isoform-scene v\d+/);
  expect(valid.status).toBe(0);
  const compiled = isoform('compile', 'scene.json');
  expect(compiled.status).toBe(0);
  expect(compiled.stdout).toContain('fn sceneDistance(');
  const shadertoy = isoform('export', 'scene.json', '--to', 'shadertoy');
  expect(shadertoy.status).toBe(0);
  expect(shadertoy.stdout).toContain('void mainImage(');
  const bad = isoform('validate', 'missing.json');
  expect(bad.status).not.toBe(0);
  expect(bad.stderr).toContain('missing.json');

  // The library: isoform (codegen), isoform/testing, isoform/viewer resolve from the package.
  writeFileSync(join(app, 'use.mjs'), `
import { readFileSync } from 'node:fs';
import { validateDocument, compileScene } from 'isoform';
import { prepareViewerPage } from 'isoform/testing';
const checked = validateDocument(JSON.parse(readFileSync('scene.json', 'utf8')));
if (!checked.ok) throw new Error('invalid');
const lines = compileScene(checked.doc).wgsl.split('\\n').length;
console.log(JSON.stringify({ lines, testing: typeof prepareViewerPage, viewer: import.meta.resolve('isoform/viewer').endsWith('isoform-viewer.js') }));
`);
  const used = spawnSync('node', ['use.mjs'], { cwd: app, encoding: 'utf8' });
  expect(used.stderr).toBe('');
  const out = JSON.parse(used.stdout);
  expect(out.lines).toBeGreaterThan(50);
  expect(out.testing).toBe('function');
  expect(out.viewer).toBe(true);
});
