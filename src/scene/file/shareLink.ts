/**
 * Share links: a whole document, deflated (fflate) and base64url-encoded into
 * the URL fragment (`#scene=...`), so a link opens the scene with no server.
 * Links past `MAX_LINK_CHARS` are refused: chat tools and browsers cut them.
 */
import { walk } from '../tree.ts';
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';
import { formatErrors, parseDocument } from './validate.ts';
import type { SceneDocument } from '../types.ts';
import { documentJson } from './documentJson.ts';

export const SHARE_PREFIX = '#scene=';
/** The longest fragment a share link may have. */
export const MAX_LINK_CHARS = 32_000;

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (const b of bytes) s += String.fromCharCode(b);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/');
  const bin = atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
  return Uint8Array.from(bin, (c) => c.charCodeAt(0));
}

export type ShareResult = { readonly ok: true; readonly fragment: string } | { readonly ok: false; readonly error: string };

const holdsGrid = (doc: SceneDocument): boolean => {
  let found = false;
  walk(doc.root, (n) => { if (n.grid) found = true; });
  return found;
};

/** The `#scene=...` fragment for a document, or why there is none. */
export function shareFragment(doc: SceneDocument): ShareResult {
  const fragment = SHARE_PREFIX + toBase64Url(deflateSync(strToU8(JSON.stringify(documentJson(doc))), { level: 9 }));
  if (fragment.length > MAX_LINK_CHARS) {
    return { ok: false, error: `This scene is too large for a link (${fragment.length.toLocaleString('en')} characters; links hold ${MAX_LINK_CHARS.toLocaleString('en')}${holdsGrid(doc) ? '; its imported meshes\' grids are most of it' : ''}): Save it as a file, or Embed it on a page, instead` };
  }
  return { ok: true, fragment };
}

export type OpenedLink =
  | { readonly ok: true; readonly doc: SceneDocument; readonly notices: readonly string[] }
  | { readonly ok: false; readonly error: string };

/** Reads a `#scene=...` fragment back into a validated document. */
export function openShareFragment(fragment: string): OpenedLink {
  if (!fragment.startsWith(SHARE_PREFIX)) return { ok: false, error: 'This link holds no scene' };
  if (fragment.length > MAX_LINK_CHARS) return { ok: false, error: `This link is longer than ${MAX_LINK_CHARS.toLocaleString('en')} characters and is not opened` };
  let text: string;
  try {
    text = strFromU8(inflateSync(fromBase64Url(fragment.slice(SHARE_PREFIX.length))));
  } catch {
    return { ok: false, error: 'This link\'s scene is damaged (it may have been cut short when it was copied)' };
  }
  const r = parseDocument(text);
  return r.ok ? { ok: true, doc: r.doc, notices: r.notices } : { ok: false, error: `This link's scene is not valid: ${formatErrors(r.errors)}` };
}
