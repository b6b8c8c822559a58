/**
 * Liveliness, the yardstick of issue 22 ("after the first seconds the animations
 * look like still pictures"): how much and how a scene still moves over seconds
 * 10–30 of a 30 s run, once the start-up transient is over. Per layer with a
 * dynamic stroke:
 *
 *  - rms: how far the strokes' points wander from their own mean place, as a share
 *    of the layer's drawn size (a still picture scores 0, whatever it looked like);
 *  - per anchored mesh (a cloth, a flag): the fly edge's swing, the waviness of its
 *    top and bottom edges, and which way waves travel along it (out from the pole);
 *  - per strand (an open line anchored at one end: hair, a cord, a falling stream):
 *    the tip's swing and the direction of travel from the anchor;
 *  - loops and stubs that persist (a strand knotted or folded back onto its root);
 *  - per scene, rendered: the share of ink pixels that change from one frame to the
 *    next (what a viewer sees move).
 *
 * `createLivelinessMeter` is fed a world's frames in order, as bench/quality.ts's
 * meter is (bench/quality.ts runs both on one simulation and prints both);
 * `measureLiveliness` runs a scene itself. LIVELINESS_TARGETS holds the issue's
 * thresholds; they are printed, not asserted (the dynamics do not meet them yet).
 */
import { createCanvas, Image, type Canvas, type SKRSContext2D } from '@napi-rs/canvas';
import { performance } from 'node:perf_hooks';
import {
  compile,
  frameOf,
  step,
  type Frame,
  type MaterialName,
  type Scene,
  type StrokeView,
} from '../src/core/index.ts';
import { matchByArcLength } from '../src/clip/matchByArcLength.ts';
import { draw } from '../src/render/draw.ts';

// ---- what is measured, and the targets ------------------------------------

export interface LivelinessOptions {
  /** Length of the run, s (measureLiveliness). */
  seconds: number;
  /** The window, [from, to] in s: frames f with from·fps < f ≤ to·fps. */
  window: [number, number];
  /** Render frame pairs and measure the ink that changes (costs a few renders). */
  ink: boolean;
  /** Decoded textures by data URL, for the ink renders; default: decoded from the scene. */
  images?: ReadonlyMap<string, Image>;
}

/** The run: 30 s, measured over seconds 10–30, with the rendered ink change. */
export const LIVELINESS_OPTIONS: LivelinessOptions = { seconds: 30, window: [10, 30], ink: true };

/** bench/quality.ts --quick: a 10 s run, measured over seconds 4–10 (not comparable). */
export const LIVELINESS_QUICK: LivelinessOptions = { seconds: 10, window: [4, 10], ink: true };

/** What a layer is, for its targets: its material, or for 'custom' what its strokes are. */
export type LayerKind = MaterialName | 'custom';

/**
 * The targets, over seconds 10–30; shares are fractions (0.15 = 15 %).
 * Flag targets apply to every anchored mesh, strand targets to the strands of
 * strand, cloth and custom layers (a banner's cords are strands); water's travel is
 * met when more than half of its streams carry ripples downstream (+1).
 */
export const LIVELINESS_TARGETS = {
  cloth: { rms: 0.025, flySwing: 0.15, travel: 1 },
  strand: { rms: 0.02, tipSwing: 0.1, persistentLoops: 0, stubs: 0 },
  water: { rms: 0.01, travelOutward: 0.5 },
  smoke: { rms: 0.03 },
  fire: { rms: 0.02 },
  /** Changed ink pixels per frame, at 60 fps, in every example. */
  inkChange: 0.03,
} as const;

/** Stations along a flag or a strand whose signals are compared for travel. */
export const STATIONS = 6;
/** Cross-correlation lags tried, ± frames. A peak at the end of the range is no peak. */
export const MAX_LAG = 30;
/** A neighbouring pair of stations tells a direction when its correlation peak reaches this… */
export const CLEAR_CORRELATION = 0.3;
/** …and both its signals move at least this much (rms, px). */
export const CLEAR_AMPLITUDE = 0.5;
/** A mean lag (frames) under this is no travel: a standing wave, a rigid sway. */
export const MIN_LAG = 0.25;
/** The fly edge: outline samples at least this share of the flag's length from the pole. */
export const FLY_EDGE = 0.9;
/** A stub: a strand whose tip is within this share of its length of its anchor… */
export const STUB_REACH = 0.25;
/** …for more than this share of the window's frames (a loop persists likewise). */
export const PERSISTS = 0.5;
/** Ink renders: output px per scene px. */
export const INK_SCALE = 0.5;
/** A pixel changed when a channel differs by more than this (of 255). */
export const INK_THRESHOLD = 24;
/** Ink is compared at a pair of consecutive frames every this many seconds of the window. */
export const INK_EVERY_SECONDS = 2;

// ---- the figures ---------------------------------------------------------------------

/** Which way waves run along a flag or a strand, from the cross-correlation of its stations. */
export interface Travel {
  /** Mean lag (frames) of the outer station behind the inner one; NaN without a clear pair. */
  lag: number;
  /** +1: waves travel outward (from the pole or anchor); −1: inward; 0: no clear travel. */
  direction: -1 | 0 | 1;
  /** Neighbouring station pairs with a clear correlation peak. */
  pairs: number;
}

/** An anchored mesh: a cloth or a flag. */
export interface FlagLiveliness {
  id: string;
  /** Drawn distance (px) from the pole to the farthest outline sample. */
  length: number;
  /** Peak-to-peak swing of the fly edge along its main axis, share of the length. */
  flySwing: number;
  /** Mean largest deviation of the top and bottom edges from their chords, share of the drawn height. */
  waviness: number;
  travel: Travel;
}

/** An open line anchored at one end: hair, a cord, a falling stream. */
export interface StrandLiveliness {
  id: string;
  /** Drawn length, px. */
  length: number;
  /** Peak-to-peak swing of the free tip along its main axis, share of the length. */
  tipSwing: number;
  travel: Travel;
  /** Shares of the window's frames with the line crossing itself, and with the tip by its anchor. */
  loopFrames: number;
  stubFrames: number;
}

export interface LayerLiveliness {
  id: string;
  kind: LayerKind;
  /** Drawn size: max(width, height) of the bounding box of its dynamic strokes at frame 0, px. */
  size: number;
  /** Tracked points (all dynamic strokes). */
  points: number;
  /** Root-mean-square distance of the points from their mean places, share of the size. */
  rms: number;
  flags: FlagLiveliness[];
  strands: StrandLiveliness[];
  /** Over the strands; null without strands. */
  tipSwing: { min: number; median: number; max: number } | null;
  /** Share of strands whose travel is +1; NaN without strands. */
  travelOutward: number;
  /** Open lines crossing themselves in more than half the window's frames. */
  persistentLoops: number;
  /** Strands whose tip is by their anchor in more than half the window's frames. */
  stubs: number;
}

export interface Liveliness {
  /** Window frames measured. */
  frames: number;
  layers: LayerLiveliness[];
  /** Mean share of ink pixels changed between consecutive frames; null when not rendered. */
  inkChange: number | null;
  /** Frame pairs rendered for it. */
  inkPairs: number;
}

export interface MeasuredLiveliness extends Liveliness {
  /** Wall time of the run with its measurements, ms. */
  ms: number;
}

// ---- tracking ------------------------------------------------------------------------

/** What a dynamic stroke is, for the figures beyond rms. */
type Role = 'flag' | 'strand' | 'other';

interface StrokeTrack {
  id: string;
  /** Its index in the layer's strokes. */
  index: number;
  role: Role;
  closed: boolean;
  /** A mesh's outline keeps its samples: point i is sample i in every frame. */
  meshed: boolean;
  /** Open and not a mesh: looked at for loops. */
  openLine: boolean;
  /** Tracked points: frame 0's samples (their places, and the arc-length fractions of lines). */
  count: number;
  ref: Float64Array;
  anchored: Uint8Array;
  /** Frame 0 polyline length, px. */
  length: number;
  /** A strand anchored at its last sample: its points are read from the end. */
  reversed: boolean;
  /** The points at each window frame: [slot][point][x, y]. */
  history: Float64Array;
  loopFrames: number;
  stubFrames: number;
}

interface LayerTrack {
  index: number;
  id: string;
  kind: LayerKind;
  size: number;
  strokes: StrokeTrack[];
}

/**
 * Measures a world's frames, fed in order from frame 0 (see measureLiveliness):
 * frame 0 fixes what is tracked and the drawn sizes; window frames are recorded;
 * `result()` computes the figures. Only `world.scene` is read (fps, materials,
 * textures), so synthetic frames can be measured with a scene of their own.
 */
export function createLivelinessMeter(
  world: { scene: Scene },
  options: LivelinessOptions = LIVELINESS_OPTIONS,
): { add(frame: Frame): void; result(): Liveliness } {
  const scene = world.scene;
  const fps = scene.fps;
  const lo = Math.round(options.window[0] * fps);
  const hi = Math.round(options.window[1] * fps);
  const slots = Math.max(0, hi - lo);
  const ink = options.ink ? createInkMeter(scene, lo, hi, options.images) : null;
  let tracks: LayerTrack[] | null = null;
  let recorded = 0;

  function add(frame: Frame): void {
    tracks ??= startTracks(scene, frame, slots);
    ink?.add(frame);
    const f = frame.frame;
    if (!(f > lo && f <= hi)) return;
    const slot = f - lo - 1;
    for (const t of tracks) {
      const layer = frame.layers[t.index];
      for (const st of t.strokes) record(st, layer.strokes[st.index], slot);
    }
    recorded = Math.max(recorded, slot + 1);
  }

  function result(): Liveliness {
    return {
      frames: recorded,
      layers: (tracks ?? []).map((t) => layerFigures(t, recorded)),
      inkChange: ink ? ink.result() : null,
      inkPairs: ink ? ink.pairs() : 0,
    };
  }

  return { add, result };
}

/** What frame 0 fixes: the tracked strokes of each layer with a dynamic stroke. */
function startTracks(scene: Scene, frame: Frame, slots: number): LayerTrack[] {
  const tracks: LayerTrack[] = [];
  frame.layers.forEach((layer, index) => {
    const dynamic = layer.strokes.filter((s) => s.dynamic && s.count > 0);
    if (dynamic.length === 0) return;
    // A world keeps its layers' strokes in order: the index finds a stroke in later frames.
    const docs = scene.layers[index]?.strokes ?? [];
    const body = new Set(docs.filter((d) => d.rigidBody === true).map((d) => d.id));
    const strokes = dynamic.map((s) =>
      startStroke(s, layer.strokes.indexOf(s), slots, body.has(s.id)),
    );
    const material = scene.layers[index]?.material;
    tracks.push({
      index,
      id: layer.id,
      kind: kindOf(material, strokes),
      size: drawnSize(dynamic),
      strokes,
    });
  });
  return tracks;
}

/**
 * `rigidBody`: the stroke keeps its drawn shape (rigidBody.ts), so it is neither a flag
 * nor a strand whatever its anchors: those targets measure how a shape bends (waves
 * along a flag, a tip swinging about its root), which a rigid body never does. It
 * still counts in its layer's rms and the scene's ink.
 */
function startStroke(s: StrokeView, index: number, slots: number, rigidBody = false): StrokeTrack {
  const n = s.count;
  const meshed = s.vertices !== null;
  const anchored = s.anchored.slice(0, n);
  const role: Role = rigidBody ? 'other' : isFlag(s) ? 'flag' : isStrand(s) ? 'strand' : 'other';
  return {
    id: s.id,
    index,
    role,
    closed: s.closed,
    meshed,
    openLine: !s.closed && !meshed,
    count: n,
    ref: s.xy.slice(0, n * 2),
    anchored,
    length: polylineLength(s.xy, n, false),
    reversed: role === 'strand' && anchored[0] === 0,
    history: new Float64Array(slots * n * 2),
    loopFrames: 0,
    stubFrames: 0,
  };
}

/** An anchored mesh with a free part: a cloth, a flag. */
function isFlag(s: StrokeView): boolean {
  if (s.vertices === null) return false;
  const a = s.anchored.subarray(0, s.count);
  return a.includes(1) && a.includes(0);
}

/** An open line anchored at one end only. */
function isStrand(s: StrokeView): boolean {
  const n = s.count;
  return !s.closed && s.vertices === null && n >= 2 && s.anchored[0] !== s.anchored[n - 1];
}

const MATERIAL_KINDS: readonly string[] = ['cloth', 'strand', 'smoke', 'water', 'fire'];

/** The layer's material; a custom one is a cloth if it holds a flag, a strand layer if a strand. */
function kindOf(material: string | undefined, strokes: StrokeTrack[]): LayerKind {
  if (material && MATERIAL_KINDS.includes(material)) return material as MaterialName;
  if (strokes.some((s) => s.role === 'flag')) return 'cloth';
  if (strokes.some((s) => s.role === 'strand')) return 'strand';
  return 'custom';
}

/** max(width, height) of the bounding box of the strokes' samples. */
function drawnSize(strokes: StrokeView[]): number {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const s of strokes) {
    for (let i = 0; i < s.count; i++) {
      x0 = Math.min(x0, s.xy[i * 2]);
      x1 = Math.max(x1, s.xy[i * 2]);
      y0 = Math.min(y0, s.xy[i * 2 + 1]);
      y1 = Math.max(y1, s.xy[i * 2 + 1]);
    }
  }
  return Math.max(x1 - x0, y1 - y0, 0);
}

/**
 * The stroke's tracked points at one window frame: a mesh's outline samples as they
 * are; a line's or a fluid outline's (resampled, its count changing) at the
 * arc-length fractions of its frame 0 samples. Also counts loop and stub frames.
 */
function record(st: StrokeTrack, s: StrokeView | undefined, slot: number): void {
  const n = st.count;
  const out = st.history.subarray(slot * n * 2, (slot + 1) * n * 2);
  if (!s || s.id !== st.id) {
    // A stroke gone from the frame stays where it was (only patched worlds lose strokes).
    if (slot > 0) out.set(st.history.subarray((slot - 1) * n * 2, slot * n * 2));
    return;
  }
  if (st.meshed && s.count === n) out.set(s.xy.subarray(0, n * 2));
  else matchByArcLength(st.ref, n, s.xy, s.count, st.closed, out);
  if (st.openLine && crossesItself(s.xy, s.count)) st.loopFrames++;
  if (st.role === 'strand') {
    const [base, tip] = st.reversed ? [n - 1, 0] : [0, n - 1];
    const reach = Math.hypot(out[tip * 2] - out[base * 2], out[tip * 2 + 1] - out[base * 2 + 1]);
    if (reach < STUB_REACH * st.length) st.stubFrames++;
  }
}

// ---- geometry and signals --------------------------------------------------------------

/** Length of the polyline through the n points of xy (a loop with its closing segment). */
export function polylineLength(xy: ArrayLike<number>, n: number, closed: boolean): number {
  let total = 0;
  for (let i = 1; i < n; i++)
    total += Math.hypot(xy[i * 2] - xy[i * 2 - 2], xy[i * 2 + 1] - xy[i * 2 - 1]);
  if (closed && n > 2) total += Math.hypot(xy[0] - xy[n * 2 - 2], xy[1] - xy[n * 2 - 1]);
  return total;
}

/**
 * Whether the open polyline through the n points of xy crosses itself: two
 * non-adjacent segments that properly intersect (touching is not crossing).
 */
export function crossesItself(xy: ArrayLike<number>, n: number): boolean {
  for (let i = 0; i + 1 < n; i++) {
    const ax = xy[i * 2];
    const ay = xy[i * 2 + 1];
    const bx = xy[i * 2 + 2];
    const by = xy[i * 2 + 3];
    const minX = Math.min(ax, bx);
    const maxX = Math.max(ax, bx);
    const minY = Math.min(ay, by);
    const maxY = Math.max(ay, by);
    for (let j = i + 2; j + 1 < n; j++) {
      const cx = xy[j * 2];
      const cy = xy[j * 2 + 1];
      const dx = xy[j * 2 + 2];
      const dy = xy[j * 2 + 3];
      // Bounding boxes first: most pairs of a line are far apart.
      if (Math.max(cx, dx) < minX || Math.min(cx, dx) > maxX) continue;
      if (Math.max(cy, dy) < minY || Math.min(cy, dy) > maxY) continue;
      const d1 = orient(ax, ay, bx, by, cx, cy);
      const d2 = orient(ax, ay, bx, by, dx, dy);
      const d3 = orient(cx, cy, dx, dy, ax, ay);
      const d4 = orient(cx, cy, dx, dy, bx, by);
      if (d1 * d2 < 0 && d3 * d4 < 0) return true;
    }
  }
  return false;
}

function orient(ax: number, ay: number, bx: number, by: number, px: number, py: number): number {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/**
 * Peak-to-peak extent of a 2-D track (frames × [x, y]) along its principal axis,
 * the eigenvector of its covariance with the larger eigenvalue: how far a point
 * swings, whatever the direction it swings in.
 */
export function principalPeakToPeak(track: Float64Array, frames: number): number {
  if (frames === 0) return 0;
  // Offsets from the first position: exact zeros for a still point, and no cancellation.
  const x0 = track[0];
  const y0 = track[1];
  let mx = 0;
  let my = 0;
  for (let t = 0; t < frames; t++) {
    mx += track[t * 2] - x0;
    my += track[t * 2 + 1] - y0;
  }
  mx /= frames;
  my /= frames;
  let cxx = 0;
  let cyy = 0;
  let cxy = 0;
  for (let t = 0; t < frames; t++) {
    const dx = track[t * 2] - x0 - mx;
    const dy = track[t * 2 + 1] - y0 - my;
    cxx += dx * dx;
    cyy += dy * dy;
    cxy += dx * dy;
  }
  const angle = 0.5 * Math.atan2(2 * cxy, cxx - cyy);
  const ux = Math.cos(angle);
  const uy = Math.sin(angle);
  let min = Infinity;
  let max = -Infinity;
  for (let t = 0; t < frames; t++) {
    const p = (track[t * 2] - x0) * ux + (track[t * 2 + 1] - y0) * uy;
    min = Math.min(min, p);
    max = Math.max(max, p);
  }
  return max - min;
}

/** Sum over the points of a history (frames × n × [x, y]) of var x + var y. */
function varianceSum(history: Float64Array, n: number, frames: number): number {
  let sum = 0;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 2; c++) {
      const first = history[i * 2 + c];
      let mean = 0;
      for (let t = 0; t < frames; t++) mean += history[(t * n + i) * 2 + c] - first;
      mean /= frames;
      let v = 0;
      for (let t = 0; t < frames; t++) {
        const d = history[(t * n + i) * 2 + c] - first - mean;
        v += d * d;
      }
      sum += v / frames;
    }
  }
  return sum;
}

/** Each point's mean position over the frames of a history, [x, y] per point. */
function meanShape(history: Float64Array, n: number, frames: number): Float64Array {
  const mean = new Float64Array(n * 2);
  for (let t = 0; t < frames; t++)
    for (let k = 0; k < n * 2; k++) mean[k] += history[t * n * 2 + k];
  for (let k = 0; k < n * 2; k++) mean[k] /= Math.max(frames, 1);
  return mean;
}

/** The mean position of the chosen points at each frame, frames × [x, y]. */
function meanTrack(
  history: Float64Array,
  n: number,
  frames: number,
  points: number[],
): Float64Array {
  const track = new Float64Array(frames * 2);
  for (let t = 0; t < frames; t++) {
    let x = 0;
    let y = 0;
    for (const i of points) {
      x += history[(t * n + i) * 2];
      y += history[(t * n + i) * 2 + 1];
    }
    track[t * 2] = x / points.length;
    track[t * 2 + 1] = y / points.length;
  }
  return track;
}

/** Centroid of the chosen points of a shape [x, y, …]. */
function centroid(xy: ArrayLike<number>, points: number[]): [number, number] {
  let x = 0;
  let y = 0;
  for (const i of points) {
    x += xy[i * 2];
    y += xy[i * 2 + 1];
  }
  return [x / points.length, y / points.length];
}

/** Unit vector from a to b, and its perpendicular (rotated +90°); [1, 0] when a = b. */
function axes(
  a: [number, number],
  b: [number, number],
): { u: [number, number]; v: [number, number] } {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const l = Math.hypot(dx, dy);
  const u: [number, number] = l > 0 ? [dx / l, dy / l] : [1, 0];
  return { u, v: [-u[1], u[0]] };
}

/**
 * Transverse signals at stations along a flag or a strand: `station[i]` is point
 * i's station (−1: none); each station's signal is the mean of its points projected
 * on `v`, minus its window mean. Stations without points have no signal (null).
 */
function stationSignals(
  history: Float64Array,
  n: number,
  frames: number,
  station: Int32Array,
  v: [number, number],
): (Float64Array | null)[] {
  const counts = new Int32Array(STATIONS);
  for (const k of station) if (k >= 0) counts[k]++;
  const signals = Array.from({ length: STATIONS }, (_, k) =>
    counts[k] > 0 ? new Float64Array(frames) : null,
  );
  for (let t = 0; t < frames; t++) {
    for (let i = 0; i < n; i++) {
      const k = station[i];
      if (k < 0) continue;
      const p = history[(t * n + i) * 2] * v[0] + history[(t * n + i) * 2 + 1] * v[1];
      signals[k]![t] += p / counts[k];
    }
  }
  for (const s of signals) if (s) subtractMean(s);
  return signals;
}

function subtractMean(s: Float64Array): void {
  let m = 0;
  for (const x of s) m += x;
  m /= Math.max(s.length, 1);
  for (let t = 0; t < s.length; t++) s[t] -= m;
}

/** Station of a point at distance d along a length L: bins of (0, L]; −1 at or before 0. */
function stationOf(d: number, L: number): number {
  if (!(d > 0) || !(L > 0)) return -1;
  return Math.min(STATIONS - 1, Math.floor((d / L) * STATIONS));
}

/**
 * Which way waves travel along a chain of stations (inner first): each neighbouring
 * pair is cross-correlated over lags −30…30 frames; a pair whose peak correlation
 * is at least 0.3, inside the range, with both signals moving at least 0.5 px rms,
 * gives the lag of its peak (refined by a parabola through its neighbours). Positive:
 * the outer station lags the inner one, so waves travel outward.
 */
export function travelOf(signals: readonly (Float64Array | null)[]): Travel {
  const lags: number[] = [];
  for (let k = 0; k + 1 < signals.length; k++) {
    const a = signals[k];
    const b = signals[k + 1];
    if (!a || !b || rms(a) < CLEAR_AMPLITUDE || rms(b) < CLEAR_AMPLITUDE) continue;
    const lag = peakLag(a, b);
    if (lag !== null) lags.push(lag);
  }
  if (lags.length === 0) return { lag: NaN, direction: 0, pairs: 0 };
  const lag = lags.reduce((s, x) => s + x, 0) / lags.length;
  const direction = lag >= MIN_LAG ? 1 : lag <= -MIN_LAG ? -1 : 0;
  return { lag, direction, pairs: lags.length };
}

function rms(s: Float64Array): number {
  let sum = 0;
  for (const x of s) sum += x * x;
  return Math.sqrt(sum / Math.max(s.length, 1));
}

/**
 * The lag at which b(t + lag) best matches a(t) (normalized over the overlap), or
 * null when the best correlation is under CLEAR_CORRELATION or at the range's end.
 */
export function peakLag(a: Float64Array, b: Float64Array): number | null {
  const corr = new Float64Array(2 * MAX_LAG + 1);
  for (let lag = -MAX_LAG; lag <= MAX_LAG; lag++) corr[lag + MAX_LAG] = correlation(a, b, lag);
  let best = 0;
  for (let k = 1; k < corr.length; k++) if (corr[k] > corr[best]) best = k;
  if (!(corr[best] >= CLEAR_CORRELATION) || best === 0 || best === corr.length - 1) return null;
  // Sub-frame peak: the vertex of the parabola through the peak and its neighbours.
  const [l, c, r] = [corr[best - 1], corr[best], corr[best + 1]];
  const curve = l - 2 * c + r;
  const offset = curve < 0 ? (0.5 * (l - r)) / curve : 0;
  return best - MAX_LAG + offset;
}

function correlation(a: Float64Array, b: Float64Array, lag: number): number {
  let ab = 0;
  let aa = 0;
  let bb = 0;
  const from = Math.max(0, -lag);
  const to = Math.min(a.length, b.length - lag);
  for (let t = from; t < to; t++) {
    const x = a[t];
    const y = b[t + lag];
    ab += x * y;
    aa += x * x;
    bb += y * y;
  }
  return aa > 0 && bb > 0 ? ab / Math.sqrt(aa * bb) : 0;
}

// ---- figures from the recorded window -------------------------------------------------

function layerFigures(t: LayerTrack, frames: number): LayerLiveliness {
  let variance = 0;
  let points = 0;
  for (const st of t.strokes) {
    if (frames > 0) variance += varianceSum(st.history, st.count, frames);
    points += st.count;
  }
  const rmsPx = points > 0 ? Math.sqrt(variance / points) : 0;
  const flags = t.strokes.filter((s) => s.role === 'flag').map((s) => flagFigures(s, frames));
  const strands = t.strokes.filter((s) => s.role === 'strand').map((s) => strandFigures(s, frames));
  const swings = strands.map((s) => s.tipSwing).sort((a, b) => a - b);
  return {
    id: t.id,
    kind: t.kind,
    size: t.size,
    points,
    rms: t.size > 0 ? rmsPx / t.size : 0,
    flags,
    strands,
    tipSwing:
      swings.length > 0
        ? { min: swings[0], median: median(swings), max: swings[swings.length - 1] }
        : null,
    travelOutward:
      strands.length > 0
        ? strands.filter((s) => s.travel.direction === 1).length / strands.length
        : NaN,
    persistentLoops: t.strokes.filter((s) => s.openLine && persists(s.loopFrames, frames)).length,
    stubs: t.strokes.filter((s) => s.role === 'strand' && persists(s.stubFrames, frames)).length,
  };
}

function persists(count: number, frames: number): boolean {
  return frames > 0 && count / frames > PERSISTS;
}

function median(sorted: number[]): number {
  const m = sorted.length >> 1;
  return sorted.length % 2 === 1 ? sorted[m] : (sorted[m - 1] + sorted[m]) / 2;
}

/**
 * A flag's figures. d(i): frame 0 distance of outline sample i from the nearest
 * anchored sample; the length L is the largest d, the fly edge the samples with
 * d ≥ 0.9·L, the top and bottom edges the two runs of samples between the anchored
 * run and the fly edge.
 */
function flagFigures(st: StrokeTrack, frames: number): FlagLiveliness {
  const n = st.count;
  const d = distanceFromPole(st.ref, st.anchored);
  const L = d.reduce((m, x) => Math.max(m, x), 0);
  const fly: number[] = [];
  for (let i = 0; i < n; i++) if (!st.anchored[i] && d[i] >= FLY_EDGE * L) fly.push(i);
  const pole = indicesOf(st.anchored, 1);
  const chains = edgeChains(st.anchored, fly, n);
  // The flag's own axes, from its mean shape over the window: pole → fly, and across.
  const mean = frames > 0 ? meanShape(st.history, n, frames) : st.ref;
  const { v } = axes(centroid(mean, pole), centroid(mean, fly));
  const height = extentAlong(st.ref, n, v);
  const station = new Int32Array(n).fill(-1);
  for (const c of chains) for (const i of c.samples) station[i] = stationOf(d[i], L);
  const still = frames === 0 || L === 0;
  return {
    id: st.id,
    length: L,
    flySwing: still ? 0 : principalPeakToPeak(meanTrack(st.history, n, frames, fly), frames) / L,
    waviness:
      still || height === 0 ? 0 : meanWaviness(st.history, st.ref, n, frames, chains) / height,
    travel: still
      ? { lag: NaN, direction: 0, pairs: 0 }
      : travelOf(stationSignals(st.history, n, frames, station, v)),
  };
}

/** Distance of each sample from the nearest anchored sample (0 for anchored ones). */
function distanceFromPole(xy: Float64Array, anchored: Uint8Array): Float64Array {
  const n = anchored.length;
  const d = new Float64Array(n).fill(Infinity);
  for (let j = 0; j < n; j++) {
    if (!anchored[j]) continue;
    for (let i = 0; i < n; i++) {
      d[i] = Math.min(d[i], Math.hypot(xy[i * 2] - xy[j * 2], xy[i * 2 + 1] - xy[j * 2 + 1]));
    }
  }
  return d;
}

function indicesOf(flags: Uint8Array, value: number): number[] {
  const out: number[] = [];
  flags.forEach((f, i) => f === value && out.push(i));
  return out;
}

/** Extent of the n points of xy along the unit vector v. */
function extentAlong(xy: ArrayLike<number>, n: number, v: [number, number]): number {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < n; i++) {
    const p = xy[i * 2] * v[0] + xy[i * 2 + 1] * v[1];
    min = Math.min(min, p);
    max = Math.max(max, p);
  }
  return n > 0 ? max - min : 0;
}

/** A run of outline samples between the anchored run and the fly edge, with its two end neighbours. */
interface Chain {
  samples: number[];
  /** The samples just before and after it around the outline: its chord's ends. */
  before: number;
  after: number;
}

/**
 * The top and bottom edges of a flag: the runs of outline samples (around the loop)
 * that are neither anchored nor on the fly edge and lie between the two; the two
 * longest if there are more (a pole anchored in pieces).
 */
function edgeChains(anchored: Uint8Array, flyList: number[], n: number): Chain[] {
  const fly = new Uint8Array(n);
  for (const i of flyList) fly[i] = 1;
  const free = (i: number) => !anchored[i] && !fly[i];
  const start = Array.from({ length: n }, (_, i) => i).find((i) => !free(i));
  if (start === undefined) return [];
  const chains: Chain[] = [];
  let run: number[] = [];
  for (let k = 1; k <= n; k++) {
    const i = (start + k) % n;
    if (free(i)) {
      run.push(i);
      continue;
    }
    if (run.length > 0) {
      const before = (run[0] + n - 1) % n;
      // A top or bottom edge joins the pole to the fly edge.
      if (anchored[before] !== anchored[i]) chains.push({ samples: run, before, after: i });
    }
    run = [];
  }
  return chains.sort((a, b) => b.samples.length - a.samples.length).slice(0, 2);
}

/**
 * Mean over frames of the largest offset of a chain sample from its chain's chord,
 * less its drawn (frame 0) offset: a drawn curve, or a corner that the pole's anchor
 * leaves in an edge (an anchor running round the pole's corner), is not waviness.
 */
function meanWaviness(
  history: Float64Array,
  ref: Float64Array,
  n: number,
  frames: number,
  chains: Chain[],
): number {
  if (chains.length === 0) return 0;
  const drawn = new Float64Array(n);
  for (const c of chains)
    for (const i of c.samples) drawn[i] = chordOffset(ref, i, c.before, c.after);
  let sum = 0;
  for (let t = 0; t < frames; t++) {
    const p = history.subarray(t * n * 2, (t + 1) * n * 2);
    let largest = 0;
    for (const c of chains) {
      for (const i of c.samples) {
        largest = Math.max(largest, Math.abs(chordOffset(p, i, c.before, c.after) - drawn[i]));
      }
    }
    sum += largest;
  }
  return sum / frames;
}

/** Signed distance of point i from the line through points a and b (0 if they coincide). */
function chordOffset(p: Float64Array, i: number, a: number, b: number): number {
  const ax = p[a * 2];
  const ay = p[a * 2 + 1];
  const dx = p[b * 2] - ax;
  const dy = p[b * 2 + 1] - ay;
  const l = Math.hypot(dx, dy);
  return l > 0 ? (dx * (p[i * 2 + 1] - ay) - dy * (p[i * 2] - ax)) / l : 0;
}

/**
 * A strand's figures: the tip's swing, and the travel measured at stations along its
 * drawn arc length from the anchored end, across its mean direction (anchor → tip).
 */
function strandFigures(st: StrokeTrack, frames: number): StrandLiveliness {
  const n = st.count;
  const at = (k: number) => (st.reversed ? n - 1 - k : k);
  const base = at(0);
  const tip = at(n - 1);
  const along = new Float64Array(n);
  for (let k = 1; k < n; k++) {
    const i = at(k);
    const j = at(k - 1);
    along[i] =
      along[j] + Math.hypot(st.ref[i * 2] - st.ref[j * 2], st.ref[i * 2 + 1] - st.ref[j * 2 + 1]);
  }
  const station = new Int32Array(n).fill(-1);
  for (let i = 0; i < n; i++) if (!st.anchored[i]) station[i] = stationOf(along[i], st.length);
  const still = frames === 0 || st.length === 0;
  const mean = frames > 0 ? meanShape(st.history, n, frames) : st.ref;
  const { v } = axes(centroid(mean, [base]), centroid(mean, [tip]));
  return {
    id: st.id,
    length: st.length,
    tipSwing: still
      ? 0
      : principalPeakToPeak(meanTrack(st.history, n, frames, [tip]), frames) / st.length,
    travel: still
      ? { lag: NaN, direction: 0, pairs: 0 }
      : travelOf(stationSignals(st.history, n, frames, station, v)),
    loopFrames: frames > 0 ? st.loopFrames / frames : 0,
    stubFrames: frames > 0 ? st.stubFrames / frames : 0,
  };
}

// ---- ink change, rendered ---------------------------------------------------------------

/**
 * Share of ink pixels that change between two RGBA pictures of one size: a pixel is
 * ink when it differs from the background in either picture, and changed when a
 * channel differs by more than INK_THRESHOLD. 0 when there is no ink.
 */
export function inkChange(
  a: ArrayLike<number>,
  b: ArrayLike<number>,
  background: ArrayLike<number>,
): number {
  let ink = 0;
  let changed = 0;
  for (let p = 0; p < a.length; p += 4) {
    let isInk = false;
    let moved = false;
    for (let c = 0; c < 4; c++) {
      const x = a[p + c];
      const y = b[p + c];
      if (x !== background[c] || y !== background[c]) isInk = true;
      if (Math.abs(x - y) > INK_THRESHOLD) moved = true;
    }
    if (isInk) ink++;
    if (moved) changed++;
  }
  return ink > 0 ? changed / ink : 0;
}

/**
 * Renders frames f and f + 1 every INK_EVERY_SECONDS of the window (lo, hi] at
 * INK_SCALE, with the renderer the command line uses, and averages their ink change.
 */
function createInkMeter(
  scene: Scene,
  lo: number,
  hi: number,
  images: ReadonlyMap<string, Image> = decodeTextures(scene),
): { add(frame: Frame): void; result(): number; pairs(): number } {
  const every = Math.max(1, Math.round(INK_EVERY_SECONDS * scene.fps));
  const isFirst = (f: number) => f >= lo && f + 1 <= hi && (f - lo) % every === 0;
  let canvas: Canvas | null = null;
  let ctx: SKRSContext2D | null = null;
  let background: Uint8ClampedArray | null = null;
  let first: Uint8ClampedArray | null = null;
  let firstFrame = -1;
  const shares: number[] = [];

  function render(frame: Frame): Uint8ClampedArray {
    const w = Math.max(1, Math.round(frame.width * INK_SCALE));
    const h = Math.max(1, Math.round(frame.height * INK_SCALE));
    if (!canvas || !ctx || canvas.width !== w || canvas.height !== h) {
      canvas = createCanvas(w, h);
      ctx = canvas.getContext('2d');
      background = backgroundPixel(frame.background);
    }
    draw(ctx, frame, { scale: INK_SCALE, images });
    return ctx.getImageData(0, 0, w, h).data;
  }

  return {
    add(frame) {
      const f = frame.frame;
      if (first && f === firstFrame + 1 && background) {
        shares.push(inkChange(first, render(frame), background));
        first = null;
      }
      if (isFirst(f)) {
        first = render(frame).slice();
        firstFrame = f;
      }
    },
    result: () => (shares.length > 0 ? shares.reduce((s, x) => s + x, 0) / shares.length : 0),
    pairs: () => shares.length,
  };
}

/** The RGBA of the background colour as the canvas paints it. */
function backgroundPixel(color: string): Uint8ClampedArray {
  const ctx = createCanvas(1, 1).getContext('2d');
  ctx.fillStyle = color;
  ctx.fillRect(0, 0, 1, 1);
  return ctx.getImageData(0, 0, 1, 1).data.slice();
}

/**
 * The scene's textures, decoded now: an Image given a Buffer decodes synchronously
 * (a data URL string would decode later), so the meter needs no await. A texture
 * that does not decode is left out, and drawn without it, as the player does.
 */
export function decodeTextures(scene: Scene): Map<string, Image> {
  const images = new Map<string, Image>();
  for (const layer of scene.layers) {
    for (const stroke of layer.strokes) {
      const url = stroke.texture?.image;
      if (!url || images.has(url)) continue;
      const comma = url.indexOf(',');
      if (comma < 0 || !url.slice(0, comma).endsWith(';base64')) continue;
      try {
        const image = new Image();
        image.src = Buffer.from(url.slice(comma + 1), 'base64');
        if (image.width > 0 && image.height > 0) images.set(url, image);
      } catch {
        // Undecodable: drawn without its texture.
      }
    }
  }
  return images;
}

// ---- a whole run ---------------------------------------------------------------------------

/** Runs a scene for options.seconds from frame 0 and measures its liveliness. */
export function measureLiveliness(
  scene: Scene,
  options: LivelinessOptions = LIVELINESS_OPTIONS,
): MeasuredLiveliness {
  const t0 = performance.now();
  const world = compile(scene);
  const meter = createLivelinessMeter(world, options);
  const frames = Math.round(options.seconds * scene.fps);
  meter.add(frameOf(world));
  for (let f = 0; f < frames; f++) {
    step(world);
    meter.add(frameOf(world));
  }
  return { ...meter.result(), ms: performance.now() - t0 };
}

// ---- the targets, judged ---------------------------------------------------------

/** The figures of a layer that have a target, as the printout names its columns. */
export type LivelinessFigure =
  'rms' | 'flySwing' | 'flagTravel' | 'tipSwing' | 'strandTravel' | 'persistentLoops' | 'stubs';

/** The rms target of a layer's kind; a custom layer of neither flags nor strands has none. */
export function rmsTarget(kind: LayerKind): number | null {
  return kind === 'custom' ? null : LIVELINESS_TARGETS[kind].rms;
}

/** Whether the strand targets apply to a layer's strands: water, smoke and fire have their own. */
function judgesStrands(kind: LayerKind): boolean {
  return kind === 'strand' || kind === 'cloth' || kind === 'custom';
}

/**
 * The targets a layer misses, each figure with what was found (see
 * LIVELINESS_TARGETS for which targets apply to which layers).
 */
export function missedLiveliness(l: LayerLiveliness): Partial<Record<LivelinessFigure, string>> {
  const T = LIVELINESS_TARGETS;
  const out: Partial<Record<LivelinessFigure, string>> = {};
  const rms = rmsTarget(l.kind);
  if (rms !== null && !(l.rms >= rms)) out.rms = `rms ${pct(l.rms)} < ${pct(rms)}`;
  const lowFlags = l.flags.filter((f) => !(f.flySwing >= T.cloth.flySwing));
  if (lowFlags.length > 0)
    out.flySwing = `fly swing ${lowFlags.map((f) => pct(f.flySwing)).join(', ')} < ${pct(T.cloth.flySwing)}`;
  const still = l.flags.filter((f) => f.travel.direction !== T.cloth.travel);
  if (still.length > 0)
    out.flagTravel = `flag travel ${still.map((f) => signed(f.travel.direction)).join(', ')}, not +1`;
  if (judgesStrands(l.kind) && l.tipSwing && !(l.tipSwing.min >= T.strand.tipSwing))
    out.tipSwing = `tip swing ${pct(l.tipSwing.min)} (least) < ${pct(T.strand.tipSwing)}`;
  if (judgesStrands(l.kind) && l.persistentLoops > T.strand.persistentLoops)
    out.persistentLoops = `${l.persistentLoops} persistent loops`;
  if (judgesStrands(l.kind) && l.stubs > T.strand.stubs) out.stubs = `${l.stubs} stubs`;
  if (l.kind === 'water' && !(l.travelOutward > T.water.travelOutward))
    out.strandTravel = `travel +1 in ${pct(l.travelOutward, 0)} of streams, not most`;
  return out;
}

/** Whether a scene's rendered ink change misses its target (not measured: no). */
export function missedInk(live: Liveliness): string | null {
  const ink = live.inkChange;
  return ink !== null && !(ink >= LIVELINESS_TARGETS.inkChange)
    ? `ink change ${pct(ink)} < ${pct(LIVELINESS_TARGETS.inkChange)}`
    : null;
}

// ---- the printout --------------------------------------------------------------------------

/** The printout's columns (see livelinessRows). */
export const LIVELINESS_HEADER = [
  'scene',
  'layer',
  'kind',
  'rms',
  'fly swing',
  'waviness',
  'flag travel (lag)',
  'tip swing min/med/max',
  'strand travel +1',
  'loops',
  'stubs',
  'ink change',
];

/** A scene's rows of the printout, one per measured layer; a figure that misses its target is marked ✗. */
export function livelinessRows(name: string, live: Liveliness): string[][] {
  const inkMiss = missedInk(live) !== null;
  const ink = live.inkChange === null ? '—' : mark(pct(live.inkChange), inkMiss);
  if (live.layers.length === 0) return [[name, '—', '', '', '', '', '', '', '', '', '', ink]];
  return live.layers.map((l, i) => {
    const miss = missedLiveliness(l);
    const flags = (figure: (f: FlagLiveliness) => string) =>
      l.flags.length > 0 ? l.flags.map(figure).join(' ') : '—';
    const swing = l.tipSwing;
    return [
      i === 0 ? name : '',
      l.id,
      l.kind,
      mark(pct(l.rms), !!miss.rms),
      mark(
        flags((f) => pct(f.flySwing)),
        !!miss.flySwing,
      ),
      flags((f) => pct(f.waviness)),
      mark(
        flags((f) => travelCell(f.travel)),
        !!miss.flagTravel,
      ),
      swing
        ? mark(`${pct(swing.min)}/${pct(swing.median)}/${pct(swing.max)}`, !!miss.tipSwing)
        : '—',
      l.strands.length > 0
        ? mark(`${pct(l.travelOutward, 0)} of ${l.strands.length}`, !!miss.strandTravel)
        : '—',
      mark(`${l.persistentLoops}`, !!miss.persistentLoops),
      mark(`${l.stubs}`, !!miss.stubs),
      i === 0 ? ink : '',
    ];
  });
}

/** Every miss of a scene, one line each, as `layer: what`. */
export function livelinessMisses(live: Liveliness): string[] {
  const ink = missedInk(live);
  return [
    ...live.layers.flatMap((l) => Object.values(missedLiveliness(l)).map((m) => `${l.id}: ${m}`)),
    ...(ink ? [ink] : []),
  ];
}

function travelCell(t: Travel): string {
  return Number.isNaN(t.lag)
    ? signed(t.direction)
    : `${signed(t.direction)} (${t.lag.toFixed(1)} f)`;
}

function signed(direction: number): string {
  return direction > 0 ? '+1' : direction < 0 ? '−1' : '0';
}

function mark(cell: string, missed: boolean): string {
  return missed ? `${cell} ✗` : cell;
}

function pct(v: number, digits = 1): string {
  return Number.isNaN(v) ? '—' : `${(100 * v).toFixed(digits)}%`;
}
