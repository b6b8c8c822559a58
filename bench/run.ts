/**
 * The benchmarks (STYLE habit 8): `npm run bench` (about two minutes), or
 * `npm run bench -- --quick` for a smoke test (few steps, particles short of steady
 * state; its figures are not comparable). `--only=paper-size,medium,stress,scaling,cores,render,raster,edit,cli,start,quality,editor,player`
 * runs a part. Run before and after any change that claims to be faster; on a busy
 * machine, `npx tsx bench/compare.ts REV` steps REV's core and this tree's in turns
 * in one process (CPU time), which keeps the ratio when the absolute figures move.
 *
 * 1. The standard scenes of bench/scenes/: each is loaded (it must still validate),
 *    compiled, warmed up to a steady particle count, then stepped; the median and
 *    p10–p90 of the step and of each stage are printed with the issue's target.
 * 2. Scaling, from the medium scene, at equal density (see SCALING_NOTE).
 * 2b. Each standard scene's step on one core and on two (layers split between the main
 *     thread and a worker; bench/parallelStep.ts), in turns, with the ratio.
 * 1b. After each, the C yardstick: influence and stretch in JS and in a C -O3 port on the
 *     same data, times and ratio, results checked equal (bench/yardstick.ts; needs cc).
 * 3. The time to draw a 1280×720 frame of each scene with the renderer in Node.
 * 3b. What painting the medium scene's lines costs, by Skia and by WebGL2 (bench/rasterFloor.ts).
 * 3b''. Edit latency: one slider step on the medium scene, store to the scene worker's
 *      world patched, as patches and as the whole document (bench/editLatency.ts).
 * 3b'. The command line's 10 s MP4 of smoke, on one thread and pipelined on two (bench/cliRender.ts).
 * 3b'''. The command's start-up: `--version` against `node -e 0`, and one SVG import (bench/cliStart.ts).
 * 3c. Motion quality of every example and the issue-11 test scenes over 30 s: shape,
 *     life, kinks, growth (bench/quality.ts; --quick runs 10 s of each), and from the
 *     same runs issue 22's liveliness over s 10–30 (bench/liveliness.ts); about 30 s.
 * 4. The editor in headless Chromium: frame times and a stroke's input-to-paint
 *    latency (bench/editorFrames.ts).
 * 5. The embeddable player on each bundled example, in headless Chromium (bench/playerFrames.ts).
 */
import { readFileSync } from 'node:fs';
import os from 'node:os';
import { performance } from 'node:perf_hooks';
import {
  STAGES,
  compile,
  formatSceneError,
  loadScene,
  parseSceneText,
  type Scene,
  type Stage,
  type World,
} from '../src/core/index.ts';
import { makeBenchScene, sceneText, type BenchSceneSpec } from './makeBenchScene.ts';
import { STANDARD_SCENES } from './standardScenes.ts';
import {
  longestTraversal,
  newStepTimes,
  stats,
  timeSteps,
  warmUp,
  warmUpFrames,
  workload,
  type StepTimes,
  type Workload,
} from './measure.ts';
import { timeRender, type RenderTimes } from './renderTime.ts';
import { editorFrames } from './editorFrames.ts';
import { cliRender } from './cliRender.ts';
import { cliStart } from './cliStart.ts';
import { parallelStep } from './parallelStep.ts';
import { skiaFloor, webglFloor } from './rasterFloor.ts';
import { playerFrames } from './playerFrames.ts';
import { editLatency } from './editLatency.ts';
import { qualityReport } from './quality.ts';
import { agrees, yardstick } from './yardstick.ts';

const args = process.argv.slice(2);
const QUICK = args.includes('--quick');
const onlyArg = args.find((a) => a.startsWith('--only='));
const ONLY = onlyArg ? new Set(onlyArg.slice('--only='.length).split(',')) : null;
const wanted = (part: string) => !ONLY || ONLY.has(part);

const WARM_CAP = QUICK ? 40 : 400;
/** Steps per scaling row (half probed), timed in rounds that go through every row in turn. */
const SCALING_STEPS = QUICK ? 8 : 60;
const SCALING_ROUNDS = QUICK ? 2 : 10;
const RENDER_FRAMES = QUICK ? 3 : 10;
/** Repeats of each stage on one snapshot for the C yardstick (both sides). */
const YARDSTICK_REPEATS = QUICK ? 5 : 41;
/** A doubling of samples or particles may cost at most this factor (the issue). */
const DOUBLING_TARGET = 2.1;

const SCALING_NOTE = [
  'Equal density: when the samples or the particles are multiplied by k, so is the',
  'canvas area: the base canvas is repeated (2560×720, then 2560×1440) with k× the',
  'layers, each layer on a region of the base size with the base mix of strokes and',
  'brushes. Each sample so meets about as many particles as at ×1 (column "in',
  'range/sample") and the per-sample work is unchanged; otherwise the ratio would',
  'measure the density, not the scaling. "samples ×k" keeps the particles per area',
  '(so has k× particles too); "particles ×k" keeps the sample count (spread k×',
  'thinner). The last rows, on the base canvas, show what density costs, for',
  'reference: each sample there meets k× as many particles.',
];

async function main(): Promise<void> {
  const t0 = performance.now();
  printMachine('start');
  const renders: { name: string; times: RenderTimes }[] = [];
  const summary: string[] = [];

  // --only=render draws every scene; with scenes named, only those.
  const namesScene = STANDARD_SCENES.some((s) => ONLY?.has(s.name));
  for (const s of STANDARD_SCENES) {
    const timed = wanted(s.name);
    if (!timed && !(wanted('render') && !namesScene)) continue;
    const scene = loadStandardScene(s.file, s.spec);
    const world = compileTimed(scene);
    if (timed) {
      const steps = QUICK ? s.quickSteps : s.steps;
      const result = benchScene(s.name, `bench/scenes/${s.file}`, world, steps, s.spec);
      const v = verdict(result.step.median, s.targetMs);
      console.log(`  target ≤ ${s.targetMs} ms per step: ${v}`);
      if (result.step.median > s.targetMs) {
        for (const line of bounds(result.times, result.work)) console.log(`    ${line}`);
      }
      summary.push(
        `${s.name.padEnd(12)} step ${ms(result.step.median).padStart(9)}  target ≤ ${s.targetMs} ms: ${v}`,
      );
      summary.push(...versusC(s.name, world));
    } else {
      warmUp(world, warmUpFrames(world, WARM_CAP));
    }
    if (wanted('render')) renders.push({ name: s.name, times: timeRender(world, RENDER_FRAMES) });
  }

  if (wanted('scaling')) summary.push(...scaling());

  if (wanted('cores')) {
    const scenes = STANDARD_SCENES.map((s) => {
      const scene = loadStandardScene(s.file, s.spec);
      const steps = QUICK ? s.quickSteps : s.steps;
      return { name: s.name, scene, warmup: warmUpFrames(compile(scene), WARM_CAP), steps };
    });
    summary.push(...(await parallelStep(scenes, { heading, printTable, ms })));
  }

  if (renders.length > 0) {
    heading(`render — one frame into a @napi-rs/canvas 2D context (Skia, CPU), Node`);
    console.log(
      `  median (p10–p90) of ${RENDER_FRAMES} draws of the scene's last frame; no textures`,
    );
    printTable(
      ['scene', 'frameOf', 'draw: fills, no overlays', 'draw: + particles + field'],
      renders.map(({ name, times }) => [
        name,
        spread(times.frameOf),
        spread(times.fills),
        spread(times.overlays),
      ]),
    );
  }

  if (wanted('raster')) {
    const medium = STANDARD_SCENES.find((s) => s.name === 'medium')!;
    const world = compile(loadStandardScene(medium.file, medium.spec));
    warmUp(world, warmUpFrames(world, WARM_CAP));
    const rows = [...skiaFloor(world, RENDER_FRAMES), ...(await webglFloor(world, RENDER_FRAMES))];
    heading("raster — painting the medium scene's lines here, by Skia (CPU) and by WebGL2");
    console.log(
      `  median (p10–p90) of ${RENDER_FRAMES} frames, 1280×720 px; each waits for its pixels`,
    );
    printTable(
      ['way', 'time'],
      rows.map((r) => [r.way, spread(r.time)]),
    );
    summary.push(...rows.map((r) => `raster medium ${r.way}: ${ms(r.time.median)}`));
  }

  if (wanted('edit')) {
    const medium = STANDARD_SCENES.find((s) => s.name === 'medium')!;
    const scene = loadStandardScene(medium.file, medium.spec);
    summary.push(...editLatency('medium', scene, QUICK, { heading, printTable, ms }));
  }

  if (wanted('cli')) summary.push(...(await cliRender(QUICK, { heading, printTable })));
  if (wanted('start')) summary.push(...(await cliStart(QUICK, { heading, printTable })));

  if (wanted('quality')) summary.push(...qualityReport(QUICK, { heading, printTable }));

  // Last: the editor in headless Chromium (a build, a preview server, a browser).
  if (wanted('editor')) summary.push(...(await editorFrames(QUICK, { heading, printTable, ms })));
  if (wanted('player')) summary.push(...(await playerFrames(QUICK, { heading, printTable, ms })));

  heading('summary (medians; one core unless it says two)');
  for (const line of summary) console.log(`  ${line}`);
  printMachine('end');
  console.log(
    `  total ${((performance.now() - t0) / 1000).toFixed(0)} s${QUICK ? ' (--quick: figures not comparable)' : ''}`,
  );
}

// ---- the standard scenes ------------------------------------------------------

/** Read and validate a kept scene; exit loudly if it no longer loads. */
function loadStandardScene(file: string, spec: BenchSceneSpec): Scene {
  const url = new URL(`./scenes/${file}`, import.meta.url);
  const text = readFileSync(url, 'utf8');
  const result = parseSceneText(text);
  if (!result.ok) {
    console.error(`bench/scenes/${file} no longer validates:`);
    for (const e of result.errors) console.error(`  ${formatSceneError(e)}`);
    console.error('Fix the loader, or regenerate the scenes: npx tsx bench/writeScenes.ts');
    process.exit(1);
  }
  if (sceneText(makeBenchScene(spec)) !== text) {
    console.log(
      `  note: bench/scenes/${file} differs from what makeBenchScene makes of its spec ` +
        `(regenerate with npx tsx bench/writeScenes.ts); timing the file as kept`,
    );
  }
  return result.scene;
}

let lastCompileMs = 0;

function compileTimed(scene: Scene): World {
  const t = performance.now();
  const world = compile(scene);
  lastCompileMs = performance.now() - t;
  return world;
}

interface SceneResult {
  times: StepTimes;
  work: Workload;
  step: ReturnType<typeof stats>;
}

function benchScene(
  name: string,
  source: string,
  world: World,
  steps: number,
  spec: BenchSceneSpec,
): SceneResult {
  const scene = world.scene;
  const brushes = scene.layers.flatMap((l) => l.brushes);
  const kinds = [...new Set(brushes.map((b) => b.particle))].join(', ');
  heading(`${name} — ${source}`);
  const initial = workload(world);
  console.log(
    `  ${scene.width}×${scene.height}, ${scene.layers.length} layers, ` +
      `${scene.layers.reduce((n, l) => n + l.strokes.length, 0)} strokes, ` +
      `${brushes.length} brushes (${kinds}); compile ${ms(lastCompileMs)}`,
  );
  const frames = warmUpFrames(world, WARM_CAP);
  const traversal = longestTraversal(world);
  const tw = performance.now();
  warmUp(world, frames);
  const warmMs = performance.now() - tw;
  const times = timeSteps(world, Math.ceil(steps / 2));
  const work = workload(world);
  const step = stats(times.step);
  console.log(
    `  warm-up ${frames} steps (longest path traversal ${traversal} frames` +
      `${frames < traversal ? ': NOT at steady state' : ''}), ${ms(warmMs / frames)} per step`,
  );
  console.log(
    `  samples ${num(initial.samples)} at compile (asked ${num(spec.samples)}), ` +
      `${num(times.samples[0])}–${num(times.samples[1])} while timed; ` +
      `live particles ${num(times.particles[0])}–${num(times.particles[1])} (asked ${num(spec.particles)})`,
  );
  console.log(
    `  each sample meets ${(work.pairsInRange / Math.max(1, work.influenced)).toFixed(1)} particles ` +
      `in range (mean); ${work.meshedStrokes} filled strokes re-triangulated; ` +
      `${work.rigidSegments} rigid segments`,
  );
  console.log(
    `  ${times.step.length} bare steps timed, and ${times.stages.motion.length} with a probe ` +
      `for the stages (alternating)`,
  );
  const rows: string[][] = [['step', ...cells(step), '']];
  let sum = 0;
  for (const s of STAGES) {
    const st = stats(times.stages[s]);
    sum += st.median;
    rows.push([`  ${s}`, ...cells(st), `${((100 * st.median) / step.median).toFixed(0)}%`]);
  }
  rows.push(['  (sum of stage medians)', ms(sum), '', '', '']);
  printTable(['', 'median', 'p10', 'p90', 'of step'], rows);
  return { times, work, step };
}

/**
 * The C yardstick on the scene's state after timing: influence and stretch in JS and
 * in a C -O3 port over the same snapshot (bench/yardstick.ts). Returns summary lines.
 */
function versusC(name: string, world: World): string[] {
  const result = yardstick(world, YARDSTICK_REPEATS);
  if (typeof result === 'string') {
    console.log(`  ${result}`);
    return [`${name.padEnd(12)} ${result}`];
  }
  console.log(
    `  vs C (bench/yardstick.c, cc -O3, same snapshot; medians of CPU time, ${YARDSTICK_REPEATS} runs of each kernel alone, JS and C in turns):`,
  );
  printTable(
    ['', 'JS', 'C', 'JS / C', 'target', 'agree (worst rel. error)'],
    result.map((r) => [
      `  ${r.stage}`,
      ms(r.js),
      ms(r.c),
      `×${(r.js / r.c).toFixed(2)}`,
      r.js <= 2 * r.c ? 'met (≤ ×2)' : 'MISSED (≤ ×2)',
      `${agrees(r) ? 'yes' : 'NO'} (${r.worst.toExponential(1)})`,
    ]),
  );
  // The step's own influence loop where WebAssembly runs (influenceKernel.ts).
  const wasm = result.find((r) => r.wasm)?.wasm;
  const influence = result.find((r) => r.stage === 'influence');
  if (wasm && influence) {
    console.log(
      `  influence in WebAssembly SIMD (the step's loop here): ${ms(wasm.ms)}, ` +
        `×${(wasm.ms / influence.c).toFixed(2)} of C, ×${(influence.js / wasm.ms).toFixed(2)} faster than JS; ` +
        `${wasm.sameBits ? 'the same bits as JS' : 'NOT the same bits as JS'}`,
    );
  }
  const bad = result.filter((r) => !agrees(r));
  if (bad.length > 0) {
    console.log(`  C and JS DISAGREE on ${bad.map((r) => r.stage).join(', ')} (tolerance 1e-9)`);
  }
  return result.flatMap((r) => [
    `${name.padEnd(12)} ${r.stage.padEnd(9)} JS ${ms(r.js).padStart(9)}  C ${ms(r.c).padStart(9)}  ×${(r.js / r.c).toFixed(2)}${agrees(r) ? '' : ' (DISAGREE)'}`,
    ...(r.wasm
      ? [
          `${name.padEnd(12)} ${r.stage.padEnd(9)} WASM ${ms(r.wasm.ms).padStart(7)}  C ${ms(r.c).padStart(9)}  ×${(r.wasm.ms / r.c).toFixed(2)}${r.wasm.sameBits ? ' (same bits as JS)' : ' (NOT the same bits as JS)'}`,
        ]
      : []),
  ]);
}

function verdict(median: number, target: number): string {
  if (median <= target) return `met (${((100 * median) / target).toFixed(0)}% of it)`;
  return `MISSED by ×${(median / target).toFixed(2)} (+${ms(median - target)})`;
}

/** The stages that take most of the step, with the work each had and its unit cost. */
function bounds(times: StepTimes, w: Workload): string[] {
  const medians = STAGES.map((s) => [s, stats(times.stages[s]).median] as const);
  const total = medians.reduce((a, [, m]) => a + m, 0);
  const sorted = [...medians].sort((a, b) => b[1] - a[1]);
  const lines = ['bounded by (stage, share of the stage sum, its work per step):'];
  let covered = 0;
  for (const [stage, m] of sorted) {
    if (covered >= 0.85 * total || lines.length > 4) break;
    covered += m;
    lines.push(`${stage} ${ms(m)} (${((100 * m) / total).toFixed(0)}%): ${describe(stage, m, w)}`);
  }
  return lines;
}

function describe(stage: Stage, m: number, w: Workload): string {
  const per = (n: number) => ns((m * 1e6) / Math.max(1, n));
  switch (stage) {
    case 'influence':
      return (
        `${num(w.pairsTested)} particle–sample pairs tested (the particles listed in each ` +
        `sample's grid cell), ${num(w.pairsInRange)} in range, ` +
        `${(w.pairsTested / Math.max(1, w.pairsInRange)).toFixed(1)}× more tested than used; ` +
        `${per(w.pairsTested)} per tested pair, ${per(w.pairsInRange)} per pair in range`
      );
    case 'stretch':
      return `${num(w.stretchPairs)} pair corrections (iterations × pairs), ${per(w.stretchPairs)} each`;
    case 'resample':
      return `${num(w.dynamicSamples)} samples in ${num(w.dynamicStrokes)} dynamic strokes, ${per(w.dynamicSamples)} per sample`;
    case 'triangulate':
      return (
        `${num(w.meshedStrokes)} filled strokes of ${num(w.meshedSamples)} samples ` +
        `(largest ${w.largestMesh}), ${per(w.meshedStrokes)} per stroke, ${per(w.meshedSamples)} per sample`
      );
    case 'rigidity':
      return `${num(w.rigidSegments)} rigid segments of ${num(w.rigidSamples)} samples, ${per(w.rigidSamples)} per sample`;
    case 'anchor':
      return `${num(w.samples)} samples visited, ${per(w.samples)} each`;
    case 'emit':
    case 'move':
      return `${num(w.particles)} particles of ${num(w.brushes)} brushes, ${per(w.particles)} per particle`;
    case 'motion':
      return `${w.layers} layers`;
    case 'tint':
    case 'elastic':
    case 'inertia':
    case 'body':
    case 'velocity':
      return `${num(w.dynamicSamples)} samples of dynamic strokes, ${per(w.dynamicSamples)} per sample`;
  }
}

// ---- scaling -------------------------------------------------------------------

interface ScalingRow {
  label: string;
  spec: BenchSceneSpec;
  /** Row this one doubles (for the per-doubling ratio), by label. */
  from: string | null;
}

function scaling(): string[] {
  const medium = STANDARD_SCENES.find((s) => s.name === 'medium')!;
  const base = medium.spec;
  const w0 = base.width ?? 1280;
  const h0 = base.height ?? 720;
  // Area ×2 doubles the width, ×4 the height too: whole copies of the base layout.
  const scaled = (samples: number, particles: number, area: 1 | 2 | 4): BenchSceneSpec => ({
    ...base,
    samples: Math.round(base.samples * samples),
    particles: Math.round(base.particles * particles),
    layers: (base.layers ?? 1) * area,
    width: w0 * (area >= 2 ? 2 : 1),
    height: h0 * (area === 4 ? 2 : 1),
  });
  const rows: ScalingRow[] = [
    { label: 'samples ×1', spec: scaled(1, 1, 1), from: null },
    { label: 'samples ×2', spec: scaled(2, 2, 2), from: 'samples ×1' },
    { label: 'samples ×4', spec: scaled(4, 4, 4), from: 'samples ×2' },
    { label: 'particles ×2', spec: scaled(1, 2, 2), from: 'samples ×1' },
    { label: 'particles ×4', spec: scaled(1, 4, 4), from: 'particles ×2' },
    { label: 'particles ×2, base canvas', spec: scaled(1, 2, 1), from: 'samples ×1' },
    {
      label: 'particles ×4, base canvas',
      spec: scaled(1, 4, 1),
      from: 'particles ×2, base canvas',
    },
  ];
  heading(
    `scaling — from the medium scene's spec (${num(base.samples)} samples, ${num(base.particles)} particles, ${w0}×${h0})`,
  );
  for (const line of SCALING_NOTE) console.log(`  ${line}`);
  console.log(
    `  Each run is generated, validated and warmed up as above (at most ${WARM_CAP} steps);` +
      ` then all are timed in turns, ${SCALING_ROUNDS} rounds of ${SCALING_STEPS / SCALING_ROUNDS}` +
      ' steps each (half probed), so a busy spell of the machine hits every row alike.',
  );
  const runs = rows.map((row) => {
    const loaded = loadScene(makeBenchScene(row.spec));
    if (!loaded.ok) {
      console.error(`scaling scene "${row.label}" does not validate:`);
      for (const e of loaded.errors.slice(0, 10)) console.error(`  ${formatSceneError(e)}`);
      process.exit(1);
    }
    const world = compile(loaded.scene);
    warmUp(world, warmUpFrames(world, WARM_CAP));
    return { row, world, times: newStepTimes(world) };
  });
  for (let round = 0; round < SCALING_ROUNDS; round++) {
    for (const run of runs) timeSteps(run.world, SCALING_STEPS / SCALING_ROUNDS / 2, run.times);
  }
  const results = new Map<string, { step: number; samples: number; particles: number }>();
  const table: string[][] = [];
  const verdicts: string[] = [];
  for (const { row, world, times } of runs) {
    const work = workload(world);
    const step = stats(times.step).median;
    const stage = (s: Stage) => ms(stats(times.stages[s]).median);
    results.set(row.label, { step, samples: work.samples, particles: work.particles });
    const base1 = results.get('samples ×1')!;
    let doubling = '';
    if (row.from) {
      const prev = results.get(row.from)!;
      const ratio = step / prev.step;
      const ok = ratio <= DOUBLING_TARGET;
      doubling = `×${ratio.toFixed(2)}${ok ? '' : ' (over 2.1)'}`;
      if (!row.label.includes('base canvas')) {
        verdicts.push(
          `${`${row.label} vs ${row.from}`.padEnd(28)} ×${ratio.toFixed(2)} time ` +
            `(samples ×${(work.samples / prev.samples).toFixed(2)}, particles ×${(work.particles / prev.particles).toFixed(2)}): ` +
            `${ok ? 'met' : `MISSED by ×${(ratio / DOUBLING_TARGET).toFixed(2)}`} (target ≤ ${DOUBLING_TARGET}×)`,
        );
      }
    }
    table.push([
      row.label,
      `${row.spec.width}×${row.spec.height}`,
      String(row.spec.layers),
      num(work.samples),
      num(work.particles),
      (work.pairsInRange / Math.max(1, work.influenced)).toFixed(1),
      ms(step),
      `×${(step / base1.step).toFixed(2)}`,
      doubling,
      stage('influence'),
      stage('stretch'),
      stage('resample'),
      stage('triangulate'),
    ]);
  }
  printTable(
    [
      'run',
      'canvas',
      'layers',
      'samples',
      'particles',
      'in range/sample',
      'step',
      'vs ×1',
      'vs half',
      'influence',
      'stretch',
      'resample',
      'triangulate',
    ],
    table,
  );
  console.log('  (samples and particles as counted after the timed steps; stage columns: medians)');
  for (const v of verdicts) console.log(`  doubling: ${v}`);
  return verdicts.map((v) => `scaling: ${v}`);
}

// ---- output --------------------------------------------------------------------

function printMachine(when: 'start' | 'end'): void {
  const load = os
    .loadavg()
    .map((l) => l.toFixed(2))
    .join(' ');
  if (when === 'start') {
    heading(`Energy Brushes benchmarks${QUICK ? ' (--quick)' : ''}`);
    console.log(
      `  ${os.cpus()[0]?.model ?? 'cpu'}, ${os.availableParallelism()} cores (nproc), ` +
        `node ${process.version}, ${process.platform} ${process.arch}`,
    );
    console.log("  one core: the step runs on Node's main thread; times by performance.now()");
  }
  console.log(
    `  ${when}: load average ${load}; speed check ${calibrate().toFixed(2)} ns per sqrt-loop ` +
      'iteration (higher than usual = a busy machine)',
  );
}

/** ns per iteration of a fixed floating-point loop: shows how contended the core is. */
function calibrate(): number {
  const a = new Float64Array(1 << 20);
  for (let i = 0; i < a.length; i++) a[i] = i * 0.5;
  const runs: number[] = [];
  let sink = 0;
  for (let r = 0; r < 7; r++) {
    const t = performance.now();
    let s = 0;
    for (let i = 0; i < a.length; i++) s += Math.sqrt(a[i] * a[i] + 1);
    sink += s;
    runs.push(((performance.now() - t) * 1e6) / a.length);
  }
  if (sink < 0) console.log(sink); // keeps the loop from being optimized away
  return stats(runs).median;
}

function heading(text: string): void {
  console.log(`\n== ${text}`);
}

function cells(s: ReturnType<typeof stats>): string[] {
  return [ms(s.median), ms(s.p10), ms(s.p90)];
}

function spread(s: ReturnType<typeof stats>): string {
  return `${ms(s.median)} (${ms(s.p10, false)}–${ms(s.p90)})`;
}

/** Milliseconds with three significant digits, at least to the µs. */
function ms(v: number, unit = true): string {
  const digits = v >= 100 ? 0 : v >= 10 ? 1 : v >= 1 ? 2 : 3;
  return `${v.toFixed(digits)}${unit ? ' ms' : ''}`;
}

function ns(v: number): string {
  return v >= 1000 ? `${(v / 1000).toFixed(1)} µs` : `${v.toFixed(v >= 10 ? 0 : 1)} ns`;
}

function num(n: number): string {
  return Math.round(n).toLocaleString('en-US');
}

/** Columns padded to their widest cell: the first left-aligned, the rest right-aligned. */
function printTable(header: string[], rows: string[][]): void {
  const all = [header, ...rows];
  const widths = header.map((_, c) => Math.max(...all.map((r) => (r[c] ?? '').length)));
  for (const r of all) {
    const line = r
      .map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c])))
      .join('  ');
    console.log(`  ${line.trimEnd()}`);
  }
}

await main();
