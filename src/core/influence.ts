import type { BrushState } from './energyBrush.ts';
import {
  FIELD_SMOKE,
  FIELD_SWIRL_CCW,
  FIELD_SWIRL_CW,
  FIELD_WIND,
  type FlowParticles,
} from './flowParticles.ts';
import type { ParticleGrid } from './particleGrid.ts';
import { gridField, smokeField, swirlField, windField, type Vec } from './fields.ts';

/** The paper's time step t_g: p′ = p + t_g·v. */
export const TIME_STEP = 0.1;

const local: Vec = { x: 0, y: 0 };

/**
 * v(s) = Σᵢ e(qᵢ)·F(qᵢ, s): the velocity at (x, y) from the particles listed in the
 * grid cell there, added to `out`.
 *
 * A particle of size r maps its normalized field f (range 1) onto a disk of radius r
 * around it, with local +y along its direction of travel d and local +x along
 * (d.y, −d.x) (a rotation, so swirls keep their sense). Velocities scale with the
 * map too: F(q, s) = e·r·R·f(Rᵀ(s − q)/r). A pattern drawn twice as large thus moves
 * samples twice as fast and looks the same, only bigger; e is dimensionless.
 * 1/r, e·r and the field's kind come precomputed per particle from the move stage.
 */
export function addVelocity(
  brushes: BrushState[],
  p: FlowParticles,
  g: ParticleGrid,
  x: number,
  y: number,
  out: Vec,
): void {
  if (g.cols === 0) return;
  const col = Math.floor((x - g.minX) * g.invCell);
  const row = Math.floor((y - g.minY) * g.invCell);
  if (col < 0 || row < 0 || col >= g.cols || row >= g.rows) return;
  const c = row * g.cols + col;
  const end = g.start[c + 1];
  const items = g.items;
  for (let k = g.start[c]; k < end; k++) {
    const i = items[k];
    const inv = p.invSize[i];
    const rx = (x - p.x[i]) * inv;
    const ry = (y - p.y[i]) * inv;
    if (rx * rx + ry * ry >= 1) continue;
    const dx = p.dx[i];
    const dy = p.dy[i];
    const lx = rx * dy - ry * dx;
    const ly = rx * dx + ry * dy;
    switch (p.field[i]) {
      case FIELD_WIND:
        windField(lx, ly, local);
        break;
      case FIELD_SWIRL_CW:
        swirlField(lx, ly, true, local);
        break;
      case FIELD_SWIRL_CCW:
        swirlField(lx, ly, false, local);
        break;
      case FIELD_SMOKE:
        smokeField(lx, ly, local);
        break;
      default: {
        const cp = brushes[p.brush[i]].custom!;
        gridField(cp.grids[p.keyframe[i]], cp.n, lx, ly, local);
      }
    }
    const e = p.gain[i];
    out.x += e * (local.x * dy + local.y * dx);
    out.y += e * (-local.x * dx + local.y * dy);
  }
}
