/**
 * Font files for a browser: fetched from `fonts/` under a base address (the
 * editor's own, or the viewer script's), which the service worker precaches
 * for offline use.
 */
import type { FontReader } from './fonts.ts';

/** A FontReader fetching `<base>fonts/<file>`. */
export function fontFetcher(base: string): FontReader {
  return async (file) => {
    const url = new URL(`fonts/${file}`, base).href;
    const r = await fetch(url);
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    return r.arrayBuffer();
  };
}
