#!/usr/bin/env node
// Runs the TypeScript CLI from the checkout through tsx (a dev dependency).
import { register } from 'tsx/esm/api';

register();
const { runCli } = await import('../src/cli/main.ts');
let progressShown = false;
process.exitCode = await runCli(process.argv.slice(2), {
  out: (t) => { if (progressShown) { process.stderr.write('\n'); progressShown = false; } process.stdout.write(`${t}\n`); },
  err: (t) => { if (progressShown) { process.stderr.write('\n'); progressShown = false; } process.stderr.write(`${t}\n`); },
  // Progress only on a terminal: a line that rewrites itself.
  ...(process.stderr.isTTY ? { progress: (t) => { process.stderr.write(`\r${t}\x1b[K`); progressShown = true; } } : {}),
});
