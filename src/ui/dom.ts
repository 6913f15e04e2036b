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
