import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { traceInkOutline } from './traceInkOutline.ts';

/** Draws a stroke's line: one filled ink outline, in its colour and opacity. */
export function drawStroke(ctx: Canvas2D, stroke: StrokeView): void {
  const opacity = clamp01(stroke.opacity);
  if (stroke.count === 0 || opacity === 0) return;
  ctx.globalAlpha = opacity;
  ctx.fillStyle = stroke.color;
  ctx.beginPath();
  traceInkOutline(ctx, stroke.xy, stroke.width, stroke.count, stroke.closed);
  ctx.fill('nonzero');
  ctx.globalAlpha = 1;
}

function clamp01(v: number): number {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}
