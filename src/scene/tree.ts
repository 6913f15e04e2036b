/** Tree helpers for immutable scene nodes. */
import type { SceneDocument, SceneNode } from './types.ts';

export function findNode(root: SceneNode, id: string): SceneNode | null {
  if (root.id === id) return root;
  for (const c of root.children) {
    const hit = findNode(c, id);
    if (hit) return hit;
  }
  return null;
}

export function findParent(root: SceneNode, id: string): SceneNode | null {
  for (const c of root.children) {
    if (c.id === id) return root;
    const hit = findParent(c, id);
    if (hit) return hit;
  }
  return null;
}

/** Replaces the node with `id`, copying only the path to it; other subtrees are shared. */
export function mapNode(root: SceneNode, id: string, f: (n: SceneNode) => SceneNode): SceneNode {
  if (root.id === id) return f(root);
  let changed = false;
  const children = root.children.map((c) => {
    const next = mapNode(c, id, f);
    if (next !== c) changed = true;
    return next;
  });
  return changed ? { ...root, children } : root;
}

/** Every node, depth first, parents before children. */
export function walk(root: SceneNode, visit: (n: SceneNode, depth: number) => void, depth = 0): void {
  visit(root, depth);
  for (const c of root.children) walk(c, visit, depth + 1);
}

/** A fresh id: "n" followed by one more than the largest numeric suffix in use. */
export function nextNodeId(doc: SceneDocument): string {
  let max = 0;
  walk(doc.root, (n) => {
    const m = /^n(\d+)$/.exec(n.id);
    if (m) max = Math.max(max, Number(m[1]));
  });
  return `n${max + 1}`;
}

export function countNodes(root: SceneNode): number {
  let n = 0;
  walk(root, () => n++);
  return n;
}
