/**
 * `--out` never destroys a file (issue 15, item 5): not the input scene, not
 * another scene without --force, and not the previous output when the command
 * fails or is interrupted.
 */
import { spawn } from 'node:child_process';
import {
  link,
  mkdir,
  mkdtemp,
  readdir,
  readFile,
  rm,
  stat,
  symlink,
  writeFile,
} from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { BIN, GRASS_SCENE, runCliIn, type CliRun } from './support/runCli.ts';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const SCENE = GRASS_SCENE;
const SCENE_TEXT = JSON.stringify(SCENE, null, 2);

type Run = CliRun;
const run = (args: string[]): Promise<Run> => runCliIn(dir, args);

function expectRefused(r: Run, pattern: RegExp): void {
  expect(r.code, r.stderr).toBe(1);
  expect(r.stderr).toMatch(pattern);
  expect(r.stderr.trim().split('\n')).toHaveLength(1);
}

/** The temporary files of unfinished writes (`.NAME.xxxxxxxx.tmp`). */
async function temps(folder = dir): Promise<string[]> {
  return (await readdir(folder)).filter((f) => f.endsWith('.tmp'));
}

let dir = '';
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'eb-outputs-'));
  await writeFile(join(dir, 'scene.json'), SCENE_TEXT);
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

describe('--out is never the input', () => {
  it('refuses the input file however it is named, and leaves the scene as it was', async () => {
    await symlink('scene.json', join(dir, 'alias.json'));
    await link(join(dir, 'scene.json'), join(dir, 'hardlink.json'));
    const runs = await Promise.all([
      run(['simulate', 'scene.json', '--frames', '3', '--out', 'scene.json']),
      run(['render', 'scene.json', '--frames', '3', '--out', 'scene.json']),
      run(['render', 'scene.json', '--frames', '3', '--out', join(dir, 'scene.json')]),
      run(['render', 'alias.json', '--frames', '3', '--out', 'scene.json']),
      run(['simulate', 'scene.json', '--frames', '3', '--out', 'hardlink.json']),
      // --force overwrites other scenes, never the input.
      run(['render', 'scene.json', '--frames', '3', '--out', 'alias.json', '--force']),
    ]);
    for (const r of runs)
      expectRefused(r, /^--out \S+: is the input file .*Choose another name\n$/);
    expect(await readFile(join(dir, 'scene.json'), 'utf8')).toBe(SCENE_TEXT);
    expect((await stat(join(dir, 'alias.json'))).isFile()).toBe(true);
    expect(await temps()).toEqual([]);
  });
});

describe('--out over another scene file', () => {
  it('is refused without --force, and overwritten with it', async () => {
    await writeFile(join(dir, 'other.json'), SCENE_TEXT);
    const refused = await Promise.all([
      run(['render', 'scene.json', '--frames', '3', '--out', 'other.json']),
      run(['simulate', 'scene.json', '--frames', '3', '--out', 'other.json']),
    ]);
    for (const r of refused)
      expectRefused(r, /^--out other\.json: is an Energy Brushes scene.*--force/);
    expect(await readFile(join(dir, 'other.json'), 'utf8')).toBe(SCENE_TEXT);

    const forced = await run([
      'render',
      'scene.json',
      '--frames',
      '3',
      '--out',
      'other.json',
      '--force',
    ]);
    expect(forced.code, forced.stderr).toBe(0);
    const lottie = JSON.parse(await readFile(join(dir, 'other.json'), 'utf8'));
    expect(lottie).toMatchObject({ op: 3, w: 160 });
    expect(lottie.format).toBeUndefined();
  });

  it('checks the frames a PNG sequence would replace, and only those', async () => {
    await mkdir(join(dir, 'seq'));
    await writeFile(join(dir, 'seq', 'frame-0001.png'), SCENE_TEXT);
    const [scene, input, beyond] = await Promise.all([
      run(['render', 'scene.json', '--frames', '3', '--out', 'seq/']),
      run(['render', 'seq/frame-0001.png', '--frames', '3', '--out', 'seq/', '--force']),
      run(['render', 'scene.json', '--frames', '1', '--out', 'seq/']),
    ]);
    expectRefused(scene, /^--out seq\/frame-0001\.png: is an Energy Brushes scene/);
    expectRefused(input, /^--out seq\/: is the input file seq\/frame-0001\.png/);
    expect(beyond.code, beyond.stderr).toBe(0);
    expect(await readFile(join(dir, 'seq', 'frame-0001.png'), 'utf8')).toBe(SCENE_TEXT);
    expect((await readdir(join(dir, 'seq'))).sort()).toEqual(['frame-0000.png', 'frame-0001.png']);
  });

  it('overwrites files that are not scenes without asking, through a symlink too', async () => {
    await writeFile(join(dir, 'notes.json'), '{"format": "something else"}');
    await symlink('notes.json', join(dir, 'notes-link.json'));
    const r = await run(['simulate', 'scene.json', '--frames', '2', '--out', 'notes-link.json']);
    expect(r.code, r.stderr).toBe(0);
    // The link survives, pointing at the new trace.
    expect((await stat(join(dir, 'notes-link.json'))).isFile()).toBe(true);
    expect(JSON.parse(await readFile(join(dir, 'notes.json'), 'utf8')).frames).toHaveLength(3);
    expect(await temps()).toEqual([]);
  });
});

describe('an interrupted simulate leaves the old trace whole', () => {
  /**
   * Starts a long simulate over trace.json, waits until `ready` holds (polling the
   * folder: the state asserted, never a fixed time), sends `signal`, and returns
   * how the process ended.
   */
  async function interrupt(
    signal: NodeJS.Signals,
    ready: () => Promise<boolean>,
  ): Promise<{ signal: NodeJS.Signals | null; code: number | null; stderr: string }> {
    const child = spawn(process.execPath, [BIN, ...LONG], { cwd: dir });
    let stderr = '';
    child.stderr.on('data', (c) => (stderr += c));
    const ended = new Promise<{ signal: NodeJS.Signals | null; code: number | null }>((resolve) =>
      child.on('exit', (code, sig) => resolve({ code, signal: sig })),
    );
    let exited = false;
    void ended.then(() => (exited = true));
    while (!exited && !(await ready())) await new Promise((r) => setTimeout(r, 2));
    expect(exited, `the command ended before the moment to interrupt it: ${stderr}`).toBe(false);
    child.kill(signal);
    return { ...(await ended), stderr };
  }

  const LONG = ['simulate', 'scene.json', '--frames', '100000', '--out', 'trace.json'];
  let old: Buffer;
  beforeAll(async () => {
    const r = await run(['simulate', 'scene.json', '--frames', '5', '--out', 'trace.json']);
    expect(r.code, r.stderr).toBe(0);
    old = await readFile(join(dir, 'trace.json'));
  });

  const sizeOfTemp = async (): Promise<number> => {
    const [temp] = await temps();
    return temp ? ((await stat(join(dir, temp)).catch(() => null))?.size ?? 0) : -1;
  };

  const moments: [string, NodeJS.Signals, () => Promise<boolean>][] = [
    ['as soon as the temporary file appears', 'SIGINT', async () => (await sizeOfTemp()) >= 0],
    ['after the first frames are written', 'SIGINT', async () => (await sizeOfTemp()) > 4096],
    ['deep into the run', 'SIGINT', async () => (await sizeOfTemp()) > 2 << 20],
    ['midway', 'SIGTERM', async () => (await sizeOfTemp()) > 64 << 10],
  ];
  for (const [when, signal, ready] of moments) {
    it(`${signal} ${when}`, async () => {
      const ended = await interrupt(signal, ready);
      expect(ended.signal, ended.stderr).toBe(signal);
      expect((await readFile(join(dir, 'trace.json'))).equals(old)).toBe(true);
      expect(await temps()).toEqual([]);
    });
  }
});

describe('a failed command leaves the old output whole', () => {
  it('a render whose texture does not decode keeps the previous PNG and leaves no temporary file', async () => {
    const good = await run(['render', 'scene.json', '--frames', '2', '--out', 'last.png']);
    expect(good.code, good.stderr).toBe(0);
    const before = await readFile(join(dir, 'last.png'));
    const scene = structuredClone(SCENE) as unknown as { layers: { strokes: unknown[] }[] };
    scene.layers[0].strokes.push({
      id: 'flag',
      points: [
        [20, 20],
        [60, 20],
        [60, 50],
      ],
      closed: true,
      color: '#000000',
      width: 1,
      texture: { image: 'data:image/png;base64,bm90IGFuIGltYWdl', x: 0, y: 0, width: 4, height: 4 },
    });
    await writeFile(join(dir, 'badtexture.json'), JSON.stringify(scene));
    for (const out of ['last.png', 'anim.json']) {
      if (out === 'anim.json') await writeFile(join(dir, out), '{"v":"old"}');
      const kept = await readFile(join(dir, out));
      const r = await run(['render', 'badtexture.json', '--frames', '2', '--out', out]);
      expect(r.code, r.stderr).toBe(1);
      expect(r.stderr).toMatch(/layers\[0\]\.strokes\[1\]\.texture\.image/);
      expect((await readFile(join(dir, out))).equals(kept)).toBe(true);
    }
    expect((await readFile(join(dir, 'last.png'))).equals(before)).toBe(true);
    expect(await temps()).toEqual([]);
  });

  it('a full disk is a user error that names the path, not an internal error', async () => {
    const r = await run(['simulate', 'scene.json', '--frames', '3', '--out', '/dev/full']);
    expectRefused(r, /^\/dev\/full: no space left on the device\n$/);
  });

  it('an output below a file is a user error that names the path', async () => {
    const r = await run(['simulate', 'scene.json', '--frames', '3', '--out', 'scene.json/t.json']);
    expectRefused(r, /^scene\.json\/t\.json: a part of the path is not a folder\n$/);
  });
});
