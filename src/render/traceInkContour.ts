import type { PathSink } from './Canvas2D.ts';

/**
 * Below this turn (radians) an outer join is a straight line, not an arc: the gap
 * it leaves is r·θ²/8, under 0.06 px for a 10 px line.
 */
const ARC_JOIN_MIN = 0.3;

/** A line turning by more than 120° somewhere is left to the union. */
const FOLD_COS = -0.5;

/** Tangent points, reused from stroke to stroke (drawing allocates nothing). */
let scratch = new Float64Array(1024);

/**
 * Adds to the current path the outline of a line of varying width through the
 * samples, as one contour (two for a closed line): along one side, round cap,
 * back along the other side, round cap. It is the shape traceInkOutline builds
 * from a disc per sample and a quadrilateral per segment, at a fraction of the
 * path's edges, which is what the rasterizer pays for.
 *
 * Each side follows the discs' outer common tangents; at a sample, the two
 * tangent points are joined by the disc's arc between them, run in the
 * contour's direction, or a chord where they nearly meet. Every loop this makes
 * lies inside the union and winds the same way, so a nonzero fill paints the
 * union once, translucent or not.
 *
 * Returns false, having added nothing, when a segment has no common tangents
 * (one disc inside its neighbour's), or the line folds back sharply: the
 * caller then traces the union instead.
 */
export function traceInkContour(
  ctx: PathSink,
  xy: ArrayLike<number>,
  width: ArrayLike<number>,
  count: number,
  closed: boolean,
): boolean {
  const n = count;
  if (n < 2) return false;
  const loop = closed && n > 2;
  const segments = loop ? n : n - 1;
  // Per segment: its tangent points at start and end on side "m", then on side "k".
  if (scratch.length < segments * 8) scratch = new Float64Array(segments * 16);
  const t = scratch;
  let px = 0;
  let py = 0;
  let fx = 0;
  let fy = 0;
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % n;
    const x1 = xy[2 * i];
    const y1 = xy[2 * i + 1];
    const x2 = xy[2 * j];
    const y2 = xy[2 * j + 1];
    const r1 = width[i] / 2;
    const r2 = width[j] / 2;
    const dx = x2 - x1;
    const dy = y2 - y1;
    const d = Math.sqrt(dx * dx + dy * dy);
    if (!(r1 > 0) || !(r2 > 0) || !(d > Math.abs(r1 - r2))) return false;
    const ux = dx / d;
    const uy = dy / d;
    // A line folding back on itself: the windings of its sides can cancel there (a
    // closed line's two loops; an open line's sides crossing at a fold).
    if (i > 0 && ux * px + uy * py < FOLD_COS) return false;
    if (i === 0) {
      fx = ux;
      fy = uy;
    }
    px = ux;
    py = uy;
    const sin = (r1 - r2) / d;
    const cos = Math.sqrt(1 - sin * sin);
    // m = u·sinα + n·cosα and k = u·sinα − n·cosα, n = (−uy, ux): see traceTangentQuad.
    const mx = ux * sin - uy * cos;
    const my = uy * sin + ux * cos;
    const kx = ux * sin + uy * cos;
    const ky = uy * sin - ux * cos;
    const o = i * 8;
    t[o] = x1 + r1 * mx;
    t[o + 1] = y1 + r1 * my;
    t[o + 2] = x2 + r2 * mx;
    t[o + 3] = y2 + r2 * my;
    t[o + 4] = x1 + r1 * kx;
    t[o + 5] = y1 + r1 * ky;
    t[o + 6] = x2 + r2 * kx;
    t[o + 7] = y2 + r2 * ky;
  }
  if (loop && fx * px + fy * py < FOLD_COS) return false;

  // Side "m" forward: segment i's end (t[o+2..3]) joins segment i+1's start.
  ctx.moveTo(t[0], t[1]);
  for (let i = 0; i < segments; i++) {
    const o = i * 8;
    ctx.lineTo(t[o + 2], t[o + 3]);
    const next = i + 1 < segments ? i + 1 : loop ? 0 : -1;
    if (next >= 0) join(ctx, xy, width, t, i, next, (i + 1) % n, 0);
  }
  if (loop) {
    ctx.closePath();
    // Side "k" as a second loop, backward, so the hole inside winds to zero.
    const last = (segments - 1) * 8;
    ctx.moveTo(t[last + 6], t[last + 7]);
  } else {
    const e = (n - 1) * 2;
    const o = (segments - 1) * 8;
    cap(ctx, xy[e], xy[e + 1], width[n - 1] / 2, t[o + 2], t[o + 3], t[o + 6], t[o + 7]);
  }
  // Side "k" backward: segment i's start (t[o+4..5]) joins segment i−1's end.
  for (let i = segments - 1; i >= 0; i--) {
    const o = i * 8;
    ctx.lineTo(t[o + 4], t[o + 5]);
    const prev = i > 0 ? i - 1 : loop ? segments - 1 : -1;
    if (prev >= 0) join(ctx, xy, width, t, i, prev, i, 4);
  }
  if (!loop) cap(ctx, xy[0], xy[1], width[0] / 2, t[4], t[5], t[0], t[1]);
  ctx.closePath();
  return true;
}

/**
 * From the current point (segment `from`'s tangent point at sample `s`) to segment
 * `to`'s tangent point at `s`, on the side at offset `side` of the tangent table
 * (0: "m", forward; 4: "k", backward), round the sample's disc.
 */
function join(
  ctx: PathSink,
  xy: ArrayLike<number>,
  width: ArrayLike<number>,
  t: Float64Array,
  from: number,
  to: number,
  s: number,
  side: 0 | 4,
): void {
  const cx = xy[2 * s];
  const cy = xy[2 * s + 1];
  // Forward on "m" the current point is `from`'s end; backward on "k", `from`'s start.
  const ax = side === 0 ? t[from * 8 + 2] : t[from * 8 + 4];
  const ay = side === 0 ? t[from * 8 + 3] : t[from * 8 + 5];
  const bx = side === 0 ? t[to * 8] : t[to * 8 + 6];
  const by = side === 0 ? t[to * 8 + 1] : t[to * 8 + 7];
  const a0 = Math.atan2(ay - cy, ax - cx);
  const a1 = Math.atan2(by - cy, bx - cx);
  // The contour runs anticlockwise on screen, so the disc's boundary from a to b
  // runs anticlockwise too; `sweep` is that arc's angle.
  let sweep = a0 - a1;
  if (sweep < 0) sweep += 2 * Math.PI;
  // a and b almost together: a chord (the bevel's gap is under r·θ²/8).
  if (sweep < ARC_JOIN_MIN || sweep > 2 * Math.PI - ARC_JOIN_MIN) {
    ctx.lineTo(bx, by);
    return;
  }
  // Otherwise the arc, also inside a sharp turn, where it goes the long way round:
  // a shortcut through the sample (Skia's inner join) can cut off a sliver of the
  // disc the tangents leave uncovered when the width changes fast; sharp turns are
  // few at the resampler's 6 px, so the arc costs little.
  ctx.arc(cx, cy, width[s] / 2, a0, a1, true);
}

/** A round cap at (cx, cy) from the current point (ax, ay) round to (bx, by). */
function cap(
  ctx: PathSink,
  cx: number,
  cy: number,
  r: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): void {
  ctx.arc(cx, cy, r, Math.atan2(ay - cy, ax - cx), Math.atan2(by - cy, bx - cx), true);
}
