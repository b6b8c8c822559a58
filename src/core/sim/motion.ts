import type { Motion } from '../format/scene.ts';

/**
 * A layer's motion-script offset at a frame. The recorded path [frame, dx, dy] is
 * played with time scaled by `speed` and interpolated linearly; it loops, so a
 * recorded motion repeats as the animation does. Before the first point the offset
 * is the first point's.
 */
export function motionOffset(
  motion: Motion | null,
  frame: number,
  out: { x: number; y: number },
): void {
  out.x = 0;
  out.y = 0;
  if (!motion || motion.points.length === 0) return;
  const pts = motion.points;
  const first = pts[0];
  const last = pts[pts.length - 1];
  const duration = last[0];
  let t = frame * motion.speed;
  if (duration > 0 && t > duration) t = t % duration;
  if (t <= first[0] || pts.length === 1) {
    out.x = first[1];
    out.y = first[2];
    return;
  }
  // Binary search for the last point at or before t.
  let lo = 0;
  let hi = pts.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (pts[mid][0] <= t) lo = mid;
    else hi = mid;
  }
  const a = pts[lo];
  const b = pts[hi];
  const span = b[0] - a[0];
  const u = span > 0 ? Math.min(1, (t - a[0]) / span) : 1;
  out.x = a[1] + (b[1] - a[1]) * u;
  out.y = a[2] + (b[2] - a[2]) * u;
}
