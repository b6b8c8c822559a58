/**
 * Brushing constraints: which arc-length ranges of a stroke (fractions 0..1 of its
 * drawn length, as the scene stores `anchors` and `rigid`) a pointer path covers.
 *
 * Two mappings, because what the user brushes over is the stroke as it is drawn
 * on screen this frame, while the ranges are measured along the stroke as drawn:
 *
 * - At rest (its samples are where the core put them when compiling the drawn
 *   points), the pointer path is projected onto the drawn polyline itself
 *   (`polylineRangesNear`). This is exact: it measures u the way the core does
 *   when it turns ranges back into per-sample flags, so the samples flagged are
 *   the ones brushed, to the sample.
 * - Deformed by the animation, the drawn polyline may be far from what is on
 *   screen, so the touched samples of the current frame are found instead and
 *   their u is their arc-length fraction along the current shape
 *   (`touchedSamples` + `arcFractions`). Sample indices cannot be used: resampling
 *   inserts and removes samples, so index i of this frame is not sample i of the
 *   drawn stroke. The fraction is close but not exact (stretch keeps the total
 *   length only approximately, and not uniformly), which is acceptable: a
 *   constraint edit restarts the stroke from its drawn shape, where the user
 *   sees at once what was marked.
 */
import type { Point, Range } from '../../core/index.ts';
import type { Vec } from './view.ts';

/** Distance from point p to the segment a–b. */
export function distanceToSegment(p: Vec, a: Vec, b: Vec): number {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2)) : 0;
  return Math.hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

/**
 * The path with points added so that no two neighbours are more than `step`
 * apart: a chain of disks of radius r every r/4 covers the path's capsule to
 * within 1 % of r.
 */
export function densifyPath(path: readonly Vec[], step: number): Vec[] {
  if (path.length < 2 || !(step > 0)) return path.slice();
  const out: Vec[] = [path[0]];
  for (let i = 1; i < path.length; i++) {
    const a = path[i - 1];
    const b = path[i];
    const n = Math.max(1, Math.ceil(Math.hypot(b.x - a.x, b.y - a.y) / step));
    for (let k = 1; k <= n; k++)
      out.push({ x: a.x + ((b.x - a.x) * k) / n, y: a.y + ((b.y - a.y) * k) / n });
  }
  return out;
}

/**
 * Arc-length ranges of the drawn polyline (the stroke's document points, with the
 * closing segment when closed) that lie within `radius` of the pointer path, each
 * widened by `pad` (a fraction) on both sides and merged. `pad` of half a sample
 * spacing makes a brush that grazes the line between two samples still mark the
 * nearer one.
 */
export function polylineRangesNear(
  points: readonly Point[],
  closed: boolean,
  path: readonly Vec[],
  radius: number,
  pad = 0,
): Range[] {
  const m = points.length;
  // As the core samples it (sampleStroke): a closed stroke's closing segment counts.
  const segs = closed ? m : m - 1;
  if (m < 2) return [];
  const cum = new Float64Array(segs + 1);
  for (let k = 0; k < segs; k++) {
    const a = points[k];
    const b = points[(k + 1) % m];
    cum[k + 1] = cum[k] + Math.hypot(b[0] - a[0], b[1] - a[1]);
  }
  const length = cum[segs];
  if (!(length > 0)) return [];
  const r2 = radius * radius;
  const found: Range[] = [];
  for (const c of densifyPath(path, radius / 4)) {
    for (let k = 0; k < segs; k++) {
      const a = points[k];
      const b = points[(k + 1) % m];
      // |a + t·(b − a) − c|² ≤ r², solved for t in [0, 1].
      const dx = b[0] - a[0];
      const dy = b[1] - a[1];
      const fx = a[0] - c.x;
      const fy = a[1] - c.y;
      const A = dx * dx + dy * dy;
      const B = 2 * (fx * dx + fy * dy);
      const C = fx * fx + fy * fy - r2;
      let t0: number;
      let t1: number;
      if (A === 0) {
        if (C > 0) continue;
        t0 = 0;
        t1 = 0;
      } else {
        const disc = B * B - 4 * A * C;
        if (disc < 0) continue;
        const sq = Math.sqrt(disc);
        t0 = Math.max(0, (-B - sq) / (2 * A));
        t1 = Math.min(1, (-B + sq) / (2 * A));
        if (t0 > t1) continue;
      }
      const len = cum[k + 1] - cum[k];
      found.push([(cum[k] + t0 * len) / length - pad, (cum[k] + t1 * len) / length + pad]);
    }
  }
  return mergeRanges(found);
}

/** Indices of the samples (xy = [x0, y0, …]) within `radius` of the pointer path. */
export function touchedSamples(
  xy: ArrayLike<number>,
  count: number,
  path: readonly Vec[],
  radius: number,
): number[] {
  const out: number[] = [];
  if (path.length === 0) return out;
  for (let i = 0; i < count; i++) {
    const p = { x: xy[2 * i], y: xy[2 * i + 1] };
    let hit = Math.hypot(p.x - path[0].x, p.y - path[0].y) <= radius;
    for (let k = 1; !hit && k < path.length; k++) {
      hit = distanceToSegment(p, path[k - 1], path[k]) <= radius;
    }
    if (hit) out.push(i);
  }
  return out;
}

/**
 * Arc-length fraction of each sample along the polyline through the samples, with
 * the closing segment counted for a loop (so the last sample of a loop is < 1).
 */
export function arcFractions(xy: ArrayLike<number>, count: number, closed: boolean): Float64Array {
  const u = new Float64Array(count);
  let total = 0;
  for (let i = 1; i < count; i++) {
    total += Math.hypot(xy[2 * i] - xy[2 * i - 2], xy[2 * i + 1] - xy[2 * i - 1]);
    u[i] = total;
  }
  if (closed && count > 2) {
    total += Math.hypot(xy[0] - xy[2 * count - 2], xy[1] - xy[2 * count - 1]);
  }
  if (total > 0) for (let i = 0; i < count; i++) u[i] /= total;
  return u;
}

/** Ranges [u − pad, u + pad] around touched fractions, merged into contiguous runs. */
export function fractionRanges(us: readonly number[], pad: number): Range[] {
  return mergeRanges(us.map((u): Range => [u - pad, u + pad]));
}

/**
 * Union of ranges clamped to [0, 1], sorted, merged where they overlap or touch
 * (within `eps`, so neighbours padded by half a spacing join into one run).
 */
export function mergeRanges(ranges: readonly Range[], eps = 1e-9): Range[] {
  const sorted = ranges
    .map(([a, b]): Range => [Math.max(0, Math.min(a, b)), Math.min(1, Math.max(a, b))])
    .filter(([a, b]) => a <= b)
    .sort((x, y) => x[0] - y[0]);
  const out: Range[] = [];
  for (const [a, b] of sorted) {
    const last = out.at(-1);
    if (last && a <= last[1] + eps) last[1] = Math.max(last[1], b);
    else out.push([a, b]);
  }
  return out;
}

/**
 * Whether a stroke of this frame still has its compiled shape: the same number of
 * samples, each within `tolerance` px of where sampling the drawn points put it.
 */
export function isAtRest(
  xy: ArrayLike<number>,
  count: number,
  restXY: ArrayLike<number>,
  tolerance = 0.5,
): boolean {
  if (restXY.length !== 2 * count) return false;
  for (let i = 0; i < 2 * count; i++) if (Math.abs(xy[i] - restXY[i]) > tolerance) return false;
  return true;
}
