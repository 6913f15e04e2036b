/** Runs requests in a fresh `dawnServer.mjs` process and returns its results. */
import { spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const serverPath = fileURLToPath(new URL('./dawnServer.mjs', import.meta.url));

function runOnce<T>(requests: readonly Record<string, unknown>[]): Promise<T[]> {
  return new Promise((resolve, reject) => {
    // A plain Node with a minimal environment: loader hooks inherited through NODE_OPTIONS (Vitest's, tsx's) make Dawn abort.
    const env: Record<string, string> = { PATH: process.env.PATH ?? '/usr/bin:/bin' };
    for (const k of ['HOME', 'VK_ICD_FILENAMES', 'TMPDIR']) if (process.env[k]) env[k] = process.env[k]!;
    const dir = mkdtempSync(join(tmpdir(), 'isoform-dawn-'));
    const file = join(dir, 'requests.jsonl');
    writeFileSync(file, requests.map((r, id) => JSON.stringify({ ...r, id })).join('\n'));
    const answers = join(dir, 'answers.jsonl');
    const child = spawn(process.execPath, [serverPath, file, answers], { stdio: 'ignore', env });
    // A helper that hangs (it can deadlock at start-up, like it can crash) is killed and retried.
    const timer = setTimeout(() => child.kill('SIGKILL'), 10000);
    child.on('close', (code, signal) => {
      clearTimeout(timer);
      const out = existsSync(answers) ? readFileSync(answers, 'utf8') : '';
      rmSync(dir, { recursive: true, force: true });
      const byId = new Map<number, { result?: T; error?: string }>();
      for (const line of out.split('\n')) if (line.trim()) {
        const msg = JSON.parse(line) as { id: number; result?: T; error?: string };
        byId.set(msg.id, msg);
      }
      const results: T[] = [];
      for (let i = 0; i < requests.length; i++) {
        const msg = byId.get(i);
        if (!msg) {
          reject(new HelperCrash(`the Dawn helper ended (code ${code}, signal ${signal}) before answering request ${i}`));
          return;
        }
        if (msg.error !== undefined) {
          reject(new Error(msg.error));
          return;
        }
        results.push(msg.result as T);
      }
      resolve(results);
    });
  });
}

class HelperCrash extends Error {}

/**
 * Runs requests in a fresh helper process. Dawn on SwiftShader sometimes
 * crashes or hangs at start-up on a loaded 2-core machine, whatever the
 * request, so that is retried a few times; a request that fails every time fails.
 */
export async function runDawn<T>(requests: readonly Record<string, unknown>[]): Promise<T[]> {
  for (let attempt = 1; ; attempt++) {
    try {
      return await runOnce<T>(requests);
    } catch (e) {
      if (!(e instanceof HelperCrash) || attempt >= 8) throw e;
    }
  }
}
