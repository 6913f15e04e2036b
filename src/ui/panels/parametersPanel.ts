/**
 * The Parameters panel, under the scene tree: every parameter of the
 * document (or, while a component is open, of the component), each with a
 * slider and a number field (range and step from its declaration; `=...`
 * makes it an expression of the others). Add, rename (every expression that
 * names it is rewritten), change the range, delete (refused while it is used,
 * saying where). Moving a slider is a values edit: nothing is rebuilt.
 */
import {
  addParameter, deleteParameter, findComponent, freeParameterName, parametersOf, renameParameter, setParameterExpression, setParameterRange,
  setParameterValue, type Parameter, type SceneDocument,
} from '../../scene/index.ts';
import { h, renameInPlace } from '../dom.ts';
import { numberField, type NumberField } from './fields.ts';
import type { Store } from '../pipeline/store.ts';

export class ParametersPanel {
  readonly element: HTMLElement;
  private readonly list: HTMLElement;
  private readonly title: HTMLElement;
  private readonly error: HTMLElement;
  private shape = '';
  private fields = new Map<string, NumberField>();

  constructor(private readonly store: Store) {
    this.title = h('h2', { class: 'panel-title' }, 'Parameters');
    const addButton = h('button', { type: 'button', class: 'small-button add-parameter', title: 'Add a parameter (then type =name in any number field)' }, '+ Add');
    addButton.addEventListener('click', () => this.add());
    this.list = h('div', { class: 'parameter-list' });
    this.error = h('div', { class: 'field-error', role: 'status' });
    this.element = h('section', { class: 'parameters-panel', 'aria-label': 'Parameters' },
      h('div', { class: 'panel-heading' }, this.title, addButton), this.error, this.list);
    store.subscribe((e) => { if (e === 'document' || e === 'opened' || e === 'focus') this.refresh(); });
    this.refresh();
  }

  /** The edit label's scope: the document's parameters, or the open component's. */
  private get where(): string {
    const c = this.store.focus ? findComponent(this.store.fullDoc, this.store.focus) : null;
    return c ? ` of ${c.name}` : '';
  }

  private edit(label: string, f: (d: SceneDocument) => ReturnType<typeof setParameterValue>, key: string | null = null): string | null {
    const r = this.store.apply(label, f, key);
    this.error.textContent = r ?? '';
    return r;
  }

  private add(): void {
    const name = freeParameterName(this.store.doc, 'param');
    if (this.edit(`Add parameter ${name}`, (d) => addParameter(d, name, { value: 1, min: 0, max: 10, step: 0.01 })) === null) {
      this.refresh();
      this.startRename(name);
    }
  }

  refresh(): void {
    const table = parametersOf(this.store.doc);
    this.title.textContent = `Parameters${this.where}`;
    // Rebuilt when names, ranges or which are expressions change; values update in place, so a drag keeps its slider.
    const shape = `${this.store.focus}|${JSON.stringify(Object.entries(table).map(([n, p]) => [n, p.min, p.max, p.step]))}`;
    if (shape !== this.shape) {
      this.shape = shape;
      this.build(table);
      return;
    }
    for (const [name, p] of Object.entries(table)) this.fields.get(name)?.update(p.value, p.expr ?? null);
  }

  private build(table: Readonly<Record<string, Parameter>>): void {
    this.fields.clear();
    const names = Object.keys(table);
    if (names.length === 0) {
      this.list.replaceChildren(h('p', { class: 'empty-note' }, 'No parameters yet. Add one, then type =name (or =name / 2) in any number field.'));
      return;
    }
    this.list.replaceChildren(...names.map((name) => this.row(name, table[name]!)));
  }

  private row(name: string, p: Parameter): HTMLElement {
    const range: [number, number] | undefined = p.min !== undefined && p.max !== undefined ? [p.min, p.max] : undefined;
    const set = (v: number) => this.edit(`Set ${name}${this.where}`, (d) => setParameterValue(d, name, v), `param:${this.store.focus}:${name}`);
    const field = numberField({
      label: name, value: p.value, step: p.step ?? 0.01, range, expr: p.expr ?? null,
      help: `The parameter ${name}: type =name in any number field to use it`,
      onInput: set, onDrag: set, onCommit: () => this.store.commit(),
      onExpression: (text) => this.edit(`Set ${name} to an expression`, (d) => setParameterExpression(d, name, text), `param:${this.store.focus}:${name}:expr`),
    });
    this.fields.set(name, field);
    const rename = h('button', { type: 'button', class: 'icon-button', title: `Rename ${name} (every expression that names it follows)`, 'aria-label': `Rename ${name}` }, '✎');
    rename.addEventListener('click', () => this.startRename(name));
    const rangeButton = h('button', { type: 'button', class: 'icon-button', title: `The range and step of ${name}`, 'aria-label': `Range of ${name}`, 'aria-expanded': 'false' }, '⋯');
    const remove = h('button', { type: 'button', class: 'icon-button', title: `Delete ${name}`, 'aria-label': `Delete ${name}` }, '✕');
    remove.addEventListener('click', () => this.edit(`Delete parameter ${name}`, (d) => deleteParameter(d, name)));
    const rangeRow = this.rangeEditor(name, p);
    rangeRow.hidden = true;
    rangeButton.addEventListener('click', () => {
      rangeRow.hidden = !rangeRow.hidden;
      rangeButton.setAttribute('aria-expanded', String(!rangeRow.hidden));
    });
    return h('div', { class: 'parameter-row', 'data-parameter': name }, field.element, h('div', { class: 'row-buttons' }, rename, rangeButton, remove), rangeRow);
  }

  private rangeEditor(name: string, p: Parameter): HTMLElement {
    const input = (label: string, value: number | undefined) => h('input', {
      type: 'text', inputmode: 'decimal', class: 'number range-input', value: value === undefined ? '' : String(value), 'aria-label': `${label} of ${name}`, placeholder: label,
    }) as HTMLInputElement;
    const min = input('min', p.min), max = input('max', p.max), step = input('step', p.step);
    for (const el of [min, max, step]) el.classList.add('range-number');
    const read = (el: HTMLInputElement) => (el.value.trim() === '' ? undefined : Number(el.value));
    const apply = () => {
      const r = { min: read(min), max: read(max), step: read(step) };
      if ([r.min, r.max, r.step].some((v) => v !== undefined && !Number.isFinite(v))) { this.error.textContent = `${name}: the range takes numbers`; return; }
      this.edit(`Range of ${name}`, (d) => setParameterRange(d, name, r));
    };
    for (const el of [min, max, step]) el.addEventListener('change', apply);
    return h('div', { class: 'range-row' }, h('span', { class: 'muted' }, 'range'), min, h('span', { class: 'muted' }, 'to'), max, h('span', { class: 'muted' }, 'step'), step);
  }

  /** Renames in place: the row's label becomes a text field; Enter renames, Esc keeps the name. */
  startRename(name: string): void {
    const row = this.list.querySelector<HTMLElement>(`[data-parameter="${CSS.escape(name)}"]`);
    const label = row?.querySelector('label');
    if (!row || !label) return;
    renameInPlace(label, {
      value: name, label: `New name for ${name}`, className: 'rename-input',
      commit: (next) => this.edit(`Rename ${name} to ${next}`, (d) => renameParameter(d, name, next)) === null,
    });
  }
}
