/**
 * Inspector fields. Each reports every input event through `onInput` (so the
 * viewport follows while typing or dragging) and `onCommit` when the gesture
 * ends. A value the caller refuses shows the reason next to the field; the
 * field keeps the text so the person can fix it.
 */
import { h, nextDomId } from '../dom.ts';
import { evaluateExpression } from '../../scene/index.ts';

export interface Field<T> {
  readonly element: HTMLElement;
  /** Shows a new value unless the person is editing this field. */
  update(value: T): void;
}

/** Returns an error message to refuse the value, or null to accept it. */
export type Accept<T> = (value: T) => string | null;

interface NumberOptions {
  readonly label: string;
  readonly value: number;
  readonly step?: number;
  readonly range?: readonly [number, number];
  readonly structural?: boolean;
  readonly help?: string;
  /** A typed number (it replaces an expression). */
  readonly onInput: Accept<number>;
  readonly onCommit: () => void;
  /**
   * The expression the value comes from (shown as `=width / 2` with its value
   * beside it), and what typing `=...` does: makes the field that expression.
   * Without `onExpression` the field takes numbers and arithmetic only.
   */
  readonly expr?: string | null;
  readonly onExpression?: Accept<string>;
  /**
   * A drag (slider, scrubbing the label, arrow keys): where the field is an
   * expression this moves the parameter it names, or is refused. Absent: as typing.
   */
  readonly onDrag?: Accept<number>;
}

/** A number field that can show an expression. */
export interface NumberField extends Field<number> {
  update(value: number, expr?: string | null): void;
}

export function fieldShell(label: string, id: string, help: string | undefined, structural: boolean, ...controls: HTMLElement[]) {
  const error = h('div', { class: 'field-error', role: 'status' });
  const labelEl = h('label', { for: id, title: help }, label);
  const el = h('div', { class: `field${structural ? ' structural' : ' runtime'}` }, labelEl, h('div', { class: 'field-controls' }, ...controls), error);
  const showError = (msg: string | null) => {
    error.textContent = msg ?? '';
    el.classList.toggle('invalid', msg !== null);
  };
  return { el, labelEl, showError };
}

/** A number as a field shows it: what is stored, to six significant digits (no float noise such as 0.30000000000000004). */
export function formatNumber(v: number): string {
  if (v === 0) return '0';
  const s = String(Number(v.toPrecision(6)));
  return s === '-0' ? '0' : s;
}

/**
 * Text typed as `=width / 2` asks for an expression: it goes to `onExpression`
 * (absent: the field takes numbers only) and what came of it is shown.
 * Returns false for any other text, which is a number to read.
 */
function typedExpression(text: string, onExpression: ((text: string) => string | null) | undefined, show: (message: string | null) => void): boolean {
  const t = text.trim();
  if (!t.startsWith('=')) return false;
  const asked = t.slice(1).trim();
  // While it is incomplete the field says why and nothing changes.
  if (!onExpression) show('this field takes numbers (expressions name parameters, which it cannot use)');
  else if (asked === '') show('type an expression after =, for example =width / 2');
  else show(onExpression(asked));
  return true;
}

/** Parses a number field's text: a number or an arithmetic expression (`2*0.5`); NaN when it is neither. */
export function parseNumber(text: string): number {
  const r = evaluateExpression(text);
  return r.ok ? r.value : Number.NaN;
}

/**
 * A number input with drag-to-scrub on its label and, when a range is
 * declared, a slider beside it.
 */
export function numberField(o: NumberOptions): NumberField {
  const id = nextDomId('num');
  const input = h('input', { id, type: 'text', inputmode: 'decimal', class: 'number', value: formatNumber(o.value), spellcheck: 'false' });
  const slider = o.range
    ? h('input', { type: 'range', min: o.range[0], max: o.range[1], step: o.step ?? 0.01, value: o.value, 'aria-label': `${o.label} slider`, tabindex: -1 })
    : null;
  const valueNote = h('span', { class: 'expr-value', hidden: true });
  const shell = fieldShell(o.label, id, o.help, !!o.structural, ...(slider ? [slider, input] : [input]), valueNote);
  let current = o.value;
  let expr: string | null = o.expr ?? null;
  const showExpr = (): void => {
    shell.el.classList.toggle('has-expr', expr !== null);
    valueNote.hidden = expr === null;
    valueNote.textContent = expr === null ? '' : `= ${formatNumber(current)}`;
    input.title = expr === null ? '' : `${o.label} is the expression ${expr}; type a number to replace it`;
    if (document.activeElement !== input) input.value = expr === null ? formatNumber(current) : `=${expr}`;
  };
  showExpr();
  // The value when the person started typing: an entry that does not parse whole, or that the
  // document refuses, puts this back, so a rejected entry leaves the document as it was.
  let committed = o.value;
  input.addEventListener('focus', () => { committed = current; });

  const propose = (v: number, fromText: boolean): string | null => {
    const problem = (fromText || !o.onDrag ? o.onInput : o.onDrag)(v);
    shell.showError(problem);
    if (problem === null) {
      current = v;
      if (!fromText) input.value = formatNumber(v);
      if (slider && fromText) slider.value = String(v);
    }
    return problem;
  };
  const refuse = (message: string): void => {
    if (current !== committed) propose(committed, true);
    shell.showError(message);
  };
  input.addEventListener('input', () => {
    if (typedExpression(input.value, o.onExpression, shell.showError)) return;
    const r = evaluateExpression(input.value);
    if (!r.ok) refuse(`"${input.value}" is not a number (${r.error})`);
    else if (!Number.isFinite(r.value)) refuse(`"${input.value}" is not a finite number`);
    else {
      const problem = propose(r.value, true);
      if (problem !== null) refuse(problem);
    }
  });
  input.addEventListener('change', () => o.onCommit());
  input.addEventListener('blur', () => {
    if (shell.el.classList.contains('invalid')) return;
    input.value = expr === null ? formatNumber(current) : `=${expr}`;
  });
  input.addEventListener('keydown', (e) => {
    if (e.key === 'ArrowUp' || e.key === 'ArrowDown') {
      e.preventDefault();
      const step = (o.step ?? 0.01) * (e.shiftKey ? 10 : 1);
      propose(current + (e.key === 'ArrowUp' ? step : -step), false);
      o.onCommit();
    }
  });
  slider?.addEventListener('input', () => propose(Number(slider.value), false));
  slider?.addEventListener('change', () => o.onCommit());

  // Drag the label sideways to scrub the value.
  shell.labelEl.classList.add('scrub');
  shell.labelEl.addEventListener('pointerdown', (e) => {
    const startX = e.clientX;
    const start = current;
    const step = o.step ?? 0.01;
    shell.labelEl.setPointerCapture(e.pointerId);
    const move = (ev: PointerEvent) => propose(Number((start + Math.round((ev.clientX - startX) / 2) * step).toFixed(6)), false);
    const up = () => {
      shell.labelEl.removeEventListener('pointermove', move);
      shell.labelEl.removeEventListener('pointerup', up);
      o.onCommit();
    };
    shell.labelEl.addEventListener('pointermove', move);
    shell.labelEl.addEventListener('pointerup', up);
  });

  return {
    element: shell.el,
    update(v, e) {
      current = v;
      if (e !== undefined) expr = e;
      if (slider) slider.value = String(v);
      showExpr();
      if (!shell.el.classList.contains('invalid') || document.activeElement !== input) shell.showError(null);
    },
  };
}

interface Vec3Options {
  readonly label: string;
  readonly value: readonly number[];
  readonly step?: number;
  readonly help?: string;
  readonly onInput: Accept<[number, number, number]>;
  readonly onCommit: () => void;
  /** Each component's expression, and what typing `=...` into component i does. */
  readonly exprs?: readonly (string | null)[];
  readonly onExpression?: (component: number, text: string) => string | null;
}

/** Three numbers that can each show an expression. */
export interface Vec3Field extends Field<readonly number[]> {
  update(value: readonly number[], exprs?: readonly (string | null)[]): void;
}

/** Three number inputs (x, y, z) in one row. */
export function vec3Field(o: Vec3Options): Vec3Field {
  const id = nextDomId('vec');
  let current = [...o.value] as [number, number, number];
  const inputs = ['x', 'y', 'z'].map((axis, i) => h('input', {
    id: i === 0 ? id : undefined, type: 'text', inputmode: 'decimal', class: 'number vec', value: formatNumber(current[i]!),
    'aria-label': `${o.label} ${axis}`, spellcheck: 'false',
  }));
  const note = h('div', { class: 'expr-value vec-note', hidden: true });
  const shell = fieldShell(o.label, id, o.help, false, ...inputs);
  shell.el.append(note);
  let exprs: (string | null)[] = [...(o.exprs ?? [null, null, null])];
  const showExprs = (): void => {
    const any = exprs.some((e) => e !== null);
    shell.el.classList.toggle('has-expr', any);
    note.hidden = !any;
    note.textContent = exprs.map((e, i) => (e === null ? '' : `${'xyz'[i]} = ${e} = ${formatNumber(current[i]!)}`)).filter(Boolean).join(' · ');
    inputs.forEach((input, i) => {
      input.classList.toggle('expr', exprs[i] !== null);
      if (document.activeElement !== input) input.value = exprs[i] === null ? formatNumber(current[i]!) : `=${exprs[i]}`;
    });
  };
  showExprs();
  // As in numberField: a refused entry puts back the value from before the person started typing.
  let committed = current;
  const refuse = (message: string): void => {
    if (current.some((c, k) => c !== committed[k]) && o.onInput(committed) === null) current = committed;
    shell.showError(message);
  };
  inputs.forEach((input, i) => {
    input.addEventListener('focus', () => { committed = [...current] as [number, number, number]; });
    input.addEventListener('input', () => {
      if (typedExpression(input.value, o.onExpression && ((text) => o.onExpression!(i, text)), shell.showError)) return;
      const r = evaluateExpression(input.value);
      if (!r.ok || !Number.isFinite(r.value)) {
        refuse(`"${input.value}" is not ${r.ok ? 'a finite number' : 'a number'}`);
        return;
      }
      const next = [...current] as [number, number, number];
      next[i] = r.value;
      const problem = o.onInput(next);
      if (problem === null) {
        current = next;
        shell.showError(null);
      } else refuse(problem);
    });
    input.addEventListener('change', () => o.onCommit());
    input.addEventListener('blur', () => {
      if (!shell.el.classList.contains('invalid')) input.value = exprs[i] === null ? formatNumber(current[i]!) : `=${exprs[i]}`;
    });
  });
  return {
    element: shell.el,
    update(v, e) {
      current = [...v] as [number, number, number];
      if (e !== undefined) exprs = [...e];
      showExprs();
      shell.showError(null);
    },
  };
}

const toHex = (c: number) => Math.round(Math.max(0, Math.min(1, c)) * 255).toString(16).padStart(2, '0');
// Colours are stored linear; the picker shows them as the display (gamma 2.2) sees them.
const linearToHex = (rgb: readonly number[]) => `#${rgb.map((c) => toHex(c ** (1 / 2.2))).join('')}`;
const hexToLinear = (hex: string): [number, number, number] =>
  [1, 3, 5].map((i) => Number(((parseInt(hex.slice(i, i + 2), 16) / 255) ** 2.2).toFixed(4))) as [number, number, number];

export function colorField(o: { label: string; value: readonly number[]; onInput: Accept<[number, number, number]>; onCommit: () => void }): Field<readonly number[]> {
  const id = nextDomId('col');
  const input = h('input', { id, type: 'color', value: linearToHex(o.value) });
  const shell = fieldShell(o.label, id, undefined, false, input);
  input.addEventListener('input', () => shell.showError(o.onInput(hexToLinear(input.value))));
  input.addEventListener('change', () => o.onCommit());
  return {
    element: shell.el,
    update(v) {
      if (document.activeElement !== input) input.value = linearToHex(v);
    },
  };
}

export function selectField(o: {
  label: string; value: string; options: readonly { value: string; label: string }[]; structural?: boolean; help?: string;
  onChange: (v: string) => string | null;
}): Field<string> {
  const id = nextDomId('sel');
  const select = h('select', { id }, ...o.options.map((opt) => h('option', { value: opt.value, selected: opt.value === o.value }, opt.label)));
  const shell = fieldShell(o.label, id, o.help, o.structural ?? true, select);
  select.addEventListener('change', () => shell.showError(o.onChange(select.value)));
  return {
    element: shell.el,
    update(v) {
      select.value = v;
    },
  };
}

/**
 * A string parameter (a text's characters): every keystroke is an input (the
 * viewport follows as the person types), leaving the field commits. With
 * `multiline`, Enter starts a new line; without, it commits.
 */
export function textAreaField(o: {
  label: string; value: string; help?: string; multiline: boolean; maxLength: number;
  onInput: (v: string) => string | null; onCommit: () => void;
}): Field<string> {
  const id = nextDomId('str');
  const area = h('textarea', { id, rows: String(o.multiline ? 3 : 1), spellcheck: 'false', class: 'string-field' });
  area.value = o.value;
  const count = h('div', { class: 'field-note' });
  const showCount = () => { count.textContent = `${[...area.value].length} / ${o.maxLength}`; };
  showCount();
  const shell = fieldShell(o.label, id, o.help, false, area, count);
  area.addEventListener('input', () => { showCount(); shell.showError(o.onInput(area.value)); });
  area.addEventListener('change', () => o.onCommit());
  area.addEventListener('keydown', (e) => {
    e.stopPropagation();
    if (e.key === 'Enter' && !o.multiline) { e.preventDefault(); area.blur(); }
  });
  return {
    element: shell.el,
    update(v) {
      if (document.activeElement !== area) { area.value = v; showCount(); }
    },
  };
}

export function textField(o: { label: string; value: string; onChange: (v: string) => string | null }): Field<string> {
  const id = nextDomId('txt');
  const input = h('input', { id, type: 'text', value: o.value, spellcheck: 'false' });
  const shell = fieldShell(o.label, id, undefined, false, input);
  input.addEventListener('change', () => shell.showError(o.onChange(input.value)));
  return {
    element: shell.el,
    update(v) {
      if (document.activeElement !== input) input.value = v;
    },
  };
}

export function checkField(o: { label: string; value: boolean; help?: string; onChange: (v: boolean) => string | null }): Field<boolean> {
  const id = nextDomId('chk');
  const input = h('input', { id, type: 'checkbox' }) as HTMLInputElement;
  input.checked = o.value;
  const shell = fieldShell(o.label, id, o.help, false, input);
  input.addEventListener('change', () => shell.showError(o.onChange(input.checked)));
  return {
    element: shell.el,
    update(v) {
      input.checked = v;
    },
  };
}
