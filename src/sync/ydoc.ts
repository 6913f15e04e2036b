/**
 * The scene tree mirrored in a Yjs document, for live editing by several
 * people (docs/collaboration.md). The JSON document stays the file format:
 * a Yjs document is made from one (`writeScene` with no previous document)
 * and read back into one (`readScene`, through the file validator), and the
 * two round trip exactly.
 *
 * Layout:
 * - `scene` (Y.Map): `format`, `version`, `rootId`, `camera` (the view it was
 *   opened with; each person's own view is not shared), `render`,
 *   `parameters`, `components`: each one JSON value, the last writer's.
 * - `nodes` (Y.Map of Y.Map by node id): `kind`, `name`, `parent` (an id, or
 *   null for the root), `order` (a fractional index among its siblings),
 *   `transform` and `params` (a Y.Map of one JSON value per field, so that two
 *   people changing different numbers of one node both keep theirs), and the
 *   other fields of the file's form (`material`, `modifiers`, `hidden`, ...)
 *   as one JSON value each.
 *
 * The tree is read from the parent links, so concurrent moves can make
 * cycles. The rule, applied the same way on every peer because it depends on
 * the merged state alone: a node whose parent is missing (deleted) is dropped
 * with its subtree (the delete wins); a cycle not reachable from the root is
 * broken at its member with the smallest id, which goes under the root, in
 * its order there.
 */
import { generateNKeysBetween } from 'fractional-indexing';
import * as Y from 'yjs';
import { documentJson, nodeFieldsJson, validateDocument, type SceneDocument, type SceneNode, type ValidationResult } from '../scene/index.ts';

type Json = Record<string, unknown>;

/** Fields of a node's map that are the tree's, not the file's node fields. */
const TREE_FIELDS = new Set(['parent', 'order']);
/** Node fields kept as a map of fields, merged field by field. */
const NESTED = new Set(['transform', 'params']);
/** Document fields, each one JSON value. `camera` is written only when the document is made. */
const DOCUMENT_FIELDS = ['format', 'version', 'render', 'parameters', 'components'] as const;

export const sceneMap = (ydoc: Y.Doc): Y.Map<unknown> => ydoc.getMap('scene');
export const nodesMap = (ydoc: Y.Doc): Y.Map<Y.Map<unknown>> => ydoc.getMap('nodes');

/** Deep equality of plain JSON values. */
export function sameJson(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  if (Array.isArray(a)) {
    if (!Array.isArray(b) || a.length !== b.length) return false;
    for (let i = 0; i < a.length; i++) if (!sameJson(a[i], b[i])) return false;
    return true;
  }
  if (Array.isArray(b)) return false;
  const ka = Object.keys(a), kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  for (const k of ka) if (!Object.prototype.hasOwnProperty.call(b, k) || !sameJson((a as Json)[k], (b as Json)[k])) return false;
  return true;
}

interface Placed {
  readonly node: SceneNode;
  readonly parent: string | null;
}

const placements = new WeakMap<SceneDocument, Map<string, Placed>>();

/** Every node of a document by id, with its parent's id (cached per document: documents are immutable). */
function placedNodes(doc: SceneDocument): Map<string, Placed> {
  let m = placements.get(doc);
  if (m) return m;
  m = new Map();
  const walk = (n: SceneNode, parent: string | null) => {
    m!.set(n.id, { node: n, parent });
    for (const c of n.children) walk(c, n.id);
  };
  walk(doc.root, null);
  placements.set(doc, m);
  return m;
}

/** Writes one JSON value into a map when it differs from what is there. */
function setJson(map: Y.Map<unknown>, key: string, value: unknown): void {
  if (value === undefined) {
    if (map.has(key)) map.delete(key);
    return;
  }
  if (!sameJson(map.get(key), value)) map.set(key, value);
}

/** A nested map of fields (transform, params) made to hold exactly `value`'s fields. */
function writeNested(node: Y.Map<unknown>, key: string, value: Json): void {
  let m = node.get(key);
  if (!(m instanceof Y.Map)) {
    m = new Y.Map();
    node.set(key, m);
  }
  const map = m as Y.Map<unknown>;
  for (const [k, v] of Object.entries(value)) setJson(map, k, v);
  for (const k of [...map.keys()]) if (!(k in value)) map.delete(k);
}

function writeNodeFields(nodes: Y.Map<Y.Map<unknown>>, n: SceneNode, parent: string | null): void {
  let map = nodes.get(n.id);
  if (!map) {
    map = new Y.Map();
    nodes.set(n.id, map);
  }
  const fields = nodeFieldsJson(n);
  delete fields.id;
  for (const [k, v] of Object.entries(fields)) {
    if (NESTED.has(k)) writeNested(map, k, v as Json);
    else setJson(map, k, v);
  }
  for (const k of [...map.keys()]) if (!TREE_FIELDS.has(k) && !(k in fields)) map.delete(k);
  setJson(map, 'parent', parent);
}

/**
 * Order keys for a parent's children in their new order: a child keeps its
 * key where the keys kept stay increasing (the longest such run, so a move
 * rewrites only the moved child), and the others get keys between their
 * neighbours'.
 */
export function orderKeys(existing: readonly (string | null)[]): string[] {
  // Longest strictly increasing subsequence of the existing keys (patience sorting).
  const tails: number[] = [];
  const prev = new Array<number>(existing.length).fill(-1);
  for (let i = 0; i < existing.length; i++) {
    const k = existing[i];
    if (k === null || k === undefined) continue;
    let lo = 0, hi = tails.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (existing[tails[mid]!]! < k) lo = mid + 1;
      else hi = mid;
    }
    if (lo > 0) prev[i] = tails[lo - 1]!;
    tails[lo] = i;
  }
  const keep = new Set<number>();
  for (let i = tails.length ? tails[tails.length - 1]! : -1; i >= 0; i = prev[i]!) keep.add(i);
  const out: string[] = new Array(existing.length);
  let i = 0;
  let lower: string | null = null;
  while (i < existing.length) {
    if (keep.has(i)) {
      lower = out[i] = existing[i]!;
      i++;
      continue;
    }
    let j = i;
    while (j < existing.length && !keep.has(j)) j++;
    const upper = j < existing.length ? existing[j]! : null;
    const keys = generateNKeysBetween(lower, upper, j - i);
    for (let k = i; k < j; k++) out[k] = keys[k - i]!;
    lower = keys[keys.length - 1] ?? lower;
    i = j;
  }
  return out;
}

/**
 * Writes a document into the Yjs document as the change from `prev` (the
 * document it held, as last written or read): only the fields that differ,
 * in one transaction with `origin`. With `prev` null, the Yjs document is
 * made anew from `next` (its camera included).
 */
export function writeScene(ydoc: Y.Doc, next: SceneDocument, prev: SceneDocument | null, origin: unknown = null): void {
  ydoc.transact(() => {
    const scene = sceneMap(ydoc);
    const nodes = nodesMap(ydoc);
    const json = prev === null ? documentJson(next) : null;
    if (prev === null) {
      for (const k of [...nodes.keys()]) nodes.delete(k);
      scene.set('camera', json!.camera);
    }
    if (prev === null || prev.root.id !== next.root.id) setJson(scene, 'rootId', next.root.id);
    if (prev === null || prev.render !== next.render || prev.parameters !== next.parameters || prev.components !== next.components
      || prev.version !== next.version) {
      const whole = json ?? documentJson({ ...next, root: { ...next.root, children: [] } });
      for (const k of DOCUMENT_FIELDS) setJson(scene, k, whole[k]);
    }
    const was = prev ? placedNodes(prev) : new Map<string, Placed>();
    const now = placedNodes(next);
    for (const id of was.keys()) if (!now.has(id)) nodes.delete(id);
    for (const [id, p] of now) {
      const old = was.get(id);
      if (old && old.node === p.node && old.parent === p.parent) continue;
      if (!old || !sameNodeFields(old.node, p.node) || old.parent !== p.parent) writeNodeFields(nodes, p.node, p.parent);
      // Children in a new order (or a new parent's): their order keys.
      if (!old || old.node.children !== p.node.children) {
        const kids = p.node.children;
        const existing = kids.map((c) => {
          const m = nodes.get(c.id);
          return m && m.get('parent') === id ? (m.get('order') as string | undefined) ?? null : null;
        });
        const keys = orderKeys(existing);
        kids.forEach((c, i) => {
          let m = nodes.get(c.id);
          if (!m) {
            writeNodeFields(nodes, c, id);
            m = nodes.get(c.id)!;
          }
          if (m.get('order') !== keys[i]) m.set('order', keys[i]);
        });
      }
    }
    const root = nodes.get(next.root.id);
    if (root && root.get('order') !== 'a0') root.set('order', 'a0');
  }, origin);
}

/** The same node fields (not children), by value. */
function sameNodeFields(a: SceneNode, b: SceneNode): boolean {
  if (a === b) return true;
  return a.kind === b.kind && a.name === b.name && a.transform === b.transform && a.material === b.material && a.params === b.params
    && a.modifiers === b.modifiers && a.hidden === b.hidden && a.exprs === b.exprs && a.component === b.component && a.source === b.source
    && a.exactness === b.exactness && a.grid === b.grid;
}

/** What `readScene` gives: the validator's result, and the nodes the tree rule left out or moved. */
export type ReadResult = ValidationResult & {
  /** Nodes left out because an ancestor was deleted (the delete wins). */
  readonly dropped: readonly string[];
  /** Nodes of a cycle that went under the root. */
  readonly rehomed: readonly string[];
};

interface NodeEntry {
  readonly parent: string | null;
  readonly order: string;
  readonly fields: Json;
}

function entryOf(m: Y.Map<unknown>): NodeEntry {
  const fields: Json = {};
  let parent: string | null = null, order = '';
  m.forEach((v, k) => {
    if (k === 'parent') parent = typeof v === 'string' ? v : null;
    else if (k === 'order') order = typeof v === 'string' ? v : '';
    else fields[k] = v instanceof Y.Map ? v.toJSON() : v;
  });
  return { parent, order, fields };
}

/**
 * Reads a Yjs document back into scene documents again and again, each time
 * turning into JSON only the nodes that changed since the last read (it
 * watches the node maps): a remote edit of one node in a thousand costs the
 * tree and the validator, not a thousand nodes' JSON.
 */
export class SceneReader {
  private readonly entries = new Map<string, NodeEntry>();
  private readonly dirty = new Set<string>();
  private everything = true;
  private readonly watch = (events: Y.YEvent<Y.AbstractType<unknown>>[]) => {
    for (const e of events) {
      if (e.path.length > 0) this.dirty.add(String(e.path[0]));
      else for (const k of e.changes.keys.keys()) this.dirty.add(k);
    }
  };

  constructor(private readonly ydoc: Y.Doc) {
    nodesMap(ydoc).observeDeep(this.watch);
  }

  read(): ReadResult {
    const nodes = nodesMap(this.ydoc);
    if (this.everything) {
      this.entries.clear();
      nodes.forEach((m, id) => this.entries.set(id, entryOf(m)));
      this.everything = false;
    } else {
      for (const id of this.dirty) {
        const m = nodes.get(id);
        if (m) this.entries.set(id, entryOf(m));
        else this.entries.delete(id);
      }
    }
    this.dirty.clear();
    return assemble(sceneMap(this.ydoc), this.entries);
  }

  destroy(): void {
    nodesMap(this.ydoc).unobserveDeep(this.watch);
  }
}

/** Reads the Yjs document back into a scene document, through the file validator (once; `SceneReader` for again and again). */
export function readScene(ydoc: Y.Doc): ReadResult {
  const entries = new Map<string, NodeEntry>();
  nodesMap(ydoc).forEach((m, id) => entries.set(id, entryOf(m)));
  return assemble(sceneMap(ydoc), entries);
}

/** The tree from the nodes' parent links (the rule in this module's comment), then the validator. */
function assemble(scene: Y.Map<unknown>, entries: ReadonlyMap<string, NodeEntry>): ReadResult {
  const rootId = scene.get('rootId') as string | undefined;
  const fields = new Map<string, Json>();
  const parentOf = new Map<string, string | null>();
  const orderOf = new Map<string, string>();
  for (const [id, e] of entries) {
    fields.set(id, e.fields);
    parentOf.set(id, e.parent);
    orderOf.set(id, e.order);
  }
  // Which nodes reach the root; the others are under a deleted node or in a cycle.
  const reaches = new Map<string, 'root' | 'orphan' | 'cycle'>();
  const rehomed: string[] = [];
  const resolve = (start: string): void => {
    const path: string[] = [];
    const onPath = new Set<string>();
    let at: string | null | undefined = start;
    let verdict: 'root' | 'orphan' | 'cycle' = 'orphan';
    for (;;) {
      if (at === rootId) { verdict = 'root'; break; }
      if (at === null || at === undefined || !fields.has(at)) { verdict = 'orphan'; break; }
      const known = reaches.get(at);
      if (known) { verdict = known; break; }
      if (onPath.has(at)) { verdict = 'cycle'; break; }
      onPath.add(at);
      path.push(at);
      at = parentOf.get(at);
    }
    for (const id of path) reaches.set(id, verdict);
  };
  if (rootId !== undefined) reaches.set(rootId, 'root');
  for (const id of fields.keys()) if (!reaches.has(id)) resolve(id);
  // Break each cycle at its smallest id, then resolve again what hung from it.
  for (;;) {
    const cyclic = [...reaches].filter(([, v]) => v === 'cycle').map(([id]) => id).sort();
    if (cyclic.length === 0 || rootId === undefined) break;
    const first = cyclic[0]!;
    parentOf.set(first, rootId);
    rehomed.push(first);
    for (const id of cyclic) reaches.delete(id);
    for (const id of cyclic) if (!reaches.has(id)) resolve(id);
  }
  const children = new Map<string, string[]>();
  for (const [id, v] of reaches) {
    if (v !== 'root' || id === rootId) continue;
    const p = parentOf.get(id)!;
    let list = children.get(p);
    if (!list) children.set(p, (list = []));
    list.push(id);
  }
  for (const list of children.values()) {
    list.sort((a, b) => {
      const oa = orderOf.get(a) ?? '', ob = orderOf.get(b) ?? '';
      return oa < ob ? -1 : oa > ob ? 1 : a < b ? -1 : a > b ? 1 : 0;
    });
  }
  const build = (id: string): Json => {
    const { kind, name, transform, material, params, modifiers, ...rest } = fields.get(id)!;
    return { id, kind, name, transform, material, params, modifiers, children: (children.get(id) ?? []).map(build), ...rest };
  };
  const dropped = [...reaches].filter(([, v]) => v === 'orphan').map(([id]) => id);
  const top: Json = { format: scene.get('format'), version: scene.get('version') };
  top.root = rootId !== undefined && fields.has(rootId) ? build(rootId) : undefined;
  top.camera = scene.get('camera');
  top.render = scene.get('render');
  if (scene.get('parameters') !== undefined) top.parameters = scene.get('parameters');
  if (scene.get('components') !== undefined) top.components = scene.get('components');
  return Object.assign(validateDocument(top), { dropped, rehomed });
}

/** A Yjs document made from a scene document. */
export function sceneToYDoc(doc: SceneDocument): Y.Doc {
  const ydoc = new Y.Doc();
  writeScene(ydoc, doc, null);
  return ydoc;
}
