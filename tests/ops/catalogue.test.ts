/** The catalogue is complete and documented: counts, declarations, docs/ops.md and its thumbnails. */
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { galleryDocument, opsMarkdown } from '../../src/cli/opsDoc.ts';
import { allDeclarations, defaultParams } from '../../src/ops/index.ts';
import { checkParamValue, validateDocument } from '../../src/scene/index.ts';

const all = allDeclarations();

describe('the op catalogue', () => {
  it('holds all 33 of Quilez\'s 3D primitives plus the platonic solids, five lattices (gyroid, Schwarz P and D, Neovius, lidinoid), curves, code and imported meshes, 18 2D shapes (text among them), 18 combiners (infill among them), instances, 16 modifiers (shell and sweep among them)', () => {
    const count = (c: string) => all.filter((o) => o.category === c).length;
    expect({ primitive: count('primitive'), primitive2d: count('primitive2d'), combiner: count('combiner'), instance: count('instance'), modifier: count('modifier') })
      .toEqual({ primitive: 44, primitive2d: 18, combiner: 18, instance: 1, modifier: 16 });
  });

  it('declares every op completely: label, description, citation, help on each parameter, valid defaults', () => {
    const problems: string[] = [];
    for (const op of all) {
      if (!op.label || !op.description || !op.citation) problems.push(`${op.kind}: missing label, description or citation`);
      for (const p of op.params) {
        if (!p.help) problems.push(`${op.kind}.${p.name}: no help text`);
        const bad = checkParamValue(p, p.default);
        if (bad) problems.push(`${op.kind}.${p.name}: default ${bad}`);
        if (p.type === 'float' && p.range && (p.range[0] < (p.min ?? -Infinity) || p.range[1] > (p.max ?? Infinity))) {
          problems.push(`${op.kind}.${p.name}: slider range outside the hard limits`);
        }
      }
      if (Object.keys(defaultParams(op)).length !== op.params.length) problems.push(`${op.kind}: duplicate parameter names`);
    }
    expect(problems).toEqual([]);
  });

  it('docs/ops.md is generated from the declarations and up to date (npm run docs:ops rewrites it)', () => {
    expect(readFileSync('docs/ops.md', 'utf8')).toBe(opsMarkdown());
    for (const op of all) expect(existsSync(`docs/ops/${op.kind}.png`), `docs/ops/${op.kind}.png`).toBe(true);
  });

  it('the gallery example holds every primitive and 2D shape (but an imported mesh, which comes from a file) and is a valid, up-to-date document', () => {
    const committed = JSON.parse(readFileSync('public/examples/gallery.json', 'utf8'));
    expect(committed).toEqual(galleryDocument());
    const r = validateDocument(committed);
    expect(r.ok).toBe(true);
    const kinds = new Set<string>();
    const walk = (n: { kind: string; children: unknown[] }) => { kinds.add(n.kind); n.children.forEach((c) => walk(c as typeof n)); };
    walk(committed.root);
    const wanted = all.filter((o) => (o.category === 'primitive' && !o.fromFile) || o.category === 'primitive2d').map((o) => o.kind);
    expect(wanted.filter((k) => !kinds.has(k))).toEqual([]);
  });
});
