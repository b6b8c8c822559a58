/**
 * One step of all layers on one core and on two (src/parallel: the layers split in
 * two groups of about equal cost, one stepped on a worker thread). Both worlds are
 * warmed up alike and then stepped in turns, a round of each at a time, so that a
 * change of load hits both; the median step of each and their ratio are printed.
 * Also: what the hand-off alone costs (a step of a scene with no running layer).
 */
import { performance } from 'node:perf_hooks';
import { compile, step, type Scene } from '../src/core/index.ts';
import { createParallelWorld } from '../src/parallel/parallelWorld.ts';
import { stats } from './measure.ts';

interface Printer {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
  ms(v: number, unit?: boolean): string;
}

export interface ParallelScene {
  name: string;
  scene: Scene;
  /** Frames stepped before timing (both worlds). */
  warmup: number;
  /** Timed steps of each world. */
  steps: number;
}

/** Prints one row per scene; returns summary lines. */
export async function parallelStep(scenes: ParallelScene[], p: Printer): Promise<string[]> {
  const rows: string[][] = [];
  const summary: string[] = [];
  for (const { name, scene, warmup, steps } of scenes) {
    const one = compile(scene);
    const two = await createParallelWorld(scene);
    try {
      for (let i = 0; i < warmup; i++) {
        step(one);
        two.step();
      }
      const t1: number[] = [];
      const t2: number[] = [];
      const round = Math.max(1, Math.round(steps / 10));
      for (let done = 0; done < steps; done += round) {
        for (let i = 0; i < round; i++) {
          const t = performance.now();
          step(one);
          t1.push(performance.now() - t);
        }
        for (let i = 0; i < round; i++) {
          const t = performance.now();
          two.step();
          t2.push(performance.now() - t);
        }
      }
      const a = stats(t1).median;
      const b = stats(t2).median;
      const split = two.groups.map((g) => g.length).join(' + ');
      rows.push([
        name,
        `${scene.layers.length} (${split})`,
        p.ms(a),
        p.ms(b),
        `×${(a / b).toFixed(2)}`,
      ]);
      summary.push(
        `${name.padEnd(12)} step one core ${p.ms(a)}, two cores ${p.ms(b)} (×${(a / b).toFixed(2)})`,
      );
    } finally {
      await two.close();
    }
  }
  // The hand-off alone: both threads have nothing to do.
  const idle = await createParallelWorld({
    ...scenes[0].scene,
    layers: scenes[0].scene.layers.map((l) => ({ ...l, running: false })),
  });
  const t: number[] = [];
  try {
    for (let i = 0; i < 2000; i++) {
      const t0 = performance.now();
      idle.step();
      t.push(performance.now() - t0);
    }
  } finally {
    await idle.close();
  }
  p.heading(
    'layers on two cores — one step of all layers, main thread + one worker (src/parallel)',
  );
  console.log('  medians of steps taken in turns, one world on one core, then the split one');
  p.printTable(['scene', 'layers (split)', 'one core', 'two cores', 'speed-up'], rows);
  const handoff = stats(t).median;
  console.log(`  hand-off alone (no running layer): ${p.ms(handoff)} a step`);
  summary.push(`two-core hand-off ${p.ms(handoff)} a step`);
  return summary;
}
