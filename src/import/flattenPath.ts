import svgpath from 'svgpath';
import { svgPathProperties } from 'svg-path-properties';

/** One subpath as drawn points in scene px, and whether it was closed (Z). */
export interface Subpath {
  points: [number, number][];
  closed: boolean;
}

/**
 * Path data under a transform (an SVG transform list, outermost first) as
 * polylines: svgpath applies the transform and turns arcs and shorthand curves
 * into cubics; svg-path-properties measures each segment, which is sampled every
 * `spacing` px of its length or less (its ends kept, so corners stay corners).
 * A subpath of more than `maxPoints` points is sampled more coarsely to fit.
 */
export function flattenPath(
  d: string,
  transform: string,
  spacing: number,
  maxPoints: number,
): Subpath[] {
  const path = svgpath(d).transform(transform).abs().unarc().unshort();
  // Split at each moveto; Z closes a subpath (a drawing after Z starts at its start).
  const subs: { d: string; closed: boolean }[] = [];
  let cur: { d: string; closed: boolean } | null = null;
  let startX = 0;
  let startY = 0;
  path.iterate((seg) => {
    const cmd = seg[0];
    if (cmd === 'M') {
      cur = { d: `M${seg[1]} ${seg[2]}`, closed: false };
      subs.push(cur);
      [startX, startY] = [seg[1], seg[2]];
      return;
    }
    if (cmd === 'Z' || cmd === 'z') {
      if (cur) cur.closed = true;
      cur = null;
      return;
    }
    if (!cur) {
      // Drawing on after a Z: a new subpath from the closed one's start.
      cur = { d: `M${startX} ${startY}`, closed: false };
      subs.push(cur);
    }
    cur.d += seg.join(' ');
  });
  const out: Subpath[] = [];
  for (const sub of subs) {
    const points = sample(sub.d, spacing, maxPoints);
    if (points.length < 2) continue;
    if (sub.closed && points.length > 2) {
      const [fx, fy] = points[0];
      const [lx, ly] = points[points.length - 1];
      if (Math.hypot(lx - fx, ly - fy) < 1e-6) points.pop();
    }
    out.push({ points, closed: sub.closed && points.length >= 3 });
  }
  return out;
}

function sample(d: string, spacing: number, maxPoints: number): [number, number][] {
  let parts;
  try {
    parts = new svgPathProperties(d).getParts();
  } catch {
    return [];
  }
  const total = parts.reduce((s, p) => s + (Number.isFinite(p.length) ? p.length : 0), 0);
  const step = Math.max(spacing, total / Math.max(1, maxPoints - parts.length - 1));
  const first = parts[0]?.start;
  if (!first || !Number.isFinite(first.x) || !Number.isFinite(first.y)) return [];
  const pts: [number, number][] = [[first.x, first.y]];
  for (const part of parts) {
    if (!(part.length > 1e-9) || !Number.isFinite(part.length)) continue;
    const straight = part.details[0] === 'L' || part.details[0] === 'H' || part.details[0] === 'V';
    // A little under the step: the library's points at a length are close to, not
    // exactly at, that arc length along a curve.
    const n = straight ? 1 : Math.max(1, Math.ceil(part.length / (0.9 * step)));
    for (let k = 1; k <= n; k++) {
      const p = k === n ? part.end : part.getPointAtLength((part.length * k) / n);
      if (Number.isFinite(p.x) && Number.isFinite(p.y)) pts.push([p.x, p.y]);
    }
  }
  return pts;
}

/** The scale a transform list gives lengths: √|det| of its linear part. */
export function transformScale(transform: string): number {
  let pts: number[] = [];
  svgpath('M0 0L1 0L0 1')
    .transform(transform)
    .abs()
    .iterate((seg) => {
      if (seg[0] === 'M' || seg[0] === 'L') pts = pts.concat([seg[1], seg[2]]);
    });
  if (pts.length < 6) return 1;
  const [x0, y0, x1, y1, x2, y2] = pts;
  const det = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  const s = Math.sqrt(Math.abs(det));
  return Number.isFinite(s) ? s : 1;
}
