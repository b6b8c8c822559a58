/**
 * What the CLI prints about a user's file (issue 15, item 7): one printable line
 * per error, whatever bytes the file holds; and flags bounded so outputs cannot wrap.
 */
import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { runCliIn, type CliRun } from './support/runCli.ts';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readGif } from './readGif.ts';

const SCENE = {
  format: 'energy-brushes-scene',
  version: 1,
  width: 40,
  height: 30,
  fps: 20,
  layers: [
    {
      id: 'l1',
      strokes: [
        {
          id: 's1',
          points: [
            [5, 5],
            [30, 20],
          ],
        },
      ],
    },
  ],
};

type Run = CliRun;
const run = (args: string[]): Promise<Run> => runCliIn(dir, args);

/** C0 but the newline that ends each line, DEL, C1, bidi controls, separators. */
// eslint-disable-next-line no-control-regex
const RAW = /[\u0000-\u0009\u000b-\u001f\u007f-\u009f\u061c\u200e\u200f\u2028-\u202e\u2066-\u2069]/;

/** Exit 1 with exactly `lines` lines on stderr, every one printable. */
function expectPrintableError(r: Run, lines: number): string[] {
  expect(r.code, r.stderr).toBe(1);
  expect(r.stderr.endsWith('\n')).toBe(true);
  const out = r.stderr.slice(0, -1).split('\n');
  expect(out, r.stderr).toHaveLength(lines);
  for (const line of out) expect(line, JSON.stringify(line)).not.toMatch(RAW);
  return out;
}

let dir = '';
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'eb-messages-'));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

describe('messages about a hostile file', () => {
  it('escape terminal commands, NUL, C1 and bidi controls in a JSON syntax error, with line and column', async () => {
    const cases: [string, string, RegExp][] = [
      [
        'esc.json',
        '{"format": \u001b[2J\u001b[1;31mRED',
        /^esc\.json: not valid JSON at line 1, column 12: the character \\x1b /,
      ],
      [
        'nul.json',
        '{\n  "format":\n  \u0000\n}',
        /^nul\.json: not valid JSON at line 3, column 3: the character \\x00 /,
      ],
      [
        'c1.json',
        '{\n\n "a": 1}\u009b2J',
        /^c1\.json: not valid JSON at line 3, column 9: the character \\x9b /,
      ],
      [
        'bidi.json',
        '{"a": "x"\u202e}',
        /^bidi\.json: not valid JSON at line 1, column 10: expected ',' or '}', found the character \\u202e$/,
      ],
      // V8 quotes the text around the error, newlines and all: that was a second line.
      [
        'lines.json',
        '{\n"format": x\n}\n',
        /^lines\.json: not valid JSON at line 2, column 11: 'x' where a value was expected$/,
      ],
      [
        'cut.json',
        '{"format": "energy-brushes-scene", "layers": [',
        /^cut\.json: not valid JSON at line 1, column 47: the file ends /,
      ],
    ];
    for (const [name, text] of cases) await writeFile(join(dir, name), text);
    const runs = await Promise.all(cases.map(([name]) => run(['validate', name])));
    runs.forEach((r, i) => expect(expectPrintableError(r, 1)[0]).toMatch(cases[i][2]));
  });

  it('escape the strings of a valid JSON file quoted in its errors', async () => {
    const bad = structuredClone(SCENE) as Record<string, unknown>;
    bad.format = '\u009b2J\u202eevil\u0085\u007f';
    await writeFile(join(dir, 'format.json'), JSON.stringify(bad));
    const dup = structuredClone(SCENE);
    dup.layers.push({ id: 'l1', strokes: [] });
    dup.layers[0].id = dup.layers[1].id = 'x\u2066\u001b[31m\n';
    await writeFile(join(dir, 'dup.json'), JSON.stringify(dup));
    const [format, dupl, name] = await Promise.all([
      run(['validate', 'format.json']),
      run(['simulate', 'dup.json', '--frames', '1']),
      run(['validate', 'odd\u001b[31m\u202ename.json']),
    ]);
    expect(expectPrintableError(format, 1)[0]).toMatch(
      /^format\.json: format: is "\\x9b2J\\u202eevil\\x85\\x7f": this is not/,
    );
    expect(expectPrintableError(dupl, 1)[0]).toContain('\\u2066');
    expect(expectPrintableError(name, 1)[0]).toBe(
      'odd\\x1b[31m\\u202ename.json: no such file or folder',
    );
  });

  it('names a UTF-16 file as such', async () => {
    const text = JSON.stringify(SCENE, null, 2);
    await writeFile(join(dir, 'le.json'), Buffer.from(`\ufeff${text}`, 'utf16le'));
    await writeFile(join(dir, 'be.json'), Buffer.from(`\ufeff${text}`, 'utf16le').swap16());
    await writeFile(join(dir, 'nobom.json'), Buffer.from(text, 'utf16le'));
    const runs = await Promise.all(
      ['le', 'be', 'nobom'].map((n) => run(['validate', `${n}.json`])),
    );
    runs.forEach((r, i) =>
      expect(expectPrintableError(r, 1)[0]).toBe(
        `${['le', 'be', 'nobom'][i]}.json: not valid JSON: this file is UTF-16 text; save it as UTF-8`,
      ),
    );
  });
});

describe('render --fps', () => {
  it('is refused outside 1 to 240, so GIF delays cannot wrap their 16 bits', async () => {
    await writeFile(join(dir, 'scene.json'), JSON.stringify(SCENE));
    const runs = await Promise.all(
      ['0.001', '0.5', '241', '1e9', 'NaN'].map((fps) =>
        run(['render', 'scene.json', '--out', 'a.gif', '--frames', '2', '--fps', fps]),
      ),
    );
    for (const r of runs) {
      expect(expectPrintableError(r, 1)[0]).toMatch(/^--fps must be a number from 1 to 240, got '/);
    }
    const slow = await run([
      'render',
      'scene.json',
      '--out',
      'slow.gif',
      '--frames',
      '2',
      '--fps',
      '1',
    ]);
    expect(slow.code, slow.stderr).toBe(0);
    expect(readGif(await readFile(join(dir, 'slow.gif'))).delays).toEqual([100, 100]);
  });
});
