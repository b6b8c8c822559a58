/**
 * Issue 28: the package as a user installs it. `npm pack` (whose prepack builds lib/
 * and the standalone player) makes the tarball; it is installed into a fresh project
 * in a temporary folder (`npm install --prefer-offline`: the registry's packages from
 * npm's cache), and from there:
 *
 * 1. the CLI runs from node_modules/.bin: --version, validate, import, render;
 * 2. plain Node imports the engine, loads and steps an example, and the node entry
 *    reads a scene file and renders a PNG;
 * 3. a tiny Vite page imports `energy-brushes/player` and plays a scene in Chromium;
 * 4. a consumer file type-checks against the shipped types (and a wrong use fails).
 *
 * The tarball's file count and size are printed and bounded. Run by scripts/test-all.sh
 * as its own suite (`npx vitest run -c vitest.consumer.config.ts`).
 */
import { execFile, type ExecFileOptions } from 'node:child_process';
import { gzipSync } from 'node:zlib';
import { createServer, type Server } from 'node:http';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { extname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM, CHROMIUM_ARGS } from '../../e2e/chromium.ts';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8')) as {
  name: string;
  version: string;
};
/** What the tarball may hold at most (it held 3.6 MB in 402 files before issue 28). */
const MAX_FILES = 600;
const MAX_PACKED_BYTES = 1_200_000;

const dir = mkdtempSync(join(tmpdir(), 'eb-consumer-'));
const bin = (name: string) => join(dir, 'node_modules', '.bin', name);

interface Run {
  code: number;
  stdout: string;
  stderr: string;
}

function run(file: string, args: string[], options: ExecFileOptions = {}): Promise<Run> {
  return new Promise((resolve) => {
    execFile(
      file,
      args,
      { cwd: dir, maxBuffer: 64 << 20, encoding: 'utf8', ...options },
      (error, stdout, stderr) => {
        const code = error ? (typeof error.code === 'number' ? error.code : 1) : 0;
        resolve({ code, stdout: String(stdout), stderr: String(stderr) });
      },
    );
  });
}

/** Runs it and fails with its output if it fails. */
async function must(file: string, args: string[], options: ExecFileOptions = {}): Promise<Run> {
  const r = await run(file, args, options);
  if (r.code !== 0) {
    throw new Error(`${file} ${args.join(' ')} exited ${r.code}\n${r.stdout}\n${r.stderr}`);
  }
  return r;
}

const NODE = process.execPath;
const NPM = process.platform === 'win32' ? 'npm.cmd' : 'npm';

let packed: { filename: string; size: number; unpackedSize: number; entryCount: number };

beforeAll(async () => {
  const t0 = performance.now();
  const pack = await must(NPM, ['pack', '--json', '--pack-destination', dir], { cwd: ROOT });
  // npm prints the prepack and prepare scripts' lines before the JSON.
  packed = JSON.parse(pack.stdout.slice(pack.stdout.search(/^\[\s*$/m)))[0];
  const t1 = performance.now();
  writeFileSync(
    join(dir, 'package.json'),
    JSON.stringify({ name: 'eb-consumer', private: true, type: 'module' }, null, 2),
  );
  const typesNode = JSON.parse(
    readFileSync(join(ROOT, 'node_modules/@types/node/package.json'), 'utf8'),
  ).version;
  await must(NPM, [
    'install',
    `./${packed.filename}`,
    `@types/node@${typesNode}`,
    '--prefer-offline',
    '--no-audit',
    '--no-fund',
    '--no-package-lock',
  ]);
  console.log(
    `tarball ${packed.filename}: ${packed.entryCount} files, ${(packed.size / 1e6).toFixed(2)} MB ` +
      `(${(packed.unpackedSize / 1e6).toFixed(2)} MB unpacked); ` +
      `pack ${((t1 - t0) / 1000).toFixed(1)} s, install ${((performance.now() - t1) / 1000).toFixed(1)} s`,
  );
});

afterAll(() => rmSync(dir, { recursive: true, force: true }));

describe('the tarball', () => {
  it(`holds at most ${MAX_FILES} files and ${MAX_PACKED_BYTES / 1e6} MB, none of the repository's own`, async () => {
    expect(packed.entryCount).toBeLessThanOrEqual(MAX_FILES);
    expect(packed.size).toBeLessThanOrEqual(MAX_PACKED_BYTES);
    const installed = join(dir, 'node_modules', pkg.name);
    const top = readdirSync(installed).sort();
    expect(top).toEqual(
      [
        'CHANGELOG.md',
        'LICENSE',
        'README.md',
        'bin',
        'custom-elements.json',
        'dist-player',
        'examples',
        'lib',
        'package.json',
        'schema',
      ].filter((f) => f !== 'LICENSE' || top.includes('LICENSE')),
    );
    expect(readdirSync(join(installed, 'lib'))).not.toContain('editor');
  });
});

describe('the CLI from node_modules/.bin', () => {
  it('prints its version, validates, lists the examples, imports an SVG, renders a PNG', async () => {
    expect((await must(bin('energy-brushes'), ['--version'])).stdout).toBe(`${pkg.version}\n`);
    const smoke = join(dir, 'node_modules', pkg.name, 'examples', 'smoke.json');
    expect((await must(bin('energy-brushes'), ['validate', smoke])).stdout).toMatch(/ok/);
    // The bundled examples, found from the bundled command.
    expect((await must(bin('energy-brushes'), ['examples'])).stdout).toMatch(/smoke/);
    writeFileSync(
      join(dir, 'drawing.svg'),
      '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">' +
        '<path d="M20 150 C 120 40, 280 260, 380 150" stroke="#333" stroke-width="4" fill="none"/></svg>',
    );
    await must(bin('energy-brushes'), ['import', 'drawing.svg', '--out', 'drawing.json']);
    const scene = JSON.parse(readFileSync(join(dir, 'drawing.json'), 'utf8'));
    expect(scene.layers[0].strokes).toHaveLength(1);
    const render = await must(bin('energy-brushes'), [
      'render',
      smoke,
      '--out',
      'smoke.png',
      '--frames',
      '10',
    ]);
    expect(render.stderr).toMatch(/wrote smoke\.png/);
    expect(readFileSync(join(dir, 'smoke.png')).subarray(1, 4).toString()).toBe('PNG');
  });
});

describe('the engine in plain Node', () => {
  it('loads an example, steps it, and renders a frame through energy-brushes/node', async () => {
    writeFileSync(
      join(dir, 'engine.mjs'),
      `import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { loadScene, compile, step, frameOf, formatSceneError, SCENE_VERSION } from 'energy-brushes';
import { readSceneFile, renderPng } from 'energy-brushes/node';

const require = createRequire(import.meta.url);
const file = require.resolve('energy-brushes/examples/smoke.json');
const loaded = loadScene(JSON.parse(readFileSync(file, 'utf8')));
if (!loaded.ok) throw new Error(loaded.errors.map(formatSceneError).join('\\n'));
const world = compile(loaded.scene);
const before = Array.from(frameOf(world).layers[0].strokes[0].xy);
for (let i = 0; i < 60; i++) step(world);
const after = frameOf(world).layers[0].strokes[0];
const xy = Array.from(after.xy.subarray(0, 2 * after.count));
const moved = Math.max(...xy.map((v, i) => Math.abs(v - (before[i] ?? v))));
const fromFile = await readSceneFile(file);
const png = await renderPng(fromFile.scene, { frame: 10, scale: 0.25 });
console.log(JSON.stringify({
  version: SCENE_VERSION, frame: frameOf(world).frame, samples: after.count,
  finite: xy.every(Number.isFinite), moved: moved > 1, png: png.subarray(1, 4).toString(),
}));
`,
    );
    const r = await must(NODE, ['engine.mjs']);
    console.log(`engine.mjs: ${r.stdout.trim()}`);
    expect(JSON.parse(r.stdout)).toMatchObject({
      version: 2,
      frame: 60,
      finite: true,
      moved: true,
      png: 'PNG',
    });
  });
});

const MIME: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.json': 'application/json',
};

describe('energy-brushes/player in a Vite page', () => {
  let server: Server | null = null;
  afterAll(() => server?.close());

  it('builds, and plays a scene in Chromium', async () => {
    const page = join(dir, 'page');
    mkdirSync(page);
    writeFileSync(
      join(page, 'index.html'),
      `<!doctype html><html><body style="margin:0">
<energy-brushes-player autoplay style="width:400px"></energy-brushes-player>
<script type="module" src="./main.js"></script></body></html>`,
    );
    writeFileSync(
      join(page, 'main.js'),
      `import 'energy-brushes/player';
import scene from 'energy-brushes/examples/smoke.json';
const player = document.querySelector('energy-brushes-player');
let frames = 0;
player.addEventListener('frame', () => frames++);
player.load(scene);
player.play();
window.framesDrawn = () => frames;
`,
    );
    const vite = await import('vite');
    await vite.build({
      root: page,
      configFile: false,
      logLevel: 'warn',
      build: { outDir: join(page, 'dist'), emptyOutDir: true },
    });
    const assets = readdirSync(join(page, 'dist', 'assets')).filter((f) => f.endsWith('.js'));
    const js = Buffer.concat(assets.map((f) => readFileSync(join(page, 'dist', 'assets', f))));
    console.log(
      `vite page: ${(js.length / 1e3).toFixed(1)} kB of JS, ${(gzipSync(js).length / 1e3).toFixed(1)} kB gzipped`,
    );
    // The engine and the element only: nothing of the editor (React) came along.
    expect(js.toString()).not.toMatch(/react\.dev|__REACT_DEVTOOLS/);

    const dist = join(page, 'dist');
    server = createServer((req, res) => {
      const path = new URL(req.url ?? '/', 'http://x').pathname;
      try {
        const body = readFileSync(join(dist, path === '/' ? 'index.html' : path));
        res.writeHead(200, { 'content-type': MIME[extname(path) || '.html'] ?? 'text/plain' });
        res.end(body);
      } catch {
        res.writeHead(404).end();
      }
    });
    await new Promise<void>((resolve) => server!.listen(0, '127.0.0.1', resolve));
    const { port } = server.address() as AddressInfo;

    const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
    try {
      const tab = await browser.newPage();
      const errors: string[] = [];
      tab.on('pageerror', (e) => errors.push(e.message));
      await tab.goto(`http://127.0.0.1:${port}/`);
      // Ten scene frames played (the element fires `frame` per drawn picture, which
      // the display's rate sets, not the scene's).
      await tab.waitForFunction(
        () =>
          (document.querySelector('energy-brushes-player') as unknown as { frame: number }).frame >=
          10,
        null,
        { timeout: 30_000 },
      );
      const state = await tab.evaluate(() => {
        const el = document.querySelector('energy-brushes-player') as HTMLElement & {
          playing: boolean;
          frame: number;
        };
        const canvas = el.shadowRoot!.querySelector('canvas')!;
        // The picture: its pixels are not all the background's.
        const copy = document.createElement('canvas');
        copy.width = canvas.width;
        copy.height = canvas.height;
        const ctx = copy.getContext('2d')!;
        ctx.drawImage(canvas, 0, 0);
        const data = ctx.getImageData(0, 0, copy.width, copy.height).data;
        let ink = 0;
        for (let i = 0; i < data.length; i += 4) if (data[i] < 200) ink++;
        return {
          defined: customElements.get('energy-brushes-player') !== undefined,
          drawn: (window as unknown as { framesDrawn(): number }).framesDrawn(),
          playing: el.playing,
          frame: el.frame,
          ink,
        };
      });
      console.log(`chromium: ${JSON.stringify(state)}`);
      expect(errors).toEqual([]);
      expect(state).toMatchObject({ defined: true, playing: true });
      expect(state.frame).toBeGreaterThanOrEqual(10);
      expect(state.drawn).toBeGreaterThan(0);
      expect(state.ink).toBeGreaterThan(100);
    } finally {
      await browser.close();
    }
  });
});

describe('the shipped types', () => {
  it('type-check a consumer file, and refuse a wrong use', async () => {
    writeFileSync(
      join(dir, 'tsconfig.json'),
      JSON.stringify({
        compilerOptions: {
          strict: true,
          noEmit: true,
          module: 'nodenext',
          moduleResolution: 'nodenext',
          target: 'es2022',
          lib: ['es2023', 'dom'],
          types: ['node'],
          skipLibCheck: true,
        },
        files: ['consumer.ts'],
      }),
    );
    writeFileSync(
      join(dir, 'consumer.ts'),
      `import { compile, draw, frameOf, loadScene, step, type Canvas2D, type Scene } from 'energy-brushes';
import { readSceneFile, renderPng } from 'energy-brushes/node';
import { EnergyBrushesPlayerElement, TAG_NAME } from 'energy-brushes/player';

export function play(doc: unknown, ctx: Canvas2D): number {
  const loaded = loadScene(doc);
  if (!loaded.ok) return loaded.errors.length;
  const scene: Scene = loaded.scene;
  const world = compile(scene);
  step(world);
  draw(ctx, frameOf(world), { scale: 1 });
  return scene.width;
}

export async function still(file: string): Promise<Buffer | null> {
  const r = await readSceneFile(file);
  return r.ok ? renderPng(r.scene, { frame: 30 }) : null;
}

export function element(): EnergyBrushesPlayerElement {
  const el = document.createElement(TAG_NAME);
  el.seek(10);
  const loaded: boolean = el.load({});
  void loaded;
  return el;
}
`,
    );
    const tsc = join(ROOT, 'node_modules', 'typescript', 'bin', 'tsc');
    const ok = await run(NODE, [tsc, '-p', 'tsconfig.json']);
    expect(ok.stdout + ok.stderr).toBe('');
    expect(ok.code).toBe(0);

    // A wrong use is an error: the types are real, not \`any\`.
    writeFileSync(
      join(dir, 'consumer.ts'),
      `import { loadScene } from 'energy-brushes';
const r = loadScene({});
export const width: string = r.ok ? r.scene.width : '';
`,
    );
    const wrong = await run(NODE, [tsc, '-p', 'tsconfig.json']);
    expect(wrong.code).not.toBe(0);
    expect(wrong.stdout).toMatch(/TS2322/);
  });
});
