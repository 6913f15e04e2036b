/**
 * The inspector's modifier stack: each entry with its parameters (numbers
 * may be expressions, as anywhere), move and remove buttons and drag to
 * reorder, then an Add menu.
 */
import { getModifier, modifierKinds, type ParamDecl, type ParamValue } from '../../ops/index.ts';
import {
  addModifier, dragNumbers, moveModifier, removeModifier, setExpression, setModifierParam, typecheckScene,
  type SceneDocument, type SceneNode,
} from '../../scene/index.ts';
import { h } from '../dom.ts';
import { selectField, type Field } from './fields.ts';
import type { Edit } from './inspector.ts';

const MODIFIER_TYPE = 'application/x-isoform-modifier';

export interface ModifierHost {
  readonly root: HTMLElement;
  readonly edit: Edit;
  readonly commit: () => void;
  readonly updaters: ((n: SceneNode) => void)[];
  readonly paramField: (
    decl: ParamDecl, value: ParamValue, set: (v: ParamValue) => string | null, commit: () => void, node?: SceneNode, key?: string,
    expression?: (key: string) => (text: string) => string | null, drag?: (key: string) => (v: number) => string | null, exprs?: Readonly<Record<string, string>>,
  ) => Field<never>;
  readonly showExprs: (field: Field<never>, n: SceneNode, decl: ParamDecl, key: string, value: unknown) => void;
}

/**
 * Drag a modifier's heading onto another modifier to move it there (the
 * upper half: before it, the lower: after it), as the arrow buttons do.
 */
function installModifierDrag(box: HTMLElement, id: string, index: number, edit: Edit): void {
  const heading = box.querySelector<HTMLElement>('.modifier-heading')!;
  heading.draggable = true;
  heading.addEventListener('dragstart', (e) => {
    e.dataTransfer?.setData(MODIFIER_TYPE, String(index));
    if (e.dataTransfer) e.dataTransfer.effectAllowed = 'move';
    box.classList.add('dragging');
  });
  heading.addEventListener('dragend', () => box.classList.remove('dragging'));
  const target = (e: DragEvent) => {
    const r = box.getBoundingClientRect();
    return e.clientY - r.top < r.height / 2 ? index : index + 1;
  };
  box.addEventListener('dragover', (e) => {
    if (!e.dataTransfer?.types.includes(MODIFIER_TYPE)) return;
    e.preventDefault();
    const before = target(e) === index;
    box.classList.toggle('drop-before', before);
    box.classList.toggle('drop-after', !before);
  });
  box.addEventListener('dragleave', () => box.classList.remove('drop-before', 'drop-after'));
  box.addEventListener('drop', (e) => {
    box.classList.remove('drop-before', 'drop-after');
    const from = Number(e.dataTransfer?.getData(MODIFIER_TYPE));
    if (!e.dataTransfer?.types.includes(MODIFIER_TYPE) || !Number.isInteger(from)) return;
    e.preventDefault();
    // Moving down, the slot shifts up by the entry taken out.
    let to = target(e);
    if (to > from) to -= 1;
    if (to !== from) edit('Move modifier', (d) => moveModifier(d, id, from, to - from), null);
  });
}

/** The modifier stack: each entry with its parameters, move and remove buttons, then an Add menu. */
export function buildModifiers(node: SceneNode, doc: SceneDocument, host: ModifierHost): void {
  const { root, edit, commit } = host;
  const id = node.id;
  root.append(h('h3', { class: 'section' }, 'Modifiers'));
  const applied = new Set(typecheckScene(doc).nodes.get(id)?.modifiers.map((m) => m.index));
  node.modifiers.forEach((m, i) => {
    const mod = getModifier(m.kind);
    const button = (label: string, title: string, run: () => void, disabled = false) => {
      const b = h('button', { class: 'icon-button', title, 'aria-label': title }, label);
      b.disabled = disabled;
      b.addEventListener('click', run);
      return b;
    };
    const box = h('div', { class: `modifier${applied.has(i) ? '' : ' skipped'}`, 'data-modifier': m.kind },
      h('div', { class: 'modifier-heading' },
        h('span', { class: 'modifier-label', title: mod.description }, `${i + 1}. ${mod.label}`),
        button('↑', 'Move up', () => edit('Move modifier', (d) => moveModifier(d, id, i, -1), null), i === 0),
        button('↓', 'Move down', () => edit('Move modifier', (d) => moveModifier(d, id, i, 1), null), i === node.modifiers.length - 1),
        button('✕', `Remove ${mod.label}`, () => edit(`Remove ${mod.label}`, (d) => removeModifier(d, id, i), null))));
    if (!applied.has(i)) box.append(h('p', { class: 'modifier-note' }, 'Skipped: it does not fit the field here (see Diagnostics).'));
    installModifierDrag(box, id, i, edit);
    root.append(box);
    const expression = (key: string) => (text: string) => edit('Set expression', (d) => setExpression(d, id, key, text), `${id}:expr:${key}`);
    const drag = (key: string) => (v: number) => edit('Drag', (d) => dragNumbers(d, id, { [key]: v }), `${id}:drag:${key}`);
    for (const decl of mod.params) {
      const set = (v: ParamValue) => edit(`Set ${mod.label} ${decl.label}`, (d) => setModifierParam(d, id, i, decl.name, v), `${id}:m${i}:${decl.name}`);
      const key = `modifiers[${i}].params.${decl.name}`;
      const field = host.paramField(decl, m.params[decl.name]!, set, commit, node, key, expression, drag, m.exprs);
      box.append(field.element);
      host.updaters.push((n) => {
        const entry = n.modifiers[i];
        const v = entry?.params[decl.name];
        if (v === undefined) return;
        field.update(v as never);
        host.showExprs(field, { ...n, exprs: entry!.exprs }, decl, `params.${decl.name}`, v);
      });
    }
  });
  const typeLabel = (k: string) => {
    const sig = getModifier(k).signature;
    const from = sig.input.map((t) => (t === 'sdf3' ? '3D' : '2D')).join('/');
    return sig.output === 'same' ? from : `${from} → ${sig.output === 'sdf3' ? '3D' : '2D'}`;
  };
  const addField = selectField({
    label: 'Add', value: '', structural: true, help: 'Adds a modifier at the end of the stack; it applies after the ones above.',
    options: [{ value: '', label: 'Add a modifier…' }, ...modifierKinds.map((k) => ({ value: k, label: `${getModifier(k).label} (${typeLabel(k)})` }))],
    onChange: (v) => (v ? edit(`Add ${getModifier(v).label}`, (d) => addModifier(d, id, v), null) : null),
  });
  root.append(addField.element);
  host.updaters.push(() => addField.update(''));
}
