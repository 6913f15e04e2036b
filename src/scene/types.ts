/**
 * The scene document, format "isoform-scene" version 10 (docs/scene-format.md).
 * Documents are immutable values: edits build new ones and share what did not change.
 *
 * Numbers are always the values shown. A field written as an expression in
 * the file (`{ "expr": "width / 2" }`) holds its current value here, and the
 * expression's text in the `exprs` of the node, modifier or parameter it
 * belongs to, keyed by its path there (`params.radius`,
 * `transform.position[1]`, `material.color[0]`); `evaluate.ts` recomputes
 * the values whenever a parameter changes, and `documentJson` writes the
 * expressions back in place.
 */
import type { Exactness, ModifierKind, OpKind, ParamValues } from '../ops/index.ts';
import type { MeshGrid } from './meshGrid.ts';

export type Vec3 = readonly [number, number, number];

export const FORMAT = 'isoform-scene';
export const CURRENT_VERSION = 10;

/** Expression texts by the path of the number they give, relative to their owner (version 6). */
export type Exprs = Readonly<Record<string, string>>;

export interface Transform {
  readonly position: Vec3;
  /** Euler angles in degrees, applied in X, then Y, then Z order (three.js 'XYZ'). */
  readonly rotation: Vec3;
  /** Uniform scale; distances are multiplied back so the field stays a distance. */
  readonly scale: number;
}

export interface Material {
  /** Linear RGB in 0..1. On a combiner it tints its children's colours. */
  readonly color: Vec3;
  /**
   * Microsurface roughness 0 (mirror) .. 1 (chalk); absent: 0.5 (version 4).
   * A combiner passes its children's through; smooth blends mix them.
   */
  readonly roughness?: number;
  /** 0: a dielectric (plastic, stone), 1: a metal tinted by its colour; absent: 0 (version 4). */
  readonly metalness?: number;
}

export const DEFAULT_ROUGHNESS = 0.5;
export const DEFAULT_METALNESS = 0;

/** A material's roughness and metalness, absent ones at their defaults. */
export function finishOf(m: Material): readonly [number, number] {
  return [m.roughness ?? DEFAULT_ROUGHNESS, m.metalness ?? DEFAULT_METALNESS];
}

/** One entry of a node's modifier stack; entries apply in order to the node's own field. */
export interface ModifierEntry {
  readonly kind: ModifierKind;
  readonly params: ParamValues;
  /** Parameters given by expressions (`params.k`), their values in `params`. */
  readonly exprs?: Exprs;
}

export interface SceneNode {
  readonly id: string;
  readonly kind: OpKind;
  readonly name: string;
  readonly transform: Transform;
  readonly material: Material;
  readonly params: ParamValues;
  readonly modifiers: readonly ModifierEntry[];
  readonly children: readonly SceneNode[];
  /**
   * Left out of the picture, the picking and every export, with its subtree
   * (format version 2). Absent means shown; only `true` is ever written.
   */
  readonly hidden?: true;
  /** Numbers of this node given by expressions (version 6), by path: `params.radius`, `transform.scale`. */
  readonly exprs?: Exprs;
  /** An `instance` node: the id of the component it stands for (version 6). */
  readonly component?: string;
  /** A `code` node: its source, in the WGSL subset of docs/parameters.md (version 6). */
  readonly source?: string;
  /** A `code` node: how far its field is from a distance, as its author declares; absent means approximate. */
  readonly exactness?: Exactness;
  /** A `mesh` node: its distance grid (version 7, scene/meshGrid.ts). */
  readonly grid?: MeshGrid;
}

/**
 * A named number (version 6): its `value`, or an expression over the
 * parameters declared with it (`expr`, with `value` its current result),
 * and the range and step a slider takes.
 */
export interface Parameter {
  readonly value: number;
  readonly expr?: string;
  readonly min?: number;
  readonly max?: number;
  readonly step?: number;
}

export type Parameters = Readonly<Record<string, Parameter>>;

/**
 * A reusable sub-scene (version 6): a root node whose numbers may be
 * expressions of the component's own parameters. An `instance` node names
 * it and sets its parameters; every instance draws the same definition.
 */
export interface Component {
  readonly id: string;
  readonly name: string;
  readonly parameters: Parameters;
  readonly root: SceneNode;
}

export interface CameraState {
  readonly position: Vec3;
  readonly target: Vec3;
  /** Vertical field of view in degrees (perspective). */
  readonly fov: number;
  /**
   * Perspective or orthographic (version 3). Orthographic shows the height
   * the perspective view has at the target's distance, so switching keeps
   * the framing.
   */
  readonly projection: 'perspective' | 'orthographic';
}

export interface RenderSettings {
  readonly maxSteps: number;
  readonly maxDistance: number;
  /**
   * Hit threshold in pixels: a ray hits where the field is below this
   * fraction of its pixel's footprint there (version 4; version 3 had a
   * fraction of the distance travelled).
   */
  readonly hitEpsilon: number;
  /** Direction towards the key light. */
  readonly lightDirection: Vec3;
  readonly background: Vec3;
  /** Soft shadows from the key light, and their sharpness k (2 soft .. 64 hard). Version 3. */
  readonly shadows: boolean;
  readonly shadowSoftness: number;
  /** Ambient occlusion, and its strength 0..1. Version 3. */
  readonly ambientOcclusion: boolean;
  readonly aoStrength: number;
  /** Multiplies the light before the display curve. Version 3. */
  readonly exposure: number;
  /** Fog density towards the sky with distance squared (0: none). Version 3. */
  readonly fog: number;
  /** The Thickness view's threshold: walls thinner than this show red (scene units). Version 8. */
  readonly minWall: number;
  /**
   * What lights the scene from all around and fills the background: `sky`, a
   * gradient of the background colour, or an equirectangular image shipped
   * with the editor (`studio`). Version 4.
   */
  readonly environment: Environment;
  /** Multiplies the environment's light (not the background). Version 4. */
  readonly environmentIntensity: number;
}

/** The environments a document may name; each but `sky` is `public/environments/<name>.png`. */
export const ENVIRONMENTS = ['sky', 'studio'] as const;
export type Environment = typeof ENVIRONMENTS[number];

export interface SceneDocument {
  readonly format: typeof FORMAT;
  readonly version: typeof CURRENT_VERSION;
  readonly root: SceneNode;
  readonly camera: CameraState;
  readonly render: RenderSettings;
  /** The document's parameters, in the order they are listed (version 6; absent: none). */
  readonly parameters?: Parameters;
  /** Components the document defines (version 6; absent: none). */
  readonly components?: readonly Component[];
}

const noParameters: Parameters = Object.freeze({});
const noComponents: readonly Component[] = Object.freeze([]);
export const parametersOf = (doc: Pick<SceneDocument, 'parameters'>): Parameters => doc.parameters ?? noParameters;
export const componentsOf = (doc: Pick<SceneDocument, 'components'>): readonly Component[] => doc.components ?? noComponents;

export const identityTransform: Transform = Object.freeze({
  position: [0, 0, 0] as Vec3, rotation: [0, 0, 0] as Vec3, scale: 1,
});

export const defaultCamera: CameraState = { position: [3.2, 2.4, 4.2], target: [0, 0.4, 0], fov: 45, projection: 'perspective' };

export const defaultRender: RenderSettings = {
  maxSteps: 128, maxDistance: 60, hitEpsilon: 0.3, lightDirection: [0.5, 0.8, 0.3], background: [0.62, 0.7, 0.8],
  shadows: true, shadowSoftness: 8, ambientOcclusion: true, aoStrength: 1, exposure: 1, fog: 0.0008,
  environment: 'sky', environmentIntensity: 1, minWall: 0.05,
};
