/**
 * BENCH=import: `isoform import` as whole processes on a 100,000-triangle
 * closed mesh (a torus knot) and a 1,000,000-triangle scan-like one (a sphere
 * with noise on its surface, as a scanner's points would be), at 128 and 256
 * samples, beside mesh2sdf (PyPI, a C++ grid SDF without winding numbers) and
 * libigl's signed_distance with fast winding numbers (PyPI), on the same
 * grid, in the same run. Also the grid's memory and the scene file's size.
 * The Python tools are run where `python3 -c "import mesh2sdf, igl"` works
 * (`pip install mesh2sdf libigl`); libigl evaluates every grid point
 * exactly, so it runs at 128 on the smaller mesh only (minutes otherwise).
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { IcosahedronGeometry, TorusKnotGeometry, type BufferGeometry } from 'three';

function stl(g: BufferGeometry, path: string, displace?: (x: number, y: number, z: number) => number): number {
  const p = (g.index ? g.toNonIndexed() : g).getAttribute('position').array as Float32Array;
  const n = p.length / 9;
  const bytes = new Uint8Array(84 + 50 * n);
  const v = new DataView(bytes.buffer);
  v.setUint32(80, n, true);
  for (let t = 0; t < n; t++) {
    for (let k = 0; k < 3; k++) {
      let x = p[t * 9 + k * 3]!, y = p[t * 9 + k * 3 + 1]!, z = p[t * 9 + k * 3 + 2]!;
      if (displace) {
        const s = 1 + displace(x, y, z);
        x *= s; y *= s; z *= s;
      }
      v.setFloat32(84 + t * 50 + 12 + k * 12, x, true);
      v.setFloat32(84 + t * 50 + 16 + k * 12, y, true);
      v.setFloat32(84 + t * 50 + 20 + k * 12, z, true);
    }
  }
  writeFileSync(path, bytes);
  return n;
}

const python = `
import sys, time, numpy as np, trimesh
t0 = time.time()
tool, path, res = sys.argv[1], sys.argv[2], int(sys.argv[3])
lo = np.array([float(x) for x in sys.argv[4].split(',')]); hi = np.array([float(x) for x in sys.argv[5].split(',')]); size = [int(x) for x in sys.argv[6].split(',')]
m = trimesh.load(path, process=False)
V, F = np.asarray(m.vertices, dtype=np.float64), np.asarray(m.faces, dtype=np.int64)
if tool == 'mesh2sdf':
    import mesh2sdf
    # mesh2sdf samples a cube [-1, 1]^3 at res^3: the mesh goes into it as our grid's box does.
    c = (lo + hi) / 2; s = (hi - lo).max() / 2
    sdf = mesh2sdf.compute((V - c) / s, F, res, fix=False, level=2 / res, return_mesh=False)
    print('points', sdf.size)
else:
    import igl
    axes = [np.linspace(lo[i], hi[i], size[i]) for i in range(3)]
    P = np.stack(np.meshgrid(*axes, indexing='ij'), -1).reshape(-1, 3)
    S, I, C, N = igl.signed_distance(P, V, F.astype(np.int64), sign_type=igl.SIGNED_DISTANCE_TYPE_FAST_WINDING_NUMBER)
    print('points', len(S))
print('seconds', time.time() - t0)
`;

function timed(cmd: string, args: string[]): { seconds: number; out: string; ok: boolean } {
  const t0 = performance.now();
  const r = spawnSync(cmd, args, { encoding: 'utf8', timeout: 900_000 });
  return { seconds: (performance.now() - t0) / 1000, out: `${r.stdout}${r.stderr}`, ok: r.status === 0 };
}

export function benchImport(): void {
  const dir = mkdtempSync(join(tmpdir(), 'isoform-bench-import-'));
  const knot = join(dir, 'knot-100k.stl'), scan = join(dir, 'scan-1m.stl');
  const knotTris = stl(new TorusKnotGeometry(1, 0.3, 1000, 50), knot);
  // Scan-like: a million triangles of a sphere with a bumpy, noisy surface.
  const scanTris = stl(new IcosahedronGeometry(1, 223), scan, (x, y, z) => 0.04 * Math.sin(9 * x) * Math.sin(7 * y + 1) * Math.sin(8 * z + 2) + 0.004 * Math.sin(97 * x + 31 * y) * Math.cos(89 * z));
  const script = join(dir, 'sdf.py');
  writeFileSync(script, python);
  const havePython = spawnSync('python3', ['-c', 'import mesh2sdf, igl, trimesh'], { encoding: 'utf8' }).status === 0;
  console.log(`\nmesh import (isoform import, whole processes; meshes ${(statSync(knot).size / 2 ** 20).toFixed(1)} MB and ${(statSync(scan).size / 2 ** 20).toFixed(0)} MB of binary STL)`);
  if (!havePython) console.log('  (mesh2sdf and libigl skipped: pip install mesh2sdf libigl trimesh)');
  for (const [label, path, tris] of [['closed torus knot', knot, knotTris], ['scan-like sphere', scan, scanTris]] as const) {
    for (const res of [128, 256]) {
      const out = join(dir, `out-${res}.json`);
      const ours = timed(process.execPath, ['bin/isoform.mjs', 'import', path, '--out', out, '--resolution', String(res)]);
      const field = /field ([\d.]+) s/.exec(ours.out)?.[1];
      const grid = /grid: (\d+) x (\d+) x (\d+)/.exec(ours.out);
      const size = grid ? [Number(grid[1]), Number(grid[2]), Number(grid[3])] : [0, 0, 0];
      const doc = ours.ok ? JSON.parse(readFileSync(out, 'utf8')) : null;
      const g = doc?.root.children[0].grid;
      const row = [`  ${label}, ${tris.toLocaleString('en')} triangles, ${res}: isoform ${ours.seconds.toFixed(1)} s (field ${field ?? '?'} s)`,
        `grid ${size.join(' x ')}, ${(size[0]! * size[1]! * size[2]! / 2 ** 20).toFixed(1)} MB on the GPU, file ${(statSync(out).size / 1024).toFixed(0)} KB`];
      if (!ours.ok) row.push(`FAILED: ${ours.out.trim().split('\n').pop()}`);
      if (havePython && g) {
        const box = [g.min.join(','), g.max.join(','), g.size.join(',')];
        const m2s = timed('python3', [script, 'mesh2sdf', path, String(res), ...box]);
        row.push(m2s.ok ? `mesh2sdf ${m2s.seconds.toFixed(1)} s (${(ours.seconds / m2s.seconds).toFixed(2)}x ours/theirs)` : `mesh2sdf failed: ${m2s.out.trim().split('\n').pop()}`);
        if (res === 128 && tris < 200_000) {
          const igl = timed('python3', [script, 'igl', path, String(res), ...box]);
          row.push(igl.ok ? `libigl ${igl.seconds.toFixed(1)} s` : `libigl failed: ${igl.out.trim().split('\n').pop()}`);
        }
      }
      console.log(row.join('; '));
    }
  }
}
