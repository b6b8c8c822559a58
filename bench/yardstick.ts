/**
 * The C yardstick (issue 13, item 1): how far the influence and stretch stages' JS
 * loops are from a plain C -O3 port of them (bench/yardstick.c) doing the same work on
 * the same data. A world's current state (positions, flags, rest lengths, the particle
 * grid and its packed items) is written to a file of doubles; the C program times each
 * stage over it and writes its results back; the JS kernels are timed on the very same
 * snapshot, and the two results must agree within 1e-9 relative (see `worstError`).
 *
 * Both sides time the kernels alone, by CPU time (see cpuMs): influence is addVelocities over every dynamic
 * stroke (the step's integration and static forces aside), stretch is the stage's loop
 * as world.ts runs it (a line's applyStretch; a mesh's stretchMesh, then applyBend).
 * Needs `cc` on the PATH; without one, says so and is skipped.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import type { World } from '../src/core/index.ts';
import type { LayerState } from '../src/core/sim/world.ts';
import type { StrokeState } from '../src/core/strokes/strokeState.ts';
import { addVelocities } from '../src/core/particles/influence.ts';
import { influenceKernel } from '../src/core/particles/influenceKernel.ts';
import { applyStretch } from '../src/core/strokes/stretch.ts';
import { applyBend } from '../src/core/strokes/bend.ts';
import { stretchMesh } from '../src/core/strokes/strokeMesh.ts';
import { stats } from './measure.ts';

/** Agreement asked of C and JS: |c − js| ≤ TOLERANCE·(|js| + 1e-6·max|js|). */
const TOLERANCE = 1e-9;
const STRIDE = 8; // influence.ts's packed item layout (INDEX at 7, KIND at 6)
const CUSTOM = 4;
/** The repeats are split into this many turns of JS then C. */
const ROUNDS = 5;

export interface YardstickStage {
  stage: 'influence' | 'stretch';
  /** Medians, ms, over the repeats. */
  js: number;
  c: number;
  /** Largest |c − js| / (|js| + 1e-6·max|js|) over the stage's outputs. */
  worst: number;
  /**
   * The WebAssembly kernel the step uses (influence only; influenceKernel.ts): its
   * median, ms, and whether its results equal the JS loop's to the bit.
   */
  wasm?: { ms: number; sameBits: boolean };
}

let binary: string | null | undefined;

/** Build bench/yardstick.c once per process; null (and why) when there is no compiler. */
function build(): { exe: string } | { skipped: string } {
  if (binary === null) return { skipped: 'no C compiler (cc) found' };
  if (binary) return { exe: binary };
  const source = fileURLToPath(new URL('./yardstick.c', import.meta.url));
  const exe = path.join(mkdtempSync(path.join(os.tmpdir(), 'eb-yardstick-')), 'yardstick');
  try {
    execFileSync('cc', ['-O3', '-march=native', '-ffp-contract=off', '-o', exe, source, '-lm'], {
      stdio: ['ignore', 'ignore', 'pipe'],
    });
  } catch (e) {
    binary = null;
    const err = e as NodeJS.ErrnoException & { stderr?: Buffer };
    if (err.code === 'ENOENT') return { skipped: 'no C compiler (cc) found' };
    return {
      skipped: `cc failed: ${
        String(err.stderr ?? err.message)
          .trim()
          .split('\n')[0]
      }`,
    };
  }
  binary = exe;
  return { exe };
}

interface Entry {
  layer: LayerState;
  st: StrokeState;
  xy: Float64Array;
  vel: Float64Array;
}

/**
 * Time both stages in JS and in C on the world's current state, `repeats` times each
 * (medians). The world is left as it was. Returns the stages, or why it was skipped.
 */
export function yardstick(world: World, repeats: number): YardstickStage[] | string {
  const built = build();
  if ('skipped' in built) return `C yardstick skipped: ${built.skipped}`;
  const layers = (world.layers as LayerState[]).filter((l) => l.doc.running);
  const entries: Entry[] = [];
  for (const layer of layers) {
    for (const st of layer.strokes) {
      if (!st.dynamic) continue;
      const n = st.vertexCount;
      entries.push({ layer, st, xy: st.s.xy.slice(0, n * 2), vel: new Float64Array(n * 2) });
    }
  }

  const dir = path.dirname(built.exe);
  const input = path.join(dir, 'in.f64');
  const output = path.join(dir, 'out.f64');
  writeFileSync(input, serialize(layers, entries));

  // JS and C in turns, so that a busy spell of the machine slows both alike.
  const times = {
    jsInfluence: [] as number[],
    jsStretch: [] as number[],
    wasmInfluence: [] as number[],
  };
  const cInfluence: number[] = [];
  const cStretch: number[] = [];
  const perRound = Math.max(1, Math.ceil(repeats / ROUNDS));
  let jsStretched: Float64Array[] = [];
  let wasmVel: Float64Array[] | null = null;
  for (let round = 0; round < ROUNDS; round++) {
    jsStretched = timeJs(entries, perRound, times);
    wasmVel = timeWasm(layers, perRound, times.wasmInfluence);
    const lines = execFileSync(built.exe, [input, output, String(perRound)], { encoding: 'utf8' });
    for (const line of lines.trim().split('\n')) {
      const [a, b] = line.split(/\s+/).map(Number);
      cInfluence.push(a);
      cStretch.push(b);
    }
  }
  const raw = readFileSync(output);
  const out = new Float64Array(raw.buffer, raw.byteOffset, raw.byteLength / 8);
  let at = 0;
  const cVel = entries.map((e) => out.subarray(at, (at += e.vel.length)));
  const cXy = entries.map((e) => out.subarray(at, (at += e.vel.length)));
  return [
    {
      stage: 'influence',
      js: stats(times.jsInfluence).median,
      c: stats(cInfluence).median,
      worst: worstError(
        entries.map((e) => e.vel),
        cVel,
      ),
      wasm: wasmVel
        ? {
            ms: stats(times.wasmInfluence).median,
            sameBits: sameBits(
              entries.map((e) => e.vel),
              wasmVel,
            ),
          }
        : undefined,
    },
    {
      stage: 'stretch',
      js: stats(times.jsStretch).median,
      c: stats(cStretch).median,
      worst: worstError(jsStretched, cXy),
    },
  ];
}

/**
 * Time the JS kernels `repeats` times on the snapshot, appending to `times`; returns
 * the stretched positions and leaves every stroke at its snapshot.
 */
function timeJs(
  entries: Entry[],
  repeats: number,
  times: { jsInfluence: number[]; jsStretch: number[] },
): Float64Array[] {
  for (let r = 0; r < repeats; r++) {
    for (const e of entries) {
      e.vel.fill(0);
      e.st.s.xy.set(e.xy);
    }
    let t = cpuMs();
    for (const { layer, st, vel } of entries) {
      const { brushes, particles, grid } = layer;
      addVelocities(brushes, particles, grid, st.s.xy, st.s.anchored, st.vertexCount, vel);
    }
    times.jsInfluence.push(cpuMs() - t);
    for (const e of entries) e.st.s.xy.set(e.xy);
    t = cpuMs();
    for (const { layer, st } of entries) {
      const it = layer.doc.stretch;
      if (it <= 0) continue;
      if (st.mesh) {
        stretchMesh(st.mesh, st.s.xy, st.s.anchored, it);
        applyBend(st);
      } else applyStretch(st, it);
    }
    times.jsStretch.push(cpuMs() - t);
  }
  const stretched = entries.map((e) => e.st.s.xy.slice(0, e.st.vertexCount * 2));
  for (const e of entries) e.st.s.xy.set(e.xy);
  return stretched;
}

/**
 * Time the WebAssembly kernel `repeats` times on the snapshot (one call a layer, as
 * the step makes), appending to `times`; returns its velocities a stroke at a time
 * in the entries' order, or null where it cannot run.
 */
function timeWasm(layers: LayerState[], repeats: number, times: number[]): Float64Array[] | null {
  const kernel = influenceKernel();
  if (!kernel) return null;
  const out: Float64Array[] = [];
  for (let r = 0; r < repeats; r++) {
    const t = cpuMs();
    for (const l of layers) kernel.layerVelocities(l.brushes, l.particles, l.grid, l.strokes);
    times.push(cpuMs() - t);
  }
  for (const l of layers) {
    const vel = kernel.layerVelocities(l.brushes, l.particles, l.grid, l.strokes);
    if (!vel) return null;
    let at = 0;
    for (const st of l.strokes) {
      if (!st.dynamic) continue;
      out.push(vel.slice(at, (at += st.vertexCount * 2)));
    }
  }
  return out;
}

/** Whether two lists of arrays hold the same values to the bit. */
function sameBits(a: Float64Array[], b: Float64Array[]): boolean {
  if (a.length !== b.length) return false;
  return a.every((x, k) => {
    const y = b[k];
    if (x.length !== y.length) return false;
    const ux = new BigUint64Array(x.buffer, x.byteOffset, x.length);
    const uy = new BigUint64Array(y.buffer, y.byteOffset, y.length);
    return ux.every((v, i) => v === uy[i]);
  });
}

/**
 * CPU time of this process, ms. Both sides are timed by the CPU time they used, not the
 * wall clock: on a machine shared by several people a few-ms run is often descheduled,
 * and that would count against whichever side ran longer.
 */
function cpuMs(): number {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
}

/** Largest |c − js| / (|js| + 1e-6·max|js|): relative, with a floor for values near 0. */
function worstError(js: Float64Array[], c: Float64Array[]): number {
  let max = 0;
  for (const a of js) for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i]));
  let worst = 0;
  for (let k = 0; k < js.length; k++) {
    for (let i = 0; i < js[k].length; i++) {
      const err = Math.abs(c[k][i] - js[k][i]) / (Math.abs(js[k][i]) + 1e-6 * max || 1);
      // NaN on either side counts as a failure.
      worst = Math.max(worst, Number.isNaN(err) ? Infinity : err);
    }
  }
  return worst;
}

/** Whether a stage's results agree. */
export function agrees(s: YardstickStage): boolean {
  return s.worst <= TOLERANCE;
}

/** The doubles bench/yardstick.c reads, in its order. */
function serialize(layers: LayerState[], entries: Entry[]): Float64Array {
  const out: number[] = [];
  const push = (a: ArrayLike<number>, n = a.length) => {
    for (let i = 0; i < n; i++) out.push(a[i]);
  };
  // Custom particles' key-frame grids, once each, referred to by offset.
  const grids = new Map<Float64Array, number>();
  const pool: number[] = [];
  const refs = new Map<LayerState, { ref: number[]; n: number[] }>();
  for (const layer of layers) {
    const { grid: g, particles: p, brushes } = layer;
    const items = g.cols === 0 ? 0 : g.start[g.cols * g.rows];
    const ref: number[] = [];
    const size: number[] = [];
    for (let k = 0; k < items; k++) {
      let offset = -1;
      let n = 0;
      if (g.data[k * STRIDE + 6] === CUSTOM) {
        const i = g.data[k * STRIDE + 7];
        const cp = brushes[p.brush[i]]?.custom;
        const field = cp?.grids[p.keyframe[i]];
        if (cp && field) {
          if (!grids.has(field)) {
            grids.set(field, pool.length);
            for (const v of field) pool.push(v);
          }
          offset = grids.get(field)!;
          n = cp.n;
        }
      }
      ref.push(offset);
      size.push(n);
    }
    refs.set(layer, { ref, n: size });
  }
  out.push(pool.length);
  push(pool);
  out.push(layers.length);
  for (const layer of layers) {
    const g = layer.grid;
    const items = g.cols === 0 ? 0 : g.start[g.cols * g.rows];
    out.push(g.minX, g.minY, g.invCell, g.cols, g.rows, items, Math.max(0, layer.doc.stretch));
    push(g.start, g.cols * g.rows + 1);
    push(g.data, items * STRIDE);
    push(refs.get(layer)!.ref);
    push(refs.get(layer)!.n);
    const mine = entries.filter((e) => e.layer === layer);
    out.push(mine.length);
    for (const { st, xy } of mine) {
      const n = st.vertexCount;
      out.push(st.mesh ? 1 : 0, st.closed ? 1 : 0, n, st.count);
      push(xy);
      push(st.s.anchored, n);
      push(st.s.rest, st.count);
      push(st.s.bend, st.count);
      if (st.mesh) {
        out.push(st.mesh.edgeRest.length);
        push(st.mesh.edges);
        push(st.mesh.edgeRest);
      }
    }
  }
  return Float64Array.from(out);
}
