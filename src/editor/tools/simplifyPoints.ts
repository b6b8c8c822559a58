import type { Point } from '../../core/index.ts';

/**
 * Drops points closer than `minDistance` to the last point kept: a pointer reports
 * many near-duplicate positions (coalesced events, a hand at rest) that add size
 * and no shape. The last input point is always kept, replacing a kept point too
 * close to it, so a stroke ends where the pointer was lifted.
 */
export function simplifyPoints<P extends Point>(points: readonly P[], minDistance: number): P[] {
  const out: P[] = [];
  for (const p of points) {
    const last = out.at(-1);
    if (!last || Math.hypot(p[0] - last[0], p[1] - last[1]) >= minDistance) out.push(p);
  }
  const end = points.at(-1);
  if (end && out.at(-1) !== end) {
    if (out.length > 1) out[out.length - 1] = end;
    else out.push(end);
  }
  return out;
}

/** Total length of a polyline of points. */
export function polylineLength(points: readonly Point[]): number {
  let length = 0;
  for (let i = 1; i < points.length; i++) {
    length += Math.hypot(points[i][0] - points[i - 1][0], points[i][1] - points[i - 1][1]);
  }
  return length;
}
