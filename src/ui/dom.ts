/** A tiny element builder; panels are plain DOM. */

type Attrs = Record<string, string | number | boolean | undefined | null>;
type Child = Node | string | null | undefined | false;

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K, attrs: Attrs = {}, ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') el.className = String(v);
    else if (v === true) el.setAttribute(k, '');
    else el.setAttribute(k, String(v));
  }
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

let uid = 0;
/** A unique id for label/field pairs. */
export function nextDomId(prefix: string): string {
  uid += 1;
  return `${prefix}-${uid}`;
}

/** Offers text as a file download (the browser's Save dialog or downloads folder). */
export function downloadText(fileName: string, text: string | Uint8Array, type: string): void {
  const url = URL.createObjectURL(new Blob([text as BlobPart], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = fileName;
  a.click();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** Rounds a dragged value to 1e-4 (a tenth of a millimetre in metres, a ten-thousandth of a degree): no float noise in the document. */
/** A dragged value rounded to what its field shows: lengths to 0.001, angles (step 0.1) to a tenth of a degree. */
export const roundDragged = (v: number, step = 1e-3): number => Number((Math.round(v / step) * step).toFixed(step < 1e-3 ? 4 : step < 0.1 ? 3 : 1)) + 0;

/**
 * Renames in place: `shown` (the name as displayed) becomes a text field.
 * Enter or leaving the field finishes; Esc keeps the name. A new name goes to
 * `commit`, which returns whether it was taken (the caller then redraws);
 * otherwise the name as it was comes back.
 */
export function renameInPlace(shown: Element, o: { value: string; label: string; className: string; commit: (name: string) => boolean }): HTMLInputElement {
  const input = h('input', { type: 'text', class: o.className, value: o.value, 'aria-label': o.label, spellcheck: 'false' }) as HTMLInputElement;
  shown.replaceWith(input);
  input.focus();
  input.select();
  let done = false;
  const finish = (keep: boolean) => {
    if (done) return;
    done = true;
    const name = input.value.trim();
    if (keep && name && name !== o.value && o.commit(name)) return;
    input.replaceWith(shown);
  };
  input.addEventListener('keydown', (k) => {
    k.stopPropagation();
    if (k.key === 'Enter') finish(true);
    if (k.key === 'Escape') { k.preventDefault(); finish(false); }
  });
  input.addEventListener('blur', () => finish(true));
  return input;
}

/** Asks for one file with the browser's picker (a hidden file input); `chosen` gets it, if one is chosen. */
export function pickFile(accept: string, chosen: (file: File) => void): void {
  const input = document.createElement('input');
  input.type = 'file';
  input.accept = accept;
  input.addEventListener('change', () => { const f = input.files?.[0]; if (f) chosen(f); });
  input.click();
}
