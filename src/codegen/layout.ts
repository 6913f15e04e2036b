/**
 * The values layout: where each node's runtime values live in the values
 * buffer (an array of vec4f), and `packValues` to fill it from a document.
 *
 * Per node, in vec4 slots from `base`:
 *   base+0      position.xyz, scale
 *   base+1..3   inverse rotation as three matrix columns; base+1.w and
 *               base+2.w hold cos and sin of the Z angle (2D nodes rotate in XY only)
 *   base+4      colour.rgb
 *   base+5      finish: roughness, metalness
 *   base+6      bounding sphere in the parent frame: centre.xyz, radius (1e9: unbounded)
 *   base+7...   one slot per runtime parameter (floats in .x, vec3 in .xyz):
 *               the node's own, then its modifiers' as `m<index>.<name>`
 */
import { getModifier, getOp, type Aabb, type ParamValue } from '../ops/index.ts';
import { finishOf, shownScene, typecheckScene, type SceneDocument, type SceneNode, type SceneTyping, type Vec3 } from '../scene/index.ts';

export const SLOT_TRANSFORM = 0;
export const SLOT_ROTATION = 1;
export const SLOT_COLOR = 4;
export const SLOT_FINISH = 5;
export const SLOT_BOUNDS = 6;
export const SLOT_PARAMS = 7;

/** Radius written for nodes without bounds: no point is ever that far outside. */
export const UNBOUNDED_RADIUS = 1e9;

export interface NodeLayout {
  readonly id: string;
  /** First vec4 slot of this node. */
  readonly base: number;
  /** Runtime parameter names in slot order, starting at base + SLOT_PARAMS. */
  readonly params: readonly string[];
  /** The node's output field is 2D (its frame and bounds are in XY). */
  readonly flat: boolean;
  /** Indices of the modifiers that apply (those that type-check), in order. */
  readonly modifiers: readonly number[];
  /** Ids of the children the node combines. */
  readonly children: readonly string[];
}

export interface ValueLayout {
  /** Nodes in depth-first order; their index + 1 is the node's picking id. */
  readonly nodes: readonly NodeLayout[];
  /** Total vec4 slots (at least 1: an empty storage buffer is not allowed). */
  readonly slotCount: number;
  /**
   * Whether packing fills the bounding-sphere slots. Only culling reads them,
   * and they are most of packing's cost, so without culling they stay zero.
   */
  readonly bounds: boolean;
}

/** Runtime parameter keys of a node: its own in declaration order, then each modifier's (`m0.radius`). */
export function runtimeParams(node: SceneNode): string[] {
  const own = getOp(node.kind).params.filter((p) => !p.structural).map((p) => p.name);
  const mods = node.modifiers.flatMap((m, i) =>
    getModifier(m.kind).params.filter((p) => !p.structural).map((p) => modifierParamKey(i, p.name)));
  return [...own, ...mods];
}

export function modifierParamKey(index: number, name: string): string {
  return `m${index}.${name}`;
}

/** The value behind a runtime parameter key of `node`. */
function paramValue(node: SceneNode, key: string): ParamValue | undefined {
  const m = /^m(\d+)\.(.+)$/.exec(key);
  return m ? node.modifiers[Number(m[1])]?.params[m[2]!] : node.params[key];
}

/**
 * Lays out every node of the tree, depth first. Depends only on structure.
 * `typing` is the tree's type check when the caller has it already.
 */
export function buildLayout(root: SceneNode, options: { bounds?: boolean; typing?: SceneTyping } = {}): ValueLayout {
  const typing = options.typing ?? typecheckScene({ root });
  const nodes: NodeLayout[] = [];
  let next = 0;
  const visit = (n: SceneNode): void => {
    const params = runtimeParams(n);
    const t = typing.nodes.get(n.id)!;
    nodes.push({
      id: n.id, base: next, params, flat: t.output === 'sdf2',
      modifiers: t.modifiers.map((m) => m.index), children: t.children.map((c) => c.id),
    });
    next += SLOT_PARAMS + params.length;
    n.children.forEach(visit);
  };
  visit(root);
  return { nodes, slotCount: Math.max(1, next), bounds: options.bounds ?? false };
}

const DEG = Math.PI / 180;

/**
 * Rows of the rotation matrix for Euler angles in degrees, order XYZ, the same
 * matrix three.js builds (R = Rx * Ry * Rz). The rows of R are the columns of
 * its inverse, which is what the shader needs to bring points into the frame.
 */
export function rotationRows(rotation: Vec3): [Vec3, Vec3, Vec3] {
  const [x, y, z] = rotation;
  const a = Math.cos(x * DEG), b = Math.sin(x * DEG);
  const c = Math.cos(y * DEG), d = Math.sin(y * DEG);
  const e = Math.cos(z * DEG), f = Math.sin(z * DEG);
  const ae = a * e, af = a * f, be = b * e, bf = b * f;
  // cos(90 degrees) is 6e-17 in doubles: write it as the 0 it means.
  const zero = (v: number) => (Math.abs(v) < 1e-12 ? 0 : v);
  return [
    [zero(c * e), zero(-c * f), zero(d)],
    [zero(af + be * d), zero(ae - bf * d), zero(-b * c)],
    [zero(bf - ae * d), zero(be + af * d), zero(a * c)],
  ];
}

/**
 * Packs all runtime values of `doc` into `out` (allocated when absent) by
 * `layout`. The document must have the structure the layout was built from.
 */
export function packValues(doc: SceneDocument, layout: ValueLayout, out?: Float32Array): Float32Array {
  const data = out ?? new Float32Array(layout.slotCount * 4);
  if (data.length < layout.slotCount * 4) throw new RangeError('values buffer is smaller than the layout');
  let i = 0;
  // Bounds of each node in its parent's frame, filled bottom-up (children are visited first).
  const childBounds = new Map<string, Aabb | null>();
  const visit = (n: SceneNode): void => {
    const nl = layout.nodes[i++];
    if (!nl || nl.id !== n.id) throw new Error(`layout does not match the document at node "${n.id}"`);
    n.children.forEach(visit);
    const o = nl.base * 4;
    const { position, scale } = n.transform;
    data[o] = position[0]; data[o + 1] = position[1]; data[o + 2] = position[2]; data[o + 3] = scale;
    const rows = rotationRows(n.transform.rotation);
    for (let r = 0; r < 3; r++) {
      const ro = o + (SLOT_ROTATION + r) * 4;
      data[ro] = rows[r]![0]; data[ro + 1] = rows[r]![1]; data[ro + 2] = rows[r]![2]; data[ro + 3] = 0;
    }
    const rz = n.transform.rotation[2] * DEG;
    data[o + SLOT_ROTATION * 4 + 3] = Math.cos(rz);
    data[o + (SLOT_ROTATION + 1) * 4 + 3] = Math.sin(rz);
    const co = o + SLOT_COLOR * 4;
    data[co] = n.material.color[0]; data[co + 1] = n.material.color[1]; data[co + 2] = n.material.color[2]; data[co + 3] = 1;
    const [roughness, metalness] = finishOf(n.material);
    const fo = o + SLOT_FINISH * 4;
    data[fo] = roughness; data[fo + 1] = metalness; data[fo + 2] = 0; data[fo + 3] = 0;
    const own = layout.bounds ? localBounds(n, nl, childBounds) : null;
    if (layout.bounds) {
      const sphere = boundingSphere(n, nl, own);
      const bo = o + SLOT_BOUNDS * 4;
      data[bo] = sphere[0]; data[bo + 1] = sphere[1]; data[bo + 2] = sphere[2]; data[bo + 3] = sphere[3];
    }
    nl.params.forEach((name, k) => {
      const po = o + (SLOT_PARAMS + k) * 4;
      const v = paramValue(n, name);
      if (typeof v === 'number') {
        data[po] = v; data[po + 1] = 0; data[po + 2] = 0; data[po + 3] = 0;
      } else if (Array.isArray(v)) {
        data[po] = v[0] ?? 0; data[po + 1] = v[1] ?? 0; data[po + 2] = v[2] ?? 0; data[po + 3] = 0;
      }
    });
    if (layout.bounds) childBounds.set(n.id, own && toParent(n, nl, own));
  };
  visit(shownScene(doc).root);
  if (i !== layout.nodes.length) throw new Error('layout does not match the document: node count differs');
  return data;
}

/**
 * Every node's bounds in its own frame (null: unbounded), the boxes culling
 * uses: children first, moved into their parent's frame, then modifiers.
 */
export function nodeBounds(doc: SceneDocument, layout: ValueLayout): Map<string, Aabb | null> {
  const byId = new Map(layout.nodes.map((nl) => [nl.id, nl]));
  const own = new Map<string, Aabb | null>();
  const inParent = new Map<string, Aabb | null>();
  const visit = (n: SceneNode): void => {
    n.children.forEach(visit);
    const nl = byId.get(n.id);
    if (!nl) return;
    const b = localBounds(n, nl, inParent);
    own.set(n.id, b);
    inParent.set(n.id, b && toParent(n, nl, b));
  };
  visit(shownScene(doc).root);
  return own;
}

const finiteBox = (b: Aabb | null): Aabb | null =>
  b && [...b.min, ...b.max].every(Number.isFinite) ? b : null;

/** A node's bounds in its own frame: its field's, then through each modifier that applies. */
function localBounds(n: SceneNode, nl: NodeLayout, childBounds: ReadonlyMap<string, Aabb | null>): Aabb | null {
  const op = getOp(n.kind);
  let b = op.category === 'combiner'
    ? op.bounds(n.params, nl.children.map((id) => childBounds.get(id) ?? null))
    : op.bounds(n.params);
  for (const index of nl.modifiers) {
    const m = n.modifiers[index]!;
    b = getModifier(m.kind).bounds(m.params, finiteBox(b));
  }
  return finiteBox(b);
}

/** Maps a point of the node's frame to its parent's: R (s p) + position (2D nodes turn about Z only). */
function toParentPoint(n: SceneNode, nl: NodeLayout, p: readonly number[]): [number, number, number] {
  const { position, rotation, scale } = n.transform;
  const q = [p[0]! * scale, p[1]! * scale, p[2]! * scale];
  if (nl.flat) {
    const c = Math.cos(rotation[2] * DEG), s = Math.sin(rotation[2] * DEG);
    return [c * q[0]! - s * q[1]! + position[0], s * q[0]! + c * q[1]! + position[1], 0];
  }
  const rows = rotationRows(rotation);
  return [0, 1, 2].map((r) => rows[r]![0] * q[0]! + rows[r]![1] * q[1]! + rows[r]![2] * q[2]! + position[r]!) as [number, number, number];
}

/** The box around the node's bounds once moved into its parent's frame. */
function toParent(n: SceneNode, nl: NodeLayout, b: Aabb): Aabb {
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((k) =>
    toParentPoint(n, nl, [k & 1 ? b.max[0] : b.min[0], k & 2 ? b.max[1] : b.min[1], k & 4 ? b.max[2] : b.min[2]]));
  const min = [0, 1, 2].map((i) => Math.min(...corners.map((c) => c[i]!))) as [number, number, number];
  const max = [0, 1, 2].map((i) => Math.max(...corners.map((c) => c[i]!))) as [number, number, number];
  return { min, max };
}

/** Centre (parent frame) and radius of a sphere holding the node; unbounded nodes get a huge radius. */
function boundingSphere(n: SceneNode, nl: NodeLayout, b: Aabb | null): [number, number, number, number] {
  if (!b) return [0, 0, 0, UNBOUNDED_RADIUS];
  const c = toParentPoint(n, nl, b.min.map((x, i) => (x + b.max[i]!) / 2));
  const r = Math.hypot(...b.max.map((x, i) => (x - b.min[i]!) / 2)) * n.transform.scale;
  return [c[0], c[1], c[2], r * (1 + 1e-5) + 1e-5];
}
