/**
 * Reads a written mesh file back as a slicer would: the file's own numbers
 * (float32 in STL, PLY, GLB and 3MF; decimal text in OBJ), triangles welded by
 * exact position, and counts what slicers complain of.
 */
import { strFromU8, unzipSync } from 'fflate';
import { parseMeshFile } from '../../src/import/parse.ts';
import { weld } from '../../src/import/weld.ts';

export interface FileFaults {
  readonly triangles: number;
  /** Triangles whose corners coincide after the file's rounding. */
  readonly collapsed: number;
  /** Triangles of area below `minArea`. */
  readonly slivers: number;
}

/** Counts degenerate triangles in triangle soup (nine floats a triangle). */
export function soupFaults(soup: Float32Array, minArea = 1e-10): FileFaults {
  const triangles = soup.length / 9;
  const { indices } = weld(soup);
  let slivers = 0;
  for (let t = 0; t < triangles; t++) {
    const o = t * 9;
    const ux = soup[o + 3]! - soup[o]!, uy = soup[o + 4]! - soup[o + 1]!, uz = soup[o + 5]! - soup[o + 2]!;
    const vx = soup[o + 6]! - soup[o]!, vy = soup[o + 7]! - soup[o + 1]!, vz = soup[o + 8]! - soup[o + 2]!;
    const area = 0.5 * Math.hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
    if (area < minArea) slivers++;
  }
  return { triangles, collapsed: triangles - indices.length / 3, slivers };
}

/**
 * A 3MF file's triangles, read from its model XML by hand (the importer does not read 3MF;
 * tests/mesh/print.test.ts also reads files through three.js's 3MFLoader in Chromium).
 */
export function threeMfSoup(bytes: Uint8Array): Float32Array {
  const xml = strFromU8(unzipSync(bytes)['3D/3dmodel.model']!);
  const out: number[] = [];
  for (const object of xml.split('<object ').slice(1)) {
    const v = [...object.matchAll(/<vertex x="([^"]+)" y="([^"]+)" z="([^"]+)"/g)].map((m) => [Number(m[1]), Number(m[2]), Number(m[3])]);
    for (const t of object.matchAll(/<triangle v1="(\d+)" v2="(\d+)" v3="(\d+)"/g)) for (const k of [1, 2, 3]) out.push(...v[Number(t[k])]!);
  }
  return Float32Array.from(out);
}

/** The faults of a written file (any format the importer reads, and 3MF). */
export async function fileFaults(name: string, bytes: Uint8Array, minArea = 1e-10): Promise<FileFaults> {
  return soupFaults(name.endsWith('.3mf') ? threeMfSoup(bytes) : (await parseMeshFile(name, bytes)).soup, minArea);
}
