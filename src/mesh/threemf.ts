/**
 * 3MF, the printing format: a zip (fflate) of the OPC parts and the core
 * model XML. One object per part, its triangles with a basic material group
 * of the mesh's colours (each triangle its corners' mean, to 5 bits a
 * channel). Scene units are written as the `unit` asked for (one scene unit
 * is one millimetre by default), and the scene's y-up axes turn to the
 * printer's z-up: (x, y, z) is written as (x, -z, y), a rotation, so nothing
 * is mirrored. Coordinates are the float32 values of the mesh, printed with
 * nine significant digits so that a reader's float32 is the same number.
 */
import { zipSync, strToU8 } from 'fflate';
import type { ColoredMesh, MeshPart } from './writers.ts';

export const threeMfUnits = ['micron', 'mm', 'cm', 'm', 'inch', 'foot'] as const;
export type ThreeMfUnit = (typeof threeMfUnits)[number];
const unitNames: Record<ThreeMfUnit, string> = { micron: 'micron', mm: 'millimeter', cm: 'centimeter', m: 'meter', inch: 'inch', foot: 'foot' };

const CONTENT_TYPES = `<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">
  <Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>
  <Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/>
</Types>
`;
const RELS = `<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">
  <Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>
</Relationships>
`;

const num = (x: number) => {
  const s = Number(x.toPrecision(9)).toString();
  return s === '-0' ? '0' : s;
};
const hex = (c: number) => Math.round(Math.min(1, Math.max(0, c)) * 255).toString(16).padStart(2, '0');
/** Linear RGB to the sRGB the file's display colours are. */
const srgb = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
const escape = (s: string) => s.replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' }[c]!));

/** The 3MF file of one mesh or of several named parts. */
export function write3mf(input: ColoredMesh | readonly MeshPart[], unit: ThreeMfUnit = 'mm'): Uint8Array {
  const parts: readonly MeshPart[] = 'positions' in input ? [{ name: 'Isoform mesh', mesh: input }] : input;
  // One palette for the file: the colours of every part's triangles.
  const palette = new Map<number, number>();
  const colours: string[] = [];
  const triangleColours = parts.map(({ mesh: m }) => {
    if (!m.colors) return null;
    const c = m.colors, ix = m.indices;
    const out = new Uint32Array(ix.length / 3);
    for (let t = 0; t < out.length; t++) {
      const rgb = [0, 1, 2].map((k) => (c[ix[t * 3]! * 3 + k]! + c[ix[t * 3 + 1]! * 3 + k]! + c[ix[t * 3 + 2]! * 3 + k]!) / 3);
      const q = rgb.map((x) => Math.round(Math.min(1, Math.max(0, srgb(x))) * 31));
      const key = (q[0]! << 10) | (q[1]! << 5) | q[2]!;
      let at = palette.get(key);
      if (at === undefined) {
        at = colours.length;
        palette.set(key, at);
        colours.push(`#${q.map((x) => hex(x / 31)).join('')}`);
      }
      out[t] = at;
    }
    return out;
  });
  const lines: string[] = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<model unit="${unitNames[unit]}" xml:lang="en-US" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">`,
    '  <metadata name="Application">Isoform</metadata>',
    '  <resources>',
  ];
  if (colours.length > 0) {
    lines.push('    <basematerials id="1">');
    colours.forEach((c, i) => lines.push(`      <base name="colour ${i + 1}" displaycolor="${c}"/>`));
    lines.push('    </basematerials>');
  }
  parts.forEach(({ name, mesh: m }, i) => {
    const p = m.positions, ix = m.indices, tc = triangleColours[i];
    lines.push(`    <object id="${i + 2}" type="model" name="${escape(name)}"${tc ? ' pid="1" pindex="0"' : ''}>`, '      <mesh>', '        <vertices>');
    for (let v = 0; v < p.length / 3; v++) {
      lines.push(`          <vertex x="${num(p[v * 3]!)}" y="${num(-p[v * 3 + 2]!)}" z="${num(p[v * 3 + 1]!)}"/>`);
    }
    lines.push('        </vertices>', '        <triangles>');
    for (let t = 0; t < ix.length / 3; t++) {
      const colour = tc ? ` pid="1" p1="${tc[t]}"` : '';
      lines.push(`          <triangle v1="${ix[t * 3]}" v2="${ix[t * 3 + 1]}" v3="${ix[t * 3 + 2]}"${colour}/>`);
    }
    lines.push('        </triangles>', '      </mesh>', '    </object>');
  });
  lines.push('  </resources>', '  <build>');
  parts.forEach((_, i) => lines.push(`    <item objectid="${i + 2}"/>`));
  lines.push('  </build>', '</model>', '');
  return zipSync({
    '[Content_Types].xml': strToU8(CONTENT_TYPES),
    '_rels/.rels': strToU8(RELS),
    '3D/3dmodel.model': strToU8(lines.join('\n')),
  }, { level: 6 });
}
