/**
 * The GLSL printer (GLSL ES 3.00 / WebGL 2 / Shadertoy): the C-family printer
 * with GLSL's spellings.
 */
import { printCExpr, printCModule, printCType, type CTarget } from './printC.ts';
import type { Expr, Module, Type } from './nodes.ts';
import { glslReserved, reservedPatterns } from './reserved.ts';

const vectorPrefix = { f32: '', i32: 'i', u32: 'u', bool: 'b' } as const;


export const glsl: CTarget = {
  name: 'GLSL',
  scalar: { f32: 'float', i32: 'int', u32: 'uint', bool: 'bool' },
  vector: (elem, size) => `${vectorPrefix[elem]}vec${size}`,
  matrix: (cols, rows) => (cols === rows ? `mat${cols}` : `mat${cols}x${rows}`),
  intrinsics: {
    abs: { name: 'abs' }, min: { name: 'min' }, max: { name: 'max' }, clamp: { name: 'clamp' },
    mix: { name: 'mix' }, step: { name: 'step' }, smoothstep: { name: 'smoothstep' },
    length: { name: 'length' }, dot: { name: 'dot' }, cross: { name: 'cross' },
    normalize: { name: 'normalize' }, sqrt: { name: 'sqrt' }, inverseSqrt: { name: 'inversesqrt' },
    sin: { name: 'sin' }, cos: { name: 'cos' }, tan: { name: 'tan' }, atan2: { name: 'atan' },
    acos: { name: 'acos' }, asin: { name: 'asin' }, exp: { name: 'exp' }, log: { name: 'log' },
    pow: { name: 'pow' }, floor: { name: 'floor' }, ceil: { name: 'ceil' }, fract: { name: 'fract' },
    round: { name: 'round' }, trunc: { name: 'trunc' }, sign: { name: 'sign' },
    select: { name: '?:', ternary: true },
    all: { name: 'all' }, any: { name: 'any' },
    mulMatVec: { name: '*', infix: '*' },
  },
  structConstructor: (name) => name,
  arrayInitialiser: (elem, length) => [`${elem}[${length}](`, ')'],
  bitcast: { f32: 'uintBitsToFloat', i32: 'floatBitsToInt', u32: 'floatBitsToUint', bool: 'floatBitsToUint' },
  privateKeyword: '',
  constKeyword: 'const',
  bindingError: 'GLSL output needs the values inlined (compile with values: "inline")',
  gridTexture: (name) => [
    `// An imported mesh's distance grid: bind a 3D texture (R8, linear filtering, clamp to edge) to ${name}Texture.`,
    `uniform highp sampler3D ${name}Texture;`,
    `float ${name}(vec3 uvw) {`, `  return textureLod(${name}Texture, uvw, 0.0).x;`, '}',
  ],
  reserved: glslReserved,
  reservedPattern: reservedPatterns.glsl,
};

export const printGlsl = (m: Module): string => printCModule(glsl, m);
export const printGlslExpr = (e: Expr): string => printCExpr(glsl, e);
export const printGlslType = (t: Type): string => printCType(glsl, t);
