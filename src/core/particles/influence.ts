import type { BrushState } from './energyBrush.ts';
import type { FlowParticles } from './flowParticles.ts';
import type { ParticleGrid } from './particleGrid.ts';
import type { Vec } from '../math/fields.ts';

/** The paper's time step t_g: p′ = p + t_g·v. */
export const TIME_STEP = 0.1;

// The layout of a grid item's copy of its particle in ParticleGrid.data, and the
// field codes stored there (particleKinds.ts's, copied: test/particleKinds.test.ts
// holds them equal). Unexported on purpose: V8 folds a module's own constants
// into the loop, but loads an exported or imported one from memory on every use (the
// loop took about ×1.15 as long with these exported, run unbundled as under tsx).
const X = 0;
const Y = 1;
const INV_SIZE = 2;
const DX = 3;
const DY = 4;
const GAIN = 5;
const KIND = 6;
/** The particle's index in FlowParticles: custom particles look up their key-frame. */
const INDEX = 7;
const STRIDE = 8;

const WIND = 0;
const SWIRL_CW = 1;
const SWIRL_CCW = 2;
const SMOKE = 3;
const CUSTOM = 4;

/**
 * Copy what addVelocities reads of each grid item's particle into g.data, in the
 * items' order, so its loop walks one array straight through instead of seven
 * arrays in the particles' scattered order. Run after every buildParticleGrid.
 */
export function packParticleItems(g: ParticleGrid, p: FlowParticles): void {
  const total = g.cols === 0 ? 0 : g.start[g.cols * g.rows];
  if (g.data.length < total * STRIDE) g.data = new Float64Array(g.items.length * STRIDE);
  const { items, data } = g;
  for (let k = 0, o = 0; k < total; k++, o += STRIDE) {
    const i = items[k];
    data[o + X] = p.x[i];
    data[o + Y] = p.y[i];
    data[o + INV_SIZE] = p.invSize[i];
    data[o + DX] = p.dx[i];
    data[o + DY] = p.dy[i];
    data[o + GAIN] = p.gain[i];
    data[o + KIND] = p.field[i];
    data[o + INDEX] = i;
  }
}

/** The particle of grid item k if it is a custom one (a key-framed grid field), else −1. */
export function customParticleOf(g: ParticleGrid, k: number): number {
  return g.data[k * STRIDE + KIND] === CUSTOM ? g.data[k * STRIDE + INDEX] : -1;
}

/**
 * v(s) = Σᵢ e(qᵢ)·F(qᵢ, s) for every sample s of a stroke not marked in `skip`: the
 * velocity at (xy[2s], xy[2s + 1]) from the particles listed in the grid cell there,
 * added to (vel[2s], vel[2s + 1]).
 *
 * A particle of size r maps its normalized field f (range 1) onto a disk of radius r
 * around it, with local +y along its direction of travel d and local +x along
 * (d.y, −d.x) (a rotation, so swirls keep their sense). Velocities scale with the
 * map too: F(q, s) = e·r·R·f(Rᵀ(s − q)/r). A pattern drawn twice as large thus moves
 * samples twice as fast and looks the same, only bigger; e is dimensionless.
 * 1/r, e·r and the field's kind come precomputed per particle from the move stage,
 * copied per grid item by packParticleItems. A whole stroke per call, so the loop
 * over its samples pays no call per sample.
 */
export function addVelocities(
  brushes: BrushState[],
  p: FlowParticles,
  g: ParticleGrid,
  xy: Float64Array,
  skip: Uint8Array,
  count: number,
  vel: Float64Array,
): void {
  if (g.cols === 0) return;
  const { minX, minY, invCell, cols, rows, start, data } = g;
  for (let s = 0; s < count; s++) {
    if (skip[s]) continue;
    const x = xy[s * 2];
    const y = xy[s * 2 + 1];
    const col = Math.floor((x - minX) * invCell);
    const row = Math.floor((y - minY) * invCell);
    if (col < 0 || row < 0 || col >= cols || row >= rows) continue;
    const c = row * cols + col;
    const end = start[c + 1] * STRIDE;
    // Summed in locals, in the same order as into vel itself would be (the same bits).
    let vx = vel[s * 2];
    let vy = vel[s * 2 + 1];
    for (let o = start[c] * STRIDE; o < end; o += STRIDE) {
      const inv = data[o + INV_SIZE];
      const rx = (x - data[o + X]) * inv;
      const ry = (y - data[o + Y]) * inv;
      if (rx * rx + ry * ry >= 1) continue;
      const dx = data[o + DX];
      const dy = data[o + DY];
      const lx = rx * dy - ry * dx;
      const ly = rx * dx + ry * dy;
      // f(lx, ly): the fields of fields.ts, inlined with the very same arithmetic (so
      // the same bits) to keep f in registers rather than in a Vec. Most common first.
      let fx = 0;
      let fy = 0;
      const kind = data[o + KIND];
      if (kind === SMOKE) {
        const r2 = lx * lx + ly * ly;
        if (r2 < 1) {
          const gs = Math.exp(-r2);
          const w = 1 - r2;
          fx = 4 * lx * ly * gs * w * (3 - r2);
          fy = 2 * gs * w * (w * (1 - 2 * lx * lx) - 4 * lx * lx);
        }
      } else if (kind === WIND) {
        const r = Math.sqrt(lx * lx + ly * ly);
        fy = r < 1 ? 1 - r : 0;
      } else if (kind === SWIRL_CW || kind === SWIRL_CCW) {
        const r = Math.sqrt(lx * lx + ly * ly);
        if (r < 1 && r !== 0) {
          const k = ((kind === SWIRL_CW ? -1 : 1) * (1 - r)) / r;
          fx = k * ly;
          fy = -k * lx;
        }
      } else {
        const i = data[o + INDEX];
        const cp = brushes[p.brush[i]]?.custom;
        // Between an edit and the next step (the field view asks then), the brush may
        // no longer emit a custom particle, or the particle have fewer key-frames: the
        // move stage brings the particle up to date; until then it adds nothing.
        const field = cp?.grids[p.keyframe[i]];
        if (!cp || !field) continue;
        // gridField of fields.ts, inlined with the very same arithmetic (so the same
        // bits): called, it got lx and ly boxed as heap numbers, garbage every step.
        if (lx * lx + ly * ly < 1) {
          const n = cp.n;
          const gx = ((lx + 1) * (n - 1)) / 2;
          const gy = ((ly + 1) * (n - 1)) / 2;
          const gi = Math.min(n - 2, Math.max(0, Math.floor(gx)));
          const gj = Math.min(n - 2, Math.max(0, Math.floor(gy)));
          const tx = gx - gi;
          const ty = gy - gj;
          const a = (gj * n + gi) * 2;
          const b = a + 2;
          const c2 = a + 2 * n;
          const d = c2 + 2;
          const w00 = (1 - tx) * (1 - ty);
          const w10 = tx * (1 - ty);
          const w01 = (1 - tx) * ty;
          const w11 = tx * ty;
          fx = w00 * field[a] + w10 * field[b] + w01 * field[c2] + w11 * field[d];
          fy = w00 * field[a + 1] + w10 * field[b + 1] + w01 * field[c2 + 1] + w11 * field[d + 1];
        }
      }
      const e = data[o + GAIN];
      vx += e * (fx * dy + fy * dx);
      vy += e * (-fx * dx + fy * dy);
    }
    vel[s * 2] = vx;
    vel[s * 2 + 1] = vy;
  }
}

const point = new Float64Array(2);
const pointVel = new Float64Array(2);
const noSkip = new Uint8Array(1);

/** v at one point (x, y), added to `out`: addVelocities for a one-sample stroke. */
export function addVelocity(
  brushes: BrushState[],
  p: FlowParticles,
  g: ParticleGrid,
  x: number,
  y: number,
  out: Vec,
): void {
  point[0] = x;
  point[1] = y;
  pointVel[0] = out.x;
  pointVel[1] = out.y;
  addVelocities(brushes, p, g, point, noSkip, 1, pointVel);
  out.x = pointVel[0];
  out.y = pointVel[1];
}
