/**
 * Document validation. Every problem names its path in the JSON
 * (`root.children[1].params.radius`) and the reason. A valid result is a
 * fresh, frozen document; the input is never modified.
 */
import { defaultParams, findParam, getModifier, getOp, isModifierKind, isOpKind, modifierKinds, opKinds } from '../ops/index.ts';
import type { ParamDecl, ParamValue } from '../ops/index.ts';
import { migrate } from './migrate.ts';
import { checkParamValue, describe, isFiniteNumber, rangeProblem } from './paramCheck.ts';
import { MAX_ID_LENGTH, nameProblem } from './limits.ts';
import {
  CURRENT_VERSION, ENVIRONMENTS, FORMAT, defaultCamera, defaultRender,
  type CameraState, type Material, type ModifierEntry, type RenderSettings, type SceneDocument, type SceneNode, type Transform, type Vec3,
} from './types.ts';

export interface ValidationError {
  readonly path: string;
  readonly message: string;
}

export type ValidationResult =
  /** `notices`: what migrating an older file changed beyond its version (names cleaned, numbers clamped). */
  | { readonly ok: true; readonly doc: SceneDocument; readonly notices: readonly string[] }
  | { readonly ok: false; readonly errors: readonly ValidationError[] };

/** Longest node chain accepted; deeper trees would overflow the shader compiler anyway. */
export const MAX_DEPTH = 64;

/**
 * Text from the document as it appears in a message: JSON-quoted (so control
 * characters show as escapes, never reach a terminal raw) and shortened.
 */
export const quote = (s: string): string => JSON.stringify(s.length > 40 ? `${s.slice(0, 40)}...` : s);

/** A path step for a key: `.key` where it is a plain word, `["..."]` otherwise. */
export const keyPath = (path: string, key: string): string => (/^[A-Za-z_][A-Za-z0-9_]{0,63}$/.test(key) ? `${path}.${key}` : `${path}[${quote(key)}]`);

class Checker {
  readonly errors: ValidationError[] = [];
  readonly ids = new Map<string, string>();

  fail(path: string, message: string): void {
    this.errors.push({ path, message });
  }

  object(v: unknown, path: string): Record<string, unknown> | null {
    if (typeof v !== 'object' || v === null || Array.isArray(v)) {
      this.fail(path, `must be an object, got ${describe(v)}`);
      return null;
    }
    return v as Record<string, unknown>;
  }

  number(v: unknown, path: string, min?: number, max?: number): number | null {
    if (!isFiniteNumber(v)) {
      this.fail(path, `must be a finite number, got ${describe(v)}`);
      return null;
    }
    const problem = rangeProblem(v, min, max);
    if (problem === null) return v;
    this.fail(path, problem);
    return null;
  }

  vec3(v: unknown, path: string, min?: number, max?: number): Vec3 | null {
    if (!Array.isArray(v) || v.length !== 3) {
      this.fail(path, `must be an array of 3 numbers, got ${describe(v)}`);
      return null;
    }
    const out = v.map((c, i) => this.number(c, `${path}[${i}]`, min, max));
    return out.every((c) => c !== null) ? (Object.freeze(out) as unknown as Vec3) : null;
  }

  string(v: unknown, path: string): string | null {
    if (typeof v !== 'string') {
      this.fail(path, `must be a string, got ${describe(v)}`);
      return null;
    }
    return v;
  }

  unknownKeys(o: Record<string, unknown>, allowed: readonly string[], path: string): void {
    for (const k of Object.keys(o)) if (!allowed.includes(k)) this.fail(keyPath(path, k), 'is not a known field');
  }
}

function checkTransform(c: Checker, v: unknown, path: string): Transform | null {
  const o = c.object(v, path);
  if (!o) return null;
  c.unknownKeys(o, ['position', 'rotation', 'scale'], path);
  const position = c.vec3(o.position, `${path}.position`);
  const rotation = c.vec3(o.rotation, `${path}.rotation`);
  const scale = c.number(o.scale, `${path}.scale`, 1e-4, 1e4);
  if (!position || !rotation || scale === null) return null;
  return Object.freeze({ position, rotation, scale });
}

function checkMaterial(c: Checker, v: unknown, path: string): Material | null {
  const o = c.object(v, path);
  if (!o) return null;
  c.unknownKeys(o, ['color', 'roughness', 'metalness'], path);
  const color = c.vec3(o.color, `${path}.color`, 0, 1);
  const roughness = o.roughness === undefined ? undefined : c.number(o.roughness, `${path}.roughness`, 0, 1);
  const metalness = o.metalness === undefined ? undefined : c.number(o.metalness, `${path}.metalness`, 0, 1);
  if (!color || roughness === null || metalness === null) return null;
  return Object.freeze({
    color, ...(roughness === undefined ? {} : { roughness }), ...(metalness === undefined ? {} : { metalness }),
  });
}

const nodeFields = ['id', 'kind', 'name', 'transform', 'material', 'params', 'modifiers', 'children', 'hidden'];

function checkNode(c: Checker, v: unknown, path: string, depth: number): SceneNode | null {
  const o = c.object(v, path);
  if (!o) return null;
  if (depth > MAX_DEPTH) {
    c.fail(path, `the tree is deeper than ${MAX_DEPTH} levels`);
    return null;
  }
  c.unknownKeys(o, nodeFields, path);
  const id = c.string(o.id, `${path}.id`);
  if (id !== null) {
    if (!/^[A-Za-z][A-Za-z0-9_]*$/.test(id)) c.fail(`${path}.id`, `${quote(id)} must start with a letter and use only letters, digits and _`);
    else if (id.length > MAX_ID_LENGTH) c.fail(`${path}.id`, `is ${id.length} characters long; an id holds at most ${MAX_ID_LENGTH}`);
    const other = c.ids.get(id);
    if (other) c.fail(`${path}.id`, `${quote(id)} is already used by ${other}`);
    else c.ids.set(id, path);
  }
  const kind = c.string(o.kind, `${path}.kind`);
  if (kind !== null && !isOpKind(kind)) {
    c.fail(`${path}.kind`, `unknown op kind ${quote(kind)} (known: ${opKinds.join(', ')})`);
  }
  let name = c.string(o.name, `${path}.name`);
  const badName = name === null ? null : nameProblem(name);
  if (badName) {
    c.fail(`${path}.name`, badName);
    name = null;
  }
  if (o.hidden !== undefined && typeof o.hidden !== 'boolean') c.fail(`${path}.hidden`, `must be true or false, got ${describe(o.hidden)}`);
  const transform = checkTransform(c, o.transform, `${path}.transform`);
  const material = checkMaterial(c, o.material, `${path}.material`);

  let params: Record<string, ParamValue> | null = null;
  if (kind !== null && isOpKind(kind)) params = checkParams(c, o.params, getOp(kind).params, `${path}.params`, kind);

  const modifiers: ModifierEntry[] = [];
  if (!Array.isArray(o.modifiers)) c.fail(`${path}.modifiers`, `must be an array, got ${describe(o.modifiers)}`);
  else o.modifiers.forEach((m, i) => {
    const mpath = `${path}.modifiers[${i}]`;
    const mo = c.object(m, mpath);
    if (!mo) return;
    c.unknownKeys(mo, ['kind', 'params'], mpath);
    const mkind = c.string(mo.kind, `${mpath}.kind`);
    if (mkind === null) return;
    if (!isModifierKind(mkind)) {
      c.fail(`${mpath}.kind`, `unknown modifier kind ${quote(mkind)} (known: ${modifierKinds.join(', ')})`);
      return;
    }
    const mparams = checkParams(c, mo.params ?? {}, getModifier(mkind).params, `${mpath}.params`, mkind);
    if (mparams) modifiers.push(Object.freeze({ kind: mkind, params: Object.freeze(mparams) }));
  });

  const children: SceneNode[] = [];
  if (!Array.isArray(o.children)) c.fail(`${path}.children`, `must be an array, got ${describe(o.children)}`);
  else {
    if (kind !== null && isOpKind(kind) && getOp(kind).category !== 'combiner' && o.children.length > 0) {
      c.fail(`${path}.children`, `a ${kind} is a primitive and cannot have children`);
    }
    o.children.forEach((child, i) => {
      const n = checkNode(c, child, `${path}.children[${i}]`, depth + 1);
      if (n) children.push(n);
    });
  }

  if (id === null || kind === null || !isOpKind(kind) || name === null || !transform || !material || !params) return null;
  return Object.freeze({
    id, kind, name, transform, material, params: Object.freeze(params),
    modifiers: Object.freeze(modifiers), children: Object.freeze(children),
    ...(o.hidden === true ? { hidden: true as const } : {}),
  });
}

/** Checks a params object against declarations; missing parameters take their defaults. */
function checkParams(
  c: Checker, v: unknown, decls: readonly ParamDecl[], path: string, kind: string,
): Record<string, ParamValue> | null {
  const p = c.object(v, path);
  if (!p) return null;
  // Missing parameters take their defaults, so documents stay readable when ops gain parameters.
  const params = defaultParams({ params: decls });
  for (const [pname, pvalue] of Object.entries(p)) {
    const decl = findParam({ params: decls }, pname);
    if (!decl) {
      c.fail(keyPath(path, pname), `is not a parameter of ${kind} (it has: ${decls.map((x) => x.name).join(', ') || 'none'})`);
      continue;
    }
    const problem = checkParamValue(decl, pvalue);
    if (problem) c.fail(`${path}.${pname}`, problem);
    else params[pname] = Array.isArray(pvalue) ? Object.freeze([...pvalue]) : (pvalue as ParamValue);
  }
  return params;
}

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
  const num = (k: 'shadowSoftness' | 'aoStrength' | 'exposure' | 'fog' | 'environmentIntensity', min: number, max: number): number | null =>
    (o[k] === undefined ? defaultRender[k] : c.number(o[k], `${path}.${k}`, min, max));
  const shadows = flag('shadows'), ambientOcclusion = flag('ambientOcclusion');
  const shadowSoftness = num('shadowSoftness', 2, 64), aoStrength = num('aoStrength', 0, 1);
  const exposure = num('exposure', 0.05, 20), fog = num('fog', 0, 1);
  let environment: RenderSettings['environment'] | null = defaultRender.environment;
  if (o.environment !== undefined) {
    environment = ENVIRONMENTS.includes(o.environment as never) ? o.environment as RenderSettings['environment'] : null;
    if (environment === null) c.fail(`${path}.environment`, `must be one of ${ENVIRONMENTS.map((e) => `"${e}"`).join(', ')}, got ${describe(o.environment)}`);
  }
  const environmentIntensity = num('environmentIntensity', 0, 8);
  if (environment === null || environmentIntensity === null) return null;
  if (maxSteps === null || maxDistance === null || hitEpsilon === null || !lightDirection || !background) return null;
  if (shadows === null || ambientOcclusion === null || shadowSoftness === null || aoStrength === null || exposure === null || fog === null) return null;
  if (lightDirection.every((x) => x === 0)) {
    c.fail(`${path}.lightDirection`, 'must not be the zero vector');
    return null;
  }
  return Object.freeze({
    maxSteps: Math.round(maxSteps), maxDistance, hitEpsilon, lightDirection, background,
    shadows, shadowSoftness, ambientOcclusion, aoStrength, exposure, fog, environment, environmentIntensity,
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
  c.unknownKeys(migrated, ['format', 'version', 'root', 'camera', 'render'], '$');
  const root = checkNode(c, migrated.root, 'root', 0);
  const camera = checkCamera(c, migrated.camera, 'camera');
  const render = checkRender(c, migrated.render, 'render');
  if (c.errors.length > 0 || !root || !camera || !render) return { ok: false, errors: c.errors };
  return { ok: true, doc: Object.freeze({ format: FORMAT, version: CURRENT_VERSION, root, camera, render }), notices };
}

/** Parses JSON text and validates it; a syntax error is reported like any other problem. */
export function parseDocument(text: string): ValidationResult {
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (e) {
    return { ok: false, errors: [{ path: '$', message: `is not valid JSON: ${(e as Error).message}` }] };
  }
  return validateDocument(value);
}

/** Serialises a document as stable, indented JSON. */
export function serializeDocument(doc: SceneDocument): string {
  return `${JSON.stringify(doc, null, 2)}\n`;
}

/** What a migration repaired, as a clause for a status message ('' when nothing). */
export function noticeText(notices: readonly string[]): string {
  return notices.length === 0 ? '' : `. It was made by an older Isoform and repaired: ${notices.join('; ')}`;
}

/** One line per error, for CLI and UI messages. */
export function formatErrors(errors: readonly ValidationError[]): string {
  return errors.map((e) => `${e.path}: ${e.message}`).join('\n');
}
