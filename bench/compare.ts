/**
 * Before and after in one process: the step of another revision's core and of this
 * working tree's, on the same standard scenes, stepped in turns, so that a busy spell
 * of the machine (shared by several people here) slows both alike and the ratio holds.
 *
 *   npx tsx bench/compare.ts [REV] [--only=paper-size,medium] [--wall]
 *
 * REV (default main) is exported with `git archive` into .tmp/compare-REV/ (its src/
 * only; the scenes are this tree's bench/scenes/). Times are CPU time of this process
 * (process.cpuUsage), or the wall clock with --wall; medians, and head / REV per stage.
 * Compile is timed once per side, cold, REV first: a rough figure (the second side
 * finds libraries such as Delaunator already optimized).
 */
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import * as head from '../src/core/index.ts';
import { STANDARD_SCENES } from './standardScenes.ts';
import { stats, warmUpFrames } from './measure.ts';

type Core = typeof head;

const args = process.argv.slice(2);
const rev = args.find((a) => !a.startsWith('--')) ?? 'main';
const onlyArg = args.find((a) => a.startsWith('--only='));
const only = onlyArg ? new Set(onlyArg.slice('--only='.length).split(',')) : null;
const wall = args.includes('--wall');
const WARM_CAP = 400;

const root = fileURLToPath(new URL('..', import.meta.url));

/** Export REV's src/ under .tmp/ (inside the repo, so its imports find node_modules). */
function exportRevision(revision: string): string {
  const dir = path.join(root, '.tmp', `compare-${revision.replace(/[^\w.-]/g, '_')}`);
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  const tar = execFileSync('git', ['-C', root, 'archive', '--format=tar', revision, 'src'], {
    maxBuffer: 1 << 28,
  });
  execFileSync('tar', ['-x', '-C', dir], { input: tar });
  return dir;
}

function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}
const clock = wall ? () => performance.now() : cpuMs;

interface Side {
  name: string;
  core: Core;
  world: head.World;
  compile: number;
  step: number[];
  stages: Map<string, number[]>;
}

async function main(): Promise<void> {
  const dir = exportRevision(rev);
  const before = (await import(pathToFileURL(path.join(dir, 'src/core/index.ts')).href)) as Core;
  const load = () =>
    os
      .loadavg()
      .map((l) => l.toFixed(2))
      .join(' ');
  console.log(
    `compare: ${rev} vs this working tree; ${wall ? 'wall-clock' : 'CPU'} ms, medians; load ${load()}`,
  );
  for (const s of STANDARD_SCENES) {
    if (only && !only.has(s.name)) continue;
    const text = readFileSync(new URL(`./scenes/${s.file}`, import.meta.url), 'utf8');
    const sides: Side[] = [];
    for (const [name, core] of [
      [rev, before],
      ['head', head],
    ] as const) {
      const parsed = core.parseSceneText(text);
      if (!parsed.ok) throw new Error(`${name} does not load bench/scenes/${s.file}`);
      const t = clock();
      const world = core.compile(parsed.scene);
      const compile = clock() - t;
      for (let i = 0, n = warmUpFrames(world, WARM_CAP); i < n; i++) core.step(world);
      sides.push({ name, core, world, compile, step: [], stages: new Map() });
    }
    // Turns, alternating who goes first; each turn a bare step, then one probed.
    for (let i = 0; i < s.steps / 2; i++) {
      for (const side of i % 2 ? sides : [...sides].reverse()) {
        let t = clock();
        side.core.step(side.world);
        side.step.push(clock() - t);
        const acc = new Map<string, number>();
        t = clock();
        side.core.step(side.world, (stage) => {
          const now = clock();
          acc.set(stage, (acc.get(stage) ?? 0) + now - t);
          t = now;
        });
        for (const [stage, v] of acc) {
          if (!side.stages.has(stage)) side.stages.set(stage, []);
          side.stages.get(stage)!.push(v);
        }
      }
    }
    const [a, b] = sides;
    const rows: string[][] = [['step', ...cells(a.step, b.step)]];
    for (const stage of b.stages.keys()) {
      const x = a.stages.get(stage) ?? [0];
      const y = b.stages.get(stage)!;
      if (Math.max(stats(x).median, stats(y).median) < 0.005) continue;
      rows.push([`  ${stage}`, ...cells(x, y)]);
    }
    rows.push(['compile (cold, once)', ...cells([a.compile], [b.compile])]);
    console.log(`\n${s.name} — bench/scenes/${s.file}, ${s.steps / 2} steps of each side`);
    printTable(['', rev, 'head', 'head / ' + rev], rows);
  }
  console.log(`\nload ${load()}`);
}

function cells(x: number[], y: number[]): string[] {
  const mx = stats(x).median;
  const my = stats(y).median;
  return [mx.toFixed(3), my.toFixed(3), mx > 0 ? `×${(my / mx).toFixed(2)}` : '—'];
}

function printTable(header: string[], rows: string[][]): void {
  const all = [header, ...rows];
  const widths = header.map((_, c) => Math.max(...all.map((r) => (r[c] ?? '').length)));
  for (const r of all) {
    console.log(
      `  ${r.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c]))).join('  ')}`,
    );
  }
}

await main();
