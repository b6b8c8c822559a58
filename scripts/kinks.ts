/**
 * Measure sample-level kinks (the "zig-zag edges" issue) in the examples:
 * `npx tsx scripts/kinks.ts [examples/flag.json …] [--frames 1200] [--motion]`.
 *
 * A kink is a sample whose polyline turns by more than 60° between two segments both
 * shorter than 10 px (a sawtooth tooth or a single-sample cusp). A kink is *new* unless
 * the drawn shape already turns by more than 60° there (a rectangle's corners): drawn
 * corners are found on the frame-0 samples. Anchored and rigid samples keep their
 * identity (their `home` is where they were drawn), so they are matched exactly; free
 * samples are renewed by resampling, so a free sample within 1.5 drawn spacings (by
 * arc-length fraction) of a drawn corner is not counted.
 *
 * Per example and layer it prints the max and the mean over frames of the new-kink
 * fraction (new kinks / the layer's dynamic samples), and the frame of the max. With
 * --motion it also prints the mean distance a free sample moves per frame (influence
 * and constraints, before resampling) over seconds 2–5 and 20–30 (so it runs 1800
 * frames at least).
 */
import { readFileSync, readdirSync } from 'node:fs';
import { compile, parseSceneText, step, type World } from '../src/core/index.ts';
import type { StrokeState } from '../src/core/strokeState.ts';

const TURN = (60 * Math.PI) / 180;
const SHORT = 10;
const COS_TURN = Math.cos(TURN);

const args = process.argv.slice(2);
const flag = (name: string) => args.includes(name);
const option = (name: string, fallback: number) => {
  const i = args.indexOf(name);
  return i >= 0 ? Number(args[i + 1]) : fallback;
};
const motion = flag('--motion');
const frames = option('--frames', 1200);
const files = args.filter((a) => a.endsWith('.json'));
if (files.length === 0)
  for (const f of readdirSync('examples').sort())
    if (f.endsWith('.json')) files.push(`examples/${f}`);

/** Whether sample i turns by more than 60°; `short` also asks both segments be < 10 px. */
function turns(xy: Float64Array, n: number, closed: boolean, i: number, short: boolean): boolean {
  if (!closed && (i === 0 || i === n - 1)) return false;
  const a = (i + n - 1) % n;
  const b = (i + 1) % n;
  const ux = xy[i * 2] - xy[a * 2];
  const uy = xy[i * 2 + 1] - xy[a * 2 + 1];
  const vx = xy[b * 2] - xy[i * 2];
  const vy = xy[b * 2 + 1] - xy[i * 2 + 1];
  const lu = Math.sqrt(ux * ux + uy * uy);
  const lv = Math.sqrt(vx * vx + vy * vy);
  if (lu < 1e-9 || lv < 1e-9) return false;
  if (short && (lu >= SHORT || lv >= SHORT)) return false;
  return (ux * vx + uy * vy) / (lu * lv) < COS_TURN;
}

/** Arc-length fraction of each sample (0 at sample 0, 1 at the end / back at 0 for loops). */
function arcFractions(st: StrokeState): Float64Array {
  const { xy } = st.s;
  const n = st.count;
  const u = new Float64Array(n);
  let total = 0;
  for (let i = 1; i < n; i++) {
    total += Math.sqrt((xy[i * 2] - xy[i * 2 - 2]) ** 2 + (xy[i * 2 + 1] - xy[i * 2 - 1]) ** 2);
    u[i] = total;
  }
  if (st.closed && n > 1)
    total += Math.sqrt((xy[0] - xy[n * 2 - 2]) ** 2 + (xy[1] - xy[n * 2 - 1]) ** 2);
  for (let i = 0; i < n; i++) u[i] /= total || 1;
  return u;
}

interface DrawnCorners {
  /** Arc fractions of the drawn samples that turn by more than 60°. */
  at: number[];
  /** Their drawn positions, as "x,y" keys, to match constrained samples by `home`. */
  home: Set<string>;
  /** 1.5 drawn spacings as a fraction of the drawn length. */
  tolerance: number;
}

function drawnCorners(st: StrokeState): DrawnCorners {
  const u = arcFractions(st);
  const at: number[] = [];
  const home = new Set<string>();
  for (let i = 0; i < st.count; i++) {
    if (!turns(st.s.xy, st.count, st.closed, i, false)) continue;
    at.push(u[i]);
    home.add(`${st.s.home[i * 2]},${st.s.home[i * 2 + 1]}`);
  }
  const pairs = st.closed ? st.count : st.count - 1;
  return { at, home, tolerance: 1.5 / Math.max(1, pairs) };
}

function nearCorner(c: DrawnCorners, u: number, closed: boolean): boolean {
  for (const a of c.at) {
    let d = Math.abs(a - u);
    if (closed) d = Math.min(d, 1 - d);
    if (d <= c.tolerance) return true;
  }
  return false;
}

/** New kinks and dynamic samples per layer of the world now. */
function countKinks(w: World, corners: DrawnCorners[][]): { kinks: number; samples: number }[] {
  return w.layers.map((layer, li) => {
    let kinks = 0;
    let samples = 0;
    layer.strokes.forEach((st, si) => {
      if (!st.dynamic) return;
      samples += st.count;
      const u = arcFractions(st);
      for (let i = 0; i < st.count; i++) {
        if (!turns(st.s.xy, st.count, st.closed, i, true)) continue;
        const c = corners[li][si];
        if (st.s.anchored[i] || st.s.rigid[i]) {
          if (c.home.has(`${st.s.home[i * 2]},${st.s.home[i * 2 + 1]}`)) continue;
        } else if (nearCorner(c, u[i], st.closed)) continue;
        kinks++;
      }
    });
    return { kinks, samples };
  });
}

const rows: string[] = [];
for (const file of files) {
  const r = parseSceneText(readFileSync(file, 'utf8'));
  if (!r.ok) throw new Error(`${file} does not load`);
  const w = compile(r.scene);
  const corners = w.layers.map((l) => l.strokes.map(drawnCorners));
  const stats = w.layers.map(() => ({ max: 0, maxAt: 0, sum: 0 }));
  // Motion: mean displacement of free dynamic samples within a step, before resampling.
  const windows = [
    [120, 300],
    [1200, 1800],
  ];
  const moved = windows.map(() => ({ d: 0, n: 0 }));
  let snapshot: Float64Array[] = [];
  let layerIndex = -1;
  const running = w.layers.map((l, i) => (l.doc.running ? i : -1)).filter((i) => i >= 0);
  const probe = (stage: string) => {
    if (stage === 'motion') {
      layerIndex++;
      const layer = w.layers[running[layerIndex]];
      snapshot = layer.strokes.map((st) => st.s.xy.slice(0, st.count * 2));
    } else if (stage === 'rigidity') {
      const f = w.frame;
      const k = windows.findIndex(([a, b]) => f >= a && f < b);
      if (k < 0) return;
      const layer = w.layers[running[layerIndex]];
      layer.strokes.forEach((st, si) => {
        if (!st.dynamic) return;
        const { xy, anchored } = st.s;
        for (let i = 0; i < st.count; i++) {
          if (anchored[i]) continue;
          const dx = xy[i * 2] - snapshot[si][i * 2];
          const dy = xy[i * 2 + 1] - snapshot[si][i * 2 + 1];
          moved[k].d += Math.sqrt(dx * dx + dy * dy);
          moved[k].n++;
        }
      });
    }
  };
  const total = motion ? Math.max(frames, 1800) : frames;
  for (let f = 1; f <= total; f++) {
    layerIndex = -1;
    step(w, motion ? probe : undefined);
    if (f > frames) continue;
    countKinks(w, corners).forEach((c, li) => {
      const frac = c.samples > 0 ? c.kinks / c.samples : 0;
      const s = stats[li];
      if (frac > s.max) {
        s.max = frac;
        s.maxAt = f;
      }
      s.sum += frac;
    });
  }
  const name = file.replace(/^.*\//, '').replace(/\.json$/, '');
  w.layers.forEach((layer, li) => {
    const s = stats[li];
    const drawn = corners[li].reduce((a, c) => a + c.at.length, 0);
    rows.push(
      [
        name.padEnd(7),
        layer.doc.id.padEnd(7),
        `max ${(100 * s.max).toFixed(2).padStart(6)}%`,
        `@${String(s.maxAt).padStart(4)}`,
        `mean ${(100 * (s.sum / frames)).toFixed(3).padStart(7)}%`,
        `drawn corners ${drawn}`,
      ].join('  '),
    );
  });
  if (motion)
    rows.push(
      `${name.padEnd(7)}  motion px/frame: 2–5 s ${(moved[0].d / (moved[0].n || 1)).toFixed(4)}` +
        `  20–30 s ${(moved[1].d / (moved[1].n || 1)).toFixed(4)}`,
    );
  console.log(rows.splice(0).join('\n'));
}
