/**
 * Comments that cannot end early. Text in a comment often comes from a
 * document (a node's name), so it is data, never code: every printer writes
 * its comments through `commentLines`, which
 *   - splits on every character any of the targets treats as a line break
 *     (LF, VT, FF, CR, NEL, LINE SEPARATOR, PARAGRAPH SEPARATOR), so each
 *     piece gets its own `//`;
 *   - writes control, format (bidi overrides, zero-width marks), surrogate,
 *     private-use and unassigned characters as `<U+XXXX>`, so nothing
 *     invisible or reordering reaches an editor;
 *   - where the target has a preprocessor (GLSL, HLSL), never ends a line with
 *     a backslash (or the trigraph `??/`), which would splice the next line
 *     into the comment.
 */

/** Every line terminator of WGSL, GLSL and HLSL, and the Unicode ones editors honour. */
export const LINE_BREAKS = /\r\n|[\n\v\f\r\u0085\u2028\u2029]/;

const UNSAFE = /[\p{Cc}\p{Cf}\p{Cs}\p{Co}\p{Cn}\p{Zl}\p{Zp}]/gu;

const escapeChar = (c: string): string => `<U+${c.codePointAt(0)!.toString(16).toUpperCase().padStart(4, '0')}>`;

/** The text of a comment as safe lines, without the `//`. */
export function commentLines(text: string, preprocessor: boolean): string[] {
  return text.split(LINE_BREAKS).map((raw) => {
    // A lone surrogate is one code unit that \p{Cs} matches under the u flag.
    let line = raw.replace(UNSAFE, escapeChar).trimEnd();
    if (preprocessor && (line.endsWith('\\') || line.endsWith('??/'))) line += '.';
    return line;
  });
}

/** `// `-prefixed lines for a comment, indented by `pad`. */
export function printComment(text: string, pad: string, preprocessor: boolean): string[] {
  return commentLines(text, preprocessor).map((line) => `${pad}// ${line}`);
}
