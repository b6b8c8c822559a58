/**
 * `render` pipelined on two threads (issue 13 item 3) gives the same bytes as on one:
 * a worker simulates and draws, the main thread encodes (src/cli/renderPipeline.ts).
 */
import { mkdtemp, readdir, readFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PassThrough } from 'node:stream';
import { fileURLToPath } from 'node:url';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { runCli } from '../src/cli/runCli.ts';
import { startRenderWorker } from '../src/cli/renderPipeline.ts';
import { runCliIn } from './support/runCli.ts';

const example = (name: string) =>
  fileURLToPath(new URL(`../examples/${name}.json`, import.meta.url));

let dir = '';
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'eb-threads-'));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

/** The files of `render` with --threads 1 and --threads 2 (the bin, as shipped). */
async function bothWays(args: string[], out: string): Promise<[string, string]> {
  const outs: [string, string] = [join(dir, `one-${out}`), join(dir, `two-${out}`)];
  const runs = await Promise.all(
    [1, 2].map((threads, i) =>
      runCliIn(dir, ['render', ...args, '--out', outs[i], '--threads', String(threads)]),
    ),
  );
  for (const r of runs) expect(r.code, r.stderr).toBe(0);
  expect(runs[1].stderr).not.toMatch(/one thread/);
  // Same lines on stderr (frames written, the loop's seam), but for the file names.
  expect(runs[0].stderr.replaceAll(outs[0], 'OUT')).toBe(runs[1].stderr.replaceAll(outs[1], 'OUT'));
  return outs;
}

describe('render on two threads', () => {
  it('writes the PNG sequence of one thread, textures and all', async () => {
    const [one, two] = await bothWays(
      [example('cloth'), '--frames', '8', '--scale', '0.5'],
      'cloth/',
    );
    const names = (await readdir(one)).sort();
    expect(names).toHaveLength(8);
    expect((await readdir(two)).sort()).toEqual(names);
    for (const name of names) {
      expect(
        Buffer.compare(await readFile(join(one, name)), await readFile(join(two, name))),
        name,
      ).toBe(0);
    }
  });

  it('writes the GIF of one thread, for a loop whose frames are thinned to 50 fps', async () => {
    const [one, two] = await bothWays(
      [example('fire'), '--loop', '--frames', '30', '--scale', '0.25'],
      'fire.gif',
    );
    const a = await readFile(one);
    expect(a.length).toBeGreaterThan(1000);
    expect(Buffer.compare(a, await readFile(two))).toBe(0);
  });

  it('writes the last frame of one thread as a PNG', async () => {
    const [one, two] = await bothWays(
      [example('smoke'), '--frames', '40', '--scale', '0.5'],
      'smoke.png',
    );
    expect(Buffer.compare(await readFile(one), await readFile(two))).toBe(0);
  });

  it('loads its worker from the TypeScript sources in this process too (not only the bin)', async () => {
    const stderr = new PassThrough();
    let text = '';
    stderr.on('data', (d) => (text += d));
    const out = join(dir, 'inprocess.gif');
    const code = await runCli(
      [
        'render',
        example('water'),
        '--out',
        out,
        '--frames',
        '4',
        '--scale',
        '0.25',
        '--threads',
        '2',
      ],
      { stdout: new PassThrough(), stderr, env: {} },
    );
    expect(code, text).toBe(0);
    expect(text).not.toMatch(/one thread/);
    expect(text).toMatch(/wrote .*inprocess\.gif: 2 frames/);
  });

  it('refuses a --threads that is not a whole number of at least 1', async () => {
    const r = await runCliIn(dir, ['render', example('smoke'), '--out', 'x.gif', '--threads', '0']);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/--threads must be a whole number of at least 1/);
  });
});

describe('the render worker', () => {
  it('says when it cannot start, so that render draws on its own thread', async () => {
    const worker = startRenderWorker();
    // No scene: the worker fails before it is ready.
    const job = { scene: null } as unknown as Parameters<typeof worker.start>[0];
    expect(await worker.start(job, 'none.json')).toMatch(/\w/);
  });
});
