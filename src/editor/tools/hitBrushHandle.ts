import { forceHandle } from '../../render/index.ts';
import type { FrameSnapshot } from '../live/copyFrame.ts';
import type { Vec } from './view.ts';

type LayerView = FrameSnapshot['layers'][number];

/**
 * The brush whose handle (the first point of its path, as drawn this frame) is
 * nearest to `p` within `radius` (scene px), among visible layers; null if none.
 * On a tie the later brush wins, as it is drawn on top.
 */
export function hitBrushHandle(frame: FrameSnapshot, p: Vec, radius: number): string | null {
  return nearestHandle(frame, p, radius, brushHandles);
}

/** The static force whose handle (see forceHandle) is nearest `p` within `radius`, likewise. */
export function hitForceHandle(frame: FrameSnapshot, p: Vec, radius: number): string | null {
  return nearestHandle(frame, p, radius, forceHandles);
}

/** Where the handle of the brush or force `id` is in this frame (scene px), if it is shown. */
export function handlePosition(frame: FrameSnapshot, id: string): Vec | null {
  for (const layer of frame.layers) {
    if (!layer.visible) continue;
    for (const handles of [brushHandles, forceHandles])
      for (const [hid, x, y] of handles(layer)) if (hid === id) return { x, y };
  }
  return null;
}

function* brushHandles(layer: LayerView): Iterable<[string, number, number]> {
  for (const b of layer.brushes) if (b.path.length >= 2) yield [b.id, b.path[0], b.path[1]];
}

function* forceHandles(layer: LayerView): Iterable<[string, number, number]> {
  let gravityIndex = 0;
  for (const f of layer.forces) {
    const [x, y] = forceHandle(f, f.kind === 'gravity' ? gravityIndex++ : 0);
    yield [f.id, x, y];
  }
}

function nearestHandle(
  frame: FrameSnapshot,
  p: Vec,
  radius: number,
  handles: (layer: LayerView) => Iterable<[string, number, number]>,
): string | null {
  let best: string | null = null;
  let bestDistance = radius;
  for (const layer of frame.layers) {
    if (!layer.visible) continue;
    for (const [id, x, y] of handles(layer)) {
      const d = Math.hypot(x - p.x, y - p.y);
      if (d <= bestDistance) {
        best = id;
        bestDistance = d;
      }
    }
  }
  return best;
}
