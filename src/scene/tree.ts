/** Tree helpers for immutable scene nodes. */
import { expandedScene } from './components/components.ts';
import { componentsOf, type SceneDocument, type SceneNode } from './types.ts';
import { isFontName, type FontName } from '../text/fonts.ts';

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

/** A fresh id: "n" followed by one more than the largest numeric suffix in use (in the tree and every component). */
export function nextNodeId(doc: Pick<SceneDocument, 'root' | 'components'>): string {
  let max = 0;
  const visit = (n: SceneNode) => {
    const m = /^n(\d+)$/.exec(n.id);
    if (m) max = Math.max(max, Number(m[1]));
  };
  walk(doc.root, visit);
  for (const c of componentsOf(doc)) walk(c.root, visit);
  return `n${max + 1}`;
}

export function countNodes(root: SceneNode): number {
  let n = 0;
  walk(root, () => n++);
  return n;
}

/** The tree without hidden nodes (their subtrees go with them); the same object when nothing is hidden. */
function withoutHidden(n: SceneNode): SceneNode {
  let changed = false;
  const children: SceneNode[] = [];
  for (const c of n.children) {
    if (c.hidden) {
      changed = true;
      continue;
    }
    const next = withoutHidden(c);
    if (next !== c) changed = true;
    children.push(next);
  }
  return changed ? { ...n, children } : n;
}

const shownCache = new WeakMap<SceneDocument, SceneDocument>();

/**
 * What is drawn, picked and meshed: the document with its instances
 * expanded (components.ts) and without its hidden nodes (the root is always
 * shown). The same document when it has neither, and one object per
 * document, so codegen can call it freely.
 */
export function shownScene(doc: SceneDocument): SceneDocument {
  const cached = shownCache.get(doc);
  if (cached) return cached;
  const expanded = expandedScene(doc);
  const root = withoutHidden(expanded.root);
  const shown = root === expanded.root ? expanded : { ...expanded, root };
  shownCache.set(doc, shown);
  return shown;
}

const visibleCache = new WeakMap<SceneDocument, SceneDocument>();

/**
 * What is exported: the document without its hidden nodes, in its tree and
 * in every component, with its instances kept (an export calls a component's
 * function once per instance).
 */
export function visibleScene(doc: SceneDocument): SceneDocument {
  const cached = visibleCache.get(doc);
  if (cached) return cached;
  const root = withoutHidden(doc.root);
  let changed = root !== doc.root;
  const components = componentsOf(doc).map((c) => {
    const r = withoutHidden(c.root);
    if (r === c.root) return c;
    changed = true;
    return { ...c, root: r };
  });
  const visible = changed ? { ...doc, root, ...(doc.components ? { components } : {}) } : doc;
  visibleCache.set(doc, visible);
  return visible;
}

/**
 * A view of only `ids` (solo): each kept node whole, and the nodes above them
 * for their frames and modifiers. A combiner above that loses children
 * becomes a plain union of what is left, so a soloed subtrahend shows as the
 * shape it is instead of cutting nothing. Ids not in the tree are ignored;
 * with none left, the document itself.
 */
export function soloScene(doc: SceneDocument, ids: readonly string[]): SceneDocument {
  const want = new Set(ids.filter((id) => id !== doc.root.id && findNode(doc.root, id)));
  if (want.size === 0) return doc;
  const keep = (n: SceneNode): SceneNode | null => {
    if (want.has(n.id)) return n;
    const children = n.children.map(keep).filter((c): c is SceneNode => c !== null);
    if (children.length === 0) return null;
    if (children.length === n.children.length && children.every((c, i) => c === n.children[i])) return n;
    return { ...n, kind: 'union', params: {}, children };
  };
  return { ...doc, root: keep(doc.root) ?? { ...doc.root, kind: 'union', params: {}, children: [] } };
}

/** The fonts a document's text nodes name (its tree's and its components'), each once. */
export function documentFonts(doc: { readonly root: SceneNode; readonly components?: readonly { readonly root: SceneNode }[] }): FontName[] {
  const out = new Set<FontName>();
  const visit = (n: SceneNode) => { if (n.kind === 'text' && isFontName(n.params.font)) out.add(n.params.font); };
  walk(doc.root, visit);
  for (const c of doc.components ?? []) walk(c.root, visit);
  return [...out];
}
