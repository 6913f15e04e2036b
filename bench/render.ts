/**
 * `isoform render` of the twelve examples (not the 1,000-node one), each in a
 * command of its own and all twelve in one batch: wall time per scene of the
 * whole command (Node, the browser's start, compile and draw on SwiftShader).
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export function benchRender(size = '320x240'): void {
  const scenes = readdirSync('public/examples').filter((f) => f.endsWith('.json') && f !== 'index.json' && f !== 'thousand.json').map((f) => `public/examples/${f}`);
  const dir = mkdtempSync(join(tmpdir(), 'isoform-bench-render-'));
  const run = (args: string[]) => {
    const t0 = performance.now();
    const r = spawnSync(process.execPath, ['bin/isoform.mjs', 'render', ...args, '--size', size], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`isoform render ${args.join(' ')}: ${r.stderr}`);
    return performance.now() - t0;
  };
  console.log(`\nisoform render, ${scenes.length} examples at ${size} (wall time of the command, SwiftShader):`);
  let single = 0;
  for (const s of scenes) {
    const ms = run([s, '--out', join(dir, 'one.png')]);
    single += ms;
    console.log(`  ${s.replace('public/examples/', '').padEnd(24)} alone: ${(ms / 1000).toFixed(2)} s`);
  }
  const batch = run([...scenes, '--out-dir', dir]);
  console.log(`  one command each: ${(single / 1000).toFixed(1)} s in all, ${(single / scenes.length / 1000).toFixed(2)} s a scene`);
  console.log(`  one batch of ${scenes.length}:    ${(batch / 1000).toFixed(1)} s in all, ${(batch / scenes.length / 1000).toFixed(2)} s a scene (${(single / batch).toFixed(2)}x faster)`);
}
