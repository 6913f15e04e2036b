/**
 * The values layout: where each node's runtime values live in the values
 * buffer (an array of vec4f), and `packValues` to fill it from a document.
 *
 * Per node, in vec4 slots from `base`:
 *   base+0      position.xyz, scale
 *   base+1..3   inverse rotation as three matrix columns; base+1.w and
 *               base+2.w hold cos and sin of the Z angle (2D nodes rotate in XY only)
 *   base+4      colour.rgb
 *   base+5...   one slot per runtime parameter (floats in .x, vec3 in .xyz):
 *               the node's own, then its modifiers' as `m<index>.<name>`
 */
import { getModifier, getOp, type ParamValue } from '../ops/index.ts';
import type { SceneDocument, SceneNode, Vec3 } from '../scene/index.ts';

export const SLOT_TRANSFORM = 0;
export const SLOT_ROTATION = 1;
export const SLOT_COLOR = 4;
export const SLOT_PARAMS = 5;

export interface NodeLayout {
  readonly id: string;
  /** First vec4 slot of this node. */
  readonly base: number;
  /** Runtime parameter names in slot order, starting at base + SLOT_PARAMS. */
  readonly params: readonly string[];
}

export interface ValueLayout {
  /** Nodes in depth-first order; their index + 1 is the node's picking id. */
  readonly nodes: readonly NodeLayout[];
  /** Total vec4 slots (at least 1: an empty storage buffer is not allowed). */
  readonly slotCount: number;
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

/** Lays out every node of the tree, depth first. Depends only on structure. */
export function buildLayout(root: SceneNode): ValueLayout {
  const nodes: NodeLayout[] = [];
  let next = 0;
  const visit = (n: SceneNode): void => {
    const params = runtimeParams(n);
    nodes.push({ id: n.id, base: next, params });
    next += SLOT_PARAMS + params.length;
    n.children.forEach(visit);
  };
  visit(root);
  return { nodes, slotCount: Math.max(1, next) };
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
  return [
    [c * e, -c * f, d],
    [af + be * d, ae - bf * d, -b * c],
    [bf - ae * d, be + af * d, a * c],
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
  const visit = (n: SceneNode): void => {
    const nl = layout.nodes[i++];
    if (!nl || nl.id !== n.id) throw new Error(`layout does not match the document at node "${n.id}"`);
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
    nl.params.forEach((name, k) => {
      const po = o + (SLOT_PARAMS + k) * 4;
      const v = paramValue(n, name);
      if (typeof v === 'number') {
        data[po] = v; data[po + 1] = 0; data[po + 2] = 0; data[po + 3] = 0;
      } else if (Array.isArray(v)) {
        data[po] = v[0] ?? 0; data[po + 1] = v[1] ?? 0; data[po + 2] = v[2] ?? 0; data[po + 3] = 0;
      }
    });
    n.children.forEach(visit);
  };
  visit(doc.root);
  if (i !== layout.nodes.length) throw new Error('layout does not match the document: node count differs');
  return data;
}
