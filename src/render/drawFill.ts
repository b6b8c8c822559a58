import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { tintPaint } from './tintPaint.ts';

/**
 * Fills a stroke's region with its fill colour, as the polygon of its samples
 * (nonzero rule). The core's triangles cover the same region, but filling them
 * as one path left faint anti-aliasing hairlines along some shared edges at
 * fractional scales; the outline has no inner edges to show. The triangles serve
 * textured meshes, where each triangle carries its own image transform. Tinted
 * samples paint it with tintPaint's gradient, as the line.
 */
export function drawFill(ctx: Canvas2D, stroke: StrokeView): void {
  if (!stroke.fill || stroke.count < 3) return;
  const { xy } = stroke;
  ctx.globalAlpha = stroke.opacity > 0 ? Math.min(1, stroke.opacity) : 0;
  ctx.fillStyle = tintPaint(ctx, stroke, stroke.fill) ?? stroke.fill;
  ctx.beginPath();
  ctx.moveTo(xy[0], xy[1]);
  for (let i = 1; i < stroke.count; i++) ctx.lineTo(xy[2 * i], xy[2 * i + 1]);
  ctx.closePath();
  ctx.fill('nonzero');
  ctx.globalAlpha = 1;
}
