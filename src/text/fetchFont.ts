/**
 * Font files for a browser: fetched from a folder (the editor's `fonts/`,
 * which the service worker precaches for offline use, or the one beside the
 * viewer script).
 */
import type { FontReader } from './fonts.ts';

/** A FontReader fetching `<folder><file>`. */
export function fontFetcher(folder: string): FontReader {
  return async (file) => {
    const url = new URL(file, folder).href;
    const r = await fetch(url);
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    return r.arrayBuffer();
  };
}
