import { mkdtemp, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { PassThrough } from 'node:stream';
import { createCanvas, loadImage } from '@napi-rs/canvas';
import { GRASS_SCENE, runCliIn, type CliRun } from './support/runCli.ts';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { runCli } from '../src/cli/runCli.ts';
import { probeVideo } from './probeVideo.ts';
import { readGif } from './readGif.ts';

const SCENE = GRASS_SCENE;
type Run = CliRun;
const run = (args: string[], env: Record<string, string> = {}): Promise<Run> =>
  runCliIn(dir, args, env);

/** A stack trace line, as Node prints them. */
const STACK = /^\s+at .+[(:]/m;

function expectUserError(r: Run, pattern: RegExp): void {
  expect(r.code, r.stderr).toBe(1);
  expect(r.stderr).toMatch(pattern);
  expect(r.stderr).not.toMatch(STACK);
  expect(r.stdout).toBe('');
}

/** Runs the cases side by side (each is a process start) and checks each is a user error. */
async function expectUserErrors(cases: [string[], RegExp][]): Promise<void> {
  const runs = await Promise.all(cases.map(([args]) => run(args)));
  runs.forEach((r, i) => expectUserError(r, cases[i][1]));
}

let dir = '';
beforeAll(async () => {
  dir = await mkdtemp(join(tmpdir(), 'eb-cli-'));
  await writeFile(join(dir, 'scene.json'), JSON.stringify(SCENE));
});
afterAll(async () => {
  await rm(dir, { recursive: true, force: true });
});

describe('energy-brushes: general', () => {
  it('prints its version and help', async () => {
    const pkg = JSON.parse(await readFile(new URL('../package.json', import.meta.url), 'utf8'));
    expect((await run(['--version'])).stdout.trim()).toBe(pkg.version);
    const help = await run(['--help']);
    expect(help.code).toBe(0);
    for (const c of ['validate', 'simulate', 'render', 'examples'])
      expect(help.stdout).toContain(c);
    expect((await run(['render', '--help'])).stdout).toMatch(
      /usage: energy-brushes render FILE --out OUT/,
    );
  });

  it('refuses unknown commands and options, and a missing command, in one line', async () => {
    await expectUserErrors([
      [['frobnicate'], /^energy-brushes: unknown command 'frobnicate'.*\n$/],
      [['validate', 'scene.json', '--bogus'], /^energy-brushes: unknown option --bogus.*\n$/],
      [['validate', 'scene.json', '--every', '2'], /no option --every/],
      [[], /^energy-brushes: missing command/],
    ]);
  });
});

describe('energy-brushes validate', () => {
  it('prints ok for a valid scene', async () => {
    const r = await run(['validate', 'scene.json']);
    expect(r).toMatchObject({ code: 0, stdout: 'ok\n' });
  });

  it('prints each error with its JSON path and exits 1', async () => {
    const bad = structuredClone(SCENE) as unknown as {
      width: unknown;
      layers: { strokes: { width: unknown }[] }[];
    };
    bad.width = -5;
    bad.layers[0].strokes[0].width = 'thick';
    await writeFile(join(dir, 'bad.json'), JSON.stringify(bad));
    const r = await run(['validate', 'bad.json']);
    expectUserError(r, /^bad\.json: width: /m);
    expect(r.stderr).toMatch(/^bad\.json: layers\[0\]\.strokes\[0\]\.width: /m);
  });

  it('reports a missing file and bad JSON in one line', async () => {
    expectUserError(await run(['validate', 'nope.json']), /^nope\.json: no such file or folder\n$/);
    await writeFile(join(dir, 'broken.json'), '{"format": ');
    const r = await run(['validate', 'broken.json']);
    expectUserError(r, /^broken\.json: .*JSON/);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
    expectUserError(await run(['validate']), /missing FILE/);
  });
});

describe('energy-brushes simulate', () => {
  it('writes frame 0 and every K-th frame with strokes and particles', async () => {
    const r = await run(['simulate', 'scene.json', '--frames', '10', '--every', '3']);
    expect(r.code, r.stderr).toBe(0);
    const trace = JSON.parse(r.stdout);
    expect(trace.frames.map((f: { frame: number }) => f.frame)).toEqual([0, 3, 6, 9]);
    const [first, , , last] = trace.frames;
    expect(first.strokes).toHaveLength(1);
    expect(first.strokes[0]).toMatchObject({ id: 's1', layer: 'l1' });
    expect(first.strokes[0].points.length).toBeGreaterThan(5);
    for (const p of first.strokes[0].points) {
      expect(p).toHaveLength(2);
      // Rounded to thousandths to keep traces small.
      for (const v of p) expect(Math.abs(v * 1000 - Math.round(v * 1000))).toBeLessThan(1e-6);
    }
    // Frame 0 is before the first step: the drawn shape, no particles yet.
    expect(first.strokes[0].points[0]).toEqual([80, 110]);
    expect(first.particles).toEqual([]);
    expect(last.particles.length).toBeGreaterThan(0);
    expect(Object.keys(last.particles[0]).sort()).toEqual(['brush', 'size', 'strength', 'x', 'y']);
    expect(last.particles[0].brush).toBe('b1');
  });

  it('writes the trace to --out, and defaults --every to 1', async () => {
    const r = await run(['simulate', 'scene.json', '--frames', '4', '--out', 'trace.json']);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toBe('');
    const trace = JSON.parse(await readFile(join(dir, 'trace.json'), 'utf8'));
    expect(trace.frames.map((f: { frame: number }) => f.frame)).toEqual([0, 1, 2, 3, 4]);
  });

  it('refuses bad flag values in one line', async () => {
    await expectUserErrors([
      [['simulate', 'scene.json', '--frames', '-3'], /^--frames must be a whole number.*-3.*\n$/],
      [['simulate', 'scene.json', '--frames', 'many'], /--frames must be a whole number/],
      [['simulate', 'scene.json', '--frames', '5', '--every', '0'], /--every must be/],
      [['simulate', 'scene.json'], /--frames N is required/],
      [['simulate', 'scene.json', '--frames'], /--frames needs a value/],
      [['simulate', 'scene.json', '--frames', '3', '--out', 'no/such/dir/t.json'], /no such file/],
    ]);
  });
});

describe('energy-brushes render', () => {
  it('renders a GIF with N frames at the scene size', async () => {
    const r = await run(['render', 'scene.json', '--out', 'out.gif', '--frames', '12']);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(/^wrote out\.gif: 12 frames/m);
    const info = readGif(await readFile(join(dir, 'out.gif')));
    expect(info).toMatchObject({ width: 160, height: 120, frames: 12 });
  });

  it('renders a Lottie animation to a .json file, and says its size per second', async () => {
    const r = await run(['render', 'scene.json', '--out', 'anim.json', '--frames', '30']);
    expect(r.code, r.stderr).toBe(0);
    expect(r.stderr).toMatch(
      /^wrote anim\.json: Lottie, 30 frames at \d+ fps .* KiB per second\)$/m,
    );
    const lottie = JSON.parse(await readFile(join(dir, 'anim.json'), 'utf8')) as {
      op: number;
      w: number;
      layers: { ty: number }[];
    };
    expect(lottie).toMatchObject({ op: 30, w: 160 });
    expect(lottie.layers.filter((l) => l.ty === 4).length).toBeGreaterThan(0);
  });

  it('defaults to 2 s at the scene fps, and --scale sizes the picture', async () => {
    const r = await run(['render', 'scene.json', '--out', 'big.gif', '--scale', '0.5']);
    expect(r.code, r.stderr).toBe(0);
    expect(readGif(await readFile(join(dir, 'big.gif')))).toMatchObject({
      width: 80,
      height: 60,
      frames: 40,
    });
  });

  for (const container of ['mp4', 'webm'] as const) {
    it(`renders ${container} that decodes to N frames`, async () => {
      const r = await run([
        'render',
        'scene.json',
        '--out',
        `out.${container}`,
        '--frames',
        '10',
        '--fps',
        '10',
      ]);
      expect(r.code, r.stderr).toBe(0);
      const p = await probeVideo(await readFile(join(dir, `out.${container}`)));
      expect(p.mime).toBe(`video/${container}`);
      expect([p.width, p.height]).toEqual([160, 120]);
      expect(p.reds).toHaveLength(10);
      expect(p.duration).toBeCloseTo(1, 2);
    });
  }

  it('renders the last frame to a PNG', async () => {
    const r = await run([
      'render',
      'scene.json',
      '--out',
      'last.png',
      '--frames',
      '5',
      '--scale',
      '2',
    ]);
    expect(r.code, r.stderr).toBe(0);
    const image = await loadImage(await readFile(join(dir, 'last.png')));
    expect([image.width, image.height]).toEqual([320, 240]);
  });

  it('renders a PNG sequence into a folder', async () => {
    const r = await run(['render', 'scene.json', '--out', 'frames/', '--frames', '6']);
    expect(r.code, r.stderr).toBe(0);
    const files = (await readdir(join(dir, 'frames'))).sort();
    expect(files).toEqual([0, 1, 2, 3, 4, 5].map((i) => `frame-000${i}.png`));
  });

  it('decodes textures from their data URLs, and reports one that does not decode at its path', async () => {
    const texture = createCanvas(4, 4);
    const tctx = texture.getContext('2d');
    tctx.fillStyle = '#7c3aed';
    tctx.fillRect(0, 0, 4, 4);
    const image = `data:image/png;base64,${(await texture.encode('png')).toString('base64')}`;
    const scene = structuredClone(SCENE) as unknown as { layers: { strokes: unknown[] }[] };
    const flag = {
      id: 'flag',
      points: [
        [20, 20],
        [60, 20],
        [60, 50],
        [20, 50],
      ],
      closed: true,
      dynamic: false,
      color: '#000000',
      width: 1,
      texture: { image, x: 20, y: 20, width: 40, height: 30 },
    };
    scene.layers[0].strokes.push(flag);
    await writeFile(join(dir, 'textured.json'), JSON.stringify(scene));
    const r = await run(['render', 'textured.json', '--out', 'textured.png', '--frames', '1']);
    expect(r.code, r.stderr).toBe(0);
    const png = await loadImage(await readFile(join(dir, 'textured.png')));
    const canvas = createCanvas(png.width, png.height);
    canvas.getContext('2d').drawImage(png, 0, 0);
    const [red, green, blue] = canvas.getContext('2d').getImageData(40, 35, 1, 1).data;
    // Within 2 of the texture's colour: the mesh's triangles each map the image anew.
    for (const [got, want] of [
      [red, 0x7c],
      [green, 0x3a],
      [blue, 0xed],
    ])
      expect(Math.abs(got - want)).toBeLessThanOrEqual(2);

    flag.texture.image = 'data:image/png;base64,bm90IGFuIGltYWdl';
    await writeFile(join(dir, 'badtexture.json'), JSON.stringify(scene));
    const bad = await run(['render', 'badtexture.json', '--out', 'bad.png', '--frames', '1']);
    expectUserError(bad, /^badtexture\.json: layers\[0\]\.strokes\[1\]\.texture\.image: /m);
    // The loader reads the image's header, so validate refuses it too, before any render.
    expectUserError(
      await run(['validate', 'badtexture.json']),
      /^badtexture\.json: layers\[0\]\.strokes\[1\]\.texture\.image: is not a PNG, JPEG, GIF or WebP image/,
    );
  });

  it('refuses bad outputs and flag values in one line', async () => {
    await expectUserErrors([
      [['render', 'scene.json', '--out', 'movie.avi'], /unknown kind of output/],
      [['render', 'scene.json', '--out', 'missing/out.gif'], /does not exist/],
      [['render', 'scene.json'], /--out OUT is required/],
      [['render', 'scene.json', '--out', 'a.gif', '--scale', '0'], /--scale must be/],
      [['render', 'scene.json', '--out', 'a.gif', '--fps', 'fast'], /--fps must be/],
      [['render', 'nope.json', '--out', 'a.gif'], /^nope\.json: no such file/],
    ]);
  });
});

describe('energy-brushes examples', () => {
  it('lists the bundled examples, each with a description, and prints one by name', async () => {
    const list = await run(['examples']);
    expect(list.code, list.stderr).toBe(0);
    const lines = list.stdout.split('\n').filter(Boolean);
    for (const line of lines) expect(line).toMatch(/^\S+\s{2,}\S/);
    if (lines.length > 0) {
      const name = lines[0].split(/\s+/)[0];
      const shown = await run(['examples', name]);
      expect(shown.code).toBe(0);
      expect(JSON.parse(shown.stdout).format).toBe('energy-brushes-scene');
    }
  });

  it('refuses an unknown example', async () => {
    expectUserError(
      await run(['examples', 'no-such-example']),
      /^no example named 'no-such-example'/,
    );
  });
});

describe('internal errors', () => {
  /** An io whose stdout breaks: not the user's fault, so exit 2 and a short message. */
  function brokenIo(env: Record<string, string | undefined>) {
    const stderr = new PassThrough();
    let err = '';
    stderr.on('data', (c) => (err += c));
    const stdout = new PassThrough();
    stdout.write = () => {
      throw new Error('disk on fire');
    };
    return { io: { stdout, stderr, env }, err: () => err };
  }

  it('prints a one-line message without a stack, or the stack with EB_DEBUG=1', async () => {
    const quiet = brokenIo({});
    expect(await runCli(['--version'], quiet.io)).toBe(2);
    expect(quiet.err()).toMatch(
      /^energy-brushes: internal error: disk on fire \(run with --debug for details\)\n$/,
    );
    const loud = brokenIo({ EB_DEBUG: '1' });
    expect(await runCli(['--version'], loud.io)).toBe(2);
    expect(loud.err()).toMatch(STACK);
  });
});
