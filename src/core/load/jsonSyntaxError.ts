import { printable } from '../format/printable.ts';

/** Where JSON text first breaks the grammar, and how, in words for the user. */
export interface JsonSyntaxError {
  /** UTF-16 offset into the text. */
  offset: number;
  /** 1-based. */
  line: number;
  /** 1-based, in characters from the start of the line. */
  column: number;
  message: string;
}

/**
 * The message for text that JSON.parse refused: `not valid JSON at line 3,
 * column 14: expected ',' or '}', found 'x'`. One line, whatever the file holds:
 * V8's own message quotes the input raw (escape sequences, newlines), so it is
 * used only if the scanner below finds nothing (it is a last resort, escaped).
 */
export function describeJsonError(text: string, error: unknown): string {
  if (looksLikeUtf16(text)) {
    return 'not valid JSON: this file is UTF-16 text; save it as UTF-8';
  }
  const found = findJsonSyntaxError(text);
  if (found)
    return `not valid JSON at line ${found.line}, column ${found.column}: ${found.message}`;
  const raw = error instanceof Error ? error.message : 'syntax error';
  return `not valid JSON: ${printable(raw.length > 200 ? raw.slice(0, 200) + '…' : raw)}`;
}

/**
 * UTF-16 read as UTF-8: every other character of the first ones is NUL (the high
 * bytes of ASCII), after two U+FFFD where the byte-order mark was.
 */
export function looksLikeUtf16(text: string): boolean {
  const head = text.slice(0, 200);
  if (head.length < 2) return false;
  let nuls = 0;
  for (let i = 0; i < head.length; i++) if (head.charCodeAt(i) === 0) nuls++;
  return nuls >= head.length / 4 || (head.startsWith('\ufffd\ufffd') && nuls > 0);
}

const NUMBER = /-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/y;
const HEX4 = /[0-9a-fA-F]{4}/y;

/**
 * The first syntax error of JSON text (RFC 8259), or null if it is valid JSON.
 * Iterative, with an explicit stack, so deep nesting cannot overflow it.
 */
export function findJsonSyntaxError(text: string): JsonSyntaxError | null {
  const n = text.length;
  // A byte-order mark is allowed: parseSceneText drops it before JSON.parse.
  let i = text.charCodeAt(0) === 0xfeff ? 1 : 0;
  /** The closing bracket of each open container, innermost last. */
  const closers: string[] = [];
  let mode: 'value' | 'key' | 'after' = 'value';
  const fail = (offset: number, message: string): JsonSyntaxError => ({
    offset,
    ...lineColumn(text, offset),
    message,
  });
  const skipSpace = () => {
    while (i < n) {
      const c = text.charCodeAt(i);
      if (c !== 0x20 && c !== 0x0a && c !== 0x0d && c !== 0x09) break;
      i++;
    }
  };
  const inside = () =>
    closers.length === 0
      ? ''
      : closers[closers.length - 1] === '}'
        ? ' inside an object'
        : ' inside an array';
  /** Reads a string starting at its opening quote; returns an error or null. */
  const string = (): JsonSyntaxError | null => {
    const start = i++;
    while (i < n) {
      const c = text.charCodeAt(i);
      if (c === 0x22) {
        i++;
        return null;
      }
      if (c < 0x20) {
        return fail(
          i,
          `${describeAt(text, i)} inside a string (write it as an escape: \\n, \\t, \\u00XX)`,
        );
      }
      if (c === 0x5c) {
        const e = text[i + 1];
        if (e === 'u') {
          HEX4.lastIndex = i + 2;
          if (!HEX4.test(text)) return fail(i, 'a \\u escape needs 4 hexadecimal digits');
          i += 6;
        } else if (e !== undefined && '"\\/bfnrt'.includes(e)) {
          i += 2;
        } else {
          return fail(i, `unknown escape \\${e === undefined ? '' : describeChar(e)} in a string`);
        }
        continue;
      }
      i++;
    }
    return fail(start, 'a string that never ends (its closing " is missing)');
  };

  for (;;) {
    skipSpace();
    if (mode === 'value') {
      if (i >= n) return fail(i, `the file ends where a value was expected${inside()}`);
      const c = text[i];
      if (c === '{' || c === '[') {
        closers.push(c === '{' ? '}' : ']');
        i++;
        skipSpace();
        if (text[i] === closers[closers.length - 1]) {
          closers.pop();
          i++;
          mode = 'after';
        } else {
          mode = c === '{' ? 'key' : 'value';
        }
        continue;
      }
      if (c === '"') {
        const e = string();
        if (e) return e;
        mode = 'after';
        continue;
      }
      NUMBER.lastIndex = i;
      if (NUMBER.test(text)) {
        i = NUMBER.lastIndex;
        mode = 'after';
        continue;
      }
      const word = ['true', 'false', 'null'].find((w) => text.startsWith(w, i));
      if (word) {
        i += word.length;
        mode = 'after';
        continue;
      }
      return fail(i, `${describeAt(text, i)} where a value was expected`);
    }
    if (mode === 'key') {
      if (i >= n) return fail(i, 'the file ends inside an object (a property name was expected)');
      if (text[i] !== '"') {
        return fail(i, `expected a property name in double quotes, found ${describeAt(text, i)}`);
      }
      const e = string();
      if (e) return e;
      skipSpace();
      if (text[i] !== ':') {
        return fail(
          i,
          i >= n
            ? "the file ends after a property name (':' was expected)"
            : `expected ':' after the property name, found ${describeAt(text, i)}`,
        );
      }
      i++;
      mode = 'value';
      continue;
    }
    // After a value: the end of the text, or a comma or the closer of its container.
    if (closers.length === 0) {
      return i < n ? fail(i, `${describeAt(text, i)} after the end of the JSON value`) : null;
    }
    const closer = closers[closers.length - 1];
    if (i >= n) return fail(i, `the file ends${inside()} (its closing '${closer}' is missing)`);
    const c = text[i];
    if (c === ',') {
      i++;
      skipSpace();
      if (text[i] === closer)
        return fail(i, `'${closer}' after a comma (JSON allows no trailing comma)`);
      mode = closer === '}' ? 'key' : 'value';
    } else if (c === closer) {
      closers.pop();
      i++;
    } else {
      return fail(i, `expected ',' or '${closer}', found ${describeAt(text, i)}`);
    }
  }
}

function lineColumn(text: string, offset: number): { line: number; column: number } {
  let line = 1;
  let lineStart = 0;
  for (let i = text.indexOf('\n'); i !== -1 && i < offset; i = text.indexOf('\n', i + 1)) {
    line++;
    lineStart = i + 1;
  }
  return { line, column: offset - lineStart + 1 };
}

/** The character at i (a whole code point), quoted and made printable. */
function describeAt(text: string, i: number): string {
  const code = text.codePointAt(i);
  return code === undefined ? 'the end of the file' : describeChar(String.fromCodePoint(code));
}

function describeChar(c: string): string {
  const shown = printable(c);
  return shown === c ? `'${c}'` : `the character ${shown}`;
}
