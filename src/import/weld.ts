/**
 * Triangle soups to indexed meshes: vertices at the same position (bit for
 * bit, after float32 rounding) become one, so that closedness can be told
 * from shared edges. Triangles with a repeated vertex are dropped. One hash
 * table of the vertices' bits, no strings, so a scan of millions of
 * triangles stays within its arrays.
 */
import type { TriangleMesh } from './field.ts';

/** Welds `soup` (nine floats a triangle). */
export function weld(soup: Float32Array): TriangleMesh & { readonly dropped: number } {
  const bits = new Uint32Array(soup.buffer, soup.byteOffset, soup.length);
  const corners = soup.length / 3;
  let cap = 1;
  while (cap < corners * 2) cap *= 2;
  const table = new Int32Array(cap).fill(-1);
  const positions = new Float32Array(soup.length);
  const posBits = new Uint32Array(positions.buffer);
  const remap = new Uint32Array(corners);
  let count = 0;
  for (let v = 0; v < corners; v++) {
    const a = bits[v * 3]!, b = bits[v * 3 + 1]!, c = bits[v * 3 + 2]!;
    // -0 and 0 are one position.
    const x = a === 0x80000000 ? 0 : a, y = b === 0x80000000 ? 0 : b, z = c === 0x80000000 ? 0 : c;
    let h = (Math.imul(x, 0x9e3779b1) ^ Math.imul(y, 0x85ebca77) ^ Math.imul(z, 0xc2b2ae3d)) >>> 0;
    h = (h ^ (h >>> 15)) & (cap - 1);
    for (;;) {
      const e = table[h]!;
      if (e < 0) {
        table[h] = count;
        posBits[count * 3] = x; posBits[count * 3 + 1] = y; posBits[count * 3 + 2] = z;
        remap[v] = count++;
        break;
      }
      if (posBits[e * 3] === x && posBits[e * 3 + 1] === y && posBits[e * 3 + 2] === z) { remap[v] = e; break; }
      h = (h + 1) & (cap - 1);
    }
  }
  const indices = new Uint32Array(corners);
  let kept = 0;
  for (let t = 0; t < corners; t += 3) {
    const a = remap[t]!, b = remap[t + 1]!, c = remap[t + 2]!;
    if (a === b || b === c || a === c) continue;
    indices[kept++] = a; indices[kept++] = b; indices[kept++] = c;
  }
  return { positions: positions.slice(0, count * 3), indices: indices.slice(0, kept), dropped: (corners - kept) / 3 };
}
