import { forceHandle } from '../../render/index.ts';
import type { FrameSnapshot } from '../live/copyFrame.ts';
import type { Vec } from './view.ts';

/** The static force whose handle is nearest p within `radius` (scene px), on visible layers. */
export function hitForceHandle(frame: FrameSnapshot, p: Vec, radius: number): string | null {
  let best: string | null = null;
  let bestDistance = radius;
  for (const layer of frame.layers) {
    if (!layer.visible) continue;
    let gravityIndex = 0;
    for (const f of layer.forces) {
      const [x, y] = forceHandle(f, f.kind === 'gravity' ? gravityIndex++ : 0);
      const d = Math.hypot(p.x - x, p.y - y);
      if (d <= bestDistance) {
        best = f.id;
        bestDistance = d;
      }
    }
  }
  return best;
}
