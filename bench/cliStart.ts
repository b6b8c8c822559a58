/**
 * Issue 28's start-up figures for the command as users run it (the bin, which runs
 * the built lib/): `energy-brushes --version` against `node -e 0` (target: within 3×)
 * and the whole of `energy-brushes import drawing.svg --out scene.json` (target:
 * 0.3 s), wall time, median of several runs taken in turns. Builds lib/ first if it
 * is stale, so that what is timed is the built command, not tsx.
 */
import { execFile, execFileSync } from 'node:child_process';
import { mkdtemp, rm, writeFile } from 'node:fs/promises';
import os from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { stats } from './measure.ts';

interface Printer {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
}

const ROOT = fileURLToPath(new URL('../', import.meta.url));
const BIN = join(ROOT, 'bin', 'energy-brushes.mjs');
const VERSION_RATIO_TARGET = 3;
const IMPORT_TARGET_S = 0.3;
/** A small drawing: two layers, a curve, a rectangle and a circle. */
const DRAWING = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 300">
  <g id="sky"><path d="M10 150 C 100 50, 300 250, 390 150" stroke="#333" stroke-width="4" fill="none"/></g>
  <g id="ground"><rect x="20" y="200" width="360" height="80" fill="#6a4" stroke="#000"/><circle cx="200" cy="100" r="40" fill="#fc0"/></g>
</svg>`;

function wall(args: string[]): Promise<number> {
  const t0 = performance.now();
  return new Promise((resolve, reject) =>
    execFile(process.execPath, args, (error) =>
      error ? reject(error) : resolve((performance.now() - t0) / 1000),
    ),
  );
}

/** Prints the table and returns the summary lines. */
export async function cliStart(quick: boolean, p: Printer): Promise<string[]> {
  execFileSync(process.execPath, [join(ROOT, 'scripts', 'build-package.mjs'), '--if-stale'], {
    stdio: 'inherit',
  });
  const rounds = quick ? 3 : 7;
  const dir = await mkdtemp(join(os.tmpdir(), 'eb-bench-start-'));
  const svg = join(dir, 'drawing.svg');
  await writeFile(svg, DRAWING);
  const times = { node: [] as number[], version: [] as number[], import: [] as number[] };
  const load = () =>
    os
      .loadavg()
      .map((l) => l.toFixed(2))
      .join(' ');
  const loadBefore = load();
  try {
    // One of each first, unrecorded: the file cache, as a user's second run has it.
    await wall(['-e', '0']);
    await wall([BIN, '--version']);
    for (let r = 0; r < rounds; r++) {
      times.node.push(await wall(['-e', '0']));
      times.version.push(await wall([BIN, '--version']));
      times.import.push(
        await wall([BIN, 'import', svg, '--out', join(dir, 'scene.json'), '--force']),
      );
    }
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  const node = stats(times.node).median;
  const version = stats(times.version).median;
  const imported = stats(times.import).median;
  const s = (v: number) => `${v.toFixed(3)} s`;
  const ratio = version / node;
  p.heading('cli start-up — the bin on the built lib/, wall time');
  console.log(`  ${rounds} runs each, in turns; load ${loadBefore} before, ${load()} after`);
  p.printTable(
    ['command', 'median', 'runs'],
    [
      ['node -e 0', s(node), times.node.map(s).join(', ')],
      ['energy-brushes --version', s(version), times.version.map(s).join(', ')],
      ['energy-brushes import drawing.svg', s(imported), times.import.map(s).join(', ')],
    ],
  );
  const versionMet = ratio <= VERSION_RATIO_TARGET ? 'met' : 'missed';
  const importMet = imported <= IMPORT_TARGET_S ? 'met' : 'missed';
  console.log(
    `  --version ×${ratio.toFixed(2)} of node -e 0 (target ≤ ×${VERSION_RATIO_TARGET}: ${versionMet}); ` +
      `import ${s(imported)} (target ≤ ${IMPORT_TARGET_S} s: ${importMet})`,
  );
  return [
    `cli start: --version ${s(version)} (×${ratio.toFixed(2)} of node -e 0, ${versionMet}), ` +
      `import one SVG ${s(imported)} (${importMet})`,
  ];
}
