/**
 * Ordered migrations: `steps[v]` turns a version-v document (as parsed JSON)
 * into version v+1. A new format version adds one step here and never edits
 * an old one.
 */
import { MAX_ID_LENGTH, nameProblem, NUMBER_LIMIT, repairName } from '../limits.ts';

type Json = Record<string, unknown>;
/** A step; `note` records a change the person should hear about (a name repaired, a number clamped). */
export type MigrationSteps = Readonly<Record<number, (doc: Json, note: (message: string) => void) => Json>>;

const steps: MigrationSteps = {
  // Version 2 added the optional `hidden` flag on nodes: a version-1 node is shown, which is what its absence means.
  1: (doc) => doc,
  // Version 3 added render settings (shadows, occlusion, exposure, fog) and the camera's projection;
  // a file without them gets the defaults, which draw as version 2 did apart from the occlusion.
  2: (doc) => doc,
  // Version 4 measures the hit threshold in pixels instead of a fraction of the distance travelled
  // (a pixel of a 45 degree view 600 pixels high is 0.00138 of its distance), and added materials'
  // roughness and metalness and the environment, which take their defaults when absent.
  3: (doc) => {
    const render = doc.render as Json | undefined;
    if (!render || typeof render.hitEpsilon !== 'number') return doc;
    const pixels = Math.min(4, Math.max(0.01, Number((render.hitEpsilon / PIXEL_PER_DISTANCE).toPrecision(3))));
    return { ...doc, render: { ...render, hitEpsilon: pixels } };
  },
  // Version 5 says what names and numbers may be (limits.ts): names printable and at most 200
  // characters, ids at most 64, numbers within ±1e6. An older file that breaks this is repaired.
  4: (doc, note) => repairLimits(doc, note),
  // Version 6 added parameters, expressions in number fields, components and instances, and code
  // nodes; a version-5 file has none of them, so it reads as it is.
  5: (doc) => doc,
  // Version 7 added imported meshes (a node of kind mesh holding its grid); a version-6 file has none.
  6: (doc) => doc,
  // Version 8 made the gyroid one of five lattices that share `cell` (its `period`) and `thickness`,
  // now the whole wall (it was half of it), with a sheet or solid `variant`. Its field is now
  // corrected to make the wall as thick as asked, so an old gyroid's wall is about as thick as before.
  7: (doc, note) => {
    let count = 0;
    const fix = (n: unknown): unknown => {
      if (!isObject(n)) return n;
      let out: Json = n;
      if (n.kind === 'gyroid' && isObject(n.params)) {
        const { period, thickness, ...rest } = n.params;
        const wall = typeof thickness === 'number' ? 2 * thickness
          : isObject(thickness) && typeof thickness.expr === 'string' ? { expr: `2 * (${thickness.expr})` } : thickness;
        out = { ...n, params: { ...rest, ...(period === undefined ? {} : { cell: period }), ...(wall === undefined ? {} : { thickness: wall }) } };
        count++;
      }
      return Array.isArray(n.children) ? { ...out, children: n.children.map(fix) } : out;
    };
    const components = Array.isArray(doc.components)
      ? doc.components.map((c) => (isObject(c) ? { ...c, root: fix(c.root) } : c)) : doc.components;
    const out = { ...doc, root: fix(doc.root), ...(components === undefined ? {} : { components }) };
    if (count > 0) note(`${count} ${count === 1 ? 'gyroid was' : 'gyroids were'} brought to the lattice parameters (cell, and the whole wall's thickness)`);
    return out;
  },
  // Version 9 added text (a 2D primitive with the first string parameter, `text`); a version-8 file has none.
  8: (doc) => doc,
  // Version 10 added lists of points (the curve primitive and the sweep modifier); a version-9 file has none.
  9: (doc) => doc,
};

const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

/** Clamps every number beyond ±NUMBER_LIMIT in a JSON value, counting them. */
function clampNumbers(v: unknown, count: { n: number }): unknown {
  if (typeof v === 'number') {
    if (Math.abs(v) <= NUMBER_LIMIT || Number.isNaN(v)) return v;
    count.n++;
    return Math.sign(v) * NUMBER_LIMIT;
  }
  if (Array.isArray(v)) return v.map((x) => clampNumbers(x, count));
  if (isObject(v)) return Object.fromEntries(Object.entries(v).map(([k, x]) => [k, clampNumbers(x, count)]));
  return v;
}

function repairLimits(doc: Json, note: (message: string) => void): Json {
  const count = { n: 0 };
  const clamped = clampNumbers(doc, count) as Json;
  if (count.n > 0) note(`${count.n} ${count.n === 1 ? 'number was' : 'numbers were'} beyond ±${NUMBER_LIMIT} and ${count.n === 1 ? 'was' : 'were'} brought within it`);
  let names = 0;
  let ids = 0;
  const used = new Set<string>();
  const collect = (n: unknown): void => {
    if (!isObject(n)) return;
    if (typeof n.id === 'string') used.add(n.id);
    if (Array.isArray(n.children)) n.children.forEach(collect);
  };
  collect(clamped.root);
  let fresh = 0;
  const freshId = (): string => {
    do fresh++; while (used.has(`n${fresh}`));
    used.add(`n${fresh}`);
    return `n${fresh}`;
  };
  const fix = (n: unknown): unknown => {
    if (!isObject(n)) return n;
    const out: Json = { ...n };
    if (typeof n.name === 'string' && nameProblem(n.name)) { out.name = repairName(n.name); names++; }
    if (typeof n.id === 'string' && n.id.length > MAX_ID_LENGTH) { out.id = freshId(); ids++; }
    if (Array.isArray(n.children)) out.children = n.children.map(fix);
    return out;
  };
  const root = fix(clamped.root);
  if (names > 0) note(`${names} ${names === 1 ? 'name held' : 'names held'} control characters or ran past 200 characters and ${names === 1 ? 'was' : 'were'} cleaned`);
  if (ids > 0) note(`${ids} ${ids === 1 ? 'id was' : 'ids were'} longer than ${MAX_ID_LENGTH} characters and ${ids === 1 ? 'was' : 'were'} replaced`);
  return { ...clamped, root };
}

/** A pixel's footprint per unit of distance in a 45 degree view 600 pixels high: 2 tan(22.5 degrees) / 600. */
const PIXEL_PER_DISTANCE = (2 * Math.tan(Math.PI / 8)) / 600;

/**
 * Runs every step from `fromVersion` up to the version the steps end at, in
 * order, and sets `version` after each; `table` is for tests.
 */
export function migrate(doc: Json, fromVersion: number, table: MigrationSteps = steps, notes: string[] = []): Json {
  let out = doc;
  for (let v = fromVersion; table[v]; v++) out = { ...table[v]!(out, (m) => notes.push(m)), version: v + 1 };
  return out;
}
