import type { Frame } from '../core/index.ts';
import type { Canvas2D } from './Canvas2D.ts';

export interface FieldViewOptions {
  /** Grid spacing in scene px. */
  spacing: number;
  /**
   * Arrow length in scene px per unit of velocity; null scales the frame's
   * strongest arrow to the full cell so the view reads whatever the units.
   */
  lengthPerVelocity: number | null;
  scale: number;
}

const FIELD_COLOR = '#334155';
/** Velocities below this are drawn as nothing rather than as dots. */
const EPSILON = 1e-6;

/**
 * Draws the velocity field of each visible layer's live particles as arrows on a
 * grid (cell centres), each arrow's length ∝ |v| and capped at about one cell.
 */
export function drawField(ctx: Canvas2D, frame: Frame, options: FieldViewOptions): void {
  const { scale } = options;
  const spacing = options.spacing > 0 ? options.spacing : 24;
  const cols = Math.max(1, Math.floor(frame.width / spacing));
  const rows = Math.max(1, Math.floor(frame.height / spacing));
  const maxLength = 0.9 * spacing;
  const v = { x: 0, y: 0 };
  const vx = new Float64Array(cols * rows);
  const vy = new Float64Array(cols * rows);

  ctx.strokeStyle = FIELD_COLOR;
  ctx.fillStyle = FIELD_COLOR;
  ctx.lineWidth = 1.25 / scale;
  ctx.lineCap = 'round';
  ctx.globalAlpha = 0.85;
  frame.layers.forEach((layer, index) => {
    if (!layer.visible || layer.particles.length === 0) return;
    let strongest = 0;
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < cols; c++) {
        v.x = 0;
        v.y = 0;
        frame.velocityAt(index, (c + 0.5) * spacing, (r + 0.5) * spacing, v);
        const n = r * cols + c;
        vx[n] = Number.isFinite(v.x) ? v.x : 0;
        vy[n] = Number.isFinite(v.y) ? v.y : 0;
        strongest = Math.max(strongest, Math.hypot(vx[n], vy[n]));
      }
    }
    if (!(strongest > EPSILON)) return;
    const k = options.lengthPerVelocity ?? maxLength / strongest;
    ctx.beginPath();
    for (let r = 0; r < rows; r++) {
      for (let c = 0; c < cols; c++) {
        const n = r * cols + c;
        const speed = Math.hypot(vx[n], vy[n]);
        if (!(speed > EPSILON)) continue;
        const length = Math.min(maxLength, k * speed);
        // Arrows shorter than a device pixel or two would be specks: skip them.
        if (length * scale < 1.5) continue;
        traceArrow(
          ctx,
          (c + 0.5) * spacing,
          (r + 0.5) * spacing,
          vx[n] / speed,
          vy[n] / speed,
          length,
        );
      }
    }
    ctx.stroke();
  });
  ctx.globalAlpha = 1;
}

/** An arrow from (x, y) along the unit direction (ux, uy), centred on the grid point. */
function traceArrow(
  ctx: Canvas2D,
  x: number,
  y: number,
  ux: number,
  uy: number,
  length: number,
): void {
  const x0 = x - 0.5 * length * ux;
  const y0 = y - 0.5 * length * uy;
  const x1 = x + 0.5 * length * ux;
  const y1 = y + 0.5 * length * uy;
  const h = Math.min(0.35 * length, 6);
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.lineTo(x1 - h * (ux - 0.5 * uy), y1 - h * (uy + 0.5 * ux));
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - h * (ux + 0.5 * uy), y1 - h * (uy - 0.5 * ux));
}
