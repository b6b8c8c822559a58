import type { FrameSnapshot } from '../live/copyFrame.ts';
import type { Vec } from './view.ts';

/** A stroke under the pointer, and its layer. */
export interface StrokeHit {
  layer: string;
  stroke: string;
}

/**
 * The topmost stroke at p, as the frame shows them: within `slop` scene px of its
 * line (plus half the line's width there), or inside a filled one. Later layers and
 * later strokes are drawn over earlier ones, so they are found first; hidden layers
 * are not hit.
 */
export function hitStroke(frame: FrameSnapshot, p: Vec, slop: number): StrokeHit | null {
  for (let li = frame.layers.length - 1; li >= 0; li--) {
    const layer = frame.layers[li];
    if (!layer.visible) continue;
    for (let si = layer.strokes.length - 1; si >= 0; si--) {
      const s = layer.strokes[si];
      if (
        nearLine(s.xy, s.width, s.count, s.closed, p, slop) ||
        (s.fill && inside(s.xy, s.count, p))
      )
        return { layer: layer.id, stroke: s.id };
    }
  }
  return null;
}

function nearLine(
  xy: ArrayLike<number>,
  width: ArrayLike<number>,
  count: number,
  closed: boolean,
  p: Vec,
  slop: number,
): boolean {
  if (count === 1) return Math.hypot(p.x - xy[0], p.y - xy[1]) <= width[0] / 2 + slop;
  const segments = closed ? count : count - 1;
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % count;
    const ax = xy[2 * i];
    const ay = xy[2 * i + 1];
    const dx = xy[2 * j] - ax;
    const dy = xy[2 * j + 1] - ay;
    const len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.max(0, Math.min(1, ((p.x - ax) * dx + (p.y - ay) * dy) / len2)) : 0;
    const reach = (width[i] + (width[j] - width[i]) * t) / 2 + slop;
    const ex = ax + t * dx - p.x;
    const ey = ay + t * dy - p.y;
    if (ex * ex + ey * ey <= reach * reach) return true;
  }
  return false;
}

/** Even–odd inside test against the samples' polygon (what a fill paints). */
function inside(xy: ArrayLike<number>, count: number, p: Vec): boolean {
  let inPolygon = false;
  for (let i = 0, j = count - 1; i < count; j = i++) {
    const yi = xy[2 * i + 1];
    const yj = xy[2 * j + 1];
    if (yi > p.y !== yj > p.y) {
      const x = xy[2 * j] + ((p.y - yj) * (xy[2 * i] - xy[2 * j])) / (yi - yj);
      if (p.x < x) inPolygon = !inPolygon;
    }
  }
  return inPolygon;
}
