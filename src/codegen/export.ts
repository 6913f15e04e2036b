/**
 * Shader exports: a scene as source text another tool can take as it is.
 * Values are always inlined as named constants at the top, so the code reads
 * and edits by hand. Targets:
 *   shadertoy  GLSL ES 3.00 `mainImage` with the scene, an orbit camera on
 *              iMouse, the editor's lighting and soft shadows
 *   glsl       the scene module: `float sceneDistance(vec3 p)` and `Sample sceneSample(vec3 p)`
 *   hlsl       the scene module as a plain HLSL include (with an include guard)
 *   unity      a Shader Graph Custom Function file: `SceneSdf_float` / `SceneSdf_half`
 *   wgsl       the standalone WGSL module
 */
import { printComment, printGlsl, printHlsl, printWgsl } from '../ast/index.ts';
import { visibleScene, type SceneDocument } from '../scene/index.ts';
import { atlasLayout, atlasTexels } from './atlas.ts';
import { lowerScene } from './compile.ts';
import { nameHint } from './names.ts';

export const exportTargets = ['shadertoy', 'glsl', 'hlsl', 'unity', 'wgsl'] as const;
export type ExportTarget = (typeof exportTargets)[number];

export interface ExportedShader {
  readonly target: ExportTarget;
  /** A file name that says what it is. */
  readonly fileName: string;
  readonly text: string;
  /**
   * A scene with imported meshes: the grid atlas the module samples as a 3D
   * texture (`meshAtlasTexture`, one byte a texel, x fastest, then y, then z;
   * R8 unorm, linear filtering, clamp to edge), to ship beside it
   * (docs/import.md).
   */
  readonly atlas?: { readonly fileName: string; readonly size: readonly [number, number, number]; readonly bytes: Uint8Array };
}

/** A scene that holds imported meshes cannot go to Shadertoy, which takes no 3D texture of one's own. */
export class ExportRefused extends Error {
  override readonly name = 'ExportRefused';
}

const fmt = (x: number): string => (Number.isInteger(x) ? `${x}.0` : String(Number(x.toFixed(6))));
const vec3 = (v: readonly number[]): string => `vec3(${v.map(fmt).join(', ')})`;

/** The name for files and guards: the root node's name as an identifier hint, or "scene". */
const baseName = (doc: SceneDocument): string => nameHint(doc.root.name, 'scene');

/** The first line: the root's name, through the target's comment printer (a name is data, never code). */
const banner = (doc: SceneDocument, what: string, preprocessor: boolean) =>
  printComment(`${doc.root.name}: ${what}, exported from Isoform (isoform-scene v${doc.version}).`, '', preprocessor).join('\n');

function shadertoy(doc: SceneDocument): string {
  const scene = printGlsl(lowerScene(doc, { values: 'inline' }).ast);
  const { camera, render } = doc;
  const offset = camera.position.map((c, i) => c - camera.target[i]!);
  const distance = Math.hypot(...offset);
  const yaw = Math.atan2(offset[0]!, offset[2]!);
  const pitch = Math.asin(offset[1]! / distance);
  return `${banner(doc, 'Shadertoy image shader (paste into the Image tab; drag to orbit)', true)}

${scene}
// ---------------------------------------------------------------- view

const vec3 CAMERA_TARGET = ${vec3(camera.target)};
const float CAMERA_DISTANCE = ${fmt(distance)};
const float CAMERA_YAW = ${fmt(yaw)};
const float CAMERA_PITCH = ${fmt(pitch)};
const float CAMERA_FOV = ${fmt(camera.fov)}; // vertical, degrees
const vec3 LIGHT_DIRECTION = ${vec3(render.lightDirection)};
const vec3 BACKGROUND = ${vec3(render.background)};
const int MAX_STEPS = ${Math.round(render.maxSteps)};
const float MAX_DISTANCE = ${fmt(render.maxDistance)};
const float HIT_PIXELS = ${fmt(render.hitEpsilon)}; // hit threshold, in pixels

// Tetrahedron technique: four evaluations for the gradient.
vec3 sceneNormal(vec3 p, float t) {
  float h = 0.0005 * max(t, 1.0);
  vec2 k = vec2(1.0, -1.0);
  return normalize(k.xyy * sceneDistance(p + k.xyy * h) + k.yyx * sceneDistance(p + k.yyx * h)
    + k.yxy * sceneDistance(p + k.yxy * h) + k.xxx * sceneDistance(p + k.xxx * h));
}

float softShadow(vec3 ro, vec3 rd) {
  float res = 1.0;
  float t = 0.02;
  for (int i = 0; i < 48; i++) {
    float h = sceneDistance(ro + rd * t);
    res = min(res, 10.0 * h / t);
    t += clamp(h, 0.02, 0.5);
    if (res < 0.002 || t > 20.0) break;
  }
  return clamp(res, 0.0, 1.0);
}

vec3 sky(vec3 rd) {
  return mix(BACKGROUND * 0.75, BACKGROUND, clamp(rd.y * 0.5 + 0.5, 0.0, 1.0));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  // Orbit: dragging turns the camera about its target.
  vec2 drag = iMouse.z > 0.0 ? (iMouse.xy / iResolution.xy - 0.5) * vec2(6.2831853, 3.1415927) : vec2(0.0);
  float yaw = CAMERA_YAW - drag.x;
  float pitch = clamp(CAMERA_PITCH - drag.y, -1.5, 1.5);
  vec3 ro = CAMERA_TARGET + CAMERA_DISTANCE * vec3(cos(pitch) * sin(yaw), sin(pitch), cos(pitch) * cos(yaw));
  vec3 forward = normalize(CAMERA_TARGET - ro);
  vec3 right = normalize(cross(forward, vec3(0.0, 1.0, 0.0)));
  vec3 up = cross(right, forward);
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  vec3 rd = normalize(forward + tan(radians(CAMERA_FOV) * 0.5) * (uv.x * right + uv.y * up));

  float pixelAngle = 2.0 * tan(radians(CAMERA_FOV) * 0.5) / iResolution.y;
  float t = 0.0;
  bool hit = false;
  for (int i = 0; i < MAX_STEPS; i++) {
    float d = sceneDistance(ro + rd * t);
    // A pixel at distance t is this big: 2 tan(fov / 2) t / height.
    if (abs(d) < HIT_PIXELS * pixelAngle * t + 1e-6) { hit = true; break; }
    t += d;
    if (t > MAX_DISTANCE) break;
  }
  vec3 color = sky(rd);
  if (hit) {
    vec3 p = ro + rd * t;
    vec3 n = sceneNormal(p, t);
    Sample s = sceneSample(p);
    vec3 l = normalize(LIGHT_DIRECTION);
    float diffuse = max(dot(n, l), 0.0);
    if (diffuse > 0.0) diffuse *= softShadow(p + n * 0.002 * max(t, 1.0), l);
    // finish: roughness, metalness. A metal's highlight takes its colour and it has no diffuse.
    float shininess = 3.0 * exp2(8.0 * (1.0 - clamp(s.finish.x, 0.02, 1.0)));
    vec3 f0 = mix(vec3(0.04), s.color, s.finish.y);
    float lobe = pow(max(dot(n, normalize(l - rd)), 0.0), shininess) * (shininess + 8.0) / 56.0;
    vec3 lit = s.color * (1.0 - s.finish.y) * (diffuse * vec3(1.0, 0.95, 0.88) + (0.5 + 0.5 * n.y) * 0.3 * BACKGROUND + 0.03)
      + f0 * 7.5 * lobe * diffuse + f0 * sky(reflect(rd, n)) * s.finish.y * 0.75;
    color = mix(lit, sky(rd), 1.0 - exp(-0.0008 * t * t));
  }
  fragColor = vec4(pow(clamp(color, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
`;
}

function guarded(doc: SceneDocument, body: string, suffix: string): string {
  const guard = `ISOFORM_${baseName(doc).toUpperCase()}_${suffix}_INCLUDED`;
  return `#ifndef ${guard}\n#define ${guard}\n\n${body.trimEnd()}\n\n#endif // ${guard}\n`;
}

/** Exports a validated document for a target. Throws ExportRefused where the target cannot take the scene. */
export function exportShader(doc: SceneDocument, target: ExportTarget): ExportedShader {
  const atlas = atlasLayout(visibleScene(doc));
  if (atlas.entries.length === 0) return exportText(doc, target);
  if (target === 'shadertoy') {
    throw new ExportRefused('this scene holds imported meshes, whose grids are 3D textures, and Shadertoy takes none of one\'s own: export GLSL, WGSL, HLSL or Unity (with the atlas file), or a mesh');
  }
  const e = exportText(doc, target);
  const note = printComment(`Imported meshes: bind the grid atlas ${baseName(doc)}.atlas.bin (${atlas.size.join(' x ')} texels, one byte each, x fastest) as a 3D texture, R8 unorm, linear filtering, clamp to edge, to meshAtlasTexture (docs/import.md of Isoform shows a loader).`, '', target !== 'wgsl').join('\n');
  return { ...e, text: `${note}\n${e.text}`, atlas: { fileName: `${baseName(doc)}.atlas.bin`, size: atlas.size as [number, number, number], bytes: atlasTexels(atlas) } };
}

function exportText(doc: SceneDocument, target: ExportTarget): ExportedShader {
  const name = baseName(doc);
  switch (target) {
    case 'shadertoy':
      return { target, fileName: `${name}.shadertoy.glsl`, text: shadertoy(doc) };
    case 'glsl':
      return {
        target, fileName: `${name}.glsl`,
        text: `${banner(doc, 'GLSL ES 3.00 scene module (sceneDistance, sceneSample)', true)}\n\n${printGlsl(lowerScene(doc, { values: 'inline' }).ast)}`,
      };
    case 'hlsl':
      return {
        target, fileName: `${name}.hlsl`,
        text: `${banner(doc, 'HLSL scene include (sceneDistance, sceneSample)', true)}\n\n${guarded(doc, printHlsl(lowerScene(doc, { values: 'inline' }).ast), 'HLSL')}`,
      };
    case 'unity': {
      const module = printHlsl(lowerScene(doc, { values: 'inline' }).ast);
      const entry = `// Shader Graph: a Custom Function node, Type File, Name SceneSdf; inputs p (Vector3), outputs Distance (Float), Color (Vector3).
void SceneSdf_float(float3 p, out float Distance, out float3 Color) {
  Sample s = sceneSample(p);
  Distance = s.d;
  Color = s.color;
}

void SceneSdf_half(half3 p, out half Distance, out half3 Color) {
  Sample s = sceneSample((float3)p);
  Distance = (half)s.d;
  Color = (half3)s.color;
}`;
      return {
        target, fileName: `${name}_SceneSdf.hlsl`,
        text: `${banner(doc, 'Unity Shader Graph Custom Function', true)}\n\n${guarded(doc, `${module}\n${entry}`, 'SCENESDF')}`,
      };
    }
    case 'wgsl':
      return {
        target, fileName: `${name}.wgsl`,
        text: `${banner(doc, 'WGSL scene module (sceneDistance, sceneSample)', false)}\n\n${printWgsl(lowerScene(doc, { values: 'inline' }).ast)}`,
      };
  }
}
