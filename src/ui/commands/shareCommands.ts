/**
 * Handing a scene to another tool or person: shader code as a download, a
 * link that opens the scene. Both read the whole document (components and
 * parameters included), never the lens the editor shows.
 */
import { exportShader, ExportRefused, type ExportedShader, type ExportTarget } from '../../codegen/index.ts';
import { shareFragment } from '../../scene/index.ts';
import { downloadText } from '../dom.ts';
import type { Store } from '../pipeline/store.ts';

/** Downloads the scene as shader code for `target`. */
export function downloadShader(store: Store, target: ExportTarget): void {
  let e: ExportedShader;
  try {
    e = exportShader(store.fullDoc, target);
  } catch (err) {
    if (!(err instanceof ExportRefused)) throw err;
    store.say({ kind: 'error', text: `Export: ${err.message}` });
    return;
  }
  downloadText(e.fileName, e.text, 'text/plain');
  // Imported meshes: their grid atlas goes beside the shader (docs/import.md).
  if (e.atlas) downloadText(e.atlas.fileName, e.atlas.bytes, 'application/octet-stream');
  store.say({ kind: 'info', text: `Exported ${e.fileName}${e.atlas ? ` and its grid atlas ${e.atlas.fileName} (${e.atlas.size.join(' × ')})` : ''}` });
}

/** Puts a link that opens the scene on the clipboard; returns it, or null where the scene is too large for one. */
export async function copyShareLink(store: Store): Promise<string | null> {
  const r = shareFragment(store.fullDoc);
  if (!r.ok) {
    store.say({ kind: 'error', text: r.error });
    return null;
  }
  const url = `${location.origin}${location.pathname}${r.fragment}`;
  try {
    await navigator.clipboard.writeText(url);
    store.say({ kind: 'info', text: `Link copied (${url.length.toLocaleString('en')} characters)` });
  } catch {
    // No clipboard permission (an embed, an insecure origin): offer the link to copy by hand.
    window.prompt('Copy this link to share the scene:', url);
  }
  return url;
}
