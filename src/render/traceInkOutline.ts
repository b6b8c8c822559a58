import type { PathSink } from './Canvas2D.ts';

/**
 * Adds to the current path the outline of a line of varying width through the
 * samples: the union of a disc at each sample (radius = width/2) and, between
 * neighbours, the quadrilateral bounded by the two discs' outer common tangents.
 * That union is exactly a round-capped, round-joined ink line whose width follows
 * the pen pressure.
 *
 * Every sub-path is traced with the same orientation, so filling with the nonzero
 * rule paints the union once: a translucent stroke does not darken where its
 * pieces overlap (which separate `stroke()` calls per segment would).
 */
export function traceInkOutline(
  ctx: PathSink,
  xy: ArrayLike<number>,
  width: ArrayLike<number>,
  count: number,
  closed: boolean,
): void {
  for (let i = 0; i < count; i++) {
    const r = width[i] / 2;
    if (!(r > 0)) continue;
    const x = xy[2 * i];
    const y = xy[2 * i + 1];
    // A fresh sub-path, or arc() would join it to the previous one with a line.
    ctx.moveTo(x + r, y);
    // Increasing angle: positive orientation in canvas coordinates (see quads below).
    ctx.arc(x, y, r, 0, 2 * Math.PI, false);
  }
  const segments = closed && count > 2 ? count : count - 1;
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % count;
    traceTangentQuad(
      ctx,
      xy[2 * i],
      xy[2 * i + 1],
      width[i] / 2,
      xy[2 * j],
      xy[2 * j + 1],
      width[j] / 2,
    );
  }
}

/**
 * The region between two discs bounded by their outer tangents. With u the unit
 * direction p1→p2 and n its normal, a tangent's unit normal m satisfies
 * m·(p2 − p1) = r1 − r2, so m = u·sinα ± n·cosα with sinα = (r1 − r2)/d; the
 * tangent points are pᵢ + rᵢ·m.
 */
function traceTangentQuad(
  ctx: PathSink,
  x1: number,
  y1: number,
  r1: number,
  x2: number,
  y2: number,
  r2: number,
): void {
  if (!(r1 > 0) || !(r2 > 0)) return;
  const dx = x2 - x1;
  const dy = y2 - y1;
  const d = Math.hypot(dx, dy);
  // One disc inside the other: the discs alone already cover the segment.
  if (!(d > Math.abs(r1 - r2))) return;
  const ux = dx / d;
  const uy = dy / d;
  const sin = (r1 - r2) / d;
  const cos = Math.sqrt(1 - sin * sin);
  const nx = -uy;
  const ny = ux;
  const mx = ux * sin + nx * cos;
  const my = uy * sin + ny * cos;
  const kx = ux * sin - nx * cos;
  const ky = uy * sin - ny * cos;
  const ax = x1 + r1 * mx;
  const ay = y1 + r1 * my;
  const bx = x2 + r2 * mx;
  const by = y2 + r2 * my;
  const cx = x2 + r2 * kx;
  const cy = y2 + r2 * ky;
  const ex = x1 + r1 * kx;
  const ey = y1 + r1 * ky;
  // a→b→c→e runs along the n side forward and back along the other; n = (−uy, ux)
  // makes that a negative shoelace area, so trace it backwards to match the discs.
  ctx.moveTo(ax, ay);
  ctx.lineTo(ex, ey);
  ctx.lineTo(cx, cy);
  ctx.lineTo(bx, by);
  ctx.closePath();
}
