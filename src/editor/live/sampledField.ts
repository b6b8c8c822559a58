import type { Frame } from '../../core/index.ts';
import { DEFAULT_DRAW_OPTIONS, fieldGrid } from '../../render/index.ts';

/**
 * The velocity field of a frame, read on the grid the field view draws (fieldGrid):
 * per layer, [vx, vy] per cell centre, row by row. A frame copy sent to another
 * thread cannot carry the field itself (it is a function of the live particles);
 * these samples stand in for it there.
 */
export interface FieldSamples {
  spacing: number;
  cols: number;
  rows: number;
  layers: Float64Array[];
}

/** Samples each layer's field on the field view's grid (`spacing` as draw is given it). */
export function sampleField(
  frame: Frame,
  spacing: number = DEFAULT_DRAW_OPTIONS.fieldSpacing,
): FieldSamples {
  const grid = fieldGrid(frame.width, frame.height, spacing);
  const v = { x: 0, y: 0 };
  const layers = frame.layers.map((_layer, index) => {
    const out = new Float64Array(2 * grid.cols * grid.rows);
    for (let r = 0; r < grid.rows; r++) {
      for (let c = 0; c < grid.cols; c++) {
        v.x = 0;
        v.y = 0;
        frame.velocityAt(index, (c + 0.5) * grid.spacing, (r + 0.5) * grid.spacing, v);
        out[2 * (r * grid.cols + c)] = v.x;
        out[2 * (r * grid.cols + c) + 1] = v.y;
      }
    }
    return out;
  });
  return { ...grid, layers };
}

/**
 * A frame's `velocityAt` from samples: the sample of the nearest cell centre (exact
 * at the centres, where the field view reads it), zero off the grid or the layers.
 */
export function sampledVelocityAt(samples: FieldSamples | null): Frame['velocityAt'] {
  return (layer, x, y, out) => {
    out.x = 0;
    out.y = 0;
    const field = samples?.layers[layer];
    if (!samples || !field) return;
    const c = Math.round(x / samples.spacing - 0.5);
    const r = Math.round(y / samples.spacing - 0.5);
    if (!(c >= 0 && c < samples.cols && r >= 0 && r < samples.rows)) return;
    out.x = field[2 * (r * samples.cols + c)];
    out.y = field[2 * (r * samples.cols + c) + 1];
  };
}
