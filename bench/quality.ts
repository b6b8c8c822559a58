/**
 * Motion quality, as an artist judges it (issue 11, "Shapes that hold and motion
 * that lives"): every bundled example and the test scenes of qualityScenes.ts are
 * run for 30 s, and per layer we measure
 *
 *  - shape (first 20 s): each closed stroke's area and height against frame 0's,
 *    the frames its outline crosses itself, and for meshed strokes the triangles
 *    that flip and each triangle's area against its rest (frame 0) area;
 *  - life: mean visible sample motion per frame over seconds 2–5 and 20–30, and
 *    their ratio (a flow that dies out scores low);
 *  - smoothness: kinks (a turn over 60° between two segments shorter than 10 px)
 *    that the drawn shape does not have, as a share of the layer's samples;
 *  - growth: the most samples and the largest |coordinate| seen.
 *
 * `npx tsx bench/quality.ts [--quick]`, or `npm run bench -- --only=quality`.
 * test/quality.test.ts holds the issue's thresholds (QUALITY_TARGETS) on these figures.
 * The same runs feed issue 22's liveliness meter (bench/liveliness.ts), whose figures
 * are printed after these, each that misses LIVELINESS_TARGETS marked ✗.
 */
import { readFileSync, readdirSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import {
  compile,
  formatSceneError,
  frameOf,
  loadScene,
  parseSceneText,
  step,
  type Frame,
  type Scene,
  type World,
} from '../src/core/index.ts';
import { isSimplePolygon } from '../src/core/math/isSimplePolygon.ts';
import { polylineDistanceSum } from '../src/clip/polylineDistance.ts';
import {
  createLivelinessMeter,
  LIVELINESS_HEADER,
  LIVELINESS_OPTIONS,
  LIVELINESS_QUICK,
  LIVELINESS_TARGETS,
  livelinessMisses,
  livelinessRows,
  type Liveliness,
  type LivelinessOptions,
} from './liveliness.ts';
import { qualityScenes } from './qualityScenes.ts';

// ---- what is measured, and the issue's targets ------------------------------------

export interface QualityOptions {
  /** Length of the run, s. */
  seconds: number;
  /** Shape figures are taken over frames 0 … shapeSeconds·fps. */
  shapeSeconds: number;
  /** Life windows, [from, to] in s: motion of frames f with from·fps < f ≤ to·fps. */
  early: [number, number];
  late: [number, number];
}

/** The issue's run: 30 s, shape over the first 20, life s 2–5 against s 20–30. */
export const QUALITY_OPTIONS: QualityOptions = {
  seconds: 30,
  shapeSeconds: 20,
  early: [2, 5],
  late: [20, 30],
};

/** The issue's thresholds. */
export const QUALITY_TARGETS = {
  /** A cloth's area, as a fraction of the drawn area, at every frame. */
  area: [0.85, 1.15],
  /**
   * A cloth's bounding-box height, as a fraction of the drawn height. Up to 1.35, not
   * 1.2 (issue 11's): a flag that flaps as issue 22 asks, its fly end swinging by a
   * third of its length, lifts its fly corner above the pole's top by that much
   * (the test flag's 300 px at strength 1: 1.28); its own size is held by the area
   * and triangle targets. Below 0.8 it has collapsed.
   */
  height: [0.8, 1.35],
  /** Each mesh triangle's area, as a fraction of its rest area. */
  triangleArea: [0.5, 2],
  /** Late motion (s 20–30) at least this share of early motion (s 2–5). */
  life: 0.3,
  /** New kinks at most this share of a layer's samples, at every frame. */
  kinks: 0.005,
  /** Coordinates stay within this many canvas sizes of the origin (no runaway samples). */
  reach: 2,
} as const;

/** Below this early motion (px per frame) a layer is still: its life ratio is NaN, not judged. */
export const STILL_MOTION = 1e-3;

/** A kink: a turn of more than this… */
export const KINK_TURN_DEGREES = 60;
/** …between two segments each shorter than this (px): a sample-level zig, not a drawn corner. */
export const KINK_SEGMENT = 10;
/** A kink within this arc (px) of a drawn kink, from either end, is the drawn one (a sample at 6 px spacing). */
export const KINK_MATCH_PX = 6;

// ---- per-frame geometry -------------------------------------------------------------

/** Signed area of the polygon through the n points of xy (shoelace; positive counterclockwise in y-up axes). */
export function polygonArea(xy: ArrayLike<number>, n: number): number {
  let a = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    a += xy[j * 2] * xy[i * 2 + 1] - xy[i * 2] * xy[j * 2 + 1];
  }
  return a / 2;
}

/** Height of the bounding box of the n points of xy. */
export function boundsHeight(xy: ArrayLike<number>, n: number): number {
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i < n; i++) {
    lo = Math.min(lo, xy[i * 2 + 1]);
    hi = Math.max(hi, xy[i * 2 + 1]);
  }
  return n > 0 ? hi - lo : 0;
}

/** Signed area of triangle t of `triangles` over the points `vertices`. */
export function triangleArea(
  vertices: ArrayLike<number>,
  triangles: ArrayLike<number>,
  t: number,
): number {
  const a = triangles[t * 3] * 2;
  const b = triangles[t * 3 + 1] * 2;
  const c = triangles[t * 3 + 2] * 2;
  return (
    ((vertices[b] - vertices[a]) * (vertices[c + 1] - vertices[a + 1]) -
      (vertices[b + 1] - vertices[a + 1]) * (vertices[c] - vertices[a])) /
    2
  );
}

const KINK_COS = Math.cos((KINK_TURN_DEGREES * Math.PI) / 180);

/** A polyline's kinks: where they are along it, and its length. */
export interface Kinks {
  /** Arc length (px) from sample 0 to each kink, increasing. */
  at: number[];
  /** The sample index of each kink. */
  index: number[];
  /** Length of the polyline (a loop with its closing segment). */
  length: number;
  /** One sample's share of the length (1 / segments). */
  sample: number;
}

/**
 * The kinks of a polyline: the samples where it turns by more than 60° between
 * segments both shorter than 10 px. A loop's samples all have two neighbours (its
 * closing segment counts); an open line's ends have none. Zero-length segments
 * have no direction: no kink. With `anchored`, a sample anchored with both its
 * neighbours is not looked at: none of the three moves, so its turn is the drawn one.
 */
export function findKinks(
  xy: ArrayLike<number>,
  n: number,
  closed: boolean,
  anchored?: ArrayLike<number>,
): Kinks {
  const at: number[] = [];
  const index: number[] = [];
  const segments = closed ? n : n - 1;
  const kinks = { at, index, length: 0, sample: segments > 0 ? 1 / segments : 1 };
  if (n < 3) return kinks;
  let along = 0;
  for (let i = 0; i < n; i++) {
    if (i > 0) along += dist(xy, i - 1, i);
    if (!closed && (i === 0 || i === n - 1)) continue;
    const p = (i + n - 1) % n;
    const q = (i + 1) % n;
    if (anchored && anchored[p] && anchored[i] && anchored[q]) continue;
    const ax = xy[i * 2] - xy[p * 2];
    const ay = xy[i * 2 + 1] - xy[p * 2 + 1];
    const bx = xy[q * 2] - xy[i * 2];
    const by = xy[q * 2 + 1] - xy[i * 2 + 1];
    const la = Math.hypot(ax, ay);
    const lb = Math.hypot(bx, by);
    if (!(la > 0 && lb > 0 && la < KINK_SEGMENT && lb < KINK_SEGMENT)) continue;
    if ((ax * bx + ay * by) / (la * lb) < KINK_COS) {
      at.push(along);
      index.push(i);
    }
  }
  kinks.length = along + (closed ? dist(xy, n - 1, 0) : 0);
  return kinks;
}

/**
 * How many of a frame's kinks the drawn shape (`drawn`, frame 0's) does not have.
 * A kink is the drawn one when a drawn kink is at about the same place along the
 * stroke: within one drawn sample by relative arc length, or within 6 px of arc
 * from either end (a loop: either way from sample 0, which resampling keeps in
 * place). The ends matter when the stroke stretches unevenly: a corner by an anchor
 * stays at its arc length from the anchored end while its relative position drifts.
 * With `sameSamples` (a mesh's outline, never resampled: sample i is the drawn sample
 * i) a kink is the drawn one when a drawn kink is at its sample or a neighbour.
 */
export function countNewKinks(
  now: Kinks,
  drawn: Kinks,
  closed: boolean,
  sameSamples = false,
): number {
  if (sameSamples) {
    let fresh = 0;
    for (const i of now.index) if (!drawn.index.some((g) => Math.abs(g - i) <= 1)) fresh++;
    return fresh;
  }
  let count = 0;
  for (const s of now.at) {
    const f = now.length > 0 ? s / now.length : 0;
    const fromEnd = now.length - s;
    const known = drawn.at.some((g) => {
      let df = Math.abs(f - (drawn.length > 0 ? g / drawn.length : 0));
      if (closed) df = Math.min(df, 1 - df);
      return (
        df <= drawn.sample + 1e-12 ||
        Math.abs(s - g) <= KINK_MATCH_PX ||
        Math.abs(fromEnd - (drawn.length - g)) <= KINK_MATCH_PX
      );
    });
    if (!known) count++;
  }
  return count;
}

function dist(p: ArrayLike<number>, i: number, j: number): number {
  return Math.hypot(p[j * 2] - p[i * 2], p[j * 2 + 1] - p[i * 2 + 1]);
}

/** Late motion over early motion; NaN for a layer that is still early on (nothing to judge). */
export function lifeRatio(early: number, late: number): number {
  return early > STILL_MOTION ? late / early : NaN;
}

// ---- the figures ---------------------------------------------------------------------

/** Shape of a layer's closed strokes over the shape window (ratios to frame 0; min/max over strokes and frames). */
export interface ShapeFigures {
  strokes: number;
  areaMin: number;
  areaMax: number;
  heightMin: number;
  heightMax: number;
  /** Frames at which some closed stroke's outline is not simple. */
  crossingFrames: number;
  /** The first such frame, or null. */
  firstCrossing: number | null;
  /** Whether a drawn outline (frame 0) already crosses itself. */
  drawnCrossing: boolean;
}

/** A layer's meshed strokes over the shape window. */
export interface MeshFigures {
  strokes: number;
  /** The first frame whose triangle list differs from frame 0's (re-triangulated), or null. */
  topologyChange: number | null;
  /** Stroke-frames whose triangles were frame 0's and could be compared (frame 0 included). */
  measuredFrames: number;
  /** Triangle-frames whose signed area changed sign against the rest area. */
  flips: number;
  firstFlip: number | null;
  /** Signed area / rest area, min and max over triangles and measured frames. */
  areaMin: number;
  areaMax: number;
}

export interface LayerQuality {
  id: string;
  samples0: number;
  samplesMax: number;
  /** Whether some stroke reached its sample capacity (growth cut off by the cap). */
  capacityReached: boolean;
  /** Largest |x| or |y| of any sample; Infinity if one was not finite. */
  maxAbs: number;
  shape: ShapeFigures | null;
  mesh: MeshFigures | null;
  /** Mean sample motion per frame (px), seconds 2–5 and 20–30, and late / early. */
  lifeEarly: number;
  lifeLate: number;
  lifeRatio: number;
  /** New kinks / layer samples: the largest share and its frame, and the mean over frames 1…. */
  kinksMax: number;
  kinksMaxFrame: number;
  kinksMean: number;
}

export interface SceneQuality {
  name: string;
  width: number;
  height: number;
  fps: number;
  frames: number;
  /** Wall time of the run with its measurements. */
  ms: number;
  layers: LayerQuality[];
  /** Issue 22's figures, when measured on the same run (see measureScene). */
  liveliness?: Liveliness;
  /** Of `ms`, the time spent in the liveliness meter. */
  livelinessMs?: number;
}

interface StrokeTrack {
  closed: boolean;
  area0: number;
  height0: number;
  /** The drawn kinks (frame 0's). */
  kinks0: Kinks;
  /** Frame 0's sample count, and whether the stroke is a mesh (its outline keeps its samples). */
  count0: number;
  meshed: boolean;
  /** Frame 0's triangles and their signed areas, for meshed strokes. */
  restTriangles: Uint32Array | null;
  restAreas: Float64Array | null;
  /** The triangle list differed from frame 0's at some frame: no rest areas from then on. */
  retriangulated: boolean;
  prev: Float64Array;
  prevCount: number;
}

interface LayerTrack {
  quality: LayerQuality;
  strokes: StrokeTrack[];
  earlySum: number;
  earlyFrames: number;
  lateSum: number;
  lateFrames: number;
  kinksSum: number;
}

/**
 * Measures a world's frames, fed in order from frame 0 (see measureScene). Reads a
 * meshed stroke's `vertices` when the frame has them (a mesh with inner vertices;
 * triangles index into it), else its samples.
 */
export function createQualityMeter(
  world: World,
  options: QualityOptions = QUALITY_OPTIONS,
): { add(frame: Frame): void; result(): LayerQuality[] } {
  const fps = world.scene.fps;
  const shapeLast = Math.round(options.shapeSeconds * fps);
  const inWindow = (f: number, [from, to]: [number, number]) => f > from * fps && f <= to * fps;
  let tracks: LayerTrack[] = [];
  let lastFrame = 0;

  function start(frame: Frame): void {
    tracks = frame.layers.map((layer) => {
      const strokes = layer.strokes.map((s): StrokeTrack => {
        const n = s.count;
        const closed = s.closed;
        const tris = s.triangles?.slice() ?? null;
        const verts = verticesOf(s);
        const areas = tris ? new Float64Array(tris.length / 3) : null;
        if (tris && areas)
          for (let t = 0; t < areas.length; t++) areas[t] = triangleArea(verts, tris, t);
        return {
          closed,
          area0: Math.abs(polygonArea(s.xy, n)),
          height0: boundsHeight(s.xy, n),
          kinks0: findKinks(s.xy, n, closed),
          count0: n,
          meshed: s.vertices !== null,
          restTriangles: tris,
          restAreas: areas,
          retriangulated: false,
          prev: s.xy.slice(0, n * 2),
          prevCount: n,
        };
      });
      const closedCount = strokes.filter((t) => t.closed && t.prevCount >= 3).length;
      const meshCount = strokes.filter((t) => t.restTriangles).length;
      const quality: LayerQuality = {
        id: layer.id,
        samples0: layer.strokes.reduce((a, s) => a + s.count, 0),
        samplesMax: 0,
        capacityReached: false,
        maxAbs: 0,
        shape:
          closedCount > 0
            ? {
                strokes: closedCount,
                areaMin: Infinity,
                areaMax: -Infinity,
                heightMin: Infinity,
                heightMax: -Infinity,
                crossingFrames: 0,
                firstCrossing: null,
                drawnCrossing: false,
              }
            : null,
        mesh:
          meshCount > 0
            ? {
                strokes: meshCount,
                topologyChange: null,
                measuredFrames: 0,
                flips: 0,
                firstFlip: null,
                areaMin: Infinity,
                areaMax: -Infinity,
              }
            : null,
        lifeEarly: 0,
        lifeLate: 0,
        lifeRatio: NaN,
        kinksMax: 0,
        kinksMaxFrame: 0,
        kinksMean: 0,
      };
      return {
        quality,
        strokes,
        earlySum: 0,
        earlyFrames: 0,
        lateSum: 0,
        lateFrames: 0,
        kinksSum: 0,
      };
    });
  }

  function add(frame: Frame): void {
    const f = frame.frame;
    if (f === 0 || tracks.length === 0) start(frame);
    frame.layers.forEach((layer, l) => {
      const track = tracks[l];
      const q = track.quality;
      const shapeFrame = f <= shapeLast;
      let samples = 0;
      let newKinks = 0;
      let motion = 0;
      let moved = 0;
      let crossed = false;
      layer.strokes.forEach((s, k) => {
        const st = track.strokes[k];
        const n = s.count;
        const xy = s.xy;
        samples += n;
        if (n >= world.layers[l].strokes[k].capacity) q.capacityReached = true;
        for (let i = 0; i < n * 2; i++) {
          const a = Math.abs(xy[i]);
          if (!(a <= q.maxAbs)) q.maxAbs = Number.isFinite(a) ? a : Infinity;
        }

        if (shapeFrame && q.shape && st.closed && st.prevCount >= 3 && n >= 3) {
          if (st.area0 > 0) {
            const r = Math.abs(polygonArea(xy, n)) / st.area0;
            q.shape.areaMin = Math.min(q.shape.areaMin, r);
            q.shape.areaMax = Math.max(q.shape.areaMax, r);
          }
          if (st.height0 > 0) {
            const r = boundsHeight(xy, n) / st.height0;
            q.shape.heightMin = Math.min(q.shape.heightMin, r);
            q.shape.heightMax = Math.max(q.shape.heightMax, r);
          }
          if (!isSimplePolygon(xy, n)) {
            crossed = true;
            if (f === 0) q.shape.drawnCrossing = true;
          }
        }

        if (shapeFrame && q.mesh && !st.retriangulated) measureMesh(q.mesh, st, s, f);

        if (f > 0) {
          // A mesh's outline keeps its samples: its kinks are matched sample by sample.
          const same = st.meshed && n === st.count0;
          const kinks = findKinks(xy, n, st.closed, s.anchored);
          newKinks += countNewKinks(kinks, st.kinks0, st.closed, same);
          // Visible motion: each previous sample's distance to this frame's line, near
          // its arc-length match (the export dialog's loop meter measures the same).
          motion += polylineDistanceSum(st.prev, st.prevCount, xy, n, st.closed);
          moved += st.prevCount;
        }
        if (st.prev.length < n * 2) st.prev = new Float64Array(n * 4);
        st.prev.set(xy.subarray(0, n * 2));
        st.prevCount = n;
      });
      q.samplesMax = Math.max(q.samplesMax, samples);
      if (q.shape && crossed && shapeFrame) {
        q.shape.crossingFrames++;
        q.shape.firstCrossing ??= f;
      }
      if (f === 0) return;
      const share = samples > 0 ? newKinks / samples : 0;
      track.kinksSum += share;
      if (share > q.kinksMax) {
        q.kinksMax = share;
        q.kinksMaxFrame = f;
      }
      const mean = moved > 0 ? motion / moved : 0;
      if (inWindow(f, options.early)) {
        track.earlySum += mean;
        track.earlyFrames++;
      }
      if (inWindow(f, options.late)) {
        track.lateSum += mean;
        track.lateFrames++;
      }
    });
    lastFrame = f;
  }

  function result(): LayerQuality[] {
    return tracks.map((t) => {
      const q = t.quality;
      q.lifeEarly = t.earlyFrames > 0 ? t.earlySum / t.earlyFrames : 0;
      q.lifeLate = t.lateFrames > 0 ? t.lateSum / t.lateFrames : 0;
      q.lifeRatio = lifeRatio(q.lifeEarly, q.lifeLate);
      q.kinksMean = lastFrame > 0 ? t.kinksSum / lastFrame : 0;
      return q;
    });
  }

  return { add, result };
}

/** All mesh vertices (outline first) when the frame has them, else the samples. */
function verticesOf(s: Frame['layers'][number]['strokes'][number]): Float64Array {
  return (s as { vertices?: Float64Array | null }).vertices ?? s.xy;
}

/**
 * Flips and area ratios of a meshed stroke's triangles against frame 0's, while
 * the triangle list is frame 0's: a mesh re-made from the moved outline (today's
 * code re-triangulates every frame) has other triangles, which have no rest area,
 * so from its first change on the stroke is not measured.
 */
function measureMesh(
  m: MeshFigures,
  st: StrokeTrack,
  s: Frame['layers'][number]['strokes'][number],
  f: number,
): void {
  const rest = st.restTriangles;
  const restAreas = st.restAreas;
  if (!rest || !restAreas) return;
  const tris = s.triangles;
  if (!tris || tris.length !== rest.length || tris.some((v, i) => v !== rest[i])) {
    st.retriangulated = true;
    m.topologyChange ??= f;
    return;
  }
  m.measuredFrames++;
  const verts = verticesOf(s);
  let flipped = false;
  for (let t = 0; t < restAreas.length; t++) {
    const r0 = restAreas[t];
    if (r0 === 0) continue; // degenerate at rest: no ratio
    const r = triangleArea(verts, tris, t) / r0;
    m.areaMin = Math.min(m.areaMin, r);
    m.areaMax = Math.max(m.areaMax, r);
    if (r <= 0) {
      m.flips++;
      flipped = true;
    }
  }
  if (flipped) m.firstFlip ??= f;
}

/**
 * Runs a scene for options.seconds and measures every frame, from frame 0; with
 * `liveliness`, the same frames also feed the liveliness meter (its window within
 * the run).
 */
export function measureScene(
  name: string,
  scene: Scene,
  options: QualityOptions = QUALITY_OPTIONS,
  liveliness?: LivelinessOptions,
): SceneQuality {
  const t0 = performance.now();
  const world = compile(scene);
  const meter = createQualityMeter(world, options);
  const live = liveliness ? createLivelinessMeter(world, liveliness) : null;
  let liveMs = 0;
  const add = (frame: Frame) => {
    meter.add(frame);
    if (!live) return;
    const t = performance.now();
    live.add(frame);
    liveMs += performance.now() - t;
  };
  const frames = Math.round(options.seconds * scene.fps);
  add(frameOf(world));
  for (let f = 0; f < frames; f++) {
    step(world);
    add(frameOf(world));
  }
  const layers = meter.result();
  const t = performance.now();
  const figures = live?.result();
  liveMs += performance.now() - t;
  return {
    name,
    width: scene.width,
    height: scene.height,
    fps: scene.fps,
    frames,
    ms: performance.now() - t0,
    layers,
    ...(figures ? { liveliness: figures, livelinessMs: liveMs } : {}),
  };
}

// ---- the scenes --------------------------------------------------------------------

/** A scene document through the loader (defaults filled, validated); throws with its errors. */
export function validated(name: string, scene: unknown): Scene {
  const r = loadScene(scene);
  if (!r.ok)
    throw new Error(`${name} does not load:\n${r.errors.map(formatSceneError).join('\n')}`);
  return r.scene;
}

/**
 * The bundled examples (examples/*.json) and the issue's test scenes, validated;
 * `cloth`: the shape targets apply (the flag scenes (a) and (b)).
 */
export function allQualityScenes(): { name: string; scene: Scene; cloth: boolean }[] {
  const dir = new URL('../examples/', import.meta.url);
  const examples = readdirSync(dir)
    .filter((f) => f.endsWith('.json'))
    .sort()
    .map((file) => {
      const r = parseSceneText(readFileSync(new URL(file, dir), 'utf8'));
      if (!r.ok) throw new Error(`examples/${file}: ${r.errors.map(formatSceneError).join('; ')}`);
      return { name: file.replace(/\.json$/, ''), scene: r.scene, cloth: false };
    });
  const tests = qualityScenes().map((s) => ({
    ...s,
    scene: validated(s.name, s.scene),
  }));
  return [...examples, ...tests];
}

/** --quick: a 10 s run, life s 1–3 against 7–10, shape over 10 s (figures not comparable). */
export const QUICK_OPTIONS: QualityOptions = {
  seconds: 10,
  shapeSeconds: 10,
  early: [1, 3],
  late: [7, 10],
};

// ---- the report --------------------------------------------------------------------

export interface ReportTools {
  heading(text: string): void;
  printTable(header: string[], rows: string[][]): void;
}

/** Runs and prints the quality part; returns summary lines (bench/run.ts). */
export function qualityReport(quick: boolean, tools: ReportTools = defaultTools): string[] {
  const options = quick ? QUICK_OPTIONS : QUALITY_OPTIONS;
  const live = quick ? LIVELINESS_QUICK : LIVELINESS_OPTIONS;
  const t0 = performance.now();
  const scenes = allQualityScenes();
  const results = scenes.map(({ name, scene }) => measureScene(name, scene, options, live));
  const totalS = (performance.now() - t0) / 1000;
  tools.heading(
    `quality — every example and the issue-11 test scenes, ${options.seconds} s each${quick ? ' (--quick: not comparable)' : ''}`,
  );
  console.log(
    `  shape over s 0–${options.shapeSeconds} (ratios to frame 0, min–max over closed strokes); ` +
      `life: mean visible sample motion per frame, s ${options.early.join('–')} and s ${options.late.join('–')}`,
  );
  console.log(
    `  kinks: turn > ${KINK_TURN_DEGREES}° between segments < ${KINK_SEGMENT} px, not drawn, per layer sample ` +
      `(max @frame, mean); targets: area ${range(QUALITY_TARGETS.area)}, height ${range(QUALITY_TARGETS.height)}, ` +
      `triangles ${QUALITY_TARGETS.triangleArea.join('–')}×, life ≥ ${QUALITY_TARGETS.life}, kinks ≤ ${pct(QUALITY_TARGETS.kinks, 1)}`,
  );
  tools.printTable(
    [
      'scene',
      'layer',
      'area %',
      'height %',
      'crossings',
      'flips',
      'tri area',
      `life ${options.early.join('–')}`,
      options.late.join('–'),
      'ratio',
      'kinks max @f',
      'mean',
      'samples',
      'max |xy|',
      'run',
    ],
    results.flatMap((r) => r.layers.map((l, i) => row(r, l, i === 0))),
  );
  const misses = results.flatMap((r, i) =>
    r.layers.flatMap((l) =>
      missedTargets(r, l, scenes[i].cloth).map((m) => `${r.name}/${l.id}: ${m}`),
    ),
  );
  console.log(`  ${results.length} scenes in ${totalS.toFixed(1)} s`);
  for (const m of misses) console.log(`  missed: ${m}`);
  const liveMisses = livelinessReport(results, live, quick, tools);
  return [
    `quality: ${results.length} scenes, ${misses.length} targets missed${quick ? ' (--quick)' : ''}, ${totalS.toFixed(0)} s`,
    `liveliness: ${liveMisses} targets missed${quick ? ' (--quick)' : ''}`,
  ];
}

/** Prints issue 22's liveliness table of the runs; returns the number of targets missed. */
function livelinessReport(
  results: SceneQuality[],
  live: LivelinessOptions,
  quick: boolean,
  tools: ReportTools,
): number {
  const T = LIVELINESS_TARGETS;
  tools.heading(
    `liveliness (issue 22) — the same runs, s ${live.window.join('–')}${quick ? ' (--quick: not comparable)' : ''}`,
  );
  console.log(
    '  rms: points from their mean place, of the layer size; fly/tip swing: peak to peak along the main axis, ' +
      'of the flag/strand length; waviness: edges off their chords, of the flag height; travel: +1 outward',
  );
  console.log(
    `  targets (✗: missed): cloth rms ≥ ${pct(T.cloth.rms, 1)}, fly swing ≥ ${pct(T.cloth.flySwing)}, travel +1; ` +
      `strand rms ≥ ${pct(T.strand.rms)}, tip swing ≥ ${pct(T.strand.tipSwing)}, no persistent loops or stubs; ` +
      `water rms ≥ ${pct(T.water.rms)}, travel +1; smoke rms ≥ ${pct(T.smoke.rms)}; fire rms ≥ ${pct(T.fire.rms)}; ` +
      `ink change ≥ ${pct(T.inkChange)}`,
  );
  const measured = results.filter((r) => r.liveliness);
  tools.printTable(
    [...LIVELINESS_HEADER, 'meter'],
    measured.flatMap((r) =>
      livelinessRows(r.name, r.liveliness!).map((row, i) => [
        ...row,
        i === 0 ? `${((r.livelinessMs ?? 0) / 1000).toFixed(1)} s` : '',
      ]),
    ),
  );
  const misses = measured.flatMap((r) =>
    livelinessMisses(r.liveliness!).map((m) => `${r.name}/${m}`),
  );
  for (const m of misses) console.log(`  missed: ${m}`);
  return misses.length;
}

/**
 * The issue's targets a layer misses. Shape targets (`cloth`) are the cloth's: the
 * flag scenes' (a fire's outline is meant to change). Still layers have no life to judge.
 */
export function missedTargets(scene: SceneQuality, l: LayerQuality, cloth: boolean): string[] {
  const T = QUALITY_TARGETS;
  const out: string[] = [];
  if (cloth && l.shape) {
    const s = l.shape;
    if (s.areaMin < T.area[0] || s.areaMax > T.area[1])
      out.push(`area ${pctRange(s.areaMin, s.areaMax)}`);
    if (s.heightMin < T.height[0] || s.heightMax > T.height[1])
      out.push(`height ${pctRange(s.heightMin, s.heightMax)}`);
    if (s.crossingFrames > 0 && !s.drawnCrossing)
      out.push(`outline crosses itself in ${s.crossingFrames} frames`);
  }
  if (cloth && l.mesh) {
    const m = l.mesh;
    if (m.topologyChange !== null) out.push(`mesh re-triangulated at frame ${m.topologyChange}`);
    if (m.flips > 0) out.push(`${m.flips} triangle flips`);
    if (m.measuredFrames > 0 && (m.areaMin < T.triangleArea[0] || m.areaMax > T.triangleArea[1]))
      out.push(`triangle area ${m.areaMin.toFixed(2)}–${m.areaMax.toFixed(2)}×`);
  }
  if (!Number.isNaN(l.lifeRatio) && l.lifeRatio < T.life)
    out.push(`life ratio ${l.lifeRatio.toFixed(2)}`);
  if (l.kinksMax > T.kinks) out.push(`kinks ${pct(l.kinksMax, 2)} at frame ${l.kinksMaxFrame}`);
  if (l.capacityReached) out.push('a stroke reached its sample capacity');
  if (!(l.maxAbs <= T.reach * Math.max(scene.width, scene.height)))
    out.push(`|xy| reached ${l.maxAbs.toFixed(0)}`);
  return out;
}

function row(r: SceneQuality, l: LayerQuality, first: boolean): string[] {
  const s = l.shape;
  const m = l.mesh;
  let flips = '—';
  let tri = '—';
  if (m) {
    // Re-triangulated: flips cannot be counted; the area range is of the frames before.
    flips =
      m.topologyChange !== null ? `n/a (topology changes @${m.topologyChange})` : `${m.flips}`;
    tri = `${m.areaMin.toFixed(2)}–${m.areaMax.toFixed(2)}×`;
    if (m.topologyChange !== null)
      tri += m.topologyChange > 1 ? ` to @${m.topologyChange - 1}` : ' (n/a)';
  }
  return [
    first ? r.name : '',
    l.id,
    s ? pctRange(s.areaMin, s.areaMax) : '—',
    s ? pctRange(s.heightMin, s.heightMax) : '—',
    s ? `${s.crossingFrames}${s.drawnCrossing ? ' (drawn)' : ''}` : '—',
    flips,
    tri,
    l.lifeEarly.toFixed(3),
    l.lifeLate.toFixed(3),
    Number.isNaN(l.lifeRatio) ? '— (still)' : l.lifeRatio.toFixed(2),
    `${pct(l.kinksMax, 2)} @${l.kinksMaxFrame}`,
    pct(l.kinksMean, 3),
    `${l.samples0}→${l.samplesMax}${l.capacityReached ? ' CAP' : ''}`,
    Number.isFinite(l.maxAbs) ? l.maxAbs.toFixed(0) : 'NaN/∞',
    first ? `${(r.ms / 1000).toFixed(1)} s` : '',
  ];
}

function pct(v: number, digits = 0): string {
  return `${(100 * v).toFixed(digits)}%`;
}

function pctRange(lo: number, hi: number): string {
  return `${(100 * lo).toFixed(0)}–${(100 * hi).toFixed(0)}%`;
}

function range([lo, hi]: readonly [number, number]): string {
  return `${pctRange(lo, hi)}`;
}

const defaultTools: ReportTools = {
  heading: (text) => console.log(`\n== ${text}`),
  printTable(header, rows) {
    const all = [header, ...rows];
    const widths = header.map((_, c) => Math.max(...all.map((r) => (r[c] ?? '').length)));
    for (const r of all) {
      const line = r
        .map((cell, c) => (c <= 1 ? cell.padEnd(widths[c]) : cell.padStart(widths[c])))
        .join('  ');
      console.log(`  ${line.trimEnd()}`);
    }
  },
};

// Run alone: npx tsx bench/quality.ts [--quick]
if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  qualityReport(process.argv.includes('--quick'));
}
