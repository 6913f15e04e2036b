/**
 * Field types through the tree. Every node denotes a 3D or a 2D field: a
 * primitive's own, or its combined children's; its modifier stack then turns
 * that into its output (extrude and revolve make 2D into 3D). A slot expects
 * one type: the root and the children of a 3D combiner want 3D fields.
 *
 * Nothing here fails: a modifier that does not fit is skipped, a node whose
 * output does not fit its slot is left out, and each is a diagnostic on that
 * node, so the shader for the rest of the scene still builds.
 */
import { getModifier, getOp, isOpKind, type FieldType } from '../ops/index.ts';
import type { SceneDocument, SceneNode } from './types.ts';
import { walk } from './tree.ts';

export interface Diagnostic {
  readonly nodeId: string | null;
  readonly severity: 'error' | 'warning';
  readonly message: string;
}

export interface NodeTyping {
  /** Type of the node's own field, before modifiers. */
  readonly core: FieldType;
  /** Type after the modifiers that apply. */
  readonly output: FieldType;
  /** Indices into `node.modifiers` that apply, in order, with the type each receives. */
  readonly modifiers: readonly { readonly index: number; readonly input: FieldType; readonly output: FieldType }[];
  /** False when the node's output does not fit its slot, so its parent leaves it out. */
  readonly included: boolean;
  /** Children the node combines (fitting, and within the combiner's maximum). */
  readonly children: readonly SceneNode[];
}

export interface SceneTyping {
  readonly nodes: ReadonlyMap<string, NodeTyping>;
  readonly diagnostics: readonly Diagnostic[];
}

const typeWords: Record<FieldType, string> = { sdf3: '3D', sdf2: '2D' };

/** The core type a node's stack must start from so that it can produce `expected`. */
function coreTypeFor(node: SceneNode, expected: FieldType): FieldType {
  const first = node.modifiers.find((m) => {
    const sig = getModifier(m.kind).signature;
    return sig.output !== 'same' && sig.output !== sig.input[0];
  });
  return first ? getModifier(first.kind).signature.input[0]! : expected;
}

/**
 * Types every node of the document (structure only: no runtime values are
 * read). An instance gives its component's field: the component's nodes are
 * typed too (their ids are the document's own), once per use.
 */
export function typecheckScene(doc: Pick<SceneDocument, 'root' | 'components'>): SceneTyping {
  const nodes = new Map<string, NodeTyping>();
  const diagnostics: Diagnostic[] = [];
  const say = (n: SceneNode, message: string, severity: Diagnostic['severity'] = 'error') =>
    diagnostics.push({ nodeId: n.id, severity, message: `${n.name}: ${message}` });

  const visit = (n: SceneNode, expected: FieldType): NodeTyping => {
    const op = getOp(n.kind);
    let core: FieldType;
    let children: SceneNode[] = [];
    if (op.category === 'combiner') {
      core = coreTypeFor(n, expected);
      const typed = n.children.map((c) => ({ c, t: visit(c, core) }));
      children = typed.filter((x) => x.t.included).map((x) => x.c);
      const max = op.signature.maxChildren;
      if (max !== null && children.length > max) {
        say(n, `${op.label} combines ${max} children; the other ${children.length - max} are left out`, 'warning');
        children = children.slice(0, max);
      }
      if (children.length === 0) say(n, `${op.label} has no ${typeWords[core]} children, so it is empty`, 'warning');
      else if (children.length < op.signature.minChildren) {
        say(n, `${op.label} needs ${op.signature.minChildren} children; with ${children.length} it shows only the first`, 'warning');
      }
    } else if (op.category === 'instance') {
      const c = (doc.components ?? []).find((x) => x.id === n.component);
      core = coreTypeFor(n, expected);
      if (!c) say(n, `names the component "${n.component ?? ''}", which this document does not define`);
      else {
        const t = visit(c.root, core);
        if (!t.included) core = t.output;
      }
    } else {
      core = op.outputOf?.(n) ?? op.signature.output;
    }
    let current = core;
    const applied: { index: number; input: FieldType; output: FieldType }[] = [];
    n.modifiers.forEach((m, index) => {
      const mod = getModifier(m.kind);
      if (!mod.signature.input.includes(current)) {
        const wants = mod.signature.input.map((t) => typeWords[t]).join(' or ');
        say(n, `${mod.label} needs a ${wants} field, but ${op.label} gives a ${typeWords[current]} one here; the modifier is skipped`);
        return;
      }
      const output = mod.signature.output === 'same' ? current : mod.signature.output;
      applied.push({ index, input: current, output });
      current = output;
    });
    const included = current === expected;
    if (!included) {
      const fix = current === 'sdf2' ? '; add an Extrude or Revolve modifier to make it 3D' : '';
      say(n, `is a ${typeWords[current]} field where a ${typeWords[expected]} one is needed, so it is left out${fix}`);
    }
    const typing: NodeTyping = { core, output: current, modifiers: applied, included, children };
    nodes.set(n.id, typing);
    return typing;
  };
  visit(doc.root, 'sdf3');
  return { nodes, diagnostics };
}

/**
 * Problems with runtime values that make a modifier meaningless (a limited
 * repetition with a zero period). These change without a structural edit, so
 * they are checked on every edit, apart from compilation.
 */
export function valueDiagnostics(doc: SceneDocument): Diagnostic[] {
  const out: Diagnostic[] = [];
  walk(doc.root, (n) => {
    const op = isOpKind(n.kind) ? getOp(n.kind) : null;
    const notice = op && op.category !== 'combiner' && op.category !== 'instance' ? op.notice?.(n.params) : null;
    if (notice) out.push({ nodeId: n.id, severity: 'warning', message: `${n.name}: ${notice}` });
    for (const m of n.modifiers) {
      const mod = getModifier(m.kind);
      const problem = mod.check?.(m.params);
      if (problem) out.push({ nodeId: n.id, severity: 'error', message: `${n.name}: ${mod.label}: ${problem}` });
    }
  });
  return out;
}

/** All diagnostics of a document: types and values. */
export function sceneDiagnostics(doc: SceneDocument): Diagnostic[] {
  return [...typecheckScene(doc).diagnostics, ...valueDiagnostics(doc)];
}
