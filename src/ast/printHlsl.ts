/**
 * The HLSL printer (Shader Model 5+, Unity, DXC): the C-family printer with
 * HLSL's spellings. Matrices are built from the same vectors as in WGSL, which
 * HLSL reads as rows, so `M * v` becomes `mul(v, M)`; structs get `make_*`
 * constructor functions; a vector built from one scalar is a cast.
 */
import { printCExpr, printCModule, printCType, type CTarget } from './printC.ts';
import type { Expr, Module, Type } from './nodes.ts';
import { hlslReserved, reservedPatterns } from './reserved.ts';

const scalar = { f32: 'float', i32: 'int', u32: 'uint', bool: 'bool' } as const;


export const hlsl: CTarget = {
  name: 'HLSL',
  scalar,
  vector: (elem, size) => `${scalar[elem]}${size}`,
  matrix: (cols, rows) => `float${rows}x${cols}`,
  intrinsics: {
    abs: { name: 'abs' }, min: { name: 'min' }, max: { name: 'max' }, clamp: { name: 'clamp' },
    mix: { name: 'lerp' }, step: { name: 'step' }, smoothstep: { name: 'smoothstep' },
    length: { name: 'length' }, dot: { name: 'dot' }, cross: { name: 'cross' },
    normalize: { name: 'normalize' }, sqrt: { name: 'sqrt' }, inverseSqrt: { name: 'rsqrt' },
    sin: { name: 'sin' }, cos: { name: 'cos' }, tan: { name: 'tan' }, atan2: { name: 'atan2' },
    acos: { name: 'acos' }, asin: { name: 'asin' }, exp: { name: 'exp' }, log: { name: 'log' },
    pow: { name: 'pow' }, floor: { name: 'floor' }, ceil: { name: 'ceil' }, fract: { name: 'frac' },
    round: { name: 'round' }, trunc: { name: 'trunc' }, sign: { name: 'sign' },
    select: { name: '?:', ternary: true },
    all: { name: 'all' }, any: { name: 'any' },
    mulMatVec: { name: 'mul', order: [1, 0] },
  },
  structConstructor: (name) => `make_${name}`,
  afterStruct: (name, fields) => [
    `${name} make_${name}(${fields.map((f) => `${f.type} ${f.name}`).join(', ')}) {`,
    `  ${name} r;`,
    ...fields.map((f) => `  r.${f.name} = ${f.name};`),
    '  return r;',
    '}',
  ],
  vectorSplat: (type, arg) => `((${type})${arg})`,
  arrayInitialiser: () => ['{', '}'],
  bitcast: { f32: 'asfloat', i32: 'asint', u32: 'asuint', bool: 'asuint' },
  privateKeyword: 'static ',
  constKeyword: 'static const',
  bindingError: 'HLSL output needs the values inlined (compile with values: "inline")',
  // Unity's convention names a texture's sampler sampler_<texture>; Texture3D<float> takes an R8 texture.
  gridTexture: (name) => [
    `// An imported mesh's distance grid: bind a 3D texture (R8, linear filtering, clamp to edge) to ${name}Texture.`,
    `Texture3D<float> ${name}Texture;`, `SamplerState sampler_${name}Texture;`,
    `float ${name}(float3 uvw) {`, `  return ${name}Texture.SampleLevel(sampler_${name}Texture, uvw, 0);`, '}',
  ],
  reserved: hlslReserved,
  reservedPattern: reservedPatterns.hlsl,
};

export const printHlsl = (m: Module): string => printCModule(hlsl, m);
export const printHlslExpr = (e: Expr): string => printCExpr(hlsl, e);
export const printHlslType = (t: Type): string => printCType(hlsl, t);
