import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { traceInkContour } from './traceInkContour.ts';
import { traceInkOutline } from './traceInkOutline.ts';
import { tintPaint } from './tintPaint.ts';
import { simplifyLine } from './simplifyLine.ts';

/** The samples kept by simplifyLine, reused from stroke to stroke. */
let keep = new Int32Array(1024);
let keptXy = new Float64Array(2048);
let keptWidth = new Float64Array(1024);

/**
 * Draws a stroke's line in its colour and opacity. A line of one width is one
 * `stroke()` of its polyline with round caps and joins: the same shape as the ink
 * outline, painted once, at about a seventh of the canvas calls. A line whose width
 * varies (pen pressure) is one filled ink outline (traceInkContour; traceInkOutline
 * where a segment has no tangents). A stroke whose samples particles have tinted
 * is painted with tintPaint's gradient (made from all its samples) instead of its colour.
 *
 * With a `tolerance` (scene px, > 0), samples whose absence moves the line's edge by
 * less than it are left out (simplifyLine): fewer edges to rasterize, for a live view.
 * A line no wider than `hairline` (scene px, > 0) is drawn `pixel` wide, or at its
 * mean width if that is thinner: the rasterizer's hairline, for a draft (see draw).
 */
export function drawStroke(
  ctx: Canvas2D,
  stroke: StrokeView,
  { tolerance = 0, hairline = 0, pixel = 1 }: LineOptions = {},
): void {
  const opacity = clamp01(stroke.opacity);
  let { xy, width, count } = stroke;
  if (count === 0 || opacity === 0) return;
  if (tolerance > 0 && count > 2) {
    if (keep.length < count) {
      keep = new Int32Array(2 * count);
      keptXy = new Float64Array(4 * count);
      keptWidth = new Float64Array(2 * count);
    }
    const n = simplifyLine(xy, width, count, tolerance, keep);
    for (let k = 0; k < n; k++) {
      const i = keep[k];
      keptXy[2 * k] = xy[2 * i];
      keptXy[2 * k + 1] = xy[2 * i + 1];
      keptWidth[k] = width[i];
    }
    xy = keptXy;
    width = keptWidth;
    count = n;
  }
  ctx.globalAlpha = opacity;
  const paint = tintPaint(ctx, stroke, stroke.color) ?? stroke.color;
  let w = width[0];
  let uniform = count > 1 && w > 0;
  for (let i = 1; i < count && uniform; i++) uniform = width[i] === w;
  if (hairline > 0 && count > 1) {
    let max = 0;
    let sum = 0;
    for (let i = 0; i < count; i++) {
      max = Math.max(max, width[i]);
      sum += width[i];
    }
    if (max <= hairline && sum > 0) {
      w = Math.min(pixel, sum / count);
      uniform = true;
    }
  }
  ctx.beginPath();
  if (uniform) {
    ctx.strokeStyle = paint;
    ctx.lineWidth = w;
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.moveTo(xy[0], xy[1]);
    for (let i = 1; i < count; i++) ctx.lineTo(xy[2 * i], xy[2 * i + 1]);
    if (stroke.closed) ctx.closePath();
    ctx.stroke();
  } else {
    ctx.fillStyle = paint;
    if (!traceInkContour(ctx, xy, width, count, stroke.closed)) {
      traceInkOutline(ctx, xy, width, count, stroke.closed);
    }
    ctx.fill('nonzero');
  }
  ctx.globalAlpha = 1;
}

/** Scene px: what drawStroke may leave out or thin; see draw's `tolerance` and `hairline`. */
export interface LineOptions {
  tolerance?: number;
  hairline?: number;
  /** One device px. */
  pixel?: number;
}

function clamp01(v: number): number {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}
