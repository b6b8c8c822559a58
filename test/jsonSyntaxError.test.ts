/** JSON syntax errors as the loader reports them (issue 15, items 7 and 9). */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  findJsonSyntaxError,
  looksLikeUtf16,
  parseSceneText,
  printable,
} from '../src/core/index.ts';

const EXAMPLE = readFileSync(new URL('../examples/water.json', import.meta.url), 'utf8');

/** A small seeded PRNG (mulberry32), so a failing mutation can be replayed. */
function rng(seed: number): () => number {
  return () => {
    seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const PIECES = [
  '{',
  '}',
  '[',
  ']',
  ',',
  ':',
  '"',
  '\\',
  '-',
  '0',
  '1e',
  '.',
  'x',
  ' ',
  '\n',
  '\u001b[2J',
  '\u0000',
  'true',
  'nul',
  '\u202e',
  '\ud800',
];

/** Text near valid JSON: a few characters deleted, inserted or cut off. */
function mutate(text: string, random: () => number): string {
  let t = text;
  const edits = 1 + Math.floor(random() * 3);
  for (let k = 0; k < edits; k++) {
    const at = Math.floor(random() * t.length);
    const r = random();
    if (r < 0.3) t = t.slice(0, at) + t.slice(at + 1 + Math.floor(random() * 3));
    else if (r < 0.9)
      t = t.slice(0, at) + PIECES[Math.floor(random() * PIECES.length)] + t.slice(at);
    else t = t.slice(0, at);
  }
  return t;
}

function parses(text: string): boolean {
  try {
    JSON.parse(text);
    return true;
  } catch {
    return false;
  }
}

describe('findJsonSyntaxError', () => {
  it('agrees with JSON.parse on 3,000 mutated documents, and its messages are one printable line', () => {
    const random = rng(15);
    const small = JSON.stringify(
      { a: [1, -2.5e3, 'x\\n"y', true, null, { b: {} }], c: [] },
      null,
      1,
    );
    let broken = 0;
    for (let i = 0; i < 3000; i++) {
      const text = mutate(i % 2 ? small : EXAMPLE.slice(0, 3000) + ']}]}', random);
      const error = findJsonSyntaxError(text);
      expect(error === null, JSON.stringify(text)).toBe(parses(text));
      if (!error) continue;
      broken++;
      expect(error.offset).toBeGreaterThanOrEqual(0);
      expect(error.offset).toBeLessThanOrEqual(text.length);
      expect(printable(error.message)).toBe(error.message);
      expect(error.message).not.toMatch(/\n/);
    }
    expect(broken).toBeGreaterThan(1500);
  });

  it('gives the line and column of the error', () => {
    const text = '{\n  "format": "energy-brushes-scene",\n  "version": 1 x\n}';
    expect(findJsonSyntaxError(text)).toMatchObject({
      line: 3,
      column: 16,
      offset: text.indexOf('x'),
    });
    const r = parseSceneText(text);
    expect(r.ok || r.errors[0].message).toBe(
      "not valid JSON at line 3, column 16: expected ',' or '}', found 'x'",
    );
  });

  it('survives nesting far deeper than a call stack', () => {
    const deep = '['.repeat(200_000) + ']'.repeat(199_999);
    expect(findJsonSyntaxError(deep)?.message).toMatch(/ends inside an array/);
  });
});

describe('parseSceneText on hostile and odd text', () => {
  const message = (text: string): string => {
    const r = parseSceneText(text);
    if (r.ok) throw new Error('expected an error');
    expect(r.errors).toHaveLength(1);
    return r.errors[0].message;
  };

  it('never quotes terminal escapes, NUL, C1 or bidi controls raw', () => {
    for (const bad of [
      '\u001b[2J\u001b[1;31m',
      '\u0000',
      '\u009b31m',
      '\u202e',
      '\u0085',
      '\u007f',
    ]) {
      for (const text of [`{"format": ${bad}}`, `{"format": "${bad}"}`, `{"a": 1}${bad}`]) {
        const m = message(text);
        expect(printable(m), JSON.stringify(text)).toBe(m);
        expect(m).toMatch(/^not valid JSON at line \d+, column \d+: |^is /);
      }
    }
  });

  it('names a UTF-16 file as such, with or without its byte-order mark', () => {
    for (const text of [`\ufeff${EXAMPLE}`, EXAMPLE]) {
      for (const encoding of ['utf16le'] as const) {
        const asUtf8 = Buffer.from(text, encoding).toString('utf8');
        expect(looksLikeUtf16(asUtf8)).toBe(true);
        expect(message(asUtf8)).toBe('not valid JSON: this file is UTF-16 text; save it as UTF-8');
      }
    }
    const bigEndian = Buffer.from(`\ufeff${EXAMPLE}`, 'utf16le').swap16().toString('utf8');
    expect(message(bigEndian)).toMatch(/UTF-16.*save it as UTF-8/);
    expect(looksLikeUtf16(EXAMPLE)).toBe(false);
  });
});

describe('printable', () => {
  it('escapes controls, separators, bidi controls and lone surrogates, and nothing else', () => {
    expect(printable('a\u001b[2Jb\u0000c\td\ne\u007f\u0085\u202e\u2066\u2028\ufeff')).toBe(
      'a\\x1b[2Jb\\x00c\\td\\ne\\x7f\\x85\\u202e\\u2066\\u2028\\ufeff',
    );
    expect(printable('\ud800x\udc00')).toBe('\\ud800x\\udc00');
    const fine = 'ümlaut 😀 中文 \\ "quotes" ☃';
    expect(printable(fine)).toBe(fine);
    expect(printable(printable('\u001b'))).toBe('\\x1b');
  });
});
