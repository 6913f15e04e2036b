/**
 * The inspector's field for a list of points (a curve's or a sweep's path):
 * one row per point with its x, y and z, a button that deletes it, and one
 * that adds a point after the last. Typing is a values edit like any number
 * field's; adding and deleting points is one too (the path is laid out on
 * the CPU), each one undo step.
 */
import { h, nextDomId } from '../dom.ts';
import { evaluateExpression } from '../../scene/index.ts';
import { fieldShell, formatNumber, type Field } from './fields.ts';

type P3 = readonly [number, number, number];

/** The point added after the last: one step on past it, along the last side (or along x). */
export function nextPoint(points: readonly P3[]): P3 {
  const last = points[points.length - 1] ?? [0, 0, 0];
  const before = points[points.length - 2];
  const side = before ? last.map((v, i) => v - before[i]!) : [0, 0, 0];
  const step = Math.hypot(...side) > 1e-9 ? side : [0.25, 0, 0];
  return last.map((v, i) => Number((v + step[i]!).toFixed(4))) as unknown as P3;
}

export function pointsField(o: {
  label: string; value: readonly P3[]; help?: string; minPoints: number; maxPoints: number;
  onInput: (v: readonly P3[]) => string | null; onCommit: () => void;
}): Field<readonly P3[]> {
  const id = nextDomId('pts');
  let current: P3[] = o.value.map((q) => [...q] as unknown as P3);
  const list = h('ol', { class: 'points-list', id });
  const add = h('button', { type: 'button', class: 'points-add', title: 'Add a point after the last (or Alt+click the curve in the viewport)' }, '+ Add point');
  const count = h('div', { class: 'field-note' });
  const shell = fieldShell(o.label, id, o.help, false, list, h('div', { class: 'points-foot' }, add, count));

  /** Sends a new list; on success it is the current one (and committed when `commit`). */
  const send = (next: P3[], commit: boolean): boolean => {
    const problem = o.onInput(next);
    shell.showError(problem);
    if (problem !== null) return false;
    current = next;
    if (commit) o.onCommit();
    return true;
  };

  const render = (): void => {
    const focused = document.activeElement instanceof HTMLInputElement && list.contains(document.activeElement) ? document.activeElement.dataset.at : undefined;
    list.replaceChildren(...current.map((q, i) => {
      const inputs = [0, 1, 2].map((k) => {
        const input = h('input', {
          type: 'text', inputmode: 'decimal', class: 'number vec', value: formatNumber(q[k]!),
          'aria-label': `${o.label} ${i + 1} ${'xyz'[k]}`, spellcheck: 'false', 'data-at': `${i}.${k}`,
        });
        input.addEventListener('input', () => {
          const r = evaluateExpression(input.value);
          if (!r.ok || !Number.isFinite(r.value)) { shell.showError(`"${input.value}" is not ${r.ok ? 'a finite number' : 'a number'}`); return; }
          const next = current.map((p) => [...p] as unknown as P3);
          (next[i] as unknown as number[])[k] = r.value;
          send(next, false);
        });
        input.addEventListener('change', () => o.onCommit());
        input.addEventListener('blur', () => { if (!shell.el.classList.contains('invalid')) input.value = formatNumber(current[i]?.[k] ?? 0); });
        return input;
      });
      const remove = h('button', {
        type: 'button', class: 'points-remove', title: `Delete point ${i + 1}`, 'aria-label': `Delete point ${i + 1}`,
        ...(current.length <= o.minPoints ? { disabled: '' } : {}),
      }, '×');
      remove.addEventListener('click', () => { send(current.filter((_, j) => j !== i), true); render(); });
      return h('li', { class: 'points-row' }, h('span', { class: 'points-index' }, String(i + 1)), ...inputs, remove);
    }));
    count.textContent = `${current.length} / ${o.maxPoints}`;
    add.toggleAttribute('disabled', current.length >= o.maxPoints);
    if (focused) (list.querySelector(`input[data-at="${focused}"]`) as HTMLInputElement | null)?.focus();
  };
  add.addEventListener('click', () => { send([...current, nextPoint(current)], true); render(); });
  render();

  return {
    element: shell.el,
    update(v) {
      const editing = document.activeElement instanceof HTMLInputElement && list.contains(document.activeElement);
      const same = v.length === current.length && v.every((q, i) => q.every((c, k) => c === current[i]![k]));
      if (same) return;
      current = v.map((q) => [...q] as unknown as P3);
      if (!editing || v.length !== list.children.length) render();
    },
  };
}
