/**
 * Document validation. Every problem names its path in the JSON
 * (`root.children[1].params.radius`) and the reason. A valid result is a
 * fresh, frozen document; the input is never modified.
 */
import { Checker, keyPath, quote, type ValidationError } from './checker.ts';
import { expansionProblems } from '../components/components.ts';
import { MAX_COMPONENTS, MAX_ID_LENGTH, nameProblem } from '../limits.ts';
import { migrate } from './migrate.ts';
import { describe } from '../paramCheck.ts';
import { emptyScope, evaluateParameters, parameterNameProblem, rangeOf } from '../parameters/parameters.ts';
import { checkNode } from './validateNode.ts';
import { documentJson } from './documentJson.ts';
import {
  CURRENT_VERSION, ENVIRONMENTS, FORMAT, defaultCamera, defaultRender,
  type CameraState, type Component, type Parameter, type Parameters, type RenderSettings, type SceneDocument,
} from '../types.ts';

export type { ValidationError } from './checker.ts';
export { keyPath, quote } from './checker.ts';
export { MAX_DEPTH } from './validateNode.ts';

export type ValidationResult =
  /** `notices`: what migrating an older file changed beyond its version (names cleaned, numbers clamped). */
  | { readonly ok: true; readonly doc: SceneDocument; readonly notices: readonly string[] }
  | { readonly ok: false; readonly errors: readonly ValidationError[] };

function checkCamera(c: Checker, v: unknown, path: string): CameraState | null {
  if (v === undefined) return defaultCamera;
  const o = c.object(v, path);
  if (!o) return null;
  c.unknownKeys(o, ['position', 'target', 'fov', 'projection'], path);
  const position = c.vec3(o.position, `${path}.position`);
  const target = c.vec3(o.target, `${path}.target`);
  const fov = c.number(o.fov, `${path}.fov`, 1, 170);
  const projection = o.projection === undefined ? 'perspective' : o.projection;
  if (projection !== 'perspective' && projection !== 'orthographic') {
    c.fail(`${path}.projection`, `must be "perspective" or "orthographic", got ${describe(projection)}`);
    return null;
  }
  if (!position || !target || fov === null) return null;
  return Object.freeze({ position, target, fov, projection });
}

function checkRender(c: Checker, v: unknown, path: string): RenderSettings | null {
  if (v === undefined) return defaultRender;
  const o = c.object(v, path);
  if (!o) return null;
  const keys = Object.keys(defaultRender) as (keyof RenderSettings)[];
  c.unknownKeys(o, keys, path);
  const maxSteps = o.maxSteps === undefined ? defaultRender.maxSteps : c.number(o.maxSteps, `${path}.maxSteps`, 1, 2048);
  const maxDistance = o.maxDistance === undefined ? defaultRender.maxDistance : c.number(o.maxDistance, `${path}.maxDistance`, 0.1, 1e5);
  const hitEpsilon = o.hitEpsilon === undefined ? defaultRender.hitEpsilon : c.number(o.hitEpsilon, `${path}.hitEpsilon`, 0.01, 4);
  const lightDirection = o.lightDirection === undefined ? defaultRender.lightDirection : c.vec3(o.lightDirection, `${path}.lightDirection`);
  const background = o.background === undefined ? defaultRender.background : c.vec3(o.background, `${path}.background`, 0, 1);
  const flag = (k: 'shadows' | 'ambientOcclusion'): boolean | null => {
    if (o[k] === undefined) return defaultRender[k];
    if (typeof o[k] === 'boolean') return o[k] as boolean;
    c.fail(`${path}.${k}`, `must be true or false, got ${describe(o[k])}`);
    return null;
  };
  const num = (k: 'shadowSoftness' | 'aoStrength' | 'exposure' | 'fog' | 'environmentIntensity' | 'minWall', min: number, max: number): number | null =>
    (o[k] === undefined ? defaultRender[k] : c.number(o[k], `${path}.${k}`, min, max));
  const shadows = flag('shadows'), ambientOcclusion = flag('ambientOcclusion');
  const shadowSoftness = num('shadowSoftness', 2, 64), aoStrength = num('aoStrength', 0, 1);
  const exposure = num('exposure', 0.05, 20), fog = num('fog', 0, 1);
  let environment: RenderSettings['environment'] | null = defaultRender.environment;
  if (o.environment !== undefined) {
    environment = ENVIRONMENTS.includes(o.environment as never) ? o.environment as RenderSettings['environment'] : null;
    if (environment === null) c.fail(`${path}.environment`, `must be one of ${ENVIRONMENTS.map((e) => `"${e}"`).join(', ')}, got ${describe(o.environment)}`);
  }
  const environmentIntensity = num('environmentIntensity', 0, 8), minWall = num('minWall', 1e-4, 1e4);
  if (environment === null || environmentIntensity === null || minWall === null) return null;
  if (maxSteps === null || maxDistance === null || hitEpsilon === null || !lightDirection || !background) return null;
  if (shadows === null || ambientOcclusion === null || shadowSoftness === null || aoStrength === null || exposure === null || fog === null) return null;
  if (lightDirection.every((x) => x === 0)) {
    c.fail(`${path}.lightDirection`, 'must not be the zero vector');
    return null;
  }
  return Object.freeze({
    maxSteps: Math.round(maxSteps), maxDistance, hitEpsilon, lightDirection, background,
    shadows, shadowSoftness, ambientOcclusion, aoStrength, exposure, fog, environment, environmentIntensity, minWall,
  });
}

/** Checks render settings on their own (the editor's Render panel); a missing field takes its default. */
export function validateRender(input: unknown): { ok: true; render: RenderSettings } | { ok: false; errors: readonly ValidationError[] } {
  const c = new Checker();
  const render = checkRender(c, input, 'render');
  return render && c.errors.length === 0 ? { ok: true, render } : { ok: false, errors: c.errors };
}

/**
 * Validates a parsed JSON value as a scene document, migrating older versions
 * first. Never throws for bad input.
 */
export function validateDocument(input: unknown): ValidationResult {
  const c = new Checker();
  const top = c.object(input, '$');
  if (!top) return { ok: false, errors: c.errors };
  if (top.format !== FORMAT) {
    return { ok: false, errors: [{ path: 'format', message: `must be "${FORMAT}", got ${typeof top.format === 'string' ? quote(top.format) : describe(top.format)}: this is not an Isoform scene` }] };
  }
  const version = top.version;
  if (!Number.isInteger(version) || (version as number) < 1) {
    return { ok: false, errors: [{ path: 'version', message: `must be a positive integer, got ${describe(version)}` }] };
  }
  if ((version as number) > CURRENT_VERSION) {
    return {
      ok: false,
      errors: [{ path: 'version', message: `this file is version ${version}, made by a newer Isoform; this one reads versions up to ${CURRENT_VERSION}` }],
    };
  }
  let migrated: Record<string, unknown>;
  const notices: string[] = [];
  try {
    migrated = migrate(top, version as number, undefined, notices);
  } catch (e) {
    return { ok: false, errors: [{ path: 'version', message: `this version-${version} file could not be brought up to version ${CURRENT_VERSION}: ${(e as Error).message}` }] };
  }
  c.unknownKeys(migrated, ['format', 'version', 'root', 'camera', 'render', 'parameters', 'components'], '$');
  const parameters = migrated.parameters === undefined ? undefined : checkParameters(c, migrated.parameters, 'parameters');
  const scope = parameters ? evaluateParameters(parameters, 'parameters') : { table: undefined, scope: emptyScope(), errors: [] };
  c.errors.push(...scope.errors);
  const components = migrated.components === undefined ? undefined : checkComponents(c, migrated.components);
  const root = checkNode(c, migrated.root, 'root', 0, { scope: scope.scope });
  const camera = checkCamera(c, migrated.camera, 'camera');
  const render = checkRender(c, migrated.render, 'render');
  if (c.errors.length > 0 || !root || !camera || !render || components === null || parameters === null) return { ok: false, errors: c.errors };
  const doc: SceneDocument = Object.freeze({
    format: FORMAT, version: CURRENT_VERSION, root, camera, render,
    ...(parameters && Object.keys(parameters).length > 0 ? { parameters: scope.table! } : {}),
    ...(components && components.length > 0 ? { components } : {}),
  });
  // Instances against their components: known, no cycles, values in range and the definitions valid with them.
  const problems = expansionProblems(doc);
  if (problems.length > 0) return { ok: false, errors: problems };
  return { ok: true, doc, notices };
}

/** A parameter table as written: names, values (numbers or expressions), ranges and steps. */
function checkParameters(c: Checker, v: unknown, path: string): Parameters | null {
  const o = c.object(v, path);
  if (!o) return null;
  const out: Record<string, Parameter> = {};
  let ok = true;
  for (const [name, raw] of Object.entries(o)) {
    const at = keyPath(path, name);
    const bad = parameterNameProblem(name);
    if (bad) { c.fail(at, bad); ok = false; continue; }
    const p = c.object(raw, at);
    if (!p) { ok = false; continue; }
    c.unknownKeys(p, ['value', 'min', 'max', 'step'], at);
    const opt = (k: 'min' | 'max' | 'step') => (p[k] === undefined ? undefined : c.number(p[k], `${at}.${k}`));
    const min = opt('min'), max = opt('max'), step = opt('step');
    if (min === null || max === null || step === null) { ok = false; continue; }
    if (min !== undefined && max !== undefined && min > max) { c.fail(`${at}.min`, `${min} is above the maximum ${max}`); ok = false; continue; }
    if (step !== undefined && step <= 0) { c.fail(`${at}.step`, `must be above 0, got ${step}`); ok = false; continue; }
    const range = rangeOf({ min, max, step });
    const value = p.value;
    if (typeof value === 'object' && value !== null && !Array.isArray(value)) {
      const e = value as Record<string, unknown>;
      if (Object.keys(e).length !== 1 || typeof e.expr !== 'string') { c.fail(`${at}.value`, 'an expression is written { "expr": "..." }, with nothing else in the object'); ok = false; continue; }
      // Evaluated with the whole table, in dependency order (evaluateParameters).
      out[name] = Object.freeze({ value: 0, expr: e.expr, ...range });
      continue;
    }
    const n = c.number(value, `${at}.value`);
    if (n === null) { ok = false; continue; }
    out[name] = Object.freeze({ value: n, ...range });
  }
  return ok ? Object.freeze(out) : null;
}

/** The components a document defines: ids, names, parameters and definitions (each in its own scope). */
function checkComponents(c: Checker, v: unknown): readonly Component[] | null {
  if (!Array.isArray(v)) { c.fail('components', `must be an array, got ${describe(v)}`); return null; }
  if (v.length > MAX_COMPONENTS) { c.fail('components', `holds ${v.length} components; a document defines at most ${MAX_COMPONENTS}`); return null; }
  const out: Component[] = [];
  const ids = new Map<string, string>();
  let ok = true;
  v.forEach((raw, i) => {
    const path = `components[${i}]`;
    const o = c.object(raw, path);
    if (!o) { ok = false; return; }
    c.unknownKeys(o, ['id', 'name', 'parameters', 'root'], path);
    const id = c.string(o.id, `${path}.id`);
    if (id !== null) {
      if (!/^[A-Za-z][A-Za-z0-9_]*$/.test(id) || id.length > MAX_ID_LENGTH) c.fail(`${path}.id`, `${quote(id)} must start with a letter, use only letters, digits and _, and hold at most ${MAX_ID_LENGTH}`);
      else if (ids.has(id)) c.fail(`${path}.id`, `${quote(id)} is already the id of ${ids.get(id)}`);
      else ids.set(id, path);
    }
    const name = c.string(o.name, `${path}.name`);
    const badName = name === null ? null : nameProblem(name);
    if (badName) c.fail(`${path}.name`, badName);
    const parameters = checkParameters(c, o.parameters ?? {}, `${path}.parameters`);
    const evaluated = parameters ? evaluateParameters(parameters, `${path}.parameters`) : null;
    if (evaluated) c.errors.push(...evaluated.errors);
    const root = evaluated ? checkNode(c, o.root, `${path}.root`, 0, { scope: evaluated.scope }) : null;
    if (id === null || name === null || badName || !evaluated || !root) { ok = false; return; }
    out.push(Object.freeze({ id, name, parameters: evaluated.table, root }));
  });
  return ok ? Object.freeze(out) : null;
}

/** Whether JSON.parse fails on a prefix only because the text stopped there (the error is at its very end). */
const endedEarly = (prefix: string): boolean => {
  try {
    JSON.parse(prefix);
    return true;
  } catch (e) {
    const message = (e as Error).message;
    if (/end of JSON input/.test(message)) return true;
    const at = /at position (\d+)/.exec(message);
    return at !== null && Number(at[1]) >= prefix.length;
  }
};

/**
 * Where a JSON syntax error is, as one line: `line 4, column 23: unexpected "N"`.
 * The engine's own message can span lines and quote the text around the
 * error; this names the first character no valid JSON could hold.
 */
export function jsonSyntaxMessage(text: string): string {
  // The shortest prefix that fails for a reason other than stopping early ends at the bad character.
  let lo = 0, hi = text.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (endedEarly(text.slice(0, mid + 1))) lo = mid + 1; else hi = mid;
  }
  if (lo >= text.length) return 'the text ends before the JSON does (a bracket, brace or quote is not closed)';
  const before = text.slice(0, lo);
  const line = before.split('\n').length;
  const column = lo - before.lastIndexOf('\n');
  const rest = text.slice(lo);
  const word = /^(NaN|-?Infinity|undefined)\b/.exec(rest)?.[1];
  const what = word ? `${word}, which JSON has no spelling for: write a number` : `unexpected ${JSON.stringify(rest[0])}`;
  return `line ${line}, column ${column}: ${what}`;
}

/** Parses JSON text and validates it; a syntax error is reported like any other problem. */
export function parseDocument(text: string): ValidationResult {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return { ok: false, errors: [{ path: '$', message: `is not valid JSON: ${jsonSyntaxMessage(text)}` }] };
  }
  return validateDocument(value);
}

/** Serialises a document as stable, indented JSON, in the file's form (documentJson.ts). */
export function serializeDocument(doc: SceneDocument): string {
  return `${JSON.stringify(documentJson(doc), null, 2)}\n`;
}

/** What a migration repaired, as a clause for a status message ('' when nothing). */
export function noticeText(notices: readonly string[]): string {
  return notices.length === 0 ? '' : `. It was made by an older Isoform and repaired: ${notices.join('; ')}`;
}

/** One line per error, for CLI and UI messages. */
export function formatErrors(errors: readonly ValidationError[]): string {
  return errors.map((e) => `${e.path}: ${e.message}`).join('\n');
}
