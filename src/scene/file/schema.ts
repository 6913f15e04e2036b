/**
 * The JSON Schema (draft 2020-12) of the current scene format, generated from
 * the op and modifier declarations, published as docs/scene.schema.json.
 * It states everything about a document's shape and values that a schema
 * can; `validate.ts` checks the same and what a schema cannot (unique ids,
 * tree depth, non-zero directions) and names the JSON path of each problem.
 */
import { allDeclarations, type AnyOpDecl, type ParamDecl } from '../../ops/index.ts';
import { GRID_ENCODING, MAX_GRID_AXIS, MAX_GRID_DATA, MIN_GRID_AXIS } from '../meshGrid.ts';
import { CURRENT_VERSION, ENVIRONMENTS, FORMAT } from '../types.ts';
import {
  FORBIDDEN_NAME_CHARS, MAX_COMPONENTS, MAX_EXPRESSION_LENGTH, MAX_ID_LENGTH, MAX_NAME_LENGTH, MAX_PARAMETERS, MAX_SOURCE_LENGTH, numberRange,
} from '../limits.ts';

type Schema = Record<string, unknown>;
/** A number: its declared range, always within ±NUMBER_LIMIT. */
const num = (min?: number, max?: number): Schema => {
  const [lo, hi] = numberRange(min, max);
  return { type: 'number', minimum: lo, maximum: hi };
};
const vec3 = (min?: number, max?: number): Schema => ({ type: 'array', items: num(min, max), minItems: 3, maxItems: 3 });
/** A number, or (version 6) an expression over the parameters in scope that gives one in the same range. */
const numOrExpr = (min?: number, max?: number): Schema => ({ anyOf: [num(min, max), { $ref: '#/$defs/expr' }] });
const vec3OrExpr = (min?: number, max?: number): Schema => ({ type: 'array', items: numOrExpr(min, max), minItems: 3, maxItems: 3 });

function paramSchema(p: ParamDecl): Schema {
  const described = { description: `${p.label}: ${p.help}` };
  switch (p.type) {
    case 'float': return { ...numOrExpr(p.min, p.max), ...described };
    case 'vec3': return { ...vec3OrExpr(p.min, p.max), ...described };
    case 'int': return { type: 'integer', minimum: numberRange(p.min, p.max)[0], maximum: numberRange(p.min, p.max)[1], ...described };
    case 'enum': return { enum: p.options.map((o) => o.value), ...described };
    case 'bool': return { type: 'boolean', ...described };
    // Points are plain numbers (no expressions): a list of [x, y, z].
    case 'points': return { type: 'array', items: vec3(), minItems: p.minPoints, maxItems: p.maxPoints, ...described };
    // At most maxLength characters (code points; JSON Schema's maxLength counts them too), no control characters but line breaks and tabs.
    case 'string': return { type: 'string', maxLength: p.maxLength, pattern: p.multiline ? '^[^\\u0000-\\u0008\\u000b-\\u001f\\u007f]*$' : '^[^\\u0000-\\u001f\\u007f]*$', ...described };
  }
}

const paramsOf = (op: AnyOpDecl): Schema => ({
  type: 'object',
  properties: Object.fromEntries(op.params.map((p) => [p.name, paramSchema(p)])),
  additionalProperties: false,
});

/** The schema document. */
export function sceneSchema(): Schema {
  const all = allDeclarations();
  const nodes = all.filter((o) => o.category !== 'modifier');
  const mods = all.filter((o) => o.category === 'modifier');
  const leafKinds = nodes.filter((o) => o.category !== 'combiner').map((o) => o.kind);
  const declared = nodes.filter((o) => o.kind !== 'code' && o.kind !== 'instance');
  const parameterName = '^[A-Za-z][A-Za-z0-9_]{0,63}$';
  return {
    $schema: 'https://json-schema.org/draft/2020-12/schema',
    $id: 'https://isoform.app/scene.schema.json',
    title: `Isoform scene, format version ${CURRENT_VERSION}`,
    description: 'Generated from the op declarations (src/scene/file/schema.ts); docs/scene-format.md explains it.',
    type: 'object',
    required: ['format', 'version', 'root'],
    additionalProperties: false,
    properties: {
      format: { const: FORMAT },
      version: { const: CURRENT_VERSION },
      root: { $ref: '#/$defs/node' },
      parameters: { $ref: '#/$defs/parameters' },
      components: {
        type: 'array', maxItems: MAX_COMPONENTS, description: 'Reusable sub-scenes; an instance node names one by id.',
        items: {
          type: 'object', additionalProperties: false, required: ['id', 'name', 'root'],
          properties: {
            id: { type: 'string', pattern: '^[A-Za-z][A-Za-z0-9_]*$', maxLength: MAX_ID_LENGTH },
            name: { type: 'string', maxLength: MAX_NAME_LENGTH },
            parameters: { $ref: '#/$defs/parameters' },
            root: { $ref: '#/$defs/node' },
          },
        },
      },
      camera: {
        type: 'object', additionalProperties: false, required: ['position', 'target', 'fov'],
        properties: { position: vec3(), target: vec3(), fov: num(1, 170), projection: { enum: ['perspective', 'orthographic'] } },
      },
      render: {
        type: 'object', additionalProperties: false,
        properties: {
          maxSteps: num(1, 2048), maxDistance: num(0.1, 1e5), hitEpsilon: num(0.01, 4),
          lightDirection: vec3(), background: vec3(0, 1),
          shadows: { type: 'boolean' }, shadowSoftness: num(2, 64), ambientOcclusion: { type: 'boolean' }, aoStrength: num(0, 1),
          exposure: num(0.05, 20), fog: num(0, 1),
          environment: { enum: [...ENVIRONMENTS] }, environmentIntensity: num(0, 8), minWall: num(1e-4, 1e4),
        },
      },
    },
    $defs: {
      expr: {
        type: 'object', additionalProperties: false, required: ['expr'],
        properties: { expr: { type: 'string', maxLength: MAX_EXPRESSION_LENGTH, description: 'Arithmetic over the parameters in scope (docs/parameters.md).' } },
      },
      parameters: {
        type: 'object', maxProperties: MAX_PARAMETERS, propertyNames: { pattern: parameterName },
        additionalProperties: {
          type: 'object', additionalProperties: false, required: ['value'],
          properties: { value: numOrExpr(), min: num(), max: num(), step: { type: 'number', exclusiveMinimum: 0 } },
        },
      },
      node: {
        type: 'object',
        additionalProperties: false,
        required: ['id', 'kind', 'name', 'transform', 'material', 'params', 'modifiers', 'children'],
        properties: {
          id: { type: 'string', pattern: '^[A-Za-z][A-Za-z0-9_]*$', maxLength: MAX_ID_LENGTH, description: 'Unique in the document; never changes.' },
          kind: { enum: nodes.map((o) => o.kind) },
          name: {
            type: 'string', maxLength: MAX_NAME_LENGTH, pattern: `^[^${FORBIDDEN_NAME_CHARS.source.slice(1, -1)}]*$`,
            description: 'Printable text: no control characters, line or paragraph separators, bidi controls or lone surrogates.',
          },
          transform: {
            type: 'object', additionalProperties: false, required: ['position', 'rotation', 'scale'],
            properties: { position: vec3OrExpr(), rotation: vec3OrExpr(), scale: numOrExpr(1e-4, 1e4) },
          },
          material: {
            type: 'object', additionalProperties: false, required: ['color'],
            properties: { color: vec3OrExpr(0, 1), roughness: numOrExpr(0, 1), metalness: numOrExpr(0, 1) },
          },
          component: { type: 'string', description: 'An instance: the id of the component it stands for.' },
          source: { type: 'string', maxLength: MAX_SOURCE_LENGTH, description: 'A code node: fn sdf(p: vec3f) -> f32 in the WGSL subset of docs/parameters.md.' },
          exactness: { enum: ['exact', 'bound', 'approximate'], description: 'A code node: what its author declares its field to be (absent: approximate).' },
          params: { type: 'object' },
          modifiers: { type: 'array', items: { $ref: '#/$defs/modifier' } },
          children: { type: 'array', items: { $ref: '#/$defs/node' } },
          hidden: { type: 'boolean', description: 'Left out of the picture and of exports, with its subtree (absent: shown).' },
          grid: {
            type: 'object', additionalProperties: false, required: ['size', 'min', 'max', 'band', 'encoding', 'data', 'triangles', 'closed'],
            description: 'An imported mesh: its signed distance samples (docs/import.md).',
            properties: {
              size: { type: 'array', items: { type: 'integer', minimum: MIN_GRID_AXIS, maximum: MAX_GRID_AXIS }, minItems: 3, maxItems: 3 },
              min: { type: 'array', items: { type: 'number' }, minItems: 3, maxItems: 3 },
              max: { type: 'array', items: { type: 'number' }, minItems: 3, maxItems: 3 },
              band: { type: 'number', exclusiveMinimum: 0 },
              encoding: { const: GRID_ENCODING },
              data: { type: 'string', maxLength: MAX_GRID_DATA, contentEncoding: 'base64' },
              triangles: { type: 'integer', minimum: 1 },
              closed: { type: 'boolean' },
              file: { type: 'string', maxLength: 200 },
              shell: { type: 'number', exclusiveMinimum: 0 },
            },
          },
        },
        allOf: [
          ...declared.map((op) => ({ if: { properties: { kind: { const: op.kind } } }, then: { properties: { params: paramsOf(op) } } })),
          { if: { properties: { kind: { enum: leafKinds } } }, then: { properties: { children: { maxItems: 0 } } } },
          {
            if: { properties: { kind: { const: 'code' } } },
            then: {
              required: ['source'],
              properties: { params: { type: 'object', propertyNames: { pattern: parameterName }, additionalProperties: { anyOf: [numOrExpr(), vec3OrExpr()] } } },
            },
          },
          { if: { properties: { kind: { const: 'mesh' } } }, then: { required: ['grid'] }, else: { not: { required: ['grid'] } } },
          {
            if: { properties: { kind: { const: 'instance' } } },
            then: { required: ['component'], properties: { params: { type: 'object', propertyNames: { pattern: parameterName }, additionalProperties: numOrExpr() } } },
          },
        ],
      },
      modifier: {
        type: 'object',
        additionalProperties: false,
        required: ['kind'],
        properties: { kind: { enum: mods.map((o) => o.kind) }, params: { type: 'object' } },
        allOf: mods.map((op) => ({ if: { properties: { kind: { const: op.kind } } }, then: { properties: { params: paramsOf(op) } } })),
      },
    },
  };
}
