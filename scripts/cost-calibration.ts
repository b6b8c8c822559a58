/**
 * The cost model's calibration (issue 15): for each scene of test/support/costScenes.ts
 * (one term each) and the heavy files of the hostile corpus that load, the model's
 * estimate per term against what a step measures here, term by term:
 *
 *   samples    the stages after influence (tint, elastic, anchor, stretch, rigidity,
 *              resample, triangulate), per line sample and per mesh vertex;
 *   particles  emit and move, and the particle grid's build (timed again apart);
 *   influence  the influence stage less the grid and the forces, per pair the model counts;
 *   forces     the static forces over the free samples (timed again apart).
 *
 * The bench's standard scenes are measured the same way.
 *
 * Then each scene at the largest size the model accepts (the worst accepted scene of
 * its kind), stepped to its steady state: median step and memory, which must stay
 * within about 1 s and 1 GB. Step times are medians of the timed steps; the load
 * average is printed, since the machine is shared.
 *
 *   node --expose-gc --import tsx scripts/cost-calibration.ts [--only WORD] [--skip-worst]
 *        [--warm N] [--timed N] [--grow N]
 *
 * --grow N steps the worst scenes N frames more and prints how far their lines grew
 * (the model's "grown" estimate assumes they reach their capacity).
 */
import { readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { compile, step, STAGES, type Stage, type World } from '../src/core/sim/world.ts';
import { buildParticleGrid } from '../src/core/particles/particleGrid.ts';
import { packParticleItems } from '../src/core/particles/influence.ts';
import { addForceVelocity } from '../src/core/sim/staticForces.ts';
import { COST_SCENES, largestAccepted, verdict, type Verdict } from '../test/support/costScenes.ts';
import { hostileCorpus } from '../test/support/hostileCorpus.ts';
import type { SceneCost } from '../src/core/load/sceneCost.ts';

const args = process.argv.slice(2);
const opt = (name: string, d: number) => {
  const i = args.indexOf(name);
  return i >= 0 ? Number(args[i + 1]) : d;
};
const only = args.includes('--only') ? args[args.indexOf('--only') + 1] : '';
const warm = opt('--warm', 40);
const timed = opt('--timed', 5);
const grow = opt('--grow', 0);

const gc = (globalThis as { gc?: () => void }).gc;
const memoryNow = () => {
  const m = process.memoryUsage();
  return m.heapUsed + m.external;
};
const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? s[Math.floor((s.length - 1) / 2)] : 0;
};

/** The stages that work per sample: tint onward (STAGES is in step order). */
const SAMPLE_STAGES: readonly Stage[] = STAGES.slice(STAGES.indexOf('tint'));

interface Measured {
  step: number;
  terms: { samples: number; particles: number; influence: number; forces: number };
  samples: number;
  meshVertices: number;
  particles: number;
  /** Particle–sample pairs the influence loop tested (its cell's items), and those in range. */
  tested: number;
  inRange: number;
  /** Entries of the particle grids: a particle is listed in every cell its disk reaches. */
  gridItems: number;
  /** Of terms.particles, the grids' build and pack. */
  gridSeconds: number;
  memory: number;
  frames: number;
}

/** What the influence stage met in the last step: pairs tested and pairs in range. */
function countPairs(world: World): { tested: number; inRange: number } {
  let tested = 0;
  let inRange = 0;
  for (const l of world.layers) {
    const g = l.grid;
    const p = l.particles;
    if (g.cols === 0 || !l.doc.running) continue;
    for (const st of l.strokes) {
      if (!st.dynamic) continue;
      const { xy, anchored } = st.s;
      for (let s = 0; s < st.vertexCount; s++) {
        if (anchored[s]) continue;
        const x = xy[s * 2];
        const y = xy[s * 2 + 1];
        const col = Math.floor((x - g.minX) * g.invCell);
        const row = Math.floor((y - g.minY) * g.invCell);
        if (col < 0 || row < 0 || col >= g.cols || row >= g.rows) continue;
        const c = row * g.cols + col;
        tested += g.start[c + 1] - g.start[c];
        for (let k = g.start[c]; k < g.start[c + 1]; k++) {
          const i = g.items[k];
          const r = p.curSize[i];
          if ((x - p.x[i]) ** 2 + (y - p.y[i]) ** 2 < r * r) inRange++;
        }
      }
    }
  }
  return { tested, inRange };
}

/** Time to rebuild every layer's particle grid as the step did (it is a pure function of the particles). */
function gridSeconds(world: World): number {
  const t0 = performance.now();
  for (const l of world.layers) {
    buildParticleGrid(l.grid, l.particles);
    packParticleItems(l.grid, l.particles);
  }
  return (performance.now() - t0) / 1000;
}

/** Time of the static forces over every free sample, as the influence stage adds them. */
function forceSeconds(world: World): number {
  const v = { x: 0, y: 0 };
  const t0 = performance.now();
  for (const l of world.layers) {
    if (l.forces.length === 0 || !l.doc.running) continue;
    for (const st of l.strokes) {
      if (!st.dynamic) continue;
      const { xy, anchored } = st.s;
      for (let i = 0; i < st.vertexCount; i++) {
        if (anchored[i]) continue;
        addForceVelocity(l.forces, xy[i * 2], xy[i * 2 + 1], l.offset.x, l.offset.y, v);
      }
    }
  }
  return (performance.now() - t0) / 1000;
}

function measure(
  v: Extract<Verdict, { ok: true }>,
  warmFrames: number,
  timedFrames: number,
): Measured {
  gc?.();
  const before = memoryNow();
  let peak = before;
  const world = compile(v.scene);
  peak = Math.max(peak, memoryNow());
  for (let i = 0; i < warmFrames; i++) {
    step(world);
    if (i % 8 === 0) peak = Math.max(peak, memoryNow());
  }
  const steps: number[] = [];
  const stage: Record<Stage, number[]> = Object.fromEntries(STAGES.map((s) => [s, []])) as never;
  const grid: number[] = [];
  const force: number[] = [];
  for (let i = 0; i < timedFrames; i++) {
    const times: Partial<Record<Stage, number>> = {};
    let last = performance.now();
    const t0 = last;
    step(world, (s) => {
      const now = performance.now();
      times[s] = (now - last) / 1000;
      last = now;
    });
    steps.push((performance.now() - t0) / 1000);
    for (const s of STAGES) stage[s].push(times[s] ?? 0);
    grid.push(gridSeconds(world));
    force.push(forceSeconds(world));
    peak = Math.max(peak, memoryNow());
  }
  const med = (s: Stage) => median(stage[s]);
  const g = median(grid);
  const f = median(force);
  let samples = 0;
  let meshVertices = 0;
  let particles = 0;
  let gridItems = 0;
  for (const l of world.layers) {
    particles += l.particles.count;
    if (l.grid.cols > 0) gridItems += l.grid.start[l.grid.cols * l.grid.rows];
    for (const st of l.strokes) {
      samples += st.count;
      meshVertices += st.vertexCount - st.count;
    }
  }
  return {
    ...countPairs(world),
    gridItems,
    gridSeconds: g,
    step: median(steps),
    terms: {
      samples: SAMPLE_STAGES.reduce((a, s) => a + med(s), 0) + med('motion'),
      particles: med('emit') + med('move') + g,
      influence: Math.max(0, med('influence') - g - f),
      forces: f,
    },
    samples,
    meshVertices,
    particles,
    memory: peak - before,
    frames: warmFrames + timedFrames,
  };
}

const ms = (s: number) => (s >= 1 ? `${s.toFixed(2)} s` : `${(s * 1000).toFixed(1)} ms`);
const mb = (b: number) => `${(b / 2 ** 20).toFixed(0)} MB`;
const num = (n: number) => Math.round(n).toLocaleString('en-US');
const ratio = (e: number, m: number) => (m > 2e-4 ? `${(e / m).toFixed(2)}×` : '–');

function table(rows: string[][]): void {
  const widths = rows[0].map((_, c) => Math.max(...rows.map((r) => r[c].length)));
  for (const [i, r] of rows.entries()) {
    console.log(
      r.map((cell, c) => (c === 0 ? cell.padEnd(widths[c]) : cell.padStart(widths[c]))).join('  '),
    );
    if (i === 0) console.log(widths.map((w) => '-'.repeat(w)).join('  '));
  }
}

/**
 * Estimate against measurement, per term. Lines grow as they are stepped (resampling
 * adds samples as the flow stretches them: 7× in 45 frames under a swirl), so the
 * model's as-drawn terms are scaled to the samples there are now, as its grown
 * estimate scales them to the lines' capacity: the comparison is per unit of work.
 */
function termRows(name: string, c: SceneCost, m: Measured): string[][] {
  const rows: string[][] = [];
  const grown = (m.samples + m.meshVertices) / Math.max(1, c.samples + c.meshVertices);
  const scale = { samples: grown, particles: 1, influence: grown, forces: grown };
  for (const t of ['samples', 'particles', 'influence', 'forces'] as const) {
    if (c.terms[t] < 1e-4 && m.terms[t] < 1e-4) continue;
    const est = c.terms[t] * scale[t];
    const units = {
      samples: [num(c.samples + c.meshVertices), num(m.samples + m.meshVertices)],
      particles: [
        `${num(c.particles)} (${num(c.gridItems)} in cells)`,
        `${num(m.particles)} (${num(m.gridItems)} in cells)`,
      ],
      influence: [num(c.influence), `${num(m.inRange)} (${num(m.tested)} tested)`],
      forces: [num(c.forceChecks), ''],
    }[t];
    rows.push([
      `${name} · ${t}`,
      units[0],
      units[1],
      ms(est),
      ms(m.terms[t]),
      ratio(est, m.terms[t]),
    ]);
  }
  const est =
    c.terms.samples * grown + c.terms.particles + (c.terms.influence + c.terms.forces) * grown;
  rows.push([
    `${name} · step`,
    `×${grown.toFixed(2)} grown`,
    '',
    ms(est),
    ms(m.step),
    ratio(est, m.step),
  ]);
  return rows;
}

console.log(
  `cost model calibration (sceneCost.ts against this machine) — load average ${loadavg()
    .map((x) => x.toFixed(2))
    .join(' ')}; ${warm} warm-up frames, median of ${timed} timed steps\n`,
);

// 1. Per term, at calibration sizes and on the corpus's heavy files that load.
const calib: string[][] = [
  ['scene · term', 'units as drawn', 'units now', 'estimate now', 'measured', 'est/meas'],
];
for (const s of COST_SCENES) {
  if (only && !s.name.includes(only)) continue;
  if (s.term === 'bytes') continue;
  const v = verdict(s.doc(s.calibrateAt));
  if (!v.ok) {
    calib.push([`${s.name} (k=${s.calibrateAt})`, 'refused', v.error.slice(0, 60), '', '', '']);
    continue;
  }
  const m = measure(v, warm, timed);
  calib.push(...termRows(`${s.name.split(':')[0]} k=${s.calibrateAt}`, v.cost, m));
}
if (!only || only === 'bench') {
  for (const name of ['paper', 'medium', 'stress']) {
    const text = readFileSync(new URL(`../bench/scenes/${name}.json`, import.meta.url), 'utf8');
    const v = verdict(JSON.parse(text));
    if (!v.ok) {
      calib.push([`bench ${name}`, 'refused', v.error.slice(0, 60), '', '', '']);
      continue;
    }
    calib.push(...termRows(`bench ${name}`, v.cost, measure(v, warm, timed)));
  }
}
if (!only) {
  for (const f of hostileCorpus()) {
    if (!f.heavy) continue;
    const v = verdict(JSON.parse(f.text()));
    if (!v.ok) continue;
    const m = measure(v, warm, timed);
    calib.push(...termRows(`corpus ${f.name}`, v.cost, m));
  }
}
table(calib);

// 2. The worst accepted scene of each kind: the largest size the model accepts.
if (!args.includes('--skip-worst')) {
  console.log('\nthe worst accepted scene of each kind (largest size the model accepts):\n');
  const worst: string[][] = [
    [
      'scene',
      'k',
      'samples',
      'particles',
      'est. step',
      'est. grown',
      'measured step',
      'est. memory',
      'measured memory',
    ],
  ];
  for (const s of COST_SCENES) {
    if (only && !s.name.includes(only)) continue;
    const k = largestAccepted(s);
    const v = verdict(s.doc(k));
    if (!v.ok) continue;
    const m = measure(v, warm, timed);
    worst.push([
      s.name,
      String(k),
      num(m.samples + m.meshVertices),
      num(m.particles),
      ms(v.cost.seconds),
      ms(v.cost.worstSeconds),
      ms(m.step),
      mb(v.cost.bytes),
      mb(m.memory),
    ]);
    if (grow > 0) {
      const world = compile(v.scene);
      const n0 = sampleTotal(world);
      for (let i = 0; i < grow; i++) step(world);
      const t0 = performance.now();
      step(world);
      const t = (performance.now() - t0) / 1000;
      console.log(
        `  ${s.name}: after ${grow} frames ${num(sampleTotal(world))} samples (×${(sampleTotal(world) / n0).toFixed(2)} drawn), a step ${ms(t)}`,
      );
    }
  }
  table(worst);
}

function sampleTotal(world: World): number {
  let n = 0;
  for (const l of world.layers) for (const st of l.strokes) n += st.vertexCount;
  return n;
}
