/**
 * Gallery examples of what a person brings (format version 6): a parametric
 * flange with a bolt component, and three code nodes (a gyroid-like lamp, a
 * superquadric and a gear written as a 2D profile). examples.ts lists them.
 */
import { CURRENT_VERSION, FORMAT, defaultRender } from '../src/scene/types.ts';
import { n, type Json, type NodeOptions } from './exampleNodes.ts';

const e = (expr: string) => ({ expr });
const ground = (color = [0.3, 0.32, 0.35]) => n('plane', { name: 'Ground', color, params: { normal: [0, 1, 0], height: 0 } });

function scene(root: Json, camera: { position: number[]; target: number[]; fov?: number }, extra: Json = {}, render: Json = {}): Json {
  return { format: FORMAT, version: CURRENT_VERSION, ...extra, root, camera: { fov: 45, ...camera }, render: { ...defaultRender, ...render } };
}

/**
 * A flange whose dimensions are parameters: the number of holes, the bolt
 * circle, the plate's thickness and the bore. The bolts are instances of one
 * component (a hex head and a shaft, its length and size its parameters),
 * spread round by the same count as the holes.
 */
export function parametricFlange(): Json {
  const steel = [0.62, 0.64, 0.68];
  const machined: [number, number] = [0.3, 1];
  const bolt = {
    id: 'c1', name: 'Bolt', parameters: { size: { value: 0.06, min: 0.02, max: 0.2, step: 0.005 }, length: { value: 0.3, min: 0.05, max: 1, step: 0.01 } },
    root: n('union', { name: 'Bolt', children: [
      n('hexPrism', { name: 'Head', rot: [90, 0, 0], at: [0, e('size * 0.6'), 0], color: [0.35, 0.36, 0.4], finish: [0.35, 1], params: { radius: e('size * 1.6'), halfLength: e('size * 0.6') } }),
      n('cylinder', { name: 'Shaft', at: [0, e('-length / 2'), 0], color: [0.45, 0.46, 0.5], finish: [0.4, 1], params: { radius: e('size'), halfHeight: e('length / 2') } }),
    ] }),
  };
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.22, 0.24, 0.28]),
      n('chamferSubtraction', {
        name: 'Flange', at: [0, e('thickness / 2'), 0], params: { r: 0.03 }, children: [
          n('chamferUnion', {
            name: 'Body', params: { r: 0.08 }, children: [
              n('cylinder', { name: 'Plate', color: steel, finish: machined, params: { radius: e('boltCircle + 0.2'), halfHeight: e('thickness / 2') } }),
              n('cylinder', { name: 'Hub', at: [0, e('thickness / 2 + 0.15'), 0], color: steel, finish: machined, params: { radius: e('bore + 0.16'), halfHeight: 0.25 } }),
            ],
          }),
          n('cylinder', { name: 'Bore', at: [0, 0.2, 0], color: [0.85, 0.5, 0.2], params: { radius: e('bore'), halfHeight: 0.6 } }),
          n('union', {
            name: 'Bolt holes', mods: [['polarRepeat', { count: e('holes') }]], children: [
              n('cylinder', { name: 'Hole', at: [e('boltCircle'), 0, 0], color: [0.85, 0.5, 0.2], params: { radius: e('holeRadius'), halfHeight: 0.3 } }),
            ],
          }),
        ],
      }),
      n('union', {
        name: 'Bolts', mods: [['polarRepeat', { count: e('holes') }]], children: [
          n('instance', { name: 'Bolt', at: [e('boltCircle'), e('thickness'), 0], extra: { component: 'c1' }, params: { size: e('holeRadius * 0.8'), length: e('thickness + 0.1') } }),
        ],
      }),
    ],
  }), { position: [1.7, 1.9, 2.3], target: [0, 0.2, 0] }, {
    parameters: {
      holes: { value: 6, min: 3, max: 16, step: 1 },
      boltCircle: { value: 0.6, min: 0.35, max: 1.2, step: 0.01 },
      thickness: { value: 0.2, min: 0.05, max: 0.5, step: 0.01 },
      bore: { value: 0.2, min: 0.05, max: 0.3, step: 0.01 },
      holeRadius: { value: e('min(0.09, boltCircle * sin(pi / holes) * 0.5)') },
    },
    components: [bolt],
  }, { environment: 'studio' });
}

const code = (name: string, source: string, params: Json, o: NodeOptions = {}, exactness = 'approximate') =>
  n('code', { name, ...o, params, extra: { source, exactness, ...o.extra } });

/** A lamp: a gyroid-like sheet (a code node) clipped to a sphere shell, over a base. */
export function gyroidLamp(): Json {
  const sheet = `// A sheet along a gyroid-like surface: sin x cos y + sin y cos z + sin z cos x = 0.
// Its gradient is at most sqrt(3) * scale, so dividing by that gives a bound.
fn gyroid(q: vec3f) -> f32 {
  return dot(sin(q), cos(q.yzx));
}

fn sdf(p: vec3f) -> f32 {
  let q = p * scale;
  return abs(gyroid(q)) / (scale * 1.7320508) - thickness;
}`;
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.28, 0.26, 0.25]),
      n('intersection', {
        name: 'Lamp', at: [0, 0.95, 0], children: [
          code('Gyroid sheet', sheet, { scale: 9, thickness: 0.025 }, { color: [0.95, 0.75, 0.4], finish: [0.35, 0] }, 'bound'),
          n('union', { name: 'Shell', mods: [['onion', { thickness: 0.09 }]], children: [n('sphere', { name: 'Globe shell', params: { radius: 0.62 } })] }),
        ],
      }),
      n('cappedCone', { name: 'Base', at: [0, 0.12, 0], color: [0.15, 0.15, 0.17], finish: [0.5, 0.6], params: { halfHeight: 0.12, bottomRadius: 0.35, topRadius: 0.2 } }),
    ],
  }), { position: [1.9, 1.7, 2.2], target: [0, 0.8, 0] }, {}, { environment: 'studio' });
}

/** Superquadrics: one code node, three exponents, from a rounded cube to a star-like shape. */
export function superquadrics(): Json {
  const source = `// A superquadric |x/a|^e + |y/b|^e + |z/c|^e = 1. Its value is not a distance:
// scaled by the smallest radius it is a fair estimate, so it is declared approximate.
fn sdf(p: vec3f) -> f32 {
  let q = pow(abs(p) / radii, vec3f(exponent));
  let s = min(radii.x, min(radii.y, radii.z));
  return (pow(q.x + q.y + q.z, 1.0 / exponent) - 1.0) * s;
}`;
  const shapes = [[0.7, [0.2, 0.45, 0.85]], [2, [0.85, 0.3, 0.25]], [6, [0.25, 0.7, 0.35]]].map(([exponent, color], i) =>
    code(`Exponent ${exponent}`, source, { radii: [0.45, 0.45, 0.45], exponent }, { at: [(i - 1) * 1.15, 0.5, 0], rot: [0, 25, 0], color: color as number[], finish: [0.3, 0] }));
  return scene(n('union', { name: 'Scene', children: [ground(), ...shapes] }), { position: [0, 1.6, 3.4], target: [0, 0.45, 0] });
}

/** A gear written as a 2D profile (teeth from the angle), extruded, with a hub cut through. */
export function gearProfile(): Json {
  const source = `// A gear's outline: a disc with teeth round it, each a trapezoid in angle.
fn toothProfile(a: f32) -> f32 {
  let seg = 6.2831853 / teeth;
  let k = a - seg * floor(a / seg + 0.5);
  // 1 on the tooth, 0 in the gap, with sloped flanks.
  return clamp((seg * 0.3 - abs(k)) / (seg * 0.12), 0.0, 1.0);
}

fn sdf(p: vec2f) -> f32 {
  let r = length(p);
  let outer = radius + depth * toothProfile(atan2(p.y, p.x));
  // Scaled down where the flanks are steep: an estimate, not a distance.
  return (r - outer) * 0.7;
}`;
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.24, 0.26, 0.3]),
      n('subtraction', {
        name: 'Gear', at: [0, 0.14, 0], rot: [90, 0, 0], children: [
          code('Profile', source, { teeth: 14, radius: 0.6, depth: 0.1 }, { color: [0.75, 0.6, 0.3], finish: [0.3, 1], mods: [['extrude', { halfHeight: 0.12 }]] }),
          n('cylinder', { name: 'Hub hole', rot: [90, 0, 0], color: [0.6, 0.4, 0.2], params: { radius: 0.15, halfHeight: 0.3 } }),
        ],
      }),
      code('Small gear', source, { teeth: 8, radius: 0.3, depth: 0.08 }, { at: [0.98, 0.12, 0.35], rot: [90, 0, 11], color: [0.55, 0.56, 0.6], finish: [0.35, 1], mods: [['extrude', { halfHeight: 0.1 }]] }),
    ],
  }), { position: [1.2, 2.2, 2.0], target: [0.25, 0.1, 0.1] }, {}, { environment: 'studio' });
}
