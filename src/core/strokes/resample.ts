import type { Samples, StrokeState } from './strokeState.ts';
import { length } from '../math/length.ts';
import { blendTint, copyTint } from './sampleTint.ts';

/**
 * Resampling (paper, Figure 23). A stroke splits into runs of anchored or rigid
 * samples, which keep their samples, and free runs, which are resampled at the
 * stroke's original spacing. A free run's curve goes from the constrained sample
 * before it (if any) through its samples to the constrained sample after it (if
 * any); its new samples divide that curve evenly.
 *
 * Stretch targets follow: the run's pairs keep their total target length, shared
 * equally by the new pairs. (The paper's example: 3 pairs become 5, so each target
 * is scaled to 3/5 = 60%.)
 *
 * At the stroke's capacity the spacing grows until the samples fit (see
 * STROKE_GROWTH), so a stroke in a chaotic flow keeps its shape at a coarser step.
 */
export function resampleStroke(st: StrokeState): void {
  const n = st.count;
  if (n < 2) return;
  const s = st.s;
  const runCount = findFreeRuns(st);
  if (runCount === 0) return;
  const runs = runPool;

  // Choose the spacing: the original one, unless the result would not fit.
  let kept = n;
  for (let k = 0; k < runCount; k++) kept -= runs[k].b - runs[k].a + 1;
  let spacing = st.spacing;
  for (let tries = 0; tries < 32; tries++) {
    let total = kept;
    for (let k = 0; k < runCount; k++) {
      const r = runs[k];
      total += emittedCount(r, pairsFor(r, spacing, st.closed && runCount === 1 && kept === 0));
    }
    if (total <= st.capacity) break;
    spacing *= Math.max(1.1, total / st.capacity);
  }

  const out = st.spare;
  let w = 0; // samples written
  let pendingRest = -1; // a target for the pair ending at the next kept sample
  let closingRest = -1; // a target for the loop's closing pair (written at out[0])
  let i = 0;
  let runIndex = 0;
  while (i < n) {
    const r = runIndex < runCount ? runs[runIndex] : undefined;
    if (r && r.a === i) {
      const wholeLoop = st.closed && kept === 0;
      const k = pairsFor(r, spacing, wholeLoop);
      const target = sumRest(st, r) / k;
      w = emitRun(st, r, k, target, out, w, wholeLoop);
      if (wholeLoop) closingRest = target;
      else if (r.next === 0 && st.closed) closingRest = target;
      else pendingRest = target;
      i = r.b + 1;
      runIndex++;
      continue;
    }
    copySample(s, i, out, w);
    if (pendingRest >= 0) {
      out.rest[w] = pendingRest;
      pendingRest = -1;
    }
    w++;
    i++;
  }
  if (closingRest >= 0) out.rest[0] = closingRest;
  if (!st.closed) out.rest[0] = 0;
  st.spare = st.s;
  st.s = out;
  st.count = w;
  st.vertexCount = w;
}

interface FreeRun {
  a: number;
  b: number;
  /** The constrained sample before the run, or −1 at an open stroke's start. */
  prev: number;
  /** The constrained sample after the run, or −1 at an open stroke's end. */
  next: number;
  length: number;
  /** Where its curve's segment lengths start in segLengths (segment c: points c, c + 1). */
  seg: number;
}

// Reused by every stroke (resampling allocates nothing once these have grown): the
// runs of the stroke being resampled (the first findFreeRuns() of runPool; not an
// array emptied and refilled, whose backing store V8 frees and regrows), and the
// lengths of their curves' segments,
// worked out once by findFreeRuns and read again by emitRun and moveBends (the same
// values, so the same bits, as working each out three times).
const runPool: FreeRun[] = [];
let segLengths = new Float64Array(1024);

function isFree(s: Samples, i: number): boolean {
  return !s.anchored[i] && !s.rigid[i];
}

/** Find the stroke's free runs, into runPool[0 …]; returns how many. */
function findFreeRuns(st: StrokeState): number {
  const { s, count: n, closed } = st;
  let count = 0;
  // Each run's curve has at most its samples and two more points.
  if (segLengths.length < 3 * n + 2) segLengths = new Float64Array(6 * n + 4);
  let seg = 0;
  let i = 0;
  while (i < n) {
    if (!isFree(s, i)) {
      i++;
      continue;
    }
    let b = i;
    while (b + 1 < n && isFree(s, b + 1)) b++;
    const allFree = i === 0 && b === n - 1;
    const prev = i > 0 ? i - 1 : closed && !allFree ? n - 1 : -1;
    const next = b < n - 1 ? b + 1 : closed && !allFree ? 0 : -1;
    const run = runPool[count] ?? { a: 0, b: 0, prev: 0, next: 0, length: 0, seg: 0 };
    runPool[count++] = run;
    run.a = i;
    run.b = b;
    run.prev = prev;
    run.next = next;
    run.seg = seg;
    run.length = curveLength(st, run, closed && allFree);
    seg += curvePoints(run, closed && allFree) - 1;
    i = b + 1;
  }
  return count;
}

/** The sample indices along a run's curve, in order (a loop returns to its start). */
function curveIndex(run: FreeRun, c: number, wholeLoop: boolean): number {
  if (run.prev >= 0) {
    if (c === 0) return run.prev;
    c--;
  }
  const len = run.b - run.a + 1;
  if (c < len) return run.a + c;
  return wholeLoop ? run.a : run.next;
}

function curvePoints(run: FreeRun, wholeLoop: boolean): number {
  return run.b - run.a + 1 + (run.prev >= 0 ? 1 : 0) + (run.next >= 0 || wholeLoop ? 1 : 0);
}

/** The curve's length; each segment's length is kept in segLengths from run.seg. */
function curveLength(st: StrokeState, run: FreeRun, wholeLoop: boolean): number {
  const xy = st.s.xy;
  const m = curvePoints(run, wholeLoop);
  let len = 0;
  let p = curveIndex(run, 0, wholeLoop);
  for (let c = 1; c < m; c++) {
    const q = curveIndex(run, c, wholeLoop);
    const l = length(xy[q * 2] - xy[p * 2], xy[q * 2 + 1] - xy[p * 2 + 1]);
    segLengths[run.seg + c - 1] = l;
    len += l;
    p = q;
  }
  return len;
}

function pairsFor(run: FreeRun, spacing: number, wholeLoop: boolean): number {
  const k = Math.max(1, Math.round(run.length / spacing));
  return wholeLoop ? Math.max(3, k) : k;
}

/** New samples a run of k pairs writes: the curve's ends are written only when free. */
function emittedCount(run: FreeRun, k: number): number {
  return k + 1 - (run.prev >= 0 ? 1 : 0) - (run.next >= 0 ? 1 : 0);
}

/** Total stretch target of the pairs along a run's curve. */
function sumRest(st: StrokeState, run: FreeRun): number {
  const { rest } = st.s;
  let sum = 0;
  // Pair (i − 1, i) is stored at rest[i]; the closing pair at rest[0].
  const first = run.prev >= 0 ? run.a : run.a + 1;
  for (let i = first; i <= run.b; i++) sum += rest[i];
  if (run.next >= 0) sum += rest[run.next];
  if (run.prev < 0 && run.next < 0 && st.closed) sum += rest[0];
  return sum;
}

function copySample(s: Samples, i: number, out: Samples, w: number): void {
  out.xy[w * 2] = s.xy[i * 2];
  out.xy[w * 2 + 1] = s.xy[i * 2 + 1];
  out.home[w * 2] = s.home[i * 2];
  out.home[w * 2 + 1] = s.home[i * 2 + 1];
  out.rest[w] = s.rest[i];
  out.bend[w] = s.bend[i];
  out.width[w] = s.width[i];
  out.anchored[w] = s.anchored[i];
  out.rigid[w] = s.rigid[i];
  out.group[w] = s.group[i];
  if (s.uv && out.uv) {
    out.uv[w * 2] = s.uv[i * 2];
    out.uv[w * 2 + 1] = s.uv[i * 2 + 1];
  }
  if (s.tint) copyTint(s, i, out, w);
  if (s.vel && out.vel) {
    out.vel[w * 2] = s.vel[i * 2];
    out.vel[w * 2 + 1] = s.vel[i * 2 + 1];
  }
}

/**
 * Write the run's new samples at arc positions j·L/k along its curve, interpolating
 * width, texture coordinates, colour state and velocity; returns the new write position.
 */
function emitRun(
  st: StrokeState,
  run: FreeRun,
  k: number,
  target: number,
  out: Samples,
  w: number,
  wholeLoop: boolean,
): number {
  const s = st.s;
  const xy = s.xy;
  const m = curvePoints(run, wholeLoop);
  const jStart = run.prev >= 0 ? 1 : 0;
  const jEnd = run.next >= 0 || wholeLoop ? k - 1 : k;
  const step = run.length / k;
  // The arrays in locals: the loop then loads no property of s or out.
  const { width, uv, tint, vel } = s;
  const oxy = out.xy;
  const ohome = out.home;
  const orest = out.rest;
  const obend = out.bend;
  const owidth = out.width;
  const oanchored = out.anchored;
  const origid = out.rigid;
  const ogroup = out.group;
  const ouv = uv ? out.uv : null;
  const ovel = vel ? out.vel : null;
  const seg = segLengths;
  const seg0 = run.seg;
  const runLength = run.length;
  let c = 0; // current curve segment [c, c + 1]
  let p = curveIndex(run, 0, wholeLoop);
  let q = curveIndex(run, 1, wholeLoop);
  let segStart = 0;
  let segLen = seg[seg0];
  const w0 = w - jStart; // out index of the run's new sample j
  for (let j = jStart; j <= jEnd; j++) {
    const at = j === k ? runLength : j * step;
    while (c < m - 2 && segStart + segLen < at) {
      segStart += segLen;
      c++;
      p = q;
      q = curveIndex(run, c + 1, wholeLoop);
      segLen = seg[seg0 + c];
    }
    const t = segLen > 0 ? Math.min(1, Math.max(0, (at - segStart) / segLen)) : 0;
    const x = xy[p * 2] + (xy[q * 2] - xy[p * 2]) * t;
    const y = xy[p * 2 + 1] + (xy[q * 2 + 1] - xy[p * 2 + 1]) * t;
    oxy[w * 2] = ohome[w * 2] = x;
    oxy[w * 2 + 1] = ohome[w * 2 + 1] = y;
    orest[w] = j === 0 ? 0 : target;
    obend[w] = 0;
    owidth[w] = width[p] + (width[q] - width[p]) * t;
    oanchored[w] = 0;
    origid[w] = 0;
    ogroup[w] = -1;
    if (uv && ouv) {
      ouv[w * 2] = uv[p * 2] + (uv[q * 2] - uv[p * 2]) * t;
      ouv[w * 2 + 1] = uv[p * 2 + 1] + (uv[q * 2 + 1] - uv[p * 2 + 1]) * t;
    }
    if (tint) blendTint(s, p, q, t, out, w);
    if (vel && ovel) {
      ovel[w * 2] = vel[p * 2] + (vel[q * 2] - vel[p * 2]) * t;
      ovel[w * 2 + 1] = vel[p * 2 + 1] + (vel[q * 2 + 1] - vel[p * 2 + 1]) * t;
    }
    w++;
  }
  moveBends(st, run, step, jStart, jEnd, w0, out, wholeLoop);
  return w;
}

/**
 * Give each old sample's drawn bend (bend.ts) to the one new sample nearest it along
 * the curve, the others 0. Interpolating it instead spreads a drawn corner over its
 * neighbours a little at every resampling, and the bending term then rounds the
 * corner off (a drawn zig-zag lost all its corners in 40 frames at rest).
 */
function moveBends(
  st: StrokeState,
  run: FreeRun,
  step: number,
  jStart: number,
  jEnd: number,
  w0: number,
  out: Samples,
  wholeLoop: boolean,
): void {
  const { bend } = st.s;
  const m = curvePoints(run, wholeLoop);
  let at = 0;
  for (let c = 0; c < m; c++) {
    const q = curveIndex(run, c, wholeLoop);
    // Segment c − 1 ends at point c (point 0 adds nothing: at stays 0).
    if (c > 0) at += segLengths[run.seg + c - 1];
    const j = Math.round(at / step);
    if (j < jStart || j > jEnd || bend[q] <= out.bend[w0 + j]) continue;
    out.bend[w0 + j] = bend[q];
  }
}
