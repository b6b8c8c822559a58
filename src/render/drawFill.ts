import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';

/**
 * Fills a stroke's region with its fill colour: its triangles when the core has
 * triangulated it, else the polygon of its samples.
 */
export function drawFill(ctx: Canvas2D, stroke: StrokeView): void {
  if (!stroke.fill || stroke.count < 3) return;
  const { xy, triangles } = stroke;
  ctx.globalAlpha = stroke.opacity > 0 ? Math.min(1, stroke.opacity) : 0;
  ctx.fillStyle = stroke.fill;
  ctx.beginPath();
  if (triangles) {
    for (let t = 0; t + 2 < triangles.length; t += 3) {
      const i = 2 * triangles[t];
      let j = 2 * triangles[t + 1];
      let k = 2 * triangles[t + 2];
      // Same orientation for all: a shared edge then never cancels to a hairline
      // gap under rasterisers that accumulate signed coverage.
      const area =
        (xy[j] - xy[i]) * (xy[k + 1] - xy[i + 1]) - (xy[k] - xy[i]) * (xy[j + 1] - xy[i + 1]);
      if (area < 0) [j, k] = [k, j];
      ctx.moveTo(xy[i], xy[i + 1]);
      ctx.lineTo(xy[j], xy[j + 1]);
      ctx.lineTo(xy[k], xy[k + 1]);
      ctx.closePath();
    }
  } else {
    ctx.moveTo(xy[0], xy[1]);
    for (let i = 1; i < stroke.count; i++) ctx.lineTo(xy[2 * i], xy[2 * i + 1]);
    ctx.closePath();
  }
  ctx.fill('nonzero');
  ctx.globalAlpha = 1;
}
