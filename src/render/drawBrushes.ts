import type { BrushView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';
import { particleColor } from './particleColor.ts';

/** Line width, handle radius and arrowhead length in device pixels. */
const LINE_WIDTH = 2;
const SELECTED_LINE_WIDTH = 3.5;
const HANDLE_RADIUS = 5;
const ARROW_LENGTH = 12;

/**
 * Draws energy brushes: a faint band as wide as the particles' range, the path in
 * its particle type's colour with an arrowhead at its end (the way particles
 * travel), and a round handle at its start. The selected brush is drawn bolder.
 */
export function drawBrushes(
  ctx: Canvas2D,
  brushes: readonly BrushView[],
  scale: number,
  selected: string | null,
): void {
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  for (const b of brushes) {
    const n = b.path.length >> 1;
    if (n === 0) continue;
    const isSelected = b.id === selected;
    const color = particleColor(b.kind, b.color);
    const p = b.path;

    if (n > 1 && b.size > 0) {
      ctx.globalAlpha = isSelected ? 0.2 : 0.1;
      ctx.strokeStyle = color;
      ctx.lineWidth = 2 * b.size;
      tracePolyline(ctx, p, n);
      ctx.stroke();
    }

    ctx.globalAlpha = 1;
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = (isSelected ? SELECTED_LINE_WIDTH : LINE_WIDTH) / scale;
    if (n > 1) {
      tracePolyline(ctx, p, n);
      ctx.stroke();
      drawArrowhead(ctx, p, n, ARROW_LENGTH / scale);
    }

    const r = (isSelected ? 1.4 * HANDLE_RADIUS : HANDLE_RADIUS) / scale;
    ctx.beginPath();
    ctx.arc(p[0], p[1], r, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = 1.5 / scale;
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

/** A new path through the first n points of [x0, y0, x1, y1, …]. */
export function tracePolyline(ctx: Canvas2D, p: ArrayLike<number>, n: number): void {
  ctx.beginPath();
  ctx.moveTo(p[0], p[1]);
  for (let i = 1; i < n; i++) ctx.lineTo(p[2 * i], p[2 * i + 1]);
}

/** A filled head at the last point, along the last segment that has a length. */
function drawArrowhead(ctx: Canvas2D, p: ArrayLike<number>, n: number, length: number): void {
  const x = p[2 * n - 2];
  const y = p[2 * n - 1];
  for (let i = n - 2; i >= 0; i--) {
    const dx = x - p[2 * i];
    const dy = y - p[2 * i + 1];
    const d = Math.hypot(dx, dy);
    if (d === 0) continue;
    const ux = dx / d;
    const uy = dy / d;
    ctx.beginPath();
    ctx.moveTo(x + 0.3 * length * ux, y + 0.3 * length * uy);
    ctx.lineTo(x - length * ux - 0.5 * length * uy, y - length * uy + 0.5 * length * ux);
    ctx.lineTo(x - length * ux + 0.5 * length * uy, y - length * uy - 0.5 * length * ux);
    ctx.closePath();
    ctx.fill();
    return;
  }
}
