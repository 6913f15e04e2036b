/**
 * The inspector's sections for what a person brings: an instance (its
 * component, Open and Unlink, its values for the component's parameters)
 * and a code node (its source, declared exactness and inputs).
 */
import type { ParamDecl, ParamValue } from '../../ops/index.ts';
import {
  addCodeInput, documentScope, dragNumbers, findComponent, nodeParamDecls, removeCodeInput, renameCodeInput, setCodeExactness, setExpression,
  setInstanceParam, setParam, unlinkInstance, type SceneNode,
} from '../../scene/index.ts';
import { h } from '../dom.ts';
import { numberField, selectField, type Field } from './fields.ts';
import type { AddField, Edit } from './inspector.ts';
import type { Store } from '../pipeline/store.ts';

export interface SectionHost {
  readonly root: HTMLElement;
  readonly store: Store;
  readonly edit: Edit;
  readonly commit: () => void;
  readonly add: AddField;
  readonly updaters: ((n: SceneNode) => void)[];
  readonly numberFieldFor: (
    decl: ParamDecl, value: ParamValue, set: (v: ParamValue) => string | null, commit: () => void, node?: SceneNode, key?: string,
    expression?: (key: string) => (text: string) => string | null, drag?: (key: string) => (v: number) => string | null,
  ) => Field<never>;
  readonly editSource: (id: string) => void;
}

/** A button: its text names it, and an icon's (one character) names it by its title. */
function button(label: string, title: string, run: () => void, cls = 'small-button'): HTMLButtonElement {
  const b = h('button', { type: 'button', class: cls, title, ...(label.length <= 1 ? { 'aria-label': title } : {}) }, label);
  b.addEventListener('click', run);
  return b;
}

/** An instance: which component, Open and Unlink, and its values for the component's parameters. */
export function instanceSection(node: SceneNode, host: SectionHost): void {
  const { root, store, edit, commit } = host;
  const id = node.id;
  const component = findComponent(store.doc, node.component ?? '');
  root.append(h('h3', { class: 'section' }, 'Component'));
  if (!component) {
    root.append(h('p', { class: 'empty-note' }, `This instance names a component the document does not define (${node.component ?? ''}).`));
    return;
  }
  root.append(h('div', { class: 'instance-heading' },
    h('span', {}, 'Instance of ', h('strong', {}, component.name)),
    button('Open', `Edit the definition of ${component.name}: every instance follows`, () => store.openComponent(component.id)),
    button('Unlink', 'Replace this instance with a plain copy of the component, no longer linked', () => edit('Unlink', (d) => unlinkInstance(d, id), null))));
  const names = Object.keys(component.parameters);
  if (names.length === 0) root.append(h('p', { class: 'empty-note' }, `${component.name} has no parameters; Open it to give it some.`));
  const defaults = () => {
    const c = findComponent(store.doc, node.component ?? '');
    return c ? documentScope({ ...store.doc, parameters: c.parameters }).scope.values : new Map<string, number>();
  };
  for (const name of names) {
    const p = component.parameters[name]!;
    const key = `params.${name}`;
    const valueOf = (n: SceneNode) => (typeof n.params[name] === 'number' ? n.params[name] as number : defaults().get(name) ?? p.value);
    const range: [number, number] | undefined = p.min !== undefined && p.max !== undefined ? [p.min, p.max] : undefined;
    const set = (v: number) => edit(`Set ${name}`, (d) => setInstanceParam(d, id, name, v), `${id}:${name}`);
    const field = numberField({
      label: name, value: valueOf(node), step: p.step ?? 0.01, range, expr: node.exprs?.[key] ?? null,
      help: `${component.name}'s parameter ${name}${p.expr ? ` (its default is ${p.expr})` : ''}`,
      onInput: set, onCommit: commit,
      onExpression: (text) => edit('Set expression', (d) => {
        const placed = setInstanceParam(d, id, name, valueOf(node));
        return placed.ok ? setExpression(placed.doc, id, key, text) : placed;
      }, `${id}:expr:${name}`),
      onDrag: (v) => edit(`Drag ${name}`, (d) => (typeof node.params[name] === 'number' ? dragNumbers(d, id, { [key]: v }) : setInstanceParam(d, id, name, v)), `${id}:drag:${name}`),
    });
    const reset = button('↺', `Back to ${component.name}'s default`, () => edit(`Reset ${name}`, (d) => setInstanceParam(d, id, name, null), null), 'icon-button');
    const note = h('span', { class: 'muted default-note' }, 'default');
    const row = h('div', { class: 'field-row' }, field.element, reset, note);
    root.append(row);
    const show = (n: SceneNode) => {
      const own = typeof n.params[name] === 'number';
      field.update(valueOf(n), n.exprs?.[key] ?? null);
      reset.hidden = !own;
      note.hidden = own;
    };
    show(node);
    host.updaters.push(show);
  }
}

/** A code node: Edit source, the declared exactness, and its inputs (add, rename, remove). */
export function codeSection(node: SceneNode, host: SectionHost): void {
  const { root, edit, commit } = host;
  const id = node.id;
  root.append(h('h3', { class: 'section' }, 'Code'));
  root.append(h('div', { class: 'instance-heading' },
    h('span', { class: 'muted' }, 'fn sdf(p) -> f32, in a subset of WGSL'),
    button('Edit source', 'Open this node\'s source in the Code panel', () => host.editSource(id))));
  const exactness = selectField({
    label: 'Exactness', value: node.exactness ?? 'approximate', structural: false,
    help: 'What the field is: a true distance (exact), never more than it (bound), or neither (approximate: the march takes shorter steps). The Overstep view shows whether it holds.',
    options: [{ value: 'exact', label: 'Exact distance' }, { value: 'bound', label: 'Bound (never too far)' }, { value: 'approximate', label: 'Approximate' }],
    onChange: (v) => edit('Set exactness', (d) => setCodeExactness(d, id, v as 'exact' | 'bound' | 'approximate'), null),
  });
  host.add(exactness, (n) => n.exactness ?? 'approximate');

  root.append(h('h3', { class: 'section' }, 'Inputs'));
  const expression = (key: string) => (text: string) => edit('Set expression', (d) => setExpression(d, id, key, text), `${id}:expr:${key}`);
  const drag = (key: string) => (v: number) => edit('Drag', (d) => dragNumbers(d, id, { [key]: v }), `${id}:drag:${key}`);
  for (const decl of nodeParamDecls(node)) {
    const set = (v: ParamValue) => edit(`Set ${decl.name}`, (d) => setParam(d, id, decl.name, v), `${id}:${decl.name}`);
    const field = host.numberFieldFor(decl, node.params[decl.name]!, set, commit, node, `params.${decl.name}`, expression, drag);
    const rename = button('✎', `Rename ${decl.name} (and the name in the source)`, () => {
      const input = h('input', { type: 'text', class: 'rename-input', value: decl.name, 'aria-label': `New name for ${decl.name}`, spellcheck: 'false' }) as HTMLInputElement;
      rename.replaceWith(input);
      input.focus();
      input.select();
      const done = (apply: boolean) => {
        if (apply && input.value.trim() && input.value.trim() !== decl.name) edit(`Rename ${decl.name}`, (d) => renameCodeInput(d, id, decl.name, input.value.trim()), null);
        input.replaceWith(rename);
      };
      input.addEventListener('keydown', (e) => { if (e.key === 'Enter') done(true); if (e.key === 'Escape') done(false); e.stopPropagation(); });
      input.addEventListener('blur', () => done(true), { once: true });
    }, 'icon-button');
    const remove = button('✕', `Remove the input ${decl.name}`, () => edit(`Remove ${decl.name}`, (d) => removeCodeInput(d, id, decl.name), null), 'icon-button');
    root.append(h('div', { class: 'field-row' }, field.element, rename, remove));
    host.updaters.push((n) => {
      const v = n.params[decl.name];
      if (v === undefined) return;
      const f = field as unknown as { update(v: unknown, e?: unknown): void };
      if (decl.type === 'vec3') f.update(v, [0, 1, 2].map((i) => n.exprs?.[`params.${decl.name}[${i}]`] ?? null));
      else f.update(v, n.exprs?.[`params.${decl.name}`] ?? null);
    });
  }
  const nameInput = h('input', { type: 'text', class: 'new-input-name', placeholder: 'name', 'aria-label': 'New input name', spellcheck: 'false' }) as HTMLInputElement;
  const kind = h('select', { 'aria-label': 'New input type' }, h('option', { value: 'number' }, 'number'), h('option', { value: 'vector' }, 'vec3')) as HTMLSelectElement;
  const error = h('div', { class: 'field-error', role: 'status' });
  const addIt = () => {
    const name = nameInput.value.trim();
    if (!name) { error.textContent = 'give the input a name, then Add'; return; }
    const r = edit(`Add input ${name}`, (d) => addCodeInput(d, id, name, kind.value === 'vector' ? [0, 0, 0] : 1), null);
    error.textContent = r ?? '';
    if (r === null) nameInput.value = '';
  };
  nameInput.addEventListener('keydown', (e) => { if (e.key === 'Enter') addIt(); });
  root.append(h('div', { class: 'field add-input' }, h('label', {}, 'Add input'), h('div', { class: 'field-controls' }, nameInput, kind, button('Add', 'Add this input; the source names it', addIt)), error));
}
