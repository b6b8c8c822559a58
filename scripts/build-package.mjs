// `npm run build:lib` (and npm's `prepack`): builds what the package ships.
//
// 1. lib/: tsc -p tsconfig.build.json — the engine (src/package/index.ts), the node
//    parts (src/package/node.ts), the player element and the CLI as ES modules, with
//    .d.ts types and source maps (sources inlined: src/ is not in the tarball).
// 2. The .d.ts files' relative imports end in .js, as the .js files' do (tsc rewrites
//    the .ts extensions of the JavaScript, not of the declarations), and the ones that
//    name gifenc, which ships no types, reference lib/types/gifenc.d.ts.
// 3. lib/cli/bundled/: the command line as one module for Node and its chunks
//    (vite.cli.config.ts), which starts faster than ~430 modules would.
// 4. dist-player/energy-brushes-player.js: the standalone player, one ES module for a
//    <script> tag (vite.player.config.ts). `--lib-only` skips it.
// 5. lib/.build-stamp, last: scripts/lib-state.mjs compares the sources with its time.
//
// `--if-stale` does nothing when lib/ is already up to date with the sources.
import { spawnSync } from 'node:child_process';
import {
  copyFileSync,
  existsSync,
  mkdirSync,
  readdirSync,
  readFileSync,
  renameSync,
  rmSync,
  utimesSync,
  writeFileSync,
} from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { libState, STAMP } from './lib-state.mjs';

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const LIB = join(ROOT, 'lib');
const require = createRequire(import.meta.url);
const args = process.argv.slice(2);

if (args.includes('--if-stale') && libState() === 'fresh') process.exit(0);

function run(what, script, scriptArgs) {
  const r = spawnSync(process.execPath, [script, ...scriptArgs], { cwd: ROOT, stdio: 'inherit' });
  if (r.status !== 0) {
    console.error(`build-package: ${what} failed`);
    process.exit(r.status ?? 1);
  }
}

function* files(dir) {
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) yield* files(path);
    else yield path;
  }
}

const started = Date.now();
// Built beside lib/ and swapped in at the end, so that a command running from lib/
// meanwhile (a test, `npm start`'s build behind the server) never finds it half made.
const NEXT = join(ROOT, `lib.next-${process.pid}`);
rmSync(NEXT, { recursive: true, force: true });
run('tsc', require.resolve('typescript/bin/tsc'), ['-p', 'tsconfig.build.json', '--outDir', NEXT]);

const GIFENC_TYPES = join(NEXT, 'types', 'gifenc.d.ts');
mkdirSync(dirname(GIFENC_TYPES), { recursive: true });
copyFileSync(join(ROOT, 'src', 'types', 'gifenc.d.ts'), GIFENC_TYPES);
const RELATIVE_TS = /((?:from|import)\s*\(?\s*['"]\.{1,2}\/[^'"]*?)\.ts(['"])/g;
for (const file of files(NEXT)) {
  if (!file.endsWith('.d.ts') || file === GIFENC_TYPES) continue;
  let text = readFileSync(file, 'utf8');
  text = text.replace(RELATIVE_TS, '$1.js$2');
  if (/from 'gifenc'/.test(text)) {
    const ref = relative(dirname(file), GIFENC_TYPES).split('\\').join('/');
    text = `/// <reference path="${ref}" />\n${text}`;
  }
  writeFileSync(file, text);
}

const vite = await import('vite');
// The command line, bundled into the new lib/ before it is swapped in.
await vite.build({
  root: ROOT,
  configFile: join(ROOT, 'vite.cli.config.ts'),
  build: { outDir: join(NEXT, 'cli', 'bundled') },
});
if (!args.includes('--lib-only')) {
  await vite.build({
    root: ROOT,
    configFile: join(ROOT, 'vite.player.config.ts'),
    logLevel: 'warn',
  });
}

// Dated when the build began: a source saved while it ran counts as newer than lib/.
const stamp = join(NEXT, relative(LIB, STAMP));
writeFileSync(stamp, `${new Date(started).toISOString()}\n`);
utimesSync(stamp, new Date(started), new Date(started));
const OLD = join(ROOT, `lib.old-${process.pid}`);
if (existsSync(LIB)) renameSync(LIB, OLD);
renameSync(NEXT, LIB);
rmSync(OLD, { recursive: true, force: true });
console.log(
  `built lib/${args.includes('--lib-only') ? '' : ' and dist-player/'} in ${((Date.now() - started) / 1000).toFixed(1)} s`,
);
