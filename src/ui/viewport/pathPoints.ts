/**
 * Alt+click on a path: a curve, or a node with a sweep. On its surface it
 * adds a control point where the path passes nearest the click (the
 * inspector's list shows it); on a point's handle it deletes that point.
 * Each is one undo step and a values edit (the path is laid out on the CPU).
 */
import type { Matrix4, Vector3 } from 'three';
import { insertionAt, pathModeOf, pointsOf, type V3 } from '../../ops/index.ts';
import { findNode, setModifierParam, setParam, type SceneDocument, type SceneNode } from '../../scene/index.ts';
import type { Store } from '../pipeline/store.ts';

/** Where a node keeps a path: its own params (a curve) or a modifier's (a sweep), or null. */
export function pathOwner(n: SceneNode): { modifier: number | null; params: SceneNode['params'] } | null {
  if (n.kind === 'curve') return { modifier: null, params: n.params };
  const i = n.modifiers.findIndex((m) => m.kind === 'sweep');
  return i >= 0 ? { modifier: i, params: n.modifiers[i]!.params } : null;
}

const writePoints = (doc: SceneDocument, id: string, modifier: number | null, points: readonly V3[], param = 'points') =>
  (modifier === null ? setParam(doc, id, param, points) : setModifierParam(doc, id, modifier, param, points));

/** Adds a point to the node's path nearest `world` (a surface point); false where the node has no path or is full. */
export function addPathPoint(store: Store, id: string, world: Vector3, nodeMatrix: Matrix4): string | boolean {
  const node = findNode(store.doc.root, id);
  const owner = node ? pathOwner(node) : null;
  if (!node || !owner) return false;
  const local = world.clone().applyMatrix4(nodeMatrix.clone().invert());
  const points = pointsOf(owner.params.points);
  const { index, point } = insertionAt(points, pathModeOf(owner.params), owner.params.closed === true, [local.x, local.y, local.z]);
  const rounded = point.map((v) => Number(v.toFixed(4))) as unknown as V3;
  const next = [...points.slice(0, index), rounded, ...points.slice(index)];
  const refused = store.apply(`Add a point to ${node.name}`, (doc) => writePoints(doc, id, owner.modifier, next));
  if (refused !== null) return refused;
  store.commit();
  return true;
}

/** Deletes point `item` of the path kept by the node (its own or modifier `modifier`'s). */
export function deletePathPoint(store: Store, id: string, modifier: number | null, param: string, item: number): string | null {
  const node = findNode(store.doc.root, id);
  if (!node) return null;
  const params = modifier === null ? node.params : node.modifiers[modifier]?.params;
  const points = pointsOf(params?.[param]);
  if (item >= points.length) return null;
  const next = points.filter((_, i) => i !== item);
  const refused = store.apply(`Delete point ${item + 1} of ${node.name}`, (doc) => writePoints(doc, id, modifier, next, param));
  if (refused === null) store.commit();
  return refused;
}
