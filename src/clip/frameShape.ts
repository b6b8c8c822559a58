import type { Frame } from '../core/index.ts';
import { polylineDistanceSum } from './polylineDistance.ts';

/** The stroke positions of a frame, copied (a frame's arrays change with the next step). */
export interface FrameShape {
  /**
   * Per layer, per stroke: sample positions [x, y, …], whether the stroke is a loop,
   * and a meshed stroke's vertex positions (outline first), or null.
   */
  layers: {
    visible: boolean;
    strokes: { xy: Float64Array; closed: boolean; vertices: Float64Array | null }[];
  }[];
}

/** Copies a frame's stroke positions. */
export function captureShape(frame: Frame): FrameShape {
  return {
    layers: frame.layers.map((layer) => ({
      visible: layer.visible,
      strokes: layer.strokes.map((s) => ({
        xy: s.xy.slice(0, s.count * 2),
        closed: s.closed,
        vertices: s.vertices ? s.vertices.slice() : null,
      })),
    })),
  };
}

/**
 * Mean distance (scene px) from each visible stroke sample of shape a to the same
 * stroke's line in shape b (the nearest point near its arc-length match; see
 * polylineDistanceSum): how far the drawing visibly moves from a to b. Both shapes
 * must come from the same document (the same layers and strokes). 0 with no samples.
 */
export function meanDisplacement(a: FrameShape, b: FrameShape): number {
  let sum = 0;
  let n = 0;
  a.layers.forEach((layer, l) => {
    if (!layer.visible) return;
    layer.strokes.forEach((sa, s) => {
      const sb = b.layers[l]?.strokes[s];
      if (!sb) return;
      const na = sa.xy.length / 2;
      sum += polylineDistanceSum(sa.xy, na, sb.xy, sb.xy.length / 2, sa.closed);
      n += na;
    });
  });
  return n > 0 ? sum / n : 0;
}
