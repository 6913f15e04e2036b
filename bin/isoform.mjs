#!/usr/bin/env node
// The `isoform` command. It runs the plain JavaScript build (lib/cli/main.mjs,
// made by `npm run build` or npm's prepare step) when that is newer than every
// source file, so it starts at once; in a checkout whose sources changed since,
// it runs the TypeScript through tsx (a dev dependency) instead.
import { existsSync, readdirSync, statSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const built = `${root}lib/built`;

/** The newest modification time under a folder of sources. */
function newest(dir) {
  let t = 0;
  for (const e of readdirSync(dir, { withFileTypes: true })) {
    const p = `${dir}/${e.name}`;
    t = Math.max(t, e.isDirectory() ? newest(p) : statSync(p).mtimeMs);
  }
  return t;
}

const sources = `${root}src`;
const fresh = existsSync(built) && (!existsSync(sources) || statSync(built).mtimeMs >= newest(sources));
let runCli;
if (fresh) {
  ({ runCli } = await import('../lib/cli/main.mjs'));
} else {
  let register;
  try {
    ({ register } = await import('tsx/esm/api'));
  } catch {
    process.stderr.write('isoform: the command is not built (lib/cli/main.mjs) and tsx is not installed to run its sources: run npm run build\n');
    process.exit(2);
  }
  register();
  ({ runCli } = await import('../src/cli/main.ts'));
}
let progressShown = false;
process.exitCode = await runCli(process.argv.slice(2), {
  out: (t) => { if (progressShown) { process.stderr.write('\n'); progressShown = false; } process.stdout.write(`${t}\n`); },
  err: (t) => { if (progressShown) { process.stderr.write('\n'); progressShown = false; } process.stderr.write(`${t}\n`); },
  // Progress only on a terminal: a line that rewrites itself.
  ...(process.stderr.isTTY ? { progress: (t) => { process.stderr.write(`\r${t}\x1b[K`); progressShown = true; } } : {}),
});
