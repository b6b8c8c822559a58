import type { Frame, StrokeView } from '../core/index.ts';
import type { FrameShape } from './frameShape.ts';
import { matchByArcLength } from './matchByArcLength.ts';

/**
 * A frame whose strokes are moved a fraction `weight` (0..1) of the way from their
 * own positions to `target`'s, matched by relative arc length: the blend of a
 * loop's final frames into the frames before its first. Blending positions, not
 * pixels, keeps one crisp stroke instead of two faded ones. A mesh's vertices are
 * points of the material, the same in both frames: they are blended vertex by vertex
 * (and its outline with them). Everything else (widths, colours, colour states,
 * texture coordinates, triangles, particles) is the frame's own.
 */
export function blendFrame(frame: Frame, target: FrameShape, weight: number): Frame {
  if (weight <= 0) return frame;
  const w = Math.min(1, weight);
  const layers = frame.layers.map((layer, l) => ({
    ...layer,
    strokes: layer.strokes.map((stroke, s): StrokeView => {
      const goal = target.layers[l]?.strokes[s];
      if (!goal) return stroke;
      const n = stroke.count;
      let vertices = stroke.vertices;
      let xy: Float64Array;
      if (vertices && goal.vertices && goal.vertices.length === vertices.length) {
        const from = vertices;
        vertices = new Float64Array(from.length);
        for (let i = 0; i < from.length; i++)
          vertices[i] = (1 - w) * from[i] + w * goal.vertices[i];
        xy = vertices.subarray(0, n * 2);
      } else {
        xy = matchByArcLength(
          stroke.xy,
          n,
          goal.xy,
          goal.xy.length / 2,
          stroke.closed,
          new Float64Array(n * 2),
        );
        for (let i = 0; i < n * 2; i++) xy[i] = (1 - w) * stroke.xy[i] + w * xy[i];
      }
      return {
        id: stroke.id,
        layer: stroke.layer,
        dynamic: stroke.dynamic,
        closed: stroke.closed,
        count: n,
        xy,
        width: stroke.width,
        anchored: stroke.anchored,
        rigid: stroke.rigid,
        color: stroke.color,
        opacity: stroke.opacity,
        fill: stroke.fill,
        vertices,
        texture: stroke.texture,
        tint: stroke.tint,
        triangles: stroke.triangles,
      };
    }),
  }));
  return { ...frame, layers };
}
