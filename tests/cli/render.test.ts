/**
 * `isoform render` and `isoform snapshot` in the system Chromium on
 * SwiftShader: three examples match their committed pictures, a second run
 * is byte-identical, a snapshot passes against its own picture and fails
 * (with a diff image) after a one-value change, and no browser means a
 * message and exit code 2.
 */
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { runCli } from '../../src/cli/main.ts';
import { comparePngs } from '../../src/cli/render.ts';

const examples = ['hello-sdf', 'mechanical-part', 'twisted-repetition'];
const size = ['--size', '160x120'];

async function cli(args: string[]): Promise<{ code: number; out: string; err: string }> {
  let out = '', err = '';
  const code = await runCli(args, { out: (t) => { out += `${t}\n`; }, err: (t) => { err += `${t}\n`; } });
  return { code, out, err };
}

describe('isoform render', () => {
  it('renders three examples in one browser session as their committed pictures, and again byte for byte', async () => {
    const runs: Buffer[][] = [];
    for (let run = 0; run < 2; run++) {
      const dir = mkdtempSync(join(tmpdir(), 'isoform-render-'));
      const r = await cli(['render', ...examples.map((e) => `public/examples/${e}.json`), '--out-dir', dir, ...size]);
      expect(r.err).toBe('');
      expect(r.code).toBe(0);
      expect(r.out).toMatch(/3 scenes in [\d.]+ s \(browser start [\d.]+ s\) on .*swiftshader/i);
      runs.push(examples.map((e) => readFileSync(join(dir, `${e}.png`))));
    }
    for (const [i, e] of examples.entries()) {
      expect(runs[1]![i]!.equals(runs[0]![i]!), `${e}: two runs, the same bytes`).toBe(true);
      // Against the committed picture, with a tolerance: another machine's Chromium may round a few pixels apart.
      const { share, sizeMismatch } = await comparePngs(runs[0]![i]!, readFileSync(`tests/cli/render/${e}.png`));
      expect(sizeMismatch).toBeNull();
      expect(share, `${e}: share of pixels unlike tests/cli/render/${e}.png`).toBeLessThan(0.005);
    }
  }, 120_000);

  it('snapshot: passes against its own picture, fails with a diff after one value changes; --update makes the reference', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'isoform-snapshot-'));
    const ref = join(dir, 'ref.png');
    const made = await cli(['snapshot', 'public/examples/hello-sdf.json', '--expect', ref, '--update', ...size]);
    expect(made.code).toBe(0);
    expect(existsSync(ref)).toBe(true);
    const same = await cli(['snapshot', 'public/examples/hello-sdf.json', '--expect', ref, ...size]);
    expect(same.code).toBe(0);
    expect(same.out).toContain('matches');

    // One value: the ball's radius.
    const doc = JSON.parse(readFileSync('public/examples/hello-sdf.json', 'utf8'));
    const ball = (function find(n: { kind: string; params: Record<string, unknown>; children: unknown[] }): typeof n | null {
      return n.kind === 'sphere' ? n : n.children.map((c) => find(c as typeof n)).find(Boolean) ?? null;
    })(doc.root)!;
    ball.params.radius = (ball.params.radius as number) - 0.15;
    writeFileSync(join(dir, 'changed.json'), JSON.stringify(doc));
    const diff = join(dir, 'diff.png');
    const changed = await cli(['snapshot', join(dir, 'changed.json'), '--expect', ref, '--diff', diff, ...size]);
    expect(changed.code).toBe(1);
    expect(changed.err).toMatch(/[\d.]+ % of pixels differ from .*ref\.png \(tolerance 2\.00 %\); the differences are red in .*diff\.png/);
    expect(existsSync(diff)).toBe(true);
    const share = Number(/([\d.]+) % of pixels/.exec(changed.err)![1]) / 100;
    expect(share).toBeGreaterThan(0.02);
    // A reference that is not there: say how to make it.
    const none = await cli(['snapshot', 'public/examples/hello-sdf.json', '--expect', join(dir, 'none.png'), ...size]);
    expect(none.code).toBe(1);
    expect(none.err).toContain('run again with --update');
  }, 120_000);

  it('without a browser: a message that says what to install, exit code 2, no stack trace', async () => {
    const saved = process.env.CHROMIUM_PATH;
    process.env.CHROMIUM_PATH = '/nonexistent/chromium';
    try {
      const r = await cli(['render', 'public/examples/hello-sdf.json', '--out', join(tmpdir(), 'never.png')]);
      expect(r.code).toBe(2);
      expect(r.err.trim()).toBe('isoform render: Chromium was not found at /nonexistent/chromium. Install it (Debian/Ubuntu: apt-get install -y chromium libvulkan1) or set CHROMIUM_PATH to a Chromium or Chrome binary.');
    } finally {
      if (saved === undefined) delete process.env.CHROMIUM_PATH;
      else process.env.CHROMIUM_PATH = saved;
    }
    const bad = await cli(['render', 'public/examples/hello-sdf.json', '--out', 'x.png', '--size', 'big']);
    expect(bad.code).toBe(2);
    expect(bad.err).toContain('--size "big": give WxH');
  });
});
