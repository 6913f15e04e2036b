/**
 * BENCH=meshfiles: every example meshed at 64 and 128 cells (the JavaScript
 * field, as `isoform mesh`), written in all five formats and read back as a
 * slicer would; prints triangles, the degenerate triangles found in the files
 * (slivers below 1e-10, coinciding corners: the goal is 0), and simplification
 * to a tenth of the triangles with its measured Hausdorff distance.
 */
import { examples } from '../scripts/examples.ts';
import { meshScene, writeMesh, meshFormats, SimplifyRefused } from '../src/mesh/index.ts';
import { validateDocument } from '../src/scene/index.ts';
import { fileFaults } from '../tests/helpers/meshFiles.ts';

export async function benchMeshFiles(): Promise<void> {
  console.log('mesh files (Node): every example at 64 and 128 cells, each format read back and welded');
  let faults = 0;
  for (const e of examples()) {
    const v = validateDocument(e.doc);
    if (!v.ok) continue;
    for (const resolution of [64, 128]) {
      const t0 = performance.now();
      const m = await meshScene(v.doc, { resolution });
      const seconds = (performance.now() - t0) / 1000;
      const found: string[] = [];
      for (const format of meshFormats) {
        const f = await fileFaults(`x.${format}`, writeMesh(m.mesh, format));
        faults += f.slivers + f.collapsed;
        if (f.slivers || f.collapsed) found.push(`${format}: ${f.slivers} slivers, ${f.collapsed} collapsed`);
      }
      let simplified = '';
      try {
        const s = await meshScene(v.doc, { resolution, simplify: { maxTriangles: Math.round(m.report.triangles / 10) } });
        simplified = `; a tenth: ${s.report.triangles.toLocaleString('en')} triangles, Hausdorff ${s.simplified!.error.toPrecision(2)} (a cell is ${m.figures.cellSize.toPrecision(2)})`;
      } catch (err) {
        simplified = `; a tenth: ${err instanceof SimplifyRefused ? `refused (${err.message})` : String(err)}`;
      }
      console.log(`  ${e.id} at ${resolution}: ${m.report.triangles.toLocaleString('en')} triangles in ${seconds.toFixed(1)} s, ${m.report.watertight && m.report.manifold ? 'closed and manifold' : 'NOT closed and manifold'}`
        + `${m.leftOut.length ? `, left out ${m.leftOut.join(', ')}` : ''}; degenerate in the files: ${found.length ? found.join('; ') : 'none'}${simplified}`);
    }
  }
  console.log(`  degenerate triangles in all files: ${faults}`);
}
