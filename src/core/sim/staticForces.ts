import type { StaticForce } from '../format/scene.ts';
import type { Vec } from '../math/fields.ts';

/**
 * Static forces (a v1 extension): velocity fields that neither travel nor change,
 * added in the influence stage to what the layer's flow particles give, so they
 * compose by summing (p′ = p + t_g·(v_particles + v_forces)). With s the force's
 * strength (px per unit time) and R its reach (`size`):
 *
 * - gravity: s·d everywhere, d the unit direction;
 * - steady wind: s·(1 − δ/R)·t within R of its path, δ the distance to the path
 *   and t the path's unit tangent at the nearest point;
 * - attractor / repeller: s·(1 − δ/R) toward / away from its point within R, δ the
 *   distance to it, eased to zero inside R/10 so samples settle at the point rather
 *   than jitter across it.
 *
 * Points and paths move with the layer's motion offset, as brush paths do.
 */
export interface CompiledForce {
  id: string;
  kind: StaticForce['kind'];
  strength: number;
  /** Gravity's unit direction. */
  dx: number;
  dy: number;
  /** The path as [x0, y0, x1, y1, …] (an attractor's point alone). */
  path: Float64Array;
  size: number;
  /** Bounding box of the reach, before the offset (wind, attractor, repeller). */
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
  /** A steady wind's segments by grid cell (see windPathGrid), else null. */
  grid: WindPathGrid | null;
}

/**
 * A uniform grid over a steady wind's reach: each cell lists, in ascending order, the
 * segments that come within `size` of it. The nearest segment to a point within
 * reach is then among its own cell's few, so a sample's cost no longer grows with
 * the path's length (a 10,000-point path compared every sample with 9,999 segments).
 * Lists keep the path's order, so ties resolve to the first segment as a scan of the
 * whole path would: the result is the same, bit for bit.
 */
export interface WindPathGrid {
  cols: number;
  rows: number;
  /** Cell side, px, and its inverse; the grid's corner is the force's (minX, minY). */
  cell: number;
  invCell: number;
  /** CSR layout: cell c's segments are items[start[c] .. start[c + 1]), by first point index ÷ 2. */
  start: Int32Array;
  items: Int32Array;
}

export function compileForces(forces: readonly StaticForce[] | undefined): CompiledForce[] {
  return (forces ?? []).map((f) => {
    const len = Math.sqrt(f.direction[0] ** 2 + f.direction[1] ** 2) || 1;
    const points = f.kind === 'wind' ? f.path : f.path.slice(0, 1);
    const path = Float64Array.from(points.flat());
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let i = 0; i < path.length; i += 2) {
      minX = Math.min(minX, path[i] - f.size);
      maxX = Math.max(maxX, path[i] + f.size);
      minY = Math.min(minY, path[i + 1] - f.size);
      maxY = Math.max(maxY, path[i + 1] + f.size);
    }
    return {
      id: f.id,
      kind: f.kind,
      strength: f.strength,
      dx: f.direction[0] / len,
      dy: f.direction[1] / len,
      path,
      size: f.size,
      minX,
      minY,
      maxX,
      maxY,
      grid: f.kind === 'wind' ? windPathGrid(path, f.size, minX, minY, maxX, maxY) : null,
    };
  });
}

/** Cells per segment a wind's grid aims at, and at most this many cells per force. */
const CELLS_PER_SEGMENT = 4;
const MAX_CELLS = 1 << 16;
/**
 * At most this many cell entries per segment on average: a path that crosses its own
 * reach again and again would fill every cell of a fine grid, so the grid coarsens
 * (its cell doubles) until it keeps memory proportional to the path.
 */
const ENTRIES_PER_SEGMENT = 32;

/** The grid of a wind path [x0, y0, x1, y1, …] of reach `size` over its reach's box. */
export function windPathGrid(
  path: Float64Array,
  size: number,
  minX: number,
  minY: number,
  maxX: number,
  maxY: number,
): WindPathGrid {
  const segments = Math.max(1, path.length / 2 - 1);
  const w = maxX - minX;
  const h = maxY - minY;
  // Cells no smaller than the reach (so a segment registers in few of them), and not
  // so many that a long path's box needs more than CELLS_PER_SEGMENT each.
  const target = Math.min(MAX_CELLS, CELLS_PER_SEGMENT * segments);
  let cell = Math.max(size, Math.sqrt((w * h) / target), (Math.max(w, h) / MAX_CELLS) * 2);
  const dims = (c: number) => [Math.max(1, Math.ceil(w / c)), Math.max(1, Math.ceil(h / c))];
  let [cols, rows] = dims(cell);
  let total = visitCells(path, size, minX, minY, cell, cols, rows, null);
  while (total > ENTRIES_PER_SEGMENT * segments + cols * rows && cols * rows > 1) {
    cell *= 2;
    [cols, rows] = dims(cell);
    total = visitCells(path, size, minX, minY, cell, cols, rows, null);
  }
  const start = new Int32Array(cols * rows + 1);
  visitCells(path, size, minX, minY, cell, cols, rows, (c) => start[c + 1]++);
  for (let c = 0; c < cols * rows; c++) start[c + 1] += start[c];
  const fill = start.slice(0, cols * rows);
  const items = new Int32Array(total);
  visitCells(path, size, minX, minY, cell, cols, rows, (c, seg) => (items[fill[c]++] = seg));
  return { cols, rows, cell, invCell: 1 / cell, start, items };
}

/**
 * Call `visit(cell, segment)` for every cell that the segment comes within `size` of,
 * segments in path order (a superset: per row of cells, the x extent of the part of
 * the segment within reach of the row, widened by the reach). Returns the count.
 */
function visitCells(
  p: Float64Array,
  size: number,
  minX: number,
  minY: number,
  cell: number,
  cols: number,
  rows: number,
  visit: ((cell: number, segment: number) => void) | null,
): number {
  // A little wider than the reach, so rounding in the cell arithmetic loses no cell.
  const r = size * (1 + 1e-9) + cell * 1e-9;
  const inv = 1 / cell;
  const clampCol = (x: number) => Math.min(cols - 1, Math.max(0, Math.floor((x - minX) * inv)));
  const clampRow = (y: number) => Math.min(rows - 1, Math.max(0, Math.floor((y - minY) * inv)));
  let total = 0;
  for (let i = 0; i + 3 < p.length; i += 2) {
    const ax = p[i];
    const ay = p[i + 1];
    const bx = p[i + 2];
    const by = p[i + 3];
    const dy = by - ay;
    // Segments of no length (its square rounding to 0, too) never win the search: the scan skips them.
    if ((bx - ax) * (bx - ax) + dy * dy === 0) continue;
    const row0 = clampRow(Math.min(ay, by) - r);
    const row1 = clampRow(Math.max(ay, by) + r);
    for (let row = row0; row <= row1; row++) {
      // The segment's part with y in the row's band widened by the reach.
      const lo = minY + row * cell - r;
      const hi = minY + (row + 1) * cell + r;
      let t0 = 0;
      let t1 = 1;
      if (dy !== 0) {
        const ta = (lo - ay) / dy;
        const tb = (hi - ay) / dy;
        t0 = Math.max(0, Math.min(ta, tb));
        t1 = Math.min(1, Math.max(ta, tb));
        if (t0 > t1) continue;
      }
      const x0 = ax + t0 * (bx - ax);
      const x1 = ax + t1 * (bx - ax);
      const col0 = clampCol(Math.min(x0, x1) - r);
      const col1 = clampCol(Math.max(x0, x1) + r);
      total += col1 - col0 + 1;
      if (visit) for (let col = col0; col <= col1; col++) visit(row * cols + col, i >> 1);
    }
  }
  return total;
}

/** Adds the forces' velocity at (x, y) to `out`; (ox, oy) is the layer's motion offset. */
export function addForceVelocity(
  forces: readonly CompiledForce[],
  x: number,
  y: number,
  ox: number,
  oy: number,
  out: Vec,
): void {
  for (const f of forces) {
    if (f.kind === 'gravity') {
      out.x += f.strength * f.dx;
      out.y += f.strength * f.dy;
      continue;
    }
    // In the force's own coordinates (before the layer's offset).
    const px = x - ox;
    const py = y - oy;
    if (px < f.minX || px > f.maxX || py < f.minY || py > f.maxY) continue;
    if (f.kind === 'wind') addWind(f, px, py, out);
    else addPoint(f, px, py, out);
  }
}

/**
 * s·(1 − δ/R)·t for the nearest segment within R: among the segments of the point's
 * grid cell, in path order, the first of the least distance (as `addWindScan`).
 */
function addWind(f: CompiledForce, px: number, py: number, out: Vec): void {
  const g = f.grid;
  if (!g) return addWindScan(f, px, py, out);
  const p = f.path;
  const col = Math.min(g.cols - 1, Math.max(0, Math.floor((px - f.minX) * g.invCell)));
  const row = Math.min(g.rows - 1, Math.max(0, Math.floor((py - f.minY) * g.invCell)));
  const c = row * g.cols + col;
  const { items } = g;
  let best = f.size * f.size;
  let tx = 0;
  let ty = 0;
  for (let k = g.start[c], end = g.start[c + 1]; k < end; k++) {
    const i = items[k] * 2;
    const ax = p[i];
    const ay = p[i + 1];
    const dx = p[i + 2] - ax;
    const dy = p[i + 3] - ay;
    const len2 = dx * dx + dy * dy;
    const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
    const ex = ax + t * dx - px;
    const ey = ay + t * dy - py;
    const d2 = ex * ex + ey * ey;
    if (d2 < best) {
      best = d2;
      const len = Math.sqrt(len2);
      tx = dx / len;
      ty = dy / len;
    }
  }
  if (tx === 0 && ty === 0) return;
  const fall = 1 - Math.sqrt(best) / f.size;
  out.x += f.strength * fall * tx;
  out.y += f.strength * fall * ty;
}

/**
 * The reference: every segment of the path, in order. Kept for tests (the grid must
 * give the same) and for a force compiled without a grid.
 */
export function addWindScan(f: CompiledForce, px: number, py: number, out: Vec): void {
  const p = f.path;
  let best = f.size * f.size;
  let tx = 0;
  let ty = 0;
  for (let i = 0; i + 3 < p.length; i += 2) {
    const ax = p[i];
    const ay = p[i + 1];
    const dx = p[i + 2] - ax;
    const dy = p[i + 3] - ay;
    const len2 = dx * dx + dy * dy;
    if (len2 === 0) continue;
    const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
    const ex = ax + t * dx - px;
    const ey = ay + t * dy - py;
    const d2 = ex * ex + ey * ey;
    if (d2 < best) {
      best = d2;
      const len = Math.sqrt(len2);
      tx = dx / len;
      ty = dy / len;
    }
  }
  if (tx === 0 && ty === 0) return;
  const fall = 1 - Math.sqrt(best) / f.size;
  out.x += f.strength * fall * tx;
  out.y += f.strength * fall * ty;
}

function addPoint(f: CompiledForce, px: number, py: number, out: Vec): void {
  const ex = f.path[0] - px;
  const ey = f.path[1] - py;
  const d = Math.sqrt(ex * ex + ey * ey);
  if (!(d < f.size) || d === 0) return;
  const ease = Math.min(1, d / (0.1 * f.size));
  const sign = f.kind === 'attractor' ? 1 : -1;
  const k = (sign * f.strength * (1 - d / f.size) * ease) / d;
  out.x += k * ex;
  out.y += k * ey;
}
