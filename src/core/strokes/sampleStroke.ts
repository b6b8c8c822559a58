import type { Point } from '../format/scene.ts';
import { length } from '../math/length.ts';
import { SAMPLE_SPACING } from '../format/sceneLimits.ts';

// The paper's sampling distance is the format's (a limit counts samples by it).
export { SAMPLE_SPACING } from '../format/sceneLimits.ts';

/** Samples of a drawn stroke, at equal arc-length steps. */
export interface StrokeSamples {
  /** [x0, y0, x1, y1, …] */
  xy: Float64Array;
  /** Pen pressure 0..1 per sample (1 where the points carry none). */
  pressure: Float64Array;
  /** Arc length of each sample as a fraction 0..1 of the drawn length. */
  u: Float64Array;
  /** Distance between adjacent samples (the same for every pair). */
  spacing: number;
  /** Whether the samples form a loop (closed strokes of three or more samples). */
  closed: boolean;
}

/**
 * Resample the drawn polyline at (nearly) `spacing` px of arc length: the spacing is
 * adjusted so the samples divide the length evenly and the last sample lands on the
 * last drawn point (or, for a closed stroke, one step before the first).
 */
export function sampleStroke(
  points: Point[],
  closed: boolean,
  spacing = SAMPLE_SPACING,
): StrokeSamples {
  const m = points.length;
  // Cumulative arc length of the drawn points, with the closing segment for loops.
  const segs = closed ? m : m - 1;
  const cum = new Float64Array(Math.max(1, segs + 1));
  for (let k = 0; k < segs; k++) {
    const a = points[k];
    const b = points[(k + 1) % m];
    cum[k + 1] = cum[k] + length(b[0] - a[0], b[1] - a[1]);
  }
  const total = segs > 0 ? cum[segs] : 0;
  if (m === 0 || total < 1e-9) {
    // A dot: one sample, nothing to stretch or fill.
    const p = points[0] ?? [0, 0];
    return {
      xy: Float64Array.of(p[0], p[1]),
      pressure: Float64Array.of(p[2] ?? 1),
      u: Float64Array.of(0),
      spacing,
      closed: false,
    };
  }
  const pairs = Math.max(1, Math.round(total / spacing));
  const loop = closed && pairs >= 3;
  const count = loop ? pairs : pairs + 1;
  const step = total / pairs;
  const xy = new Float64Array(count * 2);
  const pressure = new Float64Array(count);
  const u = new Float64Array(count);
  let k = 0;
  for (let i = 0; i < count; i++) {
    const s = Math.min(total, i * step);
    while (k < segs - 1 && cum[k + 1] < s) k++;
    const a = points[k];
    const b = points[(k + 1) % m];
    const len = cum[k + 1] - cum[k];
    const t = len > 0 ? (s - cum[k]) / len : 0;
    xy[i * 2] = a[0] + (b[0] - a[0]) * t;
    xy[i * 2 + 1] = a[1] + (b[1] - a[1]) * t;
    pressure[i] = (a[2] ?? 1) + ((b[2] ?? 1) - (a[2] ?? 1)) * t;
    u[i] = s / total;
  }
  return { xy, pressure, u, spacing: step, closed: loop };
}

/** Whether fraction u lies in any of the ranges. */
export function inRanges(u: number, ranges: readonly (readonly [number, number])[]): boolean {
  for (const [a, b] of ranges) if (u >= a && u <= b) return true;
  return false;
}
