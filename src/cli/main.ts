/**
 * The `isoform` command: validate and compile scenes without a browser.
 *   isoform validate <scene.json>
 *   isoform compile <scene.json> [--target wgsl|glsl|hlsl|js] [--inline-values] [--param NAME=VALUE ...]
 *   isoform export <scene.json> --to shadertoy|glsl|hlsl|unity|wgsl [--out <file>] [--param NAME=VALUE ...]
 *   isoform mesh <scene.json> --out <file.stl|obj|ply|glb|3mf> [--resolution N | --cell S] [--bounds x0,y0,z0,x1,y1,z1] [--sharp | --smooth] [--colors] [--parts] [--include-infinite] [--max-triangles N] [--max-error E] [--unit mm|cm|m|inch|foot|micron] [--report] [--workers N] [--param NAME=VALUE ...]
 *   isoform render / snapshot: pictures of scenes, headless (renderCommand.ts)
 *   isoform import <mesh.stl|obj|ply|glb|gltf> --out <scene.json> [--resolution N] [--into <scene.json>] [--workers N]
 *   isoform serve / invite / revoke: the sync server and room links (syncCommands.ts)
 *   isoform ops [--json]
 *   isoform --help
 * Exit codes (`exitCodes`, printed by --help): 0 done, 1 the input is invalid
 * or the result failed its check, 2 the command line is wrong (or nothing to
 * render with), 3 an internal error.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { printGlsl, printHlsl } from '../ast/index.ts';
import { compileJs, compileScene, exportShader, ExportRefused, exportTargets, lowerScene, type ExportedShader, type ExportTarget } from '../codegen/index.ts';
import { dirname, join } from 'node:path';
import { runImport } from './importCommand.ts';
import { allDeclarations, categoryLabels } from '../ops/index.ts';
import { loadFontsSync } from './fonts.ts';
import { documentFonts, formatErrors, parametersOf, parseDocument, sceneDiagnostics, setParameterValue, type SceneDocument } from '../scene/index.ts';
import {
  defaultMeshBounds, formatOf, MESH_RESOLUTION, meshFormats, meshScene, partsOf, threeMfUnits, wallSamples, write3mf, writeGlb, writeMesh,
  type Box, type MeshResult, type ThreeMfUnit, type WallSample,
} from '../mesh/index.ts';
import { availableParallelism } from 'node:os';
import { workerField } from './meshWorkers.ts';
import { renderUsage, runRenderCommand } from './renderCommand.ts';
import { runInvite, runRevoke, runServe, syncUsage } from './syncCommands.ts';

/** What each exit status means, for every command (shown by --help and the README). */
export const exitCodes: readonly (readonly [number, string])[] = [
  [0, 'done (validate: the scene is valid; snapshot: it matches)'],
  [1, 'the input is invalid (a scene that does not validate, a file that cannot be read or written), or the result failed its check (a snapshot that differs, a mesh that is not watertight)'],
  [2, 'the command line is wrong (an unknown command or option, a bad value, an unknown --param or one out of range), or there is nothing to render with'],
  [3, 'an internal error: a bug in Isoform'],
];

const usage = `usage:
  isoform validate <scene.json>
  isoform compile <scene.json> [--target wgsl|glsl|hlsl|js] [--inline-values] [--param NAME=VALUE ...]
  isoform export <scene.json> --to shadertoy|glsl|hlsl|unity|wgsl [--out <file>] [--param NAME=VALUE ...]
  isoform mesh <scene.json> --out <file.stl|obj|ply|glb|3mf> [--resolution N | --cell S] [--bounds x0,y0,z0,x1,y1,z1] [--sharp | --smooth] [--colors] [--parts] [--include-infinite] [--max-triangles N] [--max-error E] [--unit mm|cm|m|inch|foot|micron] [--report] [--workers N] [--param NAME=VALUE ...]
${renderUsage}
  isoform import <mesh.stl|obj|ply|glb|gltf> --out <scene.json> [--resolution N] [--into <scene.json>] [--workers N]
${syncUsage}
  isoform ops [--json]
  isoform --help

--param NAME=VALUE (repeatable) sets one of the scene's parameters for this run (docs/parameters.md).

exit codes:
${exitCodes.map(([code, what]) => `  ${code}  ${what}`).join('\n')}`;

interface Io {
  out(text: string): void;
  err(text: string): void;
  /** A line that replaces itself (progress on a terminal); absent: no progress shown. */
  progress?(text: string): void;
}

/** A scene, or the exit status that says why there is none (1: invalid, 2: a bad --param). */
export type Loaded = { readonly doc: SceneDocument } | { readonly status: 1 | 2 };

/** The `--param NAME=VALUE` pairs of a command line, or what is wrong with one. */
export function paramOverrides(rest: readonly string[]): { ok: true; values: [string, number][] } | { ok: false; error: string } {
  const values: [string, number][] = [];
  for (let i = 0; i < rest.length; i++) {
    if (rest[i] !== '--param') continue;
    const text = rest[i + 1];
    const m = text === undefined ? null : /^([A-Za-z][A-Za-z0-9_]*)=(.+)$/.exec(text);
    if (!m || !Number.isFinite(Number(m[2]))) return { ok: false, error: `--param ${JSON.stringify(text ?? '')}: give NAME=VALUE, a parameter of the scene and a number (for example --param width=2.5)` };
    values.push([m[1]!, Number(m[2])]);
  }
  return { ok: true, values };
}

/** The scene with the command line's --param values set; a name it lacks or a value out of range is a usage error. */
function withOverrides(doc: SceneDocument, path: string, values: readonly [string, number][], io: Io): SceneDocument | null {
  let out = doc;
  for (const [name, value] of values) {
    if (!(name in parametersOf(out))) {
      const known = Object.keys(parametersOf(out));
      io.err(`--param ${name}=${value}: ${path} has no parameter ${name} (${known.length > 0 ? `it has: ${known.join(', ')}` : 'it has none'})`);
      return null;
    }
    const r = setParameterValue(out, name, value);
    if (!r.ok) {
      io.err(`--param ${name}=${value}: ${r.error}`);
      return null;
    }
    out = r.doc;
  }
  return out;
}

/** Reads and validates a scene, then applies --param values. */
export function loadScene(path: string | undefined, rest: readonly string[], io: Io): Loaded {
  const overrides = paramOverrides(rest);
  if (!overrides.ok) { io.err(overrides.error); return { status: 2 }; }
  const doc = load(path, io);
  if (!doc) return { status: 1 };
  const set = withOverrides(doc, path!, overrides.values, io);
  return set ? { doc: set } : { status: 2 };
}

function load(path: string | undefined, io: Io): SceneDocument | null {
  if (!path) {
    io.err(`missing <scene.json>\n${usage}`);
    return null;
  }
  let text: string;
  try {
    text = readFileSync(path, 'utf8');
  } catch (e) {
    io.err(`${path}: cannot read the file: ${(e as Error).message}`);
    return null;
  }
  const r = parseDocument(text);
  if (!r.ok) {
    io.err(formatErrors(r.errors).split('\n').map((l) => `${path}: ${l}`).join('\n'));
    return null;
  }
  for (const n of r.notices) io.err(`${path}: notice: ${n}`);
  loadFontsSync(documentFonts(r.doc));
  return r.doc;
}

/**
 * Runs the CLI; returns the exit code. A failure inside Isoform on a valid
 * document is a bug: it is reported in one line (exit 3), never as a stack trace.
 */
export function runCli(args: readonly string[], io: Io): number | Promise<number> {
  const internal = (e: unknown) => {
    io.err(`isoform: internal error: ${(e as Error).message ?? String(e)} (this is a bug in Isoform; please report it with the file)`);
    return 3;
  };
  try {
    if (args[0] === '--help' || args[0] === '-h' || args[0] === 'help') {
      io.out(usage);
      return 0;
    }
    if (args[0] === 'mesh') return runMesh(args.slice(1), io).catch(internal);
    if (args[0] === 'import') return runImport(args.slice(1), io, (path) => load(path, io), usage).catch(internal);
    if (args[0] === 'serve') return runServe(args.slice(1), io).catch(internal);
    if (args[0] === 'invite') return runInvite(args.slice(1), io).catch(internal);
    if (args[0] === 'revoke') return runRevoke(args.slice(1), io).catch(internal);
    if (args[0] === 'render' || args[0] === 'snapshot') return runRenderCommand(args[0], args.slice(1), io, (path) => loadScene(path, args.slice(1), io)).catch(internal);
    return runCommand(args, io);
  } catch (e) {
    return internal(e);
  }
}

/** `--report`: what a person checks before printing. */
function reportLines(x: MeshResult, unit: string | null): string[] {
  const p = x.mesh.positions;
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let v = 0; v < p.length / 3; v++) for (let a = 0; a < 3; a++) { min[a] = Math.min(min[a]!, p[v * 3 + a]!); max[a] = Math.max(max[a]!, p[v * 3 + a]!); }
  const u = ` ${unit ?? 'units'}`;
  const fmt = (v: number) => Number(v.toPrecision(4)).toString();
  // About 20,000 rays: enough to find a thin wall, a second or two on a million triangles.
  const walls = wallSamples(x.mesh, { stride: Math.max(1, Math.floor(p.length / 3 / 20000)) });
  const thinnest = walls.reduce<WallSample | null>((a, b) => (!a || b.thickness < a.thickness ? b : a), null);
  const r = x.report;
  return [
    '  report:',
    `    volume ${fmt(r.volume)}${u}³, area ${fmt(r.area)}${u}²`,
    `    box [${min.map(fmt).join(', ')}] to [${max.map(fmt).join(', ')}], size ${max.map((v, a) => fmt(v - min[a]!)).join(' x ')}${u}`,
    thinnest ? `    thinnest wall ${fmt(thinnest.thickness)}${u} at [${thinnest.at.map(fmt).join(', ')}] (${walls.length.toLocaleString('en')} rays inward along the normals)` : '    thinnest wall: none found',
    `    watertight ${r.watertight ? 'yes' : 'NO'}, manifold ${r.manifold ? 'yes' : 'NO'}`,
  ];
}

/** `isoform mesh`: the scene's surface as a closed, manifold mesh file. */
async function runMesh(rest: readonly string[], io: Io): Promise<number> {
  const valued = new Set(['--out', '--resolution', '--cell', '--bounds', '--workers', '--param', '--max-triangles', '--max-error', '--unit']);
  const known = new Set([...valued, '--colors', '--smooth', '--sharp', '--parts', '--report', '--include-infinite']);
  const option = (name: string) => { const i = rest.indexOf(name); return i >= 0 ? rest[i + 1] : undefined; };
  const unknown = rest.filter((a, i) => a.startsWith('--') && !known.has(a) && !valued.has(rest[i - 1]!));
  if (unknown.length > 0) {
    io.err(`unknown option ${unknown.join(', ')}\n${usage}`);
    return 2;
  }
  const positional = rest.filter((a, i) => !a.startsWith('--') && !valued.has(rest[i - 1]!));
  const out = option('--out');
  if (!out) {
    io.err(`missing --out <file>: its extension picks the format (${meshFormats.join(', ')})\n${usage}`);
    return 2;
  }
  const format = formatOf(out);
  if (!format) {
    io.err(`${out}: unknown mesh format; name the file .${meshFormats.join(', .')}`);
    return 2;
  }
  const number = (name: string, min: number, max: number): number | null | undefined => {
    const text = option(name);
    if (text === undefined) return undefined;
    const v = Number(text);
    if (!Number.isFinite(v) || v < min || v > max) {
      io.err(`${name} ${JSON.stringify(text)}: give a number from ${min} to ${max}`);
      return null;
    }
    return v;
  };
  const resolution = number('--resolution', MESH_RESOLUTION.min, MESH_RESOLUTION.max);
  const cell = number('--cell', 1e-5, 1e5);
  const workers = number('--workers', 1, 64);
  const maxTriangles = number('--max-triangles', 4, 1e9);
  const maxError = number('--max-error', 0, 1e6);
  if (resolution === null || cell === null || workers === null || maxTriangles === null || maxError === null) return 2;
  const unit = option('--unit');
  if (unit !== undefined && format !== '3mf') {
    io.err('--unit says what one scene unit is in a 3MF file: name the file .3mf');
    return 2;
  }
  if (unit !== undefined && !(threeMfUnits as readonly string[]).includes(unit)) {
    io.err(`--unit ${JSON.stringify(unit)}: give one of ${threeMfUnits.join(', ')}`);
    return 2;
  }
  let bounds: Box | undefined;
  const boundsText = option('--bounds');
  if (boundsText !== undefined) {
    const v = boundsText.split(',').map(Number);
    if (v.length !== 6 || !v.every(Number.isFinite) || v[0]! >= v[3]! || v[1]! >= v[4]! || v[2]! >= v[5]!) {
      io.err(`--bounds ${JSON.stringify(boundsText)}: give x0,y0,z0,x1,y1,z1 with each minimum below its maximum`);
      return 2;
    }
    bounds = { min: [v[0]!, v[1]!, v[2]!], max: [v[3]!, v[4]!, v[5]!] };
  }
  const loaded = loadScene(positional[0], rest, io);
  if (!('doc' in loaded)) return loaded.status;
  const doc = loaded.doc;
  if (rest.includes('--sharp') && rest.includes('--smooth')) {
    io.err('give --sharp or --smooth, not both');
    return 2;
  }
  if (rest.includes('--parts') && format !== 'glb' && format !== '3mf') {
    io.err('--parts writes one mesh per top-level child, which GLB and 3MF hold: name the file .glb or .3mf');
    return 2;
  }
  // Parts share the whole scene's box, so they line up as they do in the scene.
  const parts = rest.includes('--parts') ? partsOf(doc) : [{ name: doc.root.name, doc }];
  const box = bounds ?? defaultMeshBounds(doc) ?? undefined;
  const results: { name: string; result: MeshResult }[] = [];
  for (const [k, part] of parts.entries()) {
    const pool = await workerField(compileJs(part.doc), Math.round(workers ?? Math.min(2, Math.max(1, availableParallelism()))));
    try {
      const label = parts.length > 1 ? `${positional[0]} (${k + 1} of ${parts.length}: ${JSON.stringify(part.name)})` : positional[0];
      results.push({ name: part.name, result: await meshScene(part.doc, {
        bounds: box, resolution, cell, colors: rest.includes('--colors') || format === '3mf', sharp: !rest.includes('--smooth'), field: pool.field,
        includeInfinite: rest.includes('--include-infinite'),
        simplify: maxTriangles === undefined && maxError === undefined ? undefined : { maxTriangles, maxError },
        onProgress: (done) => io.progress?.(`meshing ${label}: ${Math.round(done * 100)} %`),
      }) });
    } catch (e) {
      io.err(`${positional[0]}: ${(e as Error).message}`);
      return 1;
    } finally {
      await pool.close();
    }
  }
  const result = results[0]!.result;
  const named = results.map((r) => ({ name: r.name, mesh: r.result.mesh }));
  const bytes = format === '3mf' ? write3mf(results.length > 1 ? named : result.mesh, (unit ?? 'mm') as ThreeMfUnit)
    : results.length > 1 ? writeGlb(named) : writeMesh(result.mesh, format);
  try {
    writeFileSync(out, bytes);
  } catch (e) {
    io.err(`${out}: cannot write the file: ${(e as Error).message}`);
    return 1;
  }
  const lines = results.map(({ name, result: x }) => {
    const { report: r, figures: f } = x;
    const b = x.bounds;
    return [
      `${results.length > 1 ? `  part ${JSON.stringify(name)}: ` : `${out}: `}${r.triangles.toLocaleString('en')} triangles, ${r.vertices.toLocaleString('en')} vertices`
        + (results.length > 1 ? '' : `, ${format.toUpperCase()}, ${(bytes.byteLength / 1024).toFixed(0)} KB`),
      `  ${f.cells.join(' x ')} cells of ${f.cellSize.toPrecision(3)} in [${b.min.map((v) => v.toFixed(3)).join(', ')}] to [${b.max.map((v) => v.toFixed(3)).join(', ')}]${x.clipped ? ' (the box cuts the shape; the mesh is closed there)' : ''}`,
      `  ${f.samplesEvaluated.toLocaleString('en')} samples evaluated, ${f.samplesSkipped.toLocaleString('en')} skipped; ${(x.ms / 1000).toFixed(2)} s`,
      x.sharp
        ? `  sharp features: ${x.sharp.edges.toLocaleString('en')} vertices moved onto edges, ${x.sharp.corners} onto corners, ${x.sharp.flips.toLocaleString('en')} edges flipped along them`
        : '  smooth: no vertex moved onto an edge',
      ...(x.simplified ? [`  simplified from ${x.simplified.before.toLocaleString('en')} triangles, error ${x.simplified.error.toPrecision(3)}`] : []),
      `  watertight: ${r.watertight ? 'yes' : 'NO'}, manifold: ${r.manifold ? 'yes' : 'NO'}, degenerate triangles: ${r.degenerate}, Euler characteristic ${r.euler}`,
      ...(x.leftOut.length > 0 ? [`  left out ${x.leftOut.length} infinite ${x.leftOut.length === 1 ? 'part' : 'parts'} (${x.leftOut.map((n) => JSON.stringify(n)).join(', ')}); --include-infinite meshes ${x.leftOut.length === 1 ? 'it' : 'them'} cut by the box`] : []),
      ...(rest.includes('--report') ? reportLines(x, unit ?? null) : []),
    ].join('\n');
  });
  if (results.length > 1) {
    const total = results.reduce((n, x) => n + x.result.report.triangles, 0);
    lines.unshift(`${out}: ${results.length} parts, ${total.toLocaleString('en')} triangles, ${format.toUpperCase()}, ${(bytes.byteLength / 1024).toFixed(0)} KB`);
  }
  io.out(lines.join('\n'));
  return results.every((x) => x.result.report.watertight && x.result.report.manifold) ? 0 : 1;
}

function runCommand(args: readonly string[], io: Io): number {
  const [command, ...rest] = args;
  const flags = new Set(rest.filter((a) => a.startsWith('--')));
  const valued = new Set(['--target', '--to', '--out', '--param']);
  const positional = rest.filter((a, i) => !a.startsWith('--') && !valued.has(rest[i - 1]!));
  const option = (name: string) => { const i = rest.indexOf(name); return i >= 0 ? rest[i + 1] : undefined; };
  switch (command) {
    case 'validate': {
      const doc = load(positional[0], io);
      if (!doc) return 1;
      // Type and value problems do not stop a document loading, but errors among them fail the check.
      const diagnostics = sceneDiagnostics(doc);
      for (const d of diagnostics) io.err(`${positional[0]}: ${d.severity} at node ${d.nodeId}: ${d.message}`);
      const errors = diagnostics.filter((d) => d.severity === 'error').length;
      io.out(`${positional[0]}: valid isoform-scene v${doc.version}${errors > 0 ? `, with ${errors} error${errors > 1 ? 's' : ''} in its types or values` : ''}`);
      return errors > 0 ? 1 : 0;
    }
    case 'compile': {
      const ti = rest.indexOf('--target');
      const target = ti >= 0 ? rest[ti + 1] : 'wgsl';
      if (target !== 'wgsl' && target !== 'glsl' && target !== 'hlsl' && target !== 'js') {
        io.err(`unknown target ${JSON.stringify(target ?? '')}: choose wgsl, glsl, hlsl or js`);
        return 2;
      }
      const unknown = [...flags].filter((f) => f !== '--target' && f !== '--inline-values' && f !== '--param');
      if (unknown.length > 0) {
        io.err(`unknown option ${unknown.join(', ')}\n${usage}`);
        return 2;
      }
      const loaded = loadScene(positional[0], rest, io);
      if (!('doc' in loaded)) return loaded.status;
      const doc = loaded.doc;
      if (target === 'js') {
        // An ES module exporting sceneDistance([x, y, z]) and sceneSample([x, y, z]), values inlined.
        io.out(compileJs(doc).trimEnd());
      } else if (target === 'wgsl') {
        io.out(compileScene(doc, { values: flags.has('--inline-values') ? 'inline' : 'buffer' }).wgsl.trimEnd());
      } else {
        // GLSL and HLSL modules stand alone: their values are always named constants.
        const ast = lowerScene(doc, { values: 'inline' }).ast;
        io.out((target === 'glsl' ? printGlsl(ast) : printHlsl(ast)).trimEnd());
      }
      return 0;
    }
    case 'export': {
      const to = option('--to');
      if (!to || !(exportTargets as readonly string[]).includes(to)) {
        io.err(`${to ? `unknown export target "${to}"` : 'missing --to <target>'}: choose ${exportTargets.join(', ')}`);
        return 2;
      }
      const unknown = [...flags].filter((f) => !valued.has(f));
      if (unknown.length > 0) {
        io.err(`unknown option ${unknown.join(', ')}\n${usage}`);
        return 2;
      }
      const loaded = loadScene(positional[0], rest, io);
      if (!('doc' in loaded)) return loaded.status;
      const doc = loaded.doc;
      let e: ExportedShader;
      try {
        e = exportShader(doc, to as ExportTarget);
      } catch (err) {
        if (!(err instanceof ExportRefused)) throw err;
        io.err(`${positional[0]}: ${err.message}`);
        return 1;
      }
      const out = option('--out');
      if (out) {
        // Imported meshes: the grid atlas goes beside the shader, named after it.
        const atlasPath = e.atlas ? join(dirname(out), e.atlas.fileName) : null;
        try {
          writeFileSync(out, e.text);
          if (atlasPath) writeFileSync(atlasPath, e.atlas!.bytes);
        } catch (err) {
          io.err(`${out}: cannot write the file: ${(err as Error).message}`);
          return 1;
        }
        io.out(`${out}: ${to} export of ${positional[0]}${atlasPath ? `; grid atlas ${atlasPath} (${e.atlas!.size.join(' x ')} texels)` : ''}`);
      } else {
        if (e.atlas) io.err(`${positional[0]}: the scene holds imported meshes; give --out to write their grid atlas (${e.atlas.fileName}) beside the shader`);
        io.out(e.text.trimEnd());
      }
      return 0;
    }
    case 'ops': {
      const list = allDeclarations().map((op) => ({
        kind: op.kind, category: op.category, label: op.label, description: op.description,
        signature: op.signature, exactness: op.exactness, exactnessNote: op.exactnessNote ?? null, citation: op.citation,
        params: op.params,
      }));
      if (flags.has('--json')) io.out(JSON.stringify(list, null, 2));
      else {
        const groups = Object.keys(categoryLabels) as (keyof typeof categoryLabels)[];
        io.out(groups.map((g) => [`${categoryLabels[g]}:`, ...list.filter((o) => o.category === g)
          .map((o) => `  ${o.kind.padEnd(22)} ${o.exactness.padEnd(12)} ${o.label}`)].join('\n')).join('\n\n'));
      }
      return 0;
    }
    default:
      io.err(command ? `unknown command "${command}"\n${usage}` : usage);
      return 2;
  }
}
