import { compile, frameOf, GUST_CYCLE_SECONDS, step, type Scene } from '../core/index.ts';
import { captureShape, meanDisplacement, type FrameShape } from './frameShape.ts';

/** How a seamless loop is cut from a scene's animation (all counts in scene frames). */
export interface LoopPlan {
  /** Frames simulated before the loop's first frame, so the brushes' particles fill their paths. */
  warmup: number;
  /** The repeat of the emission pattern (and motion scripts) the loop is built on. */
  period: number;
  /** Frames in the loop: a whole number of periods, and of `frameStep`. */
  length: number;
  /** The final frames blended into the ones before the first, so the end flows into the start. */
  blend: number;
  /** Every frameStep-th frame is kept by the output; the blend ends on the last kept one. */
  frameStep: number;
  /** The repeats that the period spans exactly, and those left to the blend (too long to fit). */
  whole: PeriodPart[];
  partial: PeriodPart[];
}

export interface PeriodPart {
  /** 'brush b1' or 'motion of layer l1'. */
  what: string;
  frames: number;
}

export interface LoopOptions {
  /** Loop at least this long (rounded up to whole periods); default 2 s. */
  minFrames?: number;
  /** The output keeps every k-th frame (a GIF thinned to 50 fps, an export at half rate). */
  frameStep?: number;
  /** Overrides the blend length (0 for none: measurements of the raw jump). */
  blend?: number;
  /**
   * Search for the calmest first frame (simulates up to a loop's length more);
   * false gives the period and length at once, for a preview (default true).
   */
  findSeam?: boolean;
  /**
   * The loop's first frame, as chosen by the user (the editor's export range): the
   * warm-up is exactly this (at least the blend), and no seam is searched for.
   */
  warmup?: number;
}

/** Longest period taken whole: 12 s. Longer patterns are approximated and blended. */
const MAX_PERIOD_SECONDS = 12;
/** A loop lasts at least 2 s unless asked otherwise (the CLI's default length). */
const DEFAULT_SECONDS = 2;
/** Longest loop: 60 s. */
const MAX_LENGTH_SECONDS = 60;
/** The blend lasts up to a second, and at most a third of the loop. */
const MAX_BLEND_SECONDS = 1;
/** Warm-up bounds: at least half a second, at most 10 s. */
const MIN_WARMUP_SECONDS = 0.5;
const MAX_WARMUP_SECONDS = 10;
/** The loop's first frame is the calmest of a loop's length (2 to 12 s) after the warm-up. */
const SEAM_SEARCH_SECONDS = { min: 2, max: 12 };

/**
 * Plans a seamless loop of `scene`. Brushes emit every `interval` frames from frame
 * 0 and motion scripts repeat every duration/speed frames, so the particles (and
 * layer offsets) of frame t + P match those of frame t when P is a common multiple
 * of all of them: the loop spans P (the least common multiple); brushes that gust
 * repeat their strengths every 9 s (GUST_CYCLE_SECONDS), one more part. Parts whose LCM
 * would exceed 12 s are left out of it, longest motion first kept; randomized
 * intervals and the strokes' own state never repeat exactly, which the blend
 * absorbs. The warm-up lets every brush's first particle travel its whole path.
 */
export function planLoop(scene: Scene, options: LoopOptions = {}): LoopPlan {
  const fps = scene.fps;
  const frameStep = Math.max(1, Math.round(options.frameStep ?? 1));
  const parts: PeriodPart[] = [];
  let lifetime = 0;
  let gusts = false;
  for (const layer of scene.layers) {
    if (!layer.running) continue;
    const m = layer.motion;
    if (m && m.points.length > 1 && m.speed > 0) {
      const duration = m.points[m.points.length - 1][0];
      if (duration > 0)
        parts.push({
          what: `motion of layer ${layer.id}`,
          frames: Math.max(1, Math.round(duration / m.speed)),
        });
    }
    for (const b of layer.brushes) {
      parts.push({ what: `brush ${b.id}`, frames: Math.max(1, Math.round(b.interval)) });
      lifetime = Math.max(lifetime, pathLength(b.path) / Math.max(b.speed, 1e-3));
      gusts ||= (b.gust ?? 0) > 0;
    }
  }
  // Every gusting brush swells with the same cycle (its phase is its own).
  if (gusts)
    parts.push({ what: 'gusts', frames: Math.max(1, Math.round(GUST_CYCLE_SECONDS * fps)) });
  // Motion scripts first (a layer that jumps back shows most), then the longest intervals.
  const motionFirst = [...parts].sort(
    (a, b) =>
      Number(b.what.startsWith('motion')) - Number(a.what.startsWith('motion')) ||
      b.frames - a.frames,
  );
  const maxPeriod = Math.max(1, Math.round(MAX_PERIOD_SECONDS * fps));
  const maxLength = Math.max(maxPeriod, Math.round(MAX_LENGTH_SECONDS * fps));
  let period = frameStep;
  const whole: PeriodPart[] = [];
  const partial: PeriodPart[] = [];
  for (const part of motionFirst) {
    const next = lcm(period, part.frames);
    // The first part may take the whole loop length: a long motion script is better
    // whole than blended, where its layer would visibly slide back.
    if (next <= (whole.length === 0 ? maxLength : maxPeriod)) {
      period = next;
      whole.push(part);
    } else {
      partial.push(part);
    }
  }
  const wanted = Math.max(1, Math.round(options.minFrames ?? DEFAULT_SECONDS * fps));
  const length =
    Math.max(1, Math.min(Math.ceil(wanted / period), Math.floor(maxLength / period))) * period;
  const blend = Math.min(
    length - frameStep,
    Math.max(0, Math.round(options.blend ?? Math.min(length / 3, MAX_BLEND_SECONDS * fps))),
  );
  const minWarmup = Math.max(
    blend,
    Math.round(
      Math.min(MAX_WARMUP_SECONDS * fps, Math.max(MIN_WARMUP_SECONDS * fps, Math.ceil(lifetime))),
    ),
  );
  const chosen = options.warmup !== undefined && Number.isFinite(options.warmup);
  const warmup = chosen
    ? Math.max(blend, Math.round(options.warmup!))
    : options.findSeam === false
      ? minWarmup
      : calmestStart(
          scene,
          minWarmup,
          Math.round(
            Math.min(
              Math.max(length, SEAM_SEARCH_SECONDS.min * fps),
              SEAM_SEARCH_SECONDS.max * fps,
            ),
          ),
          frameStep,
        );
  return { warmup, period, length, blend: Math.max(0, blend), frameStep, whole, partial };
}

/**
 * The frame in [from, from + window) that the frame frameStep before it moves to
 * least. The loop's last frame ends up as that earlier frame (see animationFrames),
 * so its seam is this one ordinary step; starting at a calm moment keeps it no
 * larger than the loop's typical step (strokes still settling move fastest).
 */
function calmestStart(scene: Scene, from: number, window: number, frameStep: number): number {
  if (window <= 1) return from;
  const world = compile(scene);
  // The last frameStep shapes only: a long search on a large scene must not hold them all.
  const recent: FrameShape[] = [];
  let best = from;
  let bestStep = Infinity;
  for (let t = 0; t < from + window; t++) {
    if (t > 0) step(world);
    if (t < from - frameStep) continue;
    const shape = captureShape(frameOf(world));
    if (t >= from && recent.length === frameStep) {
      const d = meanDisplacement(recent[0], shape);
      if (d < bestStep) {
        bestStep = d;
        best = t;
      }
    }
    recent.push(shape);
    if (recent.length > frameStep) recent.shift();
  }
  return best;
}

/** One line for people: what the loop is made of. */
export function describeLoop(plan: LoopPlan, fps: number): string {
  const s = (frames: number) => `${Math.round((frames / fps) * 100) / 100} s`;
  const parts = plan.whole.map((p) => p.frames).join(', ');
  const left =
    plan.partial.length > 0
      ? `; ${plan.partial.map((p) => `${p.what} (${p.frames})`).join(', ')} not whole, blended`
      : '';
  return (
    `loop: ${plan.length} frames (${s(plan.length)}) = ${plan.length / plan.period} × period ${plan.period}` +
    (parts ? ` (LCM of ${parts})` : '') +
    ` after a ${plan.warmup}-frame warm-up, last ${plan.blend} frames blended into the first${left}`
  );
}

function pathLength(path: readonly (readonly number[])[]): number {
  let total = 0;
  for (let i = 1; i < path.length; i++) {
    total += Math.sqrt((path[i][0] - path[i - 1][0]) ** 2 + (path[i][1] - path[i - 1][1]) ** 2);
  }
  return total;
}

function gcd(a: number, b: number): number {
  while (b) [a, b] = [b, a % b];
  return a;
}

function lcm(a: number, b: number): number {
  return (a / gcd(a, b)) * b;
}
