import type { FrameSnapshot } from '../live/copyFrame.ts';
import type { Vec } from './view.ts';

/**
 * The brush whose handle (the first point of its path, as drawn this frame) is
 * nearest to `p` within `radius` (scene px), among visible layers; null if none.
 * On a tie the later brush wins, as it is drawn on top.
 */
export function hitBrushHandle(frame: FrameSnapshot, p: Vec, radius: number): string | null {
  let best: string | null = null;
  let bestDistance = radius;
  for (const layer of frame.layers) {
    if (!layer.visible) continue;
    for (const b of layer.brushes) {
      if (b.path.length < 2) continue;
      const d = Math.hypot(b.path[0] - p.x, b.path[1] - p.y);
      if (d <= bestDistance) {
        best = b.id;
        bestDistance = d;
      }
    }
  }
  return best;
}
