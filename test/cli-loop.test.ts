import { execFile } from 'node:child_process';
import { mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readGif } from './readGif.ts';

const BIN = fileURLToPath(new URL('../bin/energy-brushes.mjs', import.meta.url));
const EXAMPLES = fileURLToPath(new URL('../examples/', import.meta.url));

let dir = '';
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'eb-cli-loop-'));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

function run(args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], { cwd: dir }, (error, stdout, stderr) => {
      resolve({ code: error ? Number(error.code ?? 1) : 0, stdout, stderr });
    });
  });
}

/** The two figures `render --loop` prints: the seam and the mean frame-to-frame step. */
function loopFigures(stderr: string): { jump: number; meanStep: number } {
  const m = /loop jump ([\d.]+) px \(last → first\); frame to frame ([\d.]+) px mean/.exec(stderr);
  if (!m) throw new Error(`no loop figures in:\n${stderr}`);
  return { jump: Number(m[1]), meanStep: Number(m[2]) };
}

describe('energy-brushes render --loop', () => {
  it('writes whole periods after a warm-up and prints a seam no larger than a typical step', async () => {
    // water: brushes every 36, 12, 12 and 10 frames, three of them gusting (a 540-frame
    // cycle), so a 540-frame period (9 s at 60 fps).
    const r = await run([
      'render',
      join(EXAMPLES, 'water.json'),
      '--out',
      'water.gif',
      '--scale',
      '0.2',
      '--loop',
    ]);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(
      /loop: 540 frames \(9 s\) = 1 × period 540 \(LCM of 540, 36, 12, 12, 10\) after a \d+-frame warm-up/,
    );
    const { jump, meanStep } = loopFigures(r.stderr);
    expect(meanStep).toBeGreaterThan(0);
    expect(jump).toBeLessThanOrEqual(meanStep);
    // The GIF keeps every 2nd frame (60 fps > 50): 270 frames, at a fifth of 800×600.
    const gif = readGif(await readFile(join(dir, 'water.gif')));
    expect(gif).toMatchObject({ frames: 270, width: 160, height: 120, loops: true });
  });

  it('rounds --frames up to whole periods, and a PNG sequence gets every frame', async () => {
    const r = await run([
      'render',
      join(EXAMPLES, 'water.json'),
      '--out',
      'seq/',
      '--scale',
      '0.1',
      '--frames',
      '130',
      '--loop',
    ]);
    expect(r.code, r.stderr).toBe(0);
    // The water's brushes gust: their swells repeat every 9 s (540 frames).
    expect(r.stderr).toMatch(/loop: 540 frames \(9 s\) = 1 × period 540/);
    expect((await readdir(join(dir, 'seq'))).length).toBe(540);
  });

  it('starts after the warm-up: the first frame of a loop is not the document as drawn', async () => {
    const plain = await run([
      'render',
      join(EXAMPLES, 'water.json'),
      '--out',
      'plain/',
      '--scale',
      '0.1',
      '--frames',
      '1',
    ]);
    const loop = await run([
      'render',
      join(EXAMPLES, 'water.json'),
      '--out',
      'loop/',
      '--scale',
      '0.1',
      '--loop',
    ]);
    expect(plain.code, plain.stderr).toBe(0);
    expect(loop.code, loop.stderr).toBe(0);
    const a = await readFile(join(dir, 'plain', 'frame-0000.png'));
    const b = await readFile(join(dir, 'loop', 'frame-0000.png'));
    expect(a.equals(b)).toBe(false);
  });

  it('is refused by commands other than render', async () => {
    const r = await run(['simulate', join(EXAMPLES, 'water.json'), '--frames', '2', '--loop']);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/energy-brushes simulate: no option --loop/);
  });
});
