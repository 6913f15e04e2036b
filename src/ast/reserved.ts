/**
 * Words each target reserves, from its specification: keywords, reserved
 * words, and the predeclared names a generated declaration must not take
 * (types, and in WGSL the predeclared enumerants). Printers refuse them in
 * every identifier they print; code generation (src/codegen/names.ts) never
 * makes one, because it checks each name it builds against all targets at
 * once (`reservedInAnyTarget`), so one module prints to every target.
 */

const words = (s: string): ReadonlySet<string> => new Set(s.trim().split(/\s+/));

/** WGSL (W3C WGSL, "Keywords" and "Reserved Words", and the predeclared types with an underscore). */
export const wgslReserved = words(`
  alias break case const const_assert continue continuing default diagnostic discard else enable false fn for if let loop
  override requires return struct switch true var while
  NULL Self abstract active alignas alignof as asm asm_fragment async attribute auto await become binding_array cast catch
  class co_await co_return co_yield coherent column_major common compile compile_fragment concept const_cast consteval
  constexpr constinit crate debugger decltype delete demote demote_to_helper do dynamic_cast enum explicit export extends
  extern external fallthrough filter final finally friend from fxgroup get goto groupshared highp impl implements import
  inline instanceof interface layout lowp macro macro_rules match mediump meta mod module move mut mutable namespace new nil
  noexcept noinline nointerpolation non_coherent noncoherent noperspective null nullptr of operator package packoffset
  partition pass patch pixelfragment precise precision premerge priv protected pub public readonly ref regardless register
  reinterpret_cast require resource restrict self set shared sizeof smooth snorm static static_assert static_cast std
  subroutine super target template this thread_local throw trait try type typedef typeid typename typeof union unless unorm
  unsafe unsized use using varying virtual volatile wgsl where with writeonly yield
  bool f16 f32 i32 u32 array atomic ptr sampler sampler_comparison vec2 vec3 vec4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4
  mat4x2 mat4x3 mat4x4 texture_1d texture_2d texture_2d_array texture_3d texture_cube texture_cube_array
  texture_multisampled_2d texture_depth_multisampled_2d texture_external texture_storage_1d texture_storage_2d
  texture_storage_2d_array texture_storage_3d texture_depth_2d texture_depth_2d_array texture_depth_cube
  texture_depth_cube_array read_write function private workgroup uniform storage
`);

/** GLSL ES 3.00 (section 3.6 "Keywords", current and reserved for future use). */
export const glslReserved = words(`
  const uniform layout centroid flat smooth break continue do for while switch case default if else in out inout float int
  void bool true false invariant discard return mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 mat4x2 mat4x3 mat4x4
  vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uint uvec2 uvec3 uvec4 lowp mediump highp precision sampler2D sampler3D
  samplerCube sampler2DShadow samplerCubeShadow sampler2DArray sampler2DArrayShadow isampler2D isampler3D isamplerCube
  isampler2DArray usampler2D usampler3D usamplerCube usampler2DArray struct
  attribute varying coherent volatile restrict readonly writeonly resource atomic_uint noperspective patch sample subroutine
  common partition active asm class union enum typedef template this goto inline noinline public static extern external
  interface long short double half fixed unsigned superp input output hvec2 hvec3 hvec4 dvec2 dvec3 dvec4 fvec2 fvec3 fvec4
  sampler3DRect filter image1D image2D image3D imageCube iimage1D iimage2D iimage3D iimageCube uimage1D uimage2D uimage3D
  uimageCube image1DArray image2DArray iimage1DArray iimage2DArray uimage1DArray uimage2DArray imageBuffer iimageBuffer
  uimageBuffer sampler1D sampler1DShadow sampler1DArray sampler1DArrayShadow isampler1D isampler1DArray usampler1D
  usampler1DArray sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect samplerBuffer isamplerBuffer usamplerBuffer
  sampler2DMS isampler2DMS usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray sizeof cast namespace using
  texture buffer shared image sampler
`);

/** HLSL (Microsoft's "Keywords" and "Reserved Words" pages for Shader Model 5 and later). */
export const hlslReserved = words(`
  AppendStructuredBuffer asm asm_fragment BlendState bool break Buffer ByteAddressBuffer case cbuffer centroid class
  column_major compile compile_fragment CompileShader const continue ComputeShader ConsumeStructuredBuffer default
  DepthStencilState DepthStencilView discard do double DomainShader dword else export extern false float for fxgroup
  GeometryShader groupshared half Hullshader HullShader if in inline inout InputPatch int interface line lineadj linear
  LineStream matrix min16float min10float min16int min12int min16uint namespace nointerpolation noperspective NULL out
  OutputPatch packoffset pass pixelfragment PixelShader point PointStream precise RasterizerState RenderTargetView return
  register row_major RWBuffer RWByteAddressBuffer RWStructuredBuffer RWTexture1D RWTexture1DArray RWTexture2D
  RWTexture2DArray RWTexture3D sample sampler SamplerState SamplerComparisonState shared snorm stateblock stateblock_state
  static string struct switch StructuredBuffer tbuffer technique technique10 technique11 texture Texture1D Texture1DArray
  Texture2D Texture2DArray Texture2DMS Texture2DMSArray Texture3D TextureCube TextureCubeArray true typedef triangle
  triangleadj TriangleStream uint uniform unorm unsigned vector vertexfragment VertexShader void volatile while
  auto catch char const_cast delete dynamic_cast enum explicit friend goto long mutable new operator private protected public
  reinterpret_cast short signed sizeof static_cast template this throw try typename union using virtual
  lerp mul frac rsqrt sampler1D sampler2D sampler3D samplerCUBE sampler_state SamplerCUBE
`);

/** JavaScript (ECMAScript reserved words, strict-mode ones, and the globals a printed module uses). */
export const jsReserved = words(`
  break case catch class const continue debugger default delete do else enum export extends false finally for function if
  import in instanceof new null return super switch this throw true try typeof var void while with yield let static
  implements interface package private protected public await arguments eval undefined NaN Infinity Math Number Array
  Object Boolean
`);

/** Prefixes and infixes each target keeps for itself (GLSL: `gl_`, and `__` anywhere; WGSL and HLSL: a leading `__`). */
export const reservedPatterns: Readonly<Record<'wgsl' | 'glsl' | 'hlsl', RegExp>> = {
  wgsl: /^__|^_$/,
  glsl: /^gl_|__/,
  hlsl: /^__|^_[A-Z]/,
};

/** Whether any target reserves the name, by word or by pattern. */
export function reservedInAnyTarget(name: string): boolean {
  return wgslReserved.has(name) || glslReserved.has(name) || hlslReserved.has(name) || jsReserved.has(name)
    || Object.values(reservedPatterns).some((r) => r.test(name));
}

/** The longest identifier every target accepts (GLSL ES 3.00 allows 1024 characters). */
export const MAX_IDENTIFIER_LENGTH = 1024;

/** Built-in functions and types of the export targets: a declared name must not be one (it would hide it there). */
const builtinSpellings = new Set(`
  abs acos acosh all any asin asinh atan atan2 atanh ceil clamp cos cosh cross degrees determinant distance dot exp exp2
  faceForward floor fma fract frexp inverseSqrt inversesqrt ldexp length log log2 max min mix modf normalize pow radians
  reflect refract round roundEven saturate select sign sin sinh smoothstep sqrt step tan tanh transpose trunc lerp frac rsqrt
  mul fmod mod atan2 mulMatVec ddx ddy texture isnan isinf floatBitsToUint uintBitsToFloat asuint asfloat
  f32 i32 u32 bool f16 vec2f vec3f vec4f vec2i vec3i vec4i vec2u vec3u vec4u mat2x2f mat3x3f mat4x4f
  float int uint vec2 vec3 vec4 ivec2 ivec3 ivec4 uvec2 uvec3 uvec4 bvec2 bvec3 bvec4 mat2 mat3 mat4 float2 float3 float4
  int2 int3 int4 uint2 uint3 uint4 float2x2 float3x3 float4x4 half true false Sample sceneDistance sceneSample values
`.trim().split(/\s+/));

/** Whether a name is a built-in function or type of some export target (declaring it would hide that there). */
export const isBuiltinSpelling = (name: string): boolean => builtinSpellings.has(name);

/** Why a declared name is refused, or null. */
export function declaredNameProblem(name: string): string | null {
  if (name.length > 64) return `the name ${name.slice(0, 20)}... is longer than 64 characters`;
  if (/^gl_/.test(name) || name.includes('__')) return `"${name}" is reserved: names may not start with gl_ or hold __`;
  if (builtinSpellings.has(name)) return `"${name}" is the name of a built-in function or type in one of the export targets; choose another`;
  if (reservedInAnyTarget(name)) return `"${name}" is a reserved word in WGSL, GLSL, HLSL or JavaScript; choose another`;
  return null;
}

