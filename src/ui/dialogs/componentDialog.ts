/**
 * Make component: the selected subtree becomes a component's definition and
 * an instance takes its place. The dialog names the component and lists the
 * numbers inside the subtree; each one ticked becomes a parameter of the
 * component (its name editable), and the number an expression of it.
 * Document parameters the subtree's expressions name become parameters too,
 * passed on by the instance, without asking.
 */
import { describeKey, findNode, instancesOf, makeComponent, numbersIn, parameterNameProblem, type ComponentParameterChoice } from '../../scene/index.ts';
import { h } from '../dom.ts';
import { formatNumber } from '../panels/fields.ts';
import type { Store } from '../pipeline/store.ts';

/** A parameter name for a number: its field, with the axis for a vector component (`halfExtents[1]` → `halfExtentsY`). */
export function suggestedName(key: string): string {
  const m = /^(?:params|transform)\.([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d)\])?$/.exec(key);
  if (!m) return 'param';
  return m[2] === undefined ? m[1]! : `${m[1]!}${'XYZ'[Number(m[2])]}`;
}

export class ComponentDialog {
  private readonly dialog: HTMLDialogElement;
  private readonly nameInput: HTMLInputElement;
  private readonly list: HTMLElement;
  private readonly error: HTMLElement;
  private nodeId: string | null = null;
  private rows: { check: HTMLInputElement; name: HTMLInputElement; nodeId: string; key: string }[] = [];

  /** `made`: after a component is made, with its id (the editor keeps it in the library). */
  constructor(private readonly store: Store, private readonly made: (componentId: string) => void) {
    this.nameInput = h('input', { type: 'text', class: 'component-name', 'aria-label': 'Component name', spellcheck: 'false' }) as HTMLInputElement;
    this.list = h('div', { class: 'component-numbers', role: 'group', 'aria-label': 'Numbers that become parameters' });
    this.error = h('p', { class: 'field-error', role: 'status' });
    const cancel = h('button', { type: 'button', class: 'button' }, 'Cancel');
    const make = h('button', { type: 'button', class: 'button primary' }, 'Make component');
    cancel.addEventListener('click', () => this.dialog.close());
    make.addEventListener('click', () => this.make());
    this.dialog = h('dialog', { class: 'scenes-dialog component-dialog', 'aria-label': 'Make component' },
      h('div', { class: 'scenes-header' }, h('h2', {}, 'Make component')),
      h('p', { class: 'muted' }, 'The selection becomes a component: define it once, place instances of it anywhere, and every instance follows when you edit it (Open).'),
      h('label', { class: 'inline-label' }, 'Name ', this.nameInput),
      h('h3', {}, 'Parameters: tick the numbers each instance may set'),
      this.list, this.error,
      h('div', { class: 'dialog-buttons' }, cancel, make));
    document.body.append(this.dialog);
    this.dialog.addEventListener('keydown', (e) => { if (e.key === 'Enter' && (e.target as HTMLElement).tagName === 'INPUT') { e.preventDefault(); this.make(); } });
  }

  get isOpen(): boolean {
    return this.dialog.open;
  }

  open(nodeId: string): void {
    const node = findNode(this.store.doc.root, nodeId);
    if (!node) return;
    this.nodeId = nodeId;
    this.nameInput.value = node.name;
    this.error.textContent = '';
    const numbers = numbersIn(node);
    const used = new Map<string, number>();
    const elements: HTMLElement[] = [];
    this.rows = numbers.map((x) => {
      const base = suggestedName(x.key);
      const n = (used.get(base) ?? 0) + 1;
      used.set(base, n);
      const check = h('input', { type: 'checkbox', 'aria-label': `Make ${x.nodeName} ${describeKey(x.key)} a parameter` }) as HTMLInputElement;
      const name = h('input', { type: 'text', class: 'param-name', value: n === 1 ? base : `${base}${n}`, 'aria-label': `Parameter name for ${x.nodeName} ${x.key}`, spellcheck: 'false' }) as HTMLInputElement;
      return { check, name, nodeId: x.nodeId, key: x.key, label: `${x.nodeName} · ${describeKey(x.key)}`, value: x.value };
    }).map((r) => {
      elements.push(h('label', { class: 'component-number' }, r.check, h('span', { class: 'number-where' }, r.label), h('span', { class: 'muted' }, formatNumber(r.value)), r.name));
      return r;
    });
    this.list.replaceChildren(...(elements.length > 0 ? elements
      : [h('p', { class: 'empty-note' }, 'No numbers inside: the component will have no parameters (you can add some after Open).')]));
    this.dialog.showModal();
    this.nameInput.focus();
    this.nameInput.select();
  }

  private make(): void {
    const id = this.nodeId;
    if (!id) return;
    const choices: ComponentParameterChoice[] = [];
    for (const r of this.rows) {
      if (!r.check.checked) continue;
      const name = r.name.value.trim();
      const bad = parameterNameProblem(name);
      if (bad) { this.error.textContent = bad; r.name.focus(); return; }
      const same = choices.find((c) => c.name === name);
      // One name on two numbers: one parameter drives both.
      if (same) (same.uses as { nodeId: string; key: string }[]).push({ nodeId: r.nodeId, key: r.key });
      else choices.push({ name, uses: [{ nodeId: r.nodeId, key: r.key }] });
    }
    const before = new Set((this.store.doc.components ?? []).map((c) => c.id));
    const error = this.store.apply(`Make component ${this.nameInput.value.trim()}`, (d) => makeComponent(d, id, this.nameInput.value, choices));
    if (error) { this.error.textContent = error; return; }
    this.dialog.close();
    const made = (this.store.doc.components ?? []).find((c) => !before.has(c.id));
    if (!made) return;
    // The instance that took the subtree's place is what is selected now.
    const instance = instancesOf(this.store.doc.root, made.id)[0];
    if (instance) this.store.select(instance.id);
    this.made(made.id);
  }
}
