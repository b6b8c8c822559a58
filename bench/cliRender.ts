/**
 * The command line's render of the clip, `render examples/smoke.json --out
 * x.mp4 --frames 600` (10 s of video at 60 fps), on one thread (`--threads 1`) and
 * pipelined on two (`--threads 2`): the whole command's wall time, start-up
 * included, each way in turns so that a change of load hits both alike.
 */
import { execFile } from 'node:child_process';
import { mkdtemp, rm } from 'node:fs/promises';
import os from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { stats } from './measure.ts';

interface Printer {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
}

const BIN = fileURLToPath(new URL('../bin/energy-brushes.mjs', import.meta.url));
const SCENE = fileURLToPath(new URL('../examples/smoke.json', import.meta.url));
/** Real time: the clip lasts 10 s. */
const TARGET_S = 10;

/** Seconds the bin takes for the clip with `threads`. */
function timeRender(out: string, frames: number, threads: number): Promise<number> {
  const t0 = performance.now();
  const args = [BIN, 'render', SCENE, '--out', out, '--frames', String(frames)];
  return new Promise((resolve, reject) =>
    execFile(process.execPath, [...args, '--threads', String(threads), '--force'], (error) =>
      error ? reject(error) : resolve((performance.now() - t0) / 1000),
    ),
  );
}

/** Prints the table and returns the summary lines. */
export async function cliRender(quick: boolean, p: Printer): Promise<string[]> {
  const frames = quick ? 60 : 600;
  const rounds = quick ? 1 : 3;
  const dir = await mkdtemp(join(os.tmpdir(), 'eb-bench-cli-'));
  const times: Record<1 | 2, number[]> = { 1: [], 2: [] };
  const load = () =>
    os
      .loadavg()
      .map((l) => l.toFixed(2))
      .join(' ');
  const loadBefore = load();
  try {
    for (let r = 0; r < rounds; r++) {
      for (const threads of [1, 2] as const) {
        times[threads].push(await timeRender(join(dir, 'x.mp4'), frames, threads));
      }
    }
  } finally {
    await rm(dir, { recursive: true, force: true });
  }
  const one = stats(times[1]).median;
  const two = stats(times[2]).median;
  const s = (v: number) => `${v.toFixed(2)} s`;
  p.heading(`cli — render examples/smoke.json --out x.mp4 --frames ${frames}, whole command`);
  console.log(`  ${rounds} runs each way, in turns; load ${loadBefore} before, ${load()} after`);
  p.printTable(
    ['threads', 'median', 'runs'],
    [
      ['1', s(one), times[1].map(s).join(', ')],
      ['2 (pipelined)', s(two), times[2].map(s).join(', ')],
    ],
  );
  const ratio = (one / two).toFixed(2);
  const real = quick ? '' : `; real time ≤ ${TARGET_S} s: ${two <= TARGET_S ? 'met' : 'missed'}`;
  console.log(`  speed-up ×${ratio}${real}`);
  return [`cli smoke mp4 ${frames} fr: 1 thread ${s(one)}, 2 threads ${s(two)} (×${ratio})${real}`];
}
