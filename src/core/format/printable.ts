/**
 * Characters that must not reach a terminal or a message box raw: C0 controls
 * (ESC starts terminal commands, NUL and newlines split or cut lines), DEL, C1
 * controls (U+009B is a one-byte ESC[), the line and paragraph separators, the
 * bidirectional controls (U+202E turns the rest of a line around), the byte-order
 * mark, and halves of surrogate pairs without their other half.
 */
const UNSAFE =
  // Control characters are exactly what this pattern is for.
  // eslint-disable-next-line no-control-regex
  /[\u0000-\u001f\u007f-\u009f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069\ufeff]|[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/g;

const NAMED: Record<string, string> = { '\n': '\\n', '\r': '\\r', '\t': '\\t' };

/**
 * The text with every unsafe character written as an escape (`\x1b`, `\u202e`,
 * `\n`), so a message quoting a user's file stays one plain line. Backslashes are
 * left alone, so escaping twice changes nothing.
 */
export function printable(text: string): string {
  return text.replace(UNSAFE, (c) => {
    const code = c.charCodeAt(0);
    return (
      NAMED[c] ??
      (code < 0x100
        ? `\\x${code.toString(16).padStart(2, '0')}`
        : `\\u${code.toString(16).padStart(4, '0')}`)
    );
  });
}
