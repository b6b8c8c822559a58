import type { StrokeView } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';

export const ANCHOR_COLOR = '#dc2626';
export const RIGID_COLOR = '#16a34a';
/** Dot radius in device pixels: a view aid, so it does not grow with the zoom. */
const DOT_RADIUS = 2.5;

/** Marks constrained samples: rigid ones green, anchored ones red (drawn last, on top). */
export function drawConstraints(
  ctx: Canvas2D,
  strokes: readonly StrokeView[],
  scale: number,
): void {
  const r = DOT_RADIUS / scale;
  for (const [flag, color] of [
    ['rigid', RIGID_COLOR],
    ['anchored', ANCHOR_COLOR],
  ] as const) {
    ctx.fillStyle = color;
    ctx.beginPath();
    for (const s of strokes) {
      const marks = s[flag];
      for (let i = 0; i < s.count; i++) {
        if (!marks[i]) continue;
        const x = s.xy[2 * i];
        const y = s.xy[2 * i + 1];
        ctx.moveTo(x + r, y);
        ctx.arc(x, y, r, 0, 2 * Math.PI);
      }
    }
    ctx.fill();
  }
}
