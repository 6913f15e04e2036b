/**
 * The fonts a `text` node may name: three open fonts (SIL OFL 1.1) shipped
 * in `public/fonts/` with their licences, precached for offline use. They
 * are read with opentype.js, loaded on first use (the parser is its own
 * chunk), and kept for the session. Reading the bytes is the host's part
 * (`FontReader`): the editor and the viewer fetch them, the CLI and the
 * tests read the files.
 */
import type { Font } from 'opentype.js';

export interface FontInfo {
  readonly label: string;
  /** The file in public/fonts/. */
  readonly file: string;
}

export const FONTS = {
  sans: { label: 'Sans (Atkinson Hyperlegible)', file: 'AtkinsonHyperlegible-Regular.ttf' },
  serif: { label: 'Serif (Lora)', file: 'Lora-Regular.ttf' },
  mono: { label: 'Mono (JetBrains Mono)', file: 'JetBrainsMono-Regular.ttf' },
} as const satisfies Record<string, FontInfo>;

export type FontName = keyof typeof FONTS;
export const FONT_NAMES = Object.keys(FONTS) as FontName[];
export const isFontName = (s: unknown): s is FontName => typeof s === 'string' && Object.hasOwn(FONTS, s);

/** Reads a font file's bytes by its name in public/fonts/. */
export type FontReader = (file: string) => Promise<ArrayBuffer>;

const loaded = new Map<FontName, Font>();
const loading = new Map<FontName, Promise<Font>>();
const listeners = new Set<(name: FontName) => void>();

/** A loaded font, or undefined while it is not (a layout then waits: `TextLayout.pending`). */
export const fontOf = (name: FontName): Font | undefined => loaded.get(name);

/** Calls `fn` whenever a font finishes loading (the editor repacks its text then); returns the unsubscribe. */
export function onFontLoaded(fn: (name: FontName) => void): () => void {
  listeners.add(fn);
  return () => listeners.delete(fn);
}

export class FontError extends Error {
  override readonly name = 'FontError';
}

/** Takes a font parsed by the host (Node reads and parses synchronously: src/cli/fonts.ts). */
export function registerFont(name: FontName, font: Font): void {
  if (loaded.has(name)) return;
  loaded.set(name, font);
  for (const fn of listeners) fn(name);
}

/** Loads a font once (later calls share the first); throws FontError with the file's name when it cannot be read or parsed. */
export function loadFont(name: FontName, read: FontReader): Promise<Font> {
  const have = loaded.get(name);
  if (have) return Promise.resolve(have);
  let p = loading.get(name);
  if (!p) {
    const file = FONTS[name].file;
    p = (async () => {
      const [{ default: opentype }, bytes] = await Promise.all([import('opentype.js'), read(file)]);
      let font: Font;
      try {
        font = opentype.parse(bytes);
      } catch (e) {
        throw new FontError(`the font ${file} could not be read (${(e as Error).message})`);
      }
      loaded.set(name, font);
      for (const fn of listeners) fn(name);
      return font;
    })();
    // A failed load may be tried again (a network that came back).
    p.catch(() => { if (loading.get(name) === p) loading.delete(name); });
    loading.set(name, p);
  }
  return p;
}

/** Loads every font in `names`. */
export async function loadFonts(names: Iterable<FontName>, read: FontReader): Promise<void> {
  await Promise.all([...new Set(names)].map((n) => loadFont(n, read)));
}
