/**
 * The example scenes of the editor's gallery, built from the editor's own ops.
 * `npm run docs:examples` writes each to public/examples/<id>.json (current
 * format) with a thumbnail, and public/examples/index.json lists them; a unit
 * test keeps the committed files equal to what this module builds, and an e2e
 * test renders each against its reference image.
 */
import { readFileSync } from 'node:fs';
import { meshField, readBinaryStl, weld } from '../src/import/index.ts';
import { defaultSceneJson } from '../src/scene/defaultScene.ts';
import { galleryDocument } from '../src/cli/opsDoc.ts';
import { CURRENT_VERSION, FORMAT, defaultRender } from '../src/scene/types.ts';
import { rng } from './random.ts';
import { gearProfile, gyroidLamp, parametricFlange, superquadrics } from './examplesOwn.ts';
import { n, resetSerial, type Json } from './exampleNodes.ts';

type Vec = [number, number, number];

function scene(root: Json, camera: { position: Vec; target: Vec; fov?: number }, render: Json = {}): Json {
  return {
    format: FORMAT, version: CURRENT_VERSION, root,
    camera: { fov: 45, ...camera },
    render: { ...defaultRender, ...render },
  };
}

const ground = (color = [0.32, 0.34, 0.37]) => n('plane', { name: 'Ground', color, params: { normal: [0, 1, 0], height: 0 } });

export interface Example {
  readonly id: string;
  readonly title: string;
  readonly description: string;
  readonly doc: Json;
}

/** "Hello SDF": the rounded cube with a rounded cross cut out (the thesis, figure 3.19). */
function helloSdf(): Json {
  const bar = (name: string, rot: number[]) => n('roundedCylinder', {
    name, rot, color: [0.1, 0.55, 0.25], params: { radius: 0.26, halfHeight: 0.8, rounding: 0.06 },
  });
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('subtraction', {
        name: 'Hello SDF', at: [0, 0.72, 0], rot: [0, 25, 0], children: [
          n('intersection', {
            name: 'Rounded cube', children: [
              n('roundBox', { name: 'Cube', color: [0.85, 0.15, 0.12], params: { halfExtents: [0.5, 0.5, 0.5], radius: 0.04 } }),
              n('sphere', { name: 'Ball', color: [0.15, 0.3, 0.85], params: { radius: 0.68 } }),
            ],
          }),
          n('union', { name: 'Cross', children: [bar('Bar Y', [0, 0, 0]), bar('Bar X', [0, 0, 90]), bar('Bar Z', [90, 0, 0])] }),
        ],
      }),
    ],
  }), { position: [2.3, 1.9, 2.6], target: [0, 0.65, 0] });
}

/** A bunny of smoothly blended ellipsoids (the thesis, figure 3.15). */
function bunny(): Json {
  const fur = [0.86, 0.8, 0.72];
  const ear = (z: number) => n('ellipsoid', {
    name: z > 0 ? 'Left ear' : 'Right ear', at: [0.42, 1.38, z], rot: [z > 0 ? 14 : -14, 0, 18], color: fur, params: { radii: [0.06, 0.3, 0.1] },
  });
  const foot = (z: number) => n('ellipsoid', { name: z > 0 ? 'Left foot' : 'Right foot', at: [0.3, 0.07, z], color: fur, params: { radii: [0.22, 0.07, 0.1] } });
  const eye = (z: number) => n('sphere', { name: z > 0 ? 'Left eye' : 'Right eye', at: [0.75, 1.0, z], color: [0.05, 0.04, 0.04], params: { radius: 0.04 } });
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.35, 0.45, 0.3]),
      n('smoothUnion', {
        name: 'Bunny', params: { k: 0.1 }, children: [
          n('ellipsoid', { name: 'Body', at: [-0.05, 0.45, 0], rot: [0, 0, 15], color: fur, params: { radii: [0.58, 0.42, 0.4] } }),
          n('ellipsoid', { name: 'Head', at: [0.55, 0.95, 0], color: fur, params: { radii: [0.25, 0.22, 0.22] } }),
          ear(0.12), ear(-0.12), foot(0.2), foot(-0.2),
          n('sphere', { name: 'Tail', at: [-0.64, 0.52, 0], color: [0.97, 0.96, 0.94], params: { radius: 0.13 } }),
        ],
      }),
      n('sphere', { name: 'Nose', at: [0.81, 0.93, 0], color: [0.9, 0.45, 0.5], params: { radius: 0.035 } }),
      eye(0.11), eye(-0.11),
    ],
  }), { position: [2.3, 1.5, 2.3], target: [0.1, 0.7, 0] });
}

/** A standing figure: capsule limbs, a rounded torso and a head, blended (the thesis, figures 3.4–3.8). */
function figure(): Json {
  const skin = [0.9, 0.68, 0.52], shirt = [0.15, 0.4, 0.8], trousers = [0.18, 0.18, 0.22];
  const limb = (name: string, a: number[], b: number[], radius: number, color: number[]) => n('capsule', { name, color, params: { a, b, radius } });
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('smoothUnion', {
        name: 'Figure', params: { k: 0.04 }, children: [
          n('roundBox', { name: 'Torso', at: [0, 1.12, 0], color: shirt, params: { halfExtents: [0.25, 0.3, 0.13], radius: 0.1 } }),
          n('roundBox', { name: 'Hips', at: [0, 0.78, 0], color: trousers, params: { halfExtents: [0.22, 0.1, 0.12], radius: 0.08 } }),
          limb('Neck', [0, 1.45, 0], [0, 1.55, 0], 0.06, skin),
          n('ellipsoid', { name: 'Head', at: [0, 1.7, 0.01], color: skin, params: { radii: [0.15, 0.19, 0.16] } }),
          limb('Left upper arm', [0.33, 1.34, 0], [0.42, 1.02, 0.04], 0.07, shirt),
          limb('Left forearm', [0.42, 1.02, 0.04], [0.45, 0.72, 0.14], 0.06, skin),
          limb('Right upper arm', [-0.33, 1.34, 0], [-0.44, 1.06, -0.06], 0.07, shirt),
          limb('Right forearm', [-0.44, 1.06, -0.06], [-0.58, 0.84, 0.08], 0.06, skin),
          limb('Left thigh', [0.12, 0.72, 0], [0.14, 0.4, 0.03], 0.09, trousers),
          limb('Left shin', [0.14, 0.4, 0.03], [0.14, 0.09, 0], 0.075, trousers),
          limb('Right thigh', [-0.12, 0.72, 0], [-0.15, 0.41, -0.06], 0.09, trousers),
          limb('Right shin', [-0.15, 0.41, -0.06], [-0.16, 0.09, -0.02], 0.075, trousers),
          n('roundBox', { name: 'Left shoe', at: [0.14, 0.05, 0.06], color: [0.45, 0.25, 0.12], params: { halfExtents: [0.07, 0.04, 0.13], radius: 0.03 } }),
          n('roundBox', { name: 'Right shoe', at: [-0.16, 0.05, 0.04], color: [0.45, 0.25, 0.12], params: { halfExtents: [0.07, 0.04, 0.13], radius: 0.03 } }),
        ],
      }),
    ],
  }), { position: [1.2, 1.45, 2.5], target: [0, 0.88, 0] });
}

/** Onion layers on a rounded box and a cut torus, opened to show the shells (the thesis, figure 3.17). */
function onion(): Json {
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('subtraction', {
        name: 'Layered box', at: [-0.7, 0.55, 0], rot: [0, 20, 0], children: [
          n('roundBox', {
            name: 'Rounded box', color: [0.9, 0.6, 0.15], params: { halfExtents: [0.45, 0.45, 0.45], radius: 0.12 },
            mods: [['onion', { thickness: 0.06, layers: 3 }]],
          }),
          n('box', { name: 'Cut', at: [0.4, 0.4, 0.4], params: { halfExtents: [0.4, 0.4, 0.4] } }),
        ],
      }),
      n('subtraction', {
        name: 'Layered torus', at: [0.75, 0.3, 0.2], children: [
          n('cappedTorus', {
            name: 'Cut torus', rot: [90, 0, 0], color: [0.2, 0.55, 0.75], params: { aperture: 150, majorRadius: 0.45, minorRadius: 0.2 },
            mods: [['onion', { thickness: 0.035, layers: 2 }]],
          }),
          n('box', { name: 'Cut', at: [0, 0.5, 0], params: { halfExtents: [0.8, 0.5, 0.8] } }),
        ],
      }),
    ],
  }), { position: [1.4, 2.4, 3.0], target: [0, 0.35, 0] });
}

/** Twisted columns repeated without end across the ground. */
function twistedRepetition(): Json {
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.25, 0.26, 0.3]),
      n('roundBox', {
        name: 'Twisted columns', at: [0, 1.0, 0], color: [0.8, 0.35, 0.6], params: { halfExtents: [0.18, 1.0, 0.18], radius: 0.03 },
        mods: [['twist', { amount: 120 }], ['repeat', { period: [1.2, 0, 1.2] }]],
      }),
    ],
  }), { position: [3.4, 3.0, 4.4], target: [0, 0.8, 0] }, { maxSteps: 192, hitEpsilon: 0.7 });
}

/** A chess pawn revolved from a 2D profile, and a star and a heart extruded from 2D shapes. */
function latheAndExtrude(): Json {
  const wood = [0.92, 0.86, 0.7];
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('union', {
        name: 'Pawn', at: [-0.5, 0, 0], children: [
          n('smoothUnion', {
            name: 'Profile', params: { k: 0.05 }, mods: [['revolve', { offset: 0 }]], children: [
              n('roundedRectangle', { name: 'Foot', at: [0, 0.07, 0], color: wood, params: { halfWidth: 0.34, halfHeight: 0.07, radius: 0.03 } }),
              n('trapezoid', { name: 'Body', at: [0, 0.42, 0], color: wood, params: { bottomHalfWidth: 0.24, topHalfWidth: 0.08, halfHeight: 0.3 } }),
              n('roundedRectangle', { name: 'Collar', at: [0, 0.72, 0], color: wood, params: { halfWidth: 0.17, halfHeight: 0.03, radius: 0.02 } }),
              n('circle', { name: 'Head', at: [0, 0.92, 0], color: wood, params: { radius: 0.17 } }),
            ],
          }),
        ],
      }),
      n('star', {
        name: 'Star', at: [0.55, 0.5, -0.2], color: [0.95, 0.75, 0.1], params: { radius: 0.45, points: 5, sharpness: 2.5 },
        mods: [['extrude', { halfHeight: 0.08 }], ['round', { radius: 0.03 }]],
      }),
      n('heart', {
        name: 'Heart', at: [0.75, 0.0, 0.75], rot: [0, -30, 0], color: [0.85, 0.12, 0.2], params: { size: 0.7 },
        mods: [['extrude', { halfHeight: 0.06 }], ['round', { radius: 0.02 }]],
      }),
    ],
  }), { position: [1.6, 1.3, 2.5], target: [0.1, 0.45, 0] });
}

/** Spheres melted together with a wide smooth union and roughened with noise. */
function organic(): Json {
  const blob = (name: string, at: number[], radius: number, color: number[]) => n('sphere', { name, at, color, params: { radius } });
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.3, 0.3, 0.32]),
      n('smoothUnion', {
        name: 'Organic', params: { k: 0.2, kernel: 'cubic' },
        mods: [['displace', { amplitude: 0.02, frequency: 4, octaves: 3, noise: 'simplex' }]],
        children: [
          blob('Core', [0, 0.5, 0], 0.36, [0.75, 0.2, 0.35]),
          blob('Lobe 1', [0.62, 0.32, 0.25], 0.24, [0.95, 0.55, 0.2]),
          blob('Lobe 2', [-0.6, 0.3, 0.3], 0.22, [0.3, 0.6, 0.9]),
          blob('Lobe 3', [0.15, 1.0, -0.2], 0.2, [0.55, 0.85, 0.35]),
          blob('Lobe 4', [-0.4, 0.85, -0.3], 0.17, [0.9, 0.85, 0.3]),
          blob('Lobe 5', [0.4, 0.22, -0.55], 0.18, [0.6, 0.3, 0.85]),
        ],
      }),
    ],
  }), { position: [2.4, 1.9, 2.9], target: [0, 0.5, 0] });
}

/** A flanged hub with chamfered joints, a bore and a ring of bolt holes. */
function mechanicalPart(): Json {
  const steel = [0.62, 0.64, 0.68];
  const machined: [number, number] = [0.3, 1];
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.22, 0.24, 0.28]),
      n('chamferSubtraction', {
        name: 'Flange', at: [0, 0.16, 0], params: { r: 0.03 }, children: [
          n('chamferUnion', {
            name: 'Body', params: { r: 0.08 }, children: [
              n('cylinder', { name: 'Plate', color: steel, finish: machined, params: { radius: 0.8, halfHeight: 0.1 } }),
              n('cylinder', { name: 'Hub', at: [0, 0.25, 0], color: steel, finish: machined, params: { radius: 0.36, halfHeight: 0.25 } }),
            ],
          }),
          n('cylinder', { name: 'Bore', at: [0, 0.2, 0], color: [0.85, 0.5, 0.2], params: { radius: 0.2, halfHeight: 0.5 } }),
          n('union', {
            name: 'Bolt holes', mods: [['polarRepeat', { count: 6 }]], children: [
              n('cylinder', { name: 'Hole', at: [0.6, 0, 0], color: [0.85, 0.5, 0.2], params: { radius: 0.075, halfHeight: 0.3 } }),
            ],
          }),
          n('box', { name: 'Keyway', at: [0.2, 0.25, 0], color: [0.85, 0.5, 0.2], params: { halfExtents: [0.06, 0.4, 0.05] } }),
        ],
      }),
    ],
  }), { position: [1.7, 1.9, 2.3], target: [0, 0.2, 0] }, { environment: 'studio' });
}

/**
 * An imported mesh: the gear of public/meshes/gear.stl (made with manifold-3d by scripts/makeMeshes.ts),
 * imported as `isoform import` does at 96 samples, standing on a post it is smooth-blended into, with
 * a capsule axle through its bore and a sphere cut from its face.
 */
function importedGear(): Json {
  const grid = importedGrid('public/meshes/gear.stl', 96);
  const brass = [0.8, 0.58, 0.28];
  const steel = [0.6, 0.62, 0.66];
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.24, 0.26, 0.3]),
      n('smoothSubtraction', {
        name: 'Gear on its stand', params: { k: 0.04 }, children: [
          n('smoothUnion', {
            name: 'Stand', params: { k: 0.12 }, children: [
              n('mesh', { name: 'Gear', at: [0, 1.15, 0], color: brass, finish: [0.3, 1], extra: { grid } }),
              n('capsule', { name: 'Axle', at: [0, 1.15, 0], color: steel, finish: [0.25, 1], params: { a: [0, 0, -0.4], b: [0, 0, 0.4], radius: 0.14 } }),
              n('cylinder', { name: 'Post', at: [0, 0.6, -0.32], color: steel, finish: [0.25, 1], params: { radius: 0.1, halfHeight: 0.55 } }),
              n('roundBox', { name: 'Base', at: [0, 0.08, -0.2], color: [0.2, 0.22, 0.26], params: { halfExtents: [0.55, 0.08, 0.4], radius: 0.05 } }),
            ],
          }),
          n('sphere', { name: 'Dimple', at: [0, 1.15, 0.42], color: brass, params: { radius: 0.2 } }),
        ],
      }),
    ],
  }), { position: [1.9, 1.8, 2.6], target: [0, 0.85, 0] }, { environment: 'studio' });
}

/** A binary STL of the repository imported as a grid (the CLI's path: weld, then the field). */
function importedGrid(path: string, resolution: number): Json {
  const soup = readBinaryStl(new Uint8Array(readFileSync(path)));
  if (!soup) throw new Error(`${path} is not a binary STL`);
  const file = path.split('/').pop()!;
  return meshField(weld(soup), { resolution, file }).grid as unknown as Json;
}

/** Roughness across, metalness down, and a smooth blend of gold into rough red paint, in the studio. */
function materials(): Json {
  const balls: Json[] = [];
  for (let row = 0; row < 2; row++) {
    for (let col = 0; col < 4; col++) {
      const roughness = [0.05, 0.3, 0.6, 1][col]!;
      balls.push(n('sphere', {
        name: `${row ? 'Metal' : 'Plastic'} ${roughness}`, at: [(col - 1.5) * 0.75, 0.3, row ? -1.1 : -0.3],
        color: row ? [0.95, 0.7, 0.35] : [0.7, 0.1, 0.1], finish: [roughness, row], params: { radius: 0.3 },
      }));
    }
  }
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.3, 0.3, 0.32]),
      n('union', { name: 'Swatches', children: balls }),
      n('smoothUnion', {
        name: 'Blend', at: [0, 0.19, 0.6], scale: 0.75, params: { k: 0.25 }, children: [
          n('roundBox', { name: 'Gold', at: [-0.35, 0, 0], color: [0.95, 0.72, 0.3], finish: [0.15, 1], params: { halfExtents: [0.3, 0.22, 0.22], radius: 0.05 } }),
          n('sphere', { name: 'Paint', at: [0.35, 0, 0], color: [0.75, 0.12, 0.1], finish: [0.8, 0], params: { radius: 0.3 } }),
        ],
      }),
    ],
  }), { position: [0, 2.4, 3.3], target: [0, 0.15, -0.15] }, { environment: 'studio' });
}

/**
 * Shapes that the debug views explain: a twist and a bend (distances
 * stretched, so the step count climbs), displacement noise (fine normals), a
 * gyroid cut to a sphere, thin frames, a ground plane seen at a grazing angle.
 */
function debugTour(): Json {
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('box', {
        name: 'Twisted bar', at: [-1.1, 0.7, 0], color: [0.9, 0.3, 0.2], params: { halfExtents: [0.18, 0.7, 0.18] },
        mods: [['twist', { amount: 180 }]],
      }),
      n('box', {
        name: 'Bent plank', at: [0, 0.25, 0.9], color: [0.9, 0.7, 0.2], params: { halfExtents: [0.7, 0.06, 0.2] },
        mods: [['bend', { amount: 40 }]],
      }),
      n('sphere', {
        name: 'Rough ball', at: [0, 0.55, -0.2], color: [0.3, 0.7, 0.4], params: { radius: 0.45 },
        mods: [['displace', { amplitude: 0.06, frequency: 5, octaves: 4 }]],
      }),
      n('intersection', {
        name: 'Gyroid ball', at: [1.1, 0.5, 0], children: [
          n('gyroid', { name: 'Gyroid', color: [0.3, 0.5, 0.9], params: { cell: 0.5, thickness: 0.06 } }),
          n('sphere', { name: 'Bound', color: [0.3, 0.5, 0.9], params: { radius: 0.45 } }),
        ],
      }),
      n('boxFrame', {
        name: 'Frame', at: [0, 0.4, -1.3], rot: [0, 35, 0], color: [0.8, 0.8, 0.85], params: { halfExtents: [0.4, 0.4, 0.4], thickness: 0.02 },
      }),
    ],
  }), { position: [2.6, 2.2, 3.4], target: [0, 0.4, -0.1] }, { maxSteps: 256 });
}

/**
 * A part ready to print: a rounded block with a bore, hollowed to a 4 mm wall
 * (at 1 unit = 100 mm) and filled with a gyroid lattice, cut open at a corner to
 * show it; in front, the five lattices as balls, sheets and solids in turn.
 */
function latticeBracket(): Json {
  const lattices = ['gyroid', 'schwarzP', 'schwarzD', 'neovius', 'lidinoid'];
  const palette = [[0.3, 0.5, 0.9], [0.85, 0.45, 0.2], [0.35, 0.7, 0.4], [0.75, 0.35, 0.7], [0.9, 0.75, 0.25]];
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.3, 0.3, 0.32]),
      n('subtraction', {
        name: 'Bracket (cut open)', at: [0, 0.45, 0], children: [
          n('infill', {
            name: 'Infilled part', params: { wall: 0.04 }, children: [
              n('subtraction', {
                name: 'Part', children: [
                  n('roundBox', { name: 'Block', color: [0.8, 0.8, 0.82], params: { halfExtents: [0.7, 0.4, 0.4], radius: 0.08 } }),
                  n('cylinder', { name: 'Bore', rot: [90, 0, 0], color: [0.8, 0.8, 0.82], params: { radius: 0.18, halfHeight: 0.5 } }),
                ],
              }),
              n('gyroid', { name: 'Lattice', color: [0.3, 0.5, 0.9], params: { cell: 0.25, thickness: 0.025 } }),
            ],
          }),
          n('box', { name: 'Cut-away', at: [0.45, 0.3, 0.3], color: [0.9, 0.3, 0.2], params: { halfExtents: [0.4, 0.3, 0.3] } }),
        ],
      }),
      ...lattices.map((kind, i) => n('intersection', {
        name: `${kind} sample`, at: [-1.2 + i * 0.6, 0.2, 1.1], children: [
          n(kind, { name: kind, color: palette[i], params: { cell: 0.3, thickness: 0.04, variant: i % 2 ? 'solid' : 'sheet' } }),
          n('sphere', { name: 'Bound', color: palette[i], params: { radius: 0.22 } }),
        ],
      })),
    ],
  }), { position: [1.9, 1.9, 2.9], target: [0, 0.35, 0.3] }, { maxSteps: 256 });
}

/** Control points whose smooth path (a quadratic B-spline) winds a helix: `perTurn` a turn, pushed out so the curve keeps the radius. */
function helixPoints(radius: number, pitch: number, turns: number, perTurn: number, y0: number): Vec[] {
  const out: Vec[] = [];
  const push = radius / Math.cos(Math.PI / perTurn);
  for (let i = 0; i <= turns * perTurn; i++) {
    const a = (2 * Math.PI * i) / perTurn;
    const r = i === 0 || i === turns * perTurn ? radius : push;
    // `|| 0`: no -0, which a JSON file cannot keep apart from 0.
    out.push([Number((r * Math.cos(a)).toFixed(4)) || 0, Number((y0 + (pitch * i) / perTurn).toFixed(4)), Number((r * Math.sin(a)).toFixed(4)) || 0]);
  }
  return out;
}

/** A spring (a circle swept along a helix), a twisted ribbon on a wave, and a pipe with a bend: sweeps along paths. */
function springs(): Json {
  const steel = [0.72, 0.74, 0.78];
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('circle', {
        name: 'Spring', at: [-0.55, 0, 0], color: steel, finish: [0.3, 1], params: { radius: 0.045 },
        mods: [['sweep', { points: helixPoints(0.3, 0.2, 5, 8, 0.05), mode: 'smooth', closed: false, twist: 0, up: [0, 1, 0] }]],
      }),
      n('rectangle', {
        name: 'Ribbon', at: [0.55, 0, 0.1], color: [0.85, 0.45, 0.2], params: { halfWidth: 0.09, halfHeight: 0.015 },
        mods: [['sweep', { points: [[0, 0.05, 0], [0, 0.35, 0.25], [0, 0.65, -0.25], [0, 0.95, 0.25], [0, 1.15, 0]], mode: 'smooth', closed: false, twist: 360, up: [0, 0, 1] }]],
      }),
      n('ring', {
        name: 'Pipe', at: [0, 0, 0.75], color: [0.3, 0.55, 0.8], params: { radius: 0.06, thickness: 0.015 },
        mods: [['sweep', { points: [[-0.9, 0.08, 0], [-0.2, 0.08, 0], [0.1, 0.08, 0], [0.1, 0.5, 0]], mode: 'cubic', closed: false, twist: 0, up: [0, 1, 0] }]],
      }),
    ],
  }), { position: [1.3, 1.5, 2.6], target: [0, 0.55, 0.2] });
}

/** Two points near each corner of a w × h rectangle: a smooth closed path through them is a frame with rounded corners. */
function framePoints(w: number, h: number, corner: number): Vec[] {
  const c: [number, number][] = [[w, h], [-w, h], [-w, -h], [w, -h]];
  const out: Vec[] = [];
  c.forEach(([x, y], i) => {
    const [nx, ny] = c[(i + 1) % 4]!, [px, py] = c[(i + 3) % 4]!;
    const toward = (tx: number, ty: number): Vec => {
      const l = Math.hypot(tx - x, ty - y);
      return [Number((x + ((tx - x) / l) * corner).toFixed(4)), Number((y + ((ty - y) / l) * corner).toFixed(4)), 0];
    };
    out.push(toward(px, py), toward(nx, ny));
  });
  return out;
}

/** A sign: raised text on a board in a moulded frame (a closed sweep), on two posts. */
function sign(): Json {
  const wood = [0.55, 0.38, 0.24];
  return scene(n('union', {
    name: 'Scene', children: [
      ground(),
      n('union', {
        name: 'Sign', at: [0, 0.75, 0], children: [
          n('roundBox', { name: 'Board', color: [0.93, 0.9, 0.82], params: { halfExtents: [0.92, 0.38, 0.03], radius: 0.01 } }),
          n('text', {
            name: 'Lettering', at: [0, -0.11, 0.03], color: [0.12, 0.2, 0.38], params: { text: 'ISOFORM', font: 'serif', size: 0.34, align: 'centre', spacing: 0.02 },
            mods: [['extrude', { halfHeight: 0.025 }]],
          }),
          n('roundedRectangle', {
            name: 'Frame', color: wood, params: { halfWidth: 0.04, halfHeight: 0.06, radius: 0.025 },
            mods: [['sweep', { points: framePoints(0.95, 0.41, 0.08), mode: 'smooth', closed: true, twist: 0, up: [0, 0, 1] }]],
          }),
        ],
      }),
      n('cylinder', { name: 'Post', at: [-0.7, 0.2, -0.06], color: wood, params: { radius: 0.035, halfHeight: 0.2 } }),
      n('cylinder', { name: 'Post', at: [0.7, 0.2, -0.06], color: wood, params: { radius: 0.035, halfHeight: 0.2 } }),
    ],
  }), { position: [0.9, 1.1, 2.4], target: [0, 0.7, 0] });
}

/**
 * A thousand primitives: 900 shapes of seven kinds scattered over a ground,
 * and an arch of 100 linked tori over them, two by two in smooth unions. Each kind is
 * one group, so the shader has one function per kind, and the field's union
 * is pruned by region.
 */
function thousand(): Json {
  const r = rng(2026);
  const round = (x: number) => Number(x.toFixed(3));
  const palette = [[0.85, 0.33, 0.2], [0.95, 0.7, 0.25], [0.3, 0.6, 0.35], [0.25, 0.45, 0.8], [0.6, 0.35, 0.7], [0.85, 0.85, 0.8], [0.35, 0.75, 0.75]];
  const shapes: Json[] = [];
  const side = 30, pitch = 1;
  for (let i = 0; i < side * side; i++) {
    const x = ((i % side) - (side - 1) / 2) * pitch + (r() - 0.5) * 0.5;
    const z = (Math.floor(i / side) - (side - 1) / 2) * pitch + (r() - 0.5) * 0.5;
    const s = 0.16 + 0.16 * r();
    const color = palette[Math.floor(r() * palette.length)]!;
    const rot = [0, Math.round(r() * 90), 0];
    const at = (h: number) => [round(x), round(h), round(z)];
    const kind = i % 7;
    shapes.push(
      kind === 0 ? n('sphere', { name: `Ball ${i}`, at: at(s), color, params: { radius: round(s) } })
        : kind === 1 ? n('roundBox', { name: `Block ${i}`, at: at(s * 0.8), rot, color, params: { halfExtents: [round(s), round(s * 0.8), round(s)], radius: round(s * 0.25) } })
          : kind === 2 ? n('roundedCylinder', { name: `Drum ${i}`, at: at(s * 1.2), rot, color, params: { radius: round(s * 0.8), halfHeight: round(s * 1.2), rounding: round(s * 0.15) } })
            : kind === 3 ? n('capsule', { name: `Pill ${i}`, at: at(s * 0.5), rot, color, params: { a: [round(-s), 0, 0], b: [round(s), 0, 0], radius: round(s * 0.5) } })
              : kind === 4 ? n('torus', { name: `Ring ${i}`, at: at(s * 0.3), rot, color, params: { majorRadius: round(s), minorRadius: round(s * 0.3) } })
                : kind === 5 ? n('octahedron', { name: `Gem ${i}`, at: at(s * 1.2), rot, color, params: { size: round(s * 1.2) } })
                  : n('cappedCone', { name: `Cone ${i}`, at: at(s), rot, color, params: { halfHeight: round(s), bottomRadius: round(s * 0.8), topRadius: round(s * 0.2) } }),
    );
  }
  // The arch: a parabola in the XY plane; link A lies in that plane, link B turns about the chain.
  const links: Json[] = [];
  const major = 0.2, minor = 0.05, pairs = 50;
  const steel = [0.72, 0.74, 0.78];
  const point = (u: number) => [11 * (2 * u - 1), 0.25 + 5 * (1 - (2 * u - 1) ** 2)];
  // Sample the arch by arc length, a link every 2 (R - r).
  const dense = Array.from({ length: 2001 }, (_, i) => point(i / 2000));
  const lengths = [0];
  for (let i = 1; i < dense.length; i++) lengths.push(lengths[i - 1]! + Math.hypot(dense[i]![0]! - dense[i - 1]![0]!, dense[i]![1]! - dense[i - 1]![1]!));
  const step = lengths[lengths.length - 1]! / (2 * pairs);
  const at = (len: number) => {
    const i = Math.min(dense.length - 2, lengths.findIndex((l) => l >= len));
    const [x0, y0] = dense[Math.max(0, i - 1)]!, [x1, y1] = dense[i + 1]!;
    return { p: dense[i]!, angle: (Math.atan2(y1! - y0!, x1! - x0!) * 180) / Math.PI };
  };
  for (let k = 0; k < pairs; k++) {
    const a = at((2 * k + 0.5) * step), b = at((2 * k + 1.5) * step);
    links.push(n('smoothUnion', {
      name: `Links ${2 * k + 1}-${2 * k + 2}`, params: { k: 0.02 }, children: [
        n('torus', { name: `Link ${2 * k + 1}`, at: [round(a.p[0]!), round(a.p[1]!), 6], rot: [90, 0, 0], color: steel, finish: [0.25, 1], params: { majorRadius: major, minorRadius: minor } }),
        n('torus', { name: `Link ${2 * k + 2}`, at: [round(b.p[0]!), round(b.p[1]!), 6], rot: [0, 0, round(b.angle)], color: steel, finish: [0.25, 1], params: { majorRadius: major, minorRadius: minor } }),
      ],
    }));
  }
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.42, 0.44, 0.4]),
      n('union', { name: 'Field', children: shapes }),
      n('union', { name: 'Chain', children: links }),
    ],
  }), { position: [4, 6.5, 22], target: [0, 2.2, 0] }, { fog: 0.0006 });
}

/**
 * A boulder sculpted from a thousand clay brushes: spheres and rounded boxes
 * pressed onto a lumpy core, in one smooth union (the order they were laid
 * down is the blend's order), moss where the surface faces up.
 */
function clayBoulder(): Json {
  const r = rng(1000);
  const round = (x: number) => Number(x.toFixed(3));
  // A lumpy core: an ellipsoid whose radius wobbles with a few low-frequency waves.
  const radius = (x: number, y: number, z: number) => 1 + 0.14 * Math.sin(3 * x + 1.3) * Math.cos(2 * z - 0.4) + 0.08 * Math.sin(4 * y + 2 * x);
  const axes = [2.1, 1.15, 1.55];
  const brushes: Json[] = [];
  for (let i = 0; i < 1000; i++) {
    // A direction over the upper part of the rock (it sits in the ground), a depth under the surface.
    let d: number[];
    do d = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1]; while (Math.hypot(d[0]!, d[1]!, d[2]!) > 1 || d[1]! < -0.4);
    const len = Math.hypot(d[0]!, d[1]!, d[2]!);
    const u = d.map((x) => x / len);
    const inner = i < 40;
    const depth = inner ? 0.2 + 0.35 * r() : 0.86 + 0.12 * r();
    const k = radius(u[0]!, u[1]!, u[2]!) * depth;
    const at = [round(u[0]! * axes[0]! * k), round(u[1]! * axes[1]! * k + 0.35), round(u[2]! * axes[2]! * k)];
    // Moss where the surface faces up, a few rusty lichen spots, grey stone elsewhere.
    const up = (u[1]! * axes[0]!) / axes[1]!;
    const grey = 0.3 + 0.16 * r();
    const color = up > 1.1 && r() < 0.85 ? [round(0.22 + 0.1 * r()), round(0.38 + 0.14 * r()), round(0.14 + 0.06 * r())]
      : r() < 0.04 ? [0.72, 0.45, 0.18] : [round(grey + 0.05), round(grey), round(grey - 0.06)];
    const s = inner ? 0.45 + 0.15 * r() : 0.1 + 0.2 * r();
    const rot = [Math.round(r() * 90), Math.round(r() * 180), Math.round(r() * 90)];
    brushes.push(inner || i % 4 === 0
      ? n('sphere', { name: `Dab ${i}`, at, color, params: { radius: round(inner ? s : s * 0.9) } })
      : n('roundBox', { name: `Chip ${i}`, at, rot, color, params: { halfExtents: [round(s), round(s * 0.55), round(s * 0.85)], radius: round(s * 0.15) } }));
  }
  return scene(n('union', {
    name: 'Scene', children: [
      ground([0.46, 0.42, 0.36]),
      n('smoothUnion', { name: 'Boulder', params: { k: 0.035 }, children: brushes }),
    ],
  }), { position: [4.2, 3, 5.4], target: [0, 0.6, 0] });
}

/** Every example, in gallery order. */
export function examples(): Example[] {
  const make = (id: string, title: string, description: string, build: () => Json): Example => {
    resetSerial();
    return { id, title, description, doc: build() };
  };
  const own = (id: string, title: string, description: string, build: () => Json): Example => {
    // Ids from 100, so that a component's nodes and the tree's never meet.
    resetSerial(100);
    return { id, title, description, doc: build() };
  };
  return [
    { id: 'default', title: 'Starter scene', description: 'The scene a new document starts with: a ground, a blend and a ring.', doc: defaultSceneJson },
    make('hello-sdf', 'Hello SDF', 'Constructive solid geometry: a cube intersected with a ball, a rounded cross cut out.', helloSdf),
    make('bunny', 'Bunny', 'Ellipsoids melted together with one smooth union.', bunny),
    make('figure', 'Figure', 'A standing character: capsule limbs, a rounded torso and a head, blended.', figure),
    make('onion', 'Onion layers', 'Onion shells on a rounded box and a cut torus, opened with a subtraction.', onion),
    { id: 'gallery', title: 'Every primitive', description: 'All 3D primitives and 2D shapes (extruded) in a grid.', doc: galleryDocument() },
    make('twisted-repetition', 'Twisted repetition', 'A twisted column repeated without end across the ground.', twistedRepetition),
    make('lathe-and-extrude', 'Lathe and extrude', 'A pawn revolved from a 2D profile; a star and a heart extruded from 2D shapes.', latheAndExtrude),
    make('organic', 'Organic blend', 'Spheres blended with a wide cubic smooth union, roughened with noise.', organic),
    make('mechanical-part', 'Mechanical part', 'A flange with chamfered joints, a bore, a keyway and six bolt holes.', mechanicalPart),
    make('materials', 'Materials', 'Roughness from polished to chalky, plastic and metal, a gold block blended into rough paint, lit by the studio.', materials),
    make('debug-tour', 'Debug tour', 'Twist, bend, noise, a gyroid and thin frames: try each debug view on it.', debugTour),
    make('lattice-bracket', 'Lattice bracket', 'A part hollowed to a wall and filled with a gyroid lattice (Infill), cut open; the five lattices as samples.', latticeBracket),
    make('imported-gear', 'Imported gear', 'A gear from an STL file (made with manifold-3d), imported as a distance grid, smooth-blended into a stand and an axle and carved.', importedGear),
    make('springs', 'Springs and pipes', 'Sweeps: a circle along a helix (a spring), a twisted ribbon on a wave, a pipe along a cubic path.', springs),
    make('sign', 'Sign', 'Raised text on a board in a moulded frame, the frame a profile swept around a closed path.', sign),
    make('clay-boulder', 'Clay boulder', 'A boulder of 1,000 clay brushes (spheres and rounded boxes) in one smooth union, in the order they were laid down: pruned by region.', clayBoulder),
    make('thousand', 'A thousand shapes', '900 shapes of seven kinds over a ground and an arch of 100 linked tori: one shader function per kind, pruned by region.', thousand),
    own('parametric-flange', 'Parametric flange', 'A flange whose holes, bolt circle, thickness and bore are parameters; its bolts are instances of one component.', parametricFlange),
    own('gyroid-lamp', 'Gyroid lamp', 'A code node: a gyroid-like sheet, clipped to a spherical shell.', gyroidLamp),
    own('superquadrics', 'Superquadrics', 'One code node with three exponents: from a pinched star to a rounded cube.', superquadrics),
    own('gear', 'Gear', 'A gear written as a 2D profile in a code node, extruded, with a hub cut through.', gearProfile),
  ];
}

/** public/examples/index.json: what the gallery menu lists. */
export function examplesIndex(list: readonly Example[]): Json {
  return {
    examples: list.map((e) => ({ id: e.id, title: e.title, description: e.description, file: `${e.id}.json`, thumbnail: `${e.id}.png` })),
  };
}
