/**
 * glslangValidator (Debian package glslang-tools): proves GLSL ES 3.00 and
 * HLSL compile. Found at GLSLANG_PATH, default `glslangValidator` on PATH.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const tool = process.env.GLSLANG_PATH ?? 'glslangValidator';
const dir = mkdtempSync(join(tmpdir(), 'isoform-glslang-'));
let serial = 0;

function run(args: string[], source: string, ext: string): string[] {
  const file = join(dir, `shader${serial++}.${ext}`);
  writeFileSync(file, source);
  try {
    execFileSync(tool, [...args, file], { encoding: 'utf8', stdio: 'pipe' });
    return [];
  } catch (e) {
    const err = e as { code?: string; stdout?: string };
    if (err.code === 'ENOENT') {
      throw new Error(`${tool} was not found: install it (Debian/Ubuntu: apt-get install -y glslang-tools) or set GLSLANG_PATH`);
    }
    return (err.stdout ?? String(e)).split('\n').filter((l) => /ERROR/.test(l));
  }
}

/** Errors compiling a GLSL ES 3.00 fragment shader (empty when it compiles). */
export const glslErrors = (source: string): string[] => run(['-S', 'frag'], source, 'frag');

/** Errors compiling HLSL with entry point `main` as a pixel shader, to SPIR-V. */
export const hlslErrors = (source: string): string[] => run(['-D', '-V', '-e', 'main', '-S', 'frag', '-o', join(dir, 'out.spv')], source, 'hlsl');
