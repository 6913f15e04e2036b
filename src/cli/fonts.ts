/**
 * The bundled fonts in Node (the CLI, the tests, the scripts): read from
 * public/fonts/ and parsed synchronously, so that every command can lay out
 * a document's text before it compiles it.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import opentype from 'opentype.js';
import { FONTS, FONT_NAMES, fontOf, registerFont, type FontName } from '../text/fonts.ts';

const dir = fileURLToPath(new URL('../../public/fonts/', import.meta.url));

/** The bytes of a bundled font file. */
export function fontFile(file: string): ArrayBuffer {
  const b = readFileSync(`${dir}${file}`);
  return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength) as ArrayBuffer;
}

/** Loads the named fonts (every bundled one by default) that are not loaded yet. */
export function loadFontsSync(names: Iterable<FontName> = FONT_NAMES): void {
  for (const name of names) {
    if (fontOf(name)) continue;
    registerFont(name, opentype.parse(fontFile(FONTS[name].file)));
  }
}
