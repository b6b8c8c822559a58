/**
 * Timing one world's steps: warm-up to steady state, then per-step and per-stage
 * times, and a count of the work each stage had (to say what bounds a missed target).
 */
import { performance } from 'node:perf_hooks';
import {
  STAGES,
  particleCount,
  sampleCount,
  step,
  type Stage,
  type World,
} from '../src/core/index.ts';
// The workload count reads the world's internals (grids, strokes); only benchmarks may.
import type { LayerState } from '../src/core/sim/world.ts';

export interface Stats {
  median: number;
  p10: number;
  p90: number;
}

/** Median and 10th/90th percentiles (linear interpolation between order statistics). */
export function stats(values: readonly number[]): Stats {
  const v = [...values].sort((a, b) => a - b);
  const at = (q: number) => {
    if (v.length === 0) return NaN;
    const x = q * (v.length - 1);
    const i = Math.floor(x);
    return i + 1 < v.length ? v[i] + (v[i + 1] - v[i]) * (x - i) : v[i];
  };
  return { median: at(0.5), p10: at(0.1), p90: at(0.9) };
}

/**
 * The longest time a particle lives, in frames: a path's length over its speed. After
 * that many frames, particles die as fast as they are born (steady state).
 */
export function longestTraversal(world: World): number {
  let longest = 0;
  for (const l of world.layers) {
    for (const b of l.brushes) longest = Math.max(longest, b.length / b.doc.speed);
  }
  return Math.ceil(longest);
}

/**
 * Warm-up frames: 1.25 traversals (steady particle count after one; the rest lets the
 * strokes settle into the flow), at most `cap`.
 */
export function warmUpFrames(world: World, cap: number): number {
  return Math.min(cap, Math.ceil(1.25 * longestTraversal(world)));
}

export function warmUp(world: World, frames: number): void {
  for (let i = 0; i < frames; i++) step(world);
}

export interface StepTimes {
  /** Whole-step times, ms, of the steps run without a probe. */
  step: number[];
  /** Per-stage times, ms, summed over layers, of the steps run with the probe. */
  stages: Record<Stage, number[]>;
  /** Sample and particle counts before the first and after the last timed step. */
  samples: [number, number];
  particles: [number, number];
}

/** Empty timings for a world, to be filled by `timeSteps`. */
export function newStepTimes(world: World): StepTimes {
  const stages = Object.fromEntries(STAGES.map((s) => [s, [] as number[]])) as Record<
    Stage,
    number[]
  >;
  const samples = sampleCount(world);
  const particles = particleCount(world);
  return { step: [], stages, samples: [samples, samples], particles: [particles, particles] };
}

/**
 * Time `n` pairs of steps, alternating: a bare step (its time is the step's), then
 * one with a probe after each stage (its times split the step into stages). The
 * probe costs a clock read per stage and layer, which the bare steps do not pay;
 * alternating lets both see the same evolving scene. Appends to `into` if given, so
 * several worlds can be timed in turns (see the scaling table).
 */
export function timeSteps(world: World, n: number, into?: StepTimes): StepTimes {
  const out = into ?? newStepTimes(world);
  const acc = Object.fromEntries(STAGES.map((s) => [s, 0])) as Record<Stage, number>;
  let last = 0;
  const probe = (stage: Stage) => {
    const t = performance.now();
    acc[stage] += t - last;
    last = t;
  };
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    step(world);
    out.step.push(performance.now() - t0);
    for (const s of STAGES) acc[s] = 0;
    last = performance.now();
    step(world, probe);
    for (const s of STAGES) out.stages[s].push(acc[s]);
  }
  out.samples[1] = sampleCount(world);
  out.particles[1] = particleCount(world);
  return out;
}

/** What each stage had to do in the world's current state. */
export interface Workload {
  layers: number;
  brushes: number;
  /** Samples the influence stage moves (dynamic, not anchored). */
  influenced: number;
  /** Particle–sample pairs the influence stage tests (the particles listed in a sample's grid cell). */
  pairsTested: number;
  /** Of those, pairs within the particle's radius (those that contribute). */
  pairsInRange: number;
  /** Samples of dynamic strokes (stretch and resample visit each), and those strokes. */
  dynamicSamples: number;
  dynamicStrokes: number;
  /** All samples, static ones included (the anchor stage visits each). */
  samples: number;
  particles: number;
  stretchPairs: number;
  rigidSegments: number;
  rigidSamples: number;
  /** Dynamic filled or textured strokes, re-triangulated every step, and their samples. */
  meshedStrokes: number;
  meshedSamples: number;
  largestMesh: number;
}

export function workload(world: World): Workload {
  const w: Workload = {
    layers: world.layers.length,
    brushes: 0,
    influenced: 0,
    pairsTested: 0,
    pairsInRange: 0,
    dynamicSamples: 0,
    dynamicStrokes: 0,
    samples: 0,
    particles: 0,
    stretchPairs: 0,
    rigidSegments: 0,
    rigidSamples: 0,
    meshedStrokes: 0,
    meshedSamples: 0,
    largestMesh: 0,
  };
  for (const layer of world.layers as LayerState[]) {
    if (!layer.doc.running) continue;
    w.brushes += layer.brushes.length;
    const { grid: g, particles: p } = layer;
    w.particles += p.count;
    for (const st of layer.strokes) {
      w.samples += st.count;
      if (!st.dynamic) continue;
      w.dynamicStrokes++;
      w.dynamicSamples += st.count;
      w.stretchPairs += layer.doc.stretch * (st.closed ? st.count : st.count - 1);
      for (const seg of st.segments) {
        w.rigidSegments++;
        w.rigidSamples += seg.m;
      }
      if (st.meshed) {
        w.meshedStrokes++;
        w.meshedSamples += st.count;
        w.largestMesh = Math.max(w.largestMesh, st.count);
      }
      const { xy, anchored } = st.s;
      for (let i = 0; i < st.count; i++) {
        if (anchored[i]) continue;
        w.influenced++;
        if (g.cols === 0 || p.count === 0) continue;
        const x = xy[i * 2];
        const y = xy[i * 2 + 1];
        const col = Math.floor((x - g.minX) / g.cell);
        const row = Math.floor((y - g.minY) / g.cell);
        if (col < 0 || row < 0 || col >= g.cols || row >= g.rows) continue;
        const c = row * g.cols + col;
        for (let k = g.start[c]; k < g.start[c + 1]; k++) {
          const q = g.items[k];
          w.pairsTested++;
          const r = p.curSize[q];
          if ((x - p.x[q]) ** 2 + (y - p.y[q]) ** 2 < r * r) w.pairsInRange++;
        }
      }
    }
  }
  return w;
}
