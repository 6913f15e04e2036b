#!/usr/bin/env node
/**
 * Builds the package's plain-JavaScript entry points with esbuild (run by
 * `npm run build`, and by npm's `prepare` after `npm ci` / `npm install`):
 *   lib/cli/main.mjs   the `isoform` command (bin/isoform.mjs runs it);
 *   lib/index.mjs      the codegen API: validate, compile, export, mesh;
 * each one ES module for Node 20 with its npm dependencies left as imports.
 * The viewer library is Vite's build (dist/viewer); `isoform/testing` is
 * plain JavaScript already. With these, the command starts without
 * compiling TypeScript: the package works as a published one would.
 */
import { build } from 'esbuild';
import { mkdirSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const common = {
  bundle: true, platform: 'node', format: 'esm', target: 'node20', packages: 'external', logLevel: 'warning',
  sourcemap: false, legalComments: 'none', absWorkingDir: root, splitting: true, chunkNames: 'chunks/[name]-[hash]',
};
await build({ ...common, entryPoints: { 'cli/main': 'src/cli/main.ts', 'cli/importWorker': 'src/cli/importWorker.ts', index: 'src/lib.ts' }, outdir: 'lib', outExtension: { '.js': '.mjs' } });
mkdirSync(`${root}lib`, { recursive: true });
// The build's own stamp: bin/isoform.mjs runs lib/ only when it is newer than every source file.
writeFileSync(`${root}lib/built`, `${new Date().toISOString()}\n`);
