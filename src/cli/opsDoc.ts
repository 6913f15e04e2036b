/**
 * docs/ops.md, generated from the op declarations, and the small scene each
 * op's thumbnail is rendered from (scripts/docsOps.ts renders them in the
 * editor). A unit test keeps the committed page equal to `opsMarkdown()`.
 */
import { IcosahedronGeometry } from 'three';
import { meshField, weld } from '../import/index.ts';
import {
  allDeclarations, categoryLabels, DEFAULT_CODE_PARAMS, DEFAULT_CODE_SOURCE, defaultParams, getModifier, getOp, isOpKind, type AnyOpDecl, type ParamDecl,
} from '../ops/index.ts';
import { CURRENT_VERSION, FORMAT } from '../scene/index.ts';
import { loadFontsSync } from './fonts.ts';

const categories = Object.keys(categoryLabels) as (keyof typeof categoryLabels)[];

function range(p: ParamDecl): string {
  switch (p.type) {
    case 'float': case 'vec3': {
      const lo = p.min ?? '−∞', hi = p.max ?? '∞';
      return p.min === undefined && p.max === undefined ? 'any' : `${lo} … ${hi}`;
    }
    case 'int': return `${p.min} … ${p.max}`;
    case 'enum': return p.options.map((o) => `\`${o.value}\``).join(', ');
    case 'bool': return 'on / off';
    case 'points': return `${p.minPoints} to ${p.maxPoints} points [x, y, z]`;
    case 'string': return `text, at most ${p.maxLength.toLocaleString('en-GB')} characters${p.multiline ? ', line breaks allowed' : ''}`;
  }
}

const unit = (p: ParamDecl) => ('unit' in p ? ({ length: 'scene units', degrees: 'degrees', none: '' } as const)[p.unit] : '');
const cell = (s: string) => s.replace(/\|/g, '\\|');

function signature(op: AnyOpDecl): string {
  const word = (t: string) => (t === 'sdf3' ? '3D field' : t === 'sdf2' ? '2D field' : t);
  if (op.category === 'modifier') {
    const s = op.signature;
    return `${s.input.map(word).join(' or ')} → ${s.output === 'same' ? 'the same' : word(s.output)}`;
  }
  if (op.category === 'combiner') {
    const s = op.signature;
    const n = s.maxChildren === null ? `${s.minChildren} or more` : s.minChildren === s.maxChildren ? `${s.minChildren}` : `${s.minChildren}–${s.maxChildren}`;
    return `${n} children, all 3D or all 2D → a field of the same type`;
  }
  if (op.category === 'instance') return 'values for its component\'s parameters → the component\'s field';
  if (op.kind === 'code') return 'its inputs (numbers and vec3s) → a 3D field, or a 2D one when its sdf takes a vec2f';
  if (op.kind === 'mesh') return 'a mesh file (STL, OBJ, PLY, glTF), imported as a grid → a 3D field (docs/import.md)';
  return `parameters → ${word(op.signature.output)}`;
}

function entry(op: AnyOpDecl): string {
  const lines = [
    `### ${op.label} (\`${op.kind}\`)`,
    '',
    `<img src="ops/${op.kind}.png" width="200" height="160" alt="${op.label}">`,
    '',
    op.description,
    '',
    `- **Signature:** ${signature(op)}`,
    `- **Exactness:** ${op.exactness}${op.exactnessNote ? ` (${op.exactnessNote})` : ''}`,
    `- **Source:** ${op.citation}`,
  ];
  if (op.params.length > 0) {
    lines.push('', '| Parameter | Type | Default | Valid | Unit | Changes | Help |', '|---|---|---|---|---|---|---|');
    for (const p of op.params) {
      lines.push(`| \`${p.name}\` ${cell(p.label)} | ${p.type} | \`${JSON.stringify(p.default)}\` | ${cell(range(p))} | ${unit(p)} | ${p.structural ? 'shader' : 'values'} | ${cell(p.help)} |`);
    }
  }
  return lines.join('\n');
}

/** The whole catalogue page. */
export function opsMarkdown(): string {
  const all = allDeclarations();
  const count = (c: string) => all.filter((o) => o.category === c).length;
  const parts = [
    '# Op catalogue',
    '',
    '<!-- Generated from src/ops by `npm run docs:ops`; edit the declarations, not this page. -->',
    '',
    `${all.length} ops: ${categories.map((c) => `${count(c)} ${categoryLabels[c].toLowerCase()}`).join(', ')}.`,
    'Exactness follows Quilez: *exact* is the Euclidean distance, *bound* never overestimates it and',
    'is 1-Lipschitz, *approximate* is neither everywhere. Every claim here is checked numerically by',
    '`tests/ops/claims.test.ts`, and every formula against a CPU reference on the GPU by `tests/ops/gpu.test.ts`.',
    'Parameters marked *values* change without rebuilding the shader; *shader* ones rebuild it.',
    'Every op gives a finite field at both ends of every parameter\'s declared range, in the JavaScript target',
    'and on the GPU (`tests/ops/extremes.test.ts`): a stairs or columns blend of size 0 is the plain boolean,',
    'a cone of height 0 is its tip.',
    '',
    'The lattices (gyroid, Schwarz P, Schwarz D, Neovius, lidinoid) are level sets g(q) = 0 of trigonometric',
    'functions, q = 2πp / cell, not distances. Each is a *bound*, so marching never oversteps (the Overstep view',
    'stays clean): the sheet is (|g| − ½tw|∇g|) / (w(G + ½twH)), with G and H the largest gradient and Hessian',
    'of g over a period, which is 1-Lipschitz (`src/ops/primitives/tpms.ts` derives it; claims.test.ts measures it).',
    'Its zero set is where the first-order distance g / |∇g| is half the wall, so `thickness` is the real wall,',
    'corrected to second order per surface: a sheet of thickness 0.4 at a cell of 4 meshes to walls within 1 %',
    '(gyroid, P, D, Neovius) and 2 % (lidinoid) of 0.4, measured by rays through the mesh (`tests/mesh/lattice.test.ts`);',
    'at a sixth of the cell the gyroid, P and D stay within 3.5 % and Neovius comes out 7 % thin. *Solid* is one of',
    'the two labyrinths, grown by half the thickness. Shell hollows any shape to a wall; Infill hollows its first',
    'child to a wall and fills it with its second (a lattice, or any shape) clipped inside.',
  ];
  for (const c of categories) {
    parts.push('', `## ${categoryLabels[c]}`, '');
    parts.push(all.filter((o) => o.category === c).map(entry).join('\n\n'));
  }
  return `${parts.join('\n')}\n`;
}

// ---------------------------------------------------------------- thumbnails

type Json = Record<string, unknown>;
let serial = 0;
function node(kind: string, extra: Json = {}): Json {
  const op = isOpKind(kind) ? getOp(kind) : null;
  return {
    id: `n${++serial}`, kind, name: kind,
    transform: { position: [0, 0, 0], rotation: [0, 0, 0], scale: 1 },
    material: { color: op?.category === 'combiner' ? [1, 1, 1] : [0.85, 0.5, 0.25] },
    params: op ? defaultParams(op) : {}, modifiers: [], children: [],
    // A code node starts as the editor's new one does: a sphere of radius 0.5.
    ...(kind === 'code' ? { source: DEFAULT_CODE_SOURCE, params: { ...DEFAULT_CODE_PARAMS } } : {}),
    ...extra,
  };
}

/** Three instances of a small component (a peg: a post and a cap), each with its own height. */
function instanceThumbnail(): Json {
  const peg = {
    id: 'c1', name: 'Peg', parameters: { height: { value: 0.5, min: 0.1, max: 2 } },
    root: node('smoothUnion', { name: 'Peg', params: { k: 0.08 }, children: [
      node('cappedCylinder', { name: 'Post', params: { radius: 0.12, a: [0, 0, 0], b: [0, { expr: 'height' }, 0] } }),
      node('sphere', { name: 'Cap', params: { radius: 0.2 }, transform: { position: [0, { expr: 'height' }, 0], rotation: [0, 0, 0], scale: 1 } }),
    ] }),
  };
  const instances = [0.3, 0.6, 0.9].map((h, i) => node('instance', {
    name: `Peg ${i + 1}`, component: 'c1', params: { height: h }, transform: at([(i - 1) * 0.55, -0.4, 0]),
    material: { color: [[0.85, 0.35, 0.25], [0.3, 0.6, 0.85], [0.9, 0.75, 0.3]][i] },
  }));
  return {
    format: FORMAT, version: CURRENT_VERSION, components: [peg],
    root: node('union', { children: instances }),
    camera: { position: [1.5, 1.2, 2.1], target: [0, 0.1, 0], fov: 40 },
    render: { background: [0.16, 0.18, 0.22] },
  };
}
const at = (position: number[]) => ({ position, rotation: [0, 0, 0], scale: 1 });

/** The imported mesh of the mesh op's thumbnail: an icosahedron split once, at 48 samples. */
function thumbnailGrid(): Json {
  const g = new IcosahedronGeometry(0.75, 1);
  return meshField(weld(new Float32Array(g.getAttribute('position').array)), { resolution: 48, file: 'icosahedron.stl' }).grid as unknown as Json;
}

/** A scene showing one op on its own, with a camera framing it. */
export function thumbnailDocument(kind: string): Json {
  serial = 0;
  if (kind === 'instance') return instanceThumbnail();
  let subject: Json;
  let front = false;
  let target = [0, 0, 0];
  if (isOpKind(kind)) {
    const op = getOp(kind);
    if (op.kind === 'mesh') {
      // A faceted ball (an icosahedron split once), imported as a person would.
      subject = { ...node(kind), grid: thumbnailGrid() };
    } else if (op.category === 'primitive') {
      subject = node(kind);
      if (op.bounds(defaultParams(op)) === null) {
        // Unbounded fields are shown cut to a box.
        subject = node('intersection', { children: [subject, node('box', { params: { halfExtents: [0.8, 0.8, 0.8] }, material: { color: [1, 1, 1] } })] });
      }
    } else if (op.category === 'primitive2d') {
      subject = node(kind, { modifiers: [{ kind: 'extrude', params: { halfHeight: 0.08 } }] });
      front = true;
    } else if (kind === 'infill') {
      // A ball filled with a gyroid, a corner cut away to show the wall and the lattice.
      subject = node('subtraction', { children: [
        node('infill', { params: { wall: 0.06 }, children: [
          node('sphere', { params: { radius: 0.7 }, material: { color: [0.85, 0.25, 0.2] } }),
          node('gyroid', { params: { cell: 0.35, thickness: 0.04 }, material: { color: [0.2, 0.4, 0.85] } }),
        ] }),
        node('box', { params: { halfExtents: [0.5, 0.5, 0.5] }, transform: at([0.5, 0.5, 0.5]), material: { color: [0.9, 0.8, 0.3] } }),
      ] });
    } else {
      // Carving and overlapping read best with a small box biting into a corner of a larger ball.
      const carve = /Subtraction|Intersection/.test(kind) || kind === 'subtraction' || kind === 'intersection';
      // A thinner blend than the default shows the shapes as well as the blend.
      const params = { ...defaultParams(op), ...('k' in defaultParams(op) ? { k: 0.12 } : {}), ...('r' in defaultParams(op) ? { r: 0.15 } : {}) };
      subject = node(kind, {
        params,
        children: carve ? [
          node('sphere', { params: { radius: 0.6 }, material: { color: [0.85, 0.25, 0.2] } }),
          node('box', { params: { halfExtents: [0.35, 0.35, 0.35] }, transform: at([0.4, 0.3, 0.3]), material: { color: [0.2, 0.4, 0.85] } }),
        ] : [
          node('sphere', { params: { radius: 0.5 }, transform: at([-0.15, 0, 0]), material: { color: [0.85, 0.25, 0.2] } }),
          node('box', { params: { halfExtents: [0.4, 0.3, 0.35] }, transform: at([0.15, 0.05, 0]), material: { color: [0.2, 0.4, 0.85] } }),
        ],
      });
      if (kind.includes('ntersection')) {
        subject = node(kind, { params, children: [
          node('sphere', { params: { radius: 0.6 }, material: { color: [0.85, 0.25, 0.2] } }),
          node('box', { params: { halfExtents: [0.45, 0.45, 0.45] }, transform: at([0.1, 0.1, 0.1]), material: { color: [0.2, 0.4, 0.85] } }),
        ] });
      }
    }
    const b = op.category === 'primitive' ? op.bounds(op.kind === 'code' ? DEFAULT_CODE_PARAMS : defaultParams(op)) : null;
    if (b) target = b.min.map((x, i) => (x + b.max[i]!) / 2);
  } else {
    const mod = getModifier(kind);
    const twoD = !mod.signature.input.includes('sdf3');
    const child = twoD
      ? node('rectangle', { params: { halfWidth: 0.15, halfHeight: 0.3 }, transform: at([0.1, 0, 0]) })
      : kind === 'polarRepeat' ? node('sphere', { params: { radius: 0.15 }, transform: at([0.6, 0, 0]) })
        : kind === 'mirror' ? node('box', { params: { halfExtents: [0.2, 0.3, 0.2] }, transform: at([0.35, 0, 0]) })
          : kind === 'repeat' || kind === 'limitedRepeat' ? node('sphere', { params: { radius: 0.2 } })
            : node('box', { params: { halfExtents: [0.3, 0.3, 0.3] } });
    subject = node('union', {
      modifiers: [{ kind, params: kind === 'repeat' ? { period: [0.6, 0, 0.6] } : {} }],
      children: [child],
    });
    if (kind === 'repeat') subject = node('intersection', { children: [subject, node('box', { params: { halfExtents: [1, 0.3, 1] }, material: { color: [1, 1, 1] } })] });
    // A hollow wall shows only where the shape is cut open.
    if (kind === 'shell') {
      subject = node('subtraction', { children: [subject, node('box', { params: { halfExtents: [0.4, 0.4, 0.4] }, transform: at([0.3, 0.3, 0.3]), material: { color: [0.9, 0.8, 0.3] } })] });
    }
    // The complement fills all space: show it as a hole cut in a block.
    if (kind === 'invert') {
      subject = node('intersection', { children: [
        node('union', { modifiers: [{ kind, params: {} }], children: [node('sphere', { params: { radius: 0.55 }, transform: at([0.3, 0.3, 0.3]) })] }),
        node('box', { params: { halfExtents: [0.5, 0.5, 0.5] } }),
      ] });
    }
  }
  const eye = front ? [0.4, 0.5, 2.4] : [1.7, 1.4, 2.3];
  const camera = { position: eye.map((x, i) => x + target[i]!), target, fov: 40 };
  return {
    format: FORMAT, version: CURRENT_VERSION,
    root: node('union', { children: [subject] }),
    camera,
    render: { background: [0.16, 0.18, 0.22] },
  };
}

/**
 * Every primitive and 2D shape (extruded) in one scene, on a grid, each scaled
 * to about one unit: public/examples/gallery.json, and the e2e gallery test.
 */
export function galleryDocument(): Json {
  serial = 0;
  // The text's box (and so its place in the gallery) comes from its font.
  loadFontsSync();
  // An imported mesh comes from a file: the gallery shows the catalogue's own shapes.
  const kinds = allDeclarations().filter((o) => (o.category === 'primitive' && !o.fromFile) || o.category === 'primitive2d');
  const cols = 9, spacing = 1.25;
  const rows = Math.ceil(kinds.length / cols);
  const children = kinds.map((op, i) => {
    const x = (i % cols - (cols - 1) / 2) * spacing;
    const z = (Math.floor(i / cols) - (rows - 1) / 2) * spacing;
    const hue = i / kinds.length;
    const color = [0.5 + 0.4 * Math.cos(6.283 * hue), 0.5 + 0.4 * Math.cos(6.283 * (hue - 0.33)), 0.5 + 0.4 * Math.cos(6.283 * (hue - 0.67))];
    if (op.category === 'primitive2d') {
      const b = (op as { bounds: (p: unknown) => { min: number[]; max: number[] } | null }).bounds(defaultParams(op));
      const size = b ? Math.max(b.max[0]! - b.min[0]!, b.max[1]! - b.min[1]!) : 1;
      return node(op.kind, {
        name: op.label, material: { color },
        transform: { position: [x, 0.45, z], rotation: [0, 0, 0], scale: Math.min(2, 0.9 / size) },
        modifiers: [{ kind: 'extrude', params: { halfHeight: 0.1 } }],
      });
    }
    const b = (op as { bounds: (p: unknown) => { min: number[]; max: number[] } | null }).bounds(defaultParams(op));
    const size = b ? Math.max(...b.max.map((v, k) => v - b.min[k]!)) : 1;
    const center = b ? b.min.map((v, k) => (v + b.max[k]!) / 2) : [0, 0, 0];
    const s = Math.min(2, 0.9 / size);
    const shape = node(op.kind, {
      name: op.label, material: { color },
      transform: { position: [x - center[0]! * s, 0.45 - center[1]! * s, z - center[2]! * s], rotation: [0, 0, 0], scale: s },
    });
    // Unbounded fields are cut to a cube.
    return b ? shape : node('intersection', {
      name: `${op.label} (cut)`, children: [shape, node('box', {
        name: 'Cut', params: { halfExtents: [0.45, 0.45, 0.45] }, material: { color: [1, 1, 1] },
        transform: { position: [x, 0.45, z], rotation: [0, 0, 0], scale: 1 },
      })],
    });
  });
  return {
    format: FORMAT, version: CURRENT_VERSION,
    root: node('union', { name: 'Gallery', children }),
    camera: { position: [0, 9.5, 9], target: [0, 0, 0.3], fov: 45 },
    render: { maxSteps: 160 },
  };
}
