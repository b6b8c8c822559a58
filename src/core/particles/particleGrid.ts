import type { FlowParticles } from './flowParticles.ts';

/**
 * A uniform grid over the live particles' disks, so each sample meets only the
 * particles whose range can reach it (never all pairs). A particle is listed in
 * every cell its disk reaches; a sample looks in its one cell. Cells are about one
 * particle radius wide, so a sample tests few particles that cannot reach it; the
 * grid has at most MAX_GRID_CELLS cells per side, so one huge particle cannot make it huge.
 */
export const MAX_GRID_CELLS = 256;

export interface ParticleGrid {
  minX: number;
  minY: number;
  cell: number;
  invCell: number;
  cols: number;
  rows: number;
  /** Particles of cell c are items[start[c] .. start[c + 1]). */
  start: Int32Array;
  items: Int32Array;
  /**
   * The influence stage's copy of each item's particle, in the items' order (written
   * by packParticleItems of influence.ts, which alone knows its layout).
   */
  data: Float64Array;
  /** Scratch: the next free slot of each cell while filling. */
  cursor: Int32Array;
}

export function createParticleGrid(): ParticleGrid {
  return {
    minX: 0,
    minY: 0,
    cell: 1,
    invCell: 1,
    cols: 0,
    rows: 0,
    start: new Int32Array(1),
    items: new Int32Array(64),
    data: new Float64Array(0),
    cursor: new Int32Array(1),
  };
}

/** Rebuild the grid for this frame's particle positions and sizes (curSize). */
export function buildParticleGrid(g: ParticleGrid, p: FlowParticles): void {
  const n = p.count;
  g.cols = g.rows = 0;
  if (n === 0) return;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let sumSize = 0;
  for (let i = 0; i < n; i++) {
    const r = p.curSize[i];
    minX = Math.min(minX, p.x[i] - r);
    minY = Math.min(minY, p.y[i] - r);
    maxX = Math.max(maxX, p.x[i] + r);
    maxY = Math.max(maxY, p.y[i] + r);
    sumSize += r;
  }
  const span = Math.max(maxX - minX, maxY - minY, 1e-6);
  const cell = Math.max(sumSize / n, span / MAX_GRID_CELLS, 1e-3);
  const cols = Math.min(MAX_GRID_CELLS, Math.floor((maxX - minX) / cell) + 1);
  const rows = Math.min(MAX_GRID_CELLS, Math.floor((maxY - minY) / cell) + 1);
  g.minX = minX;
  g.minY = minY;
  g.cell = cell;
  g.invCell = 1 / cell;
  g.cols = cols;
  g.rows = rows;
  const cells = cols * rows;
  if (g.start.length < cells + 1) g.start = new Int32Array(cells + 1);
  if (g.cursor.length < cells) g.cursor = new Int32Array(cells);
  const start = g.start;
  start.fill(0, 0, cells + 1);
  // Counting sort: count per cell, prefix sums, then place.
  let total = 0;
  for (let i = 0; i < n; i++) total += visitCells(g, p, i, start, null);
  for (let c = 0; c < cells; c++) start[c + 1] += start[c];
  if (g.items.length < total) g.items = new Int32Array(total * 2);
  const cursor = g.cursor;
  cursor.set(start.subarray(0, cells));
  for (let i = 0; i < n; i++) visitCells(g, p, i, cursor, g.items);
}

/**
 * For each cell particle i's disk reaches: without `items`, count it in
 * slots[cell + 1]; with `items`, write i at slots[cell] and advance it.
 * Returns the number of cells reached.
 */
function visitCells(
  g: ParticleGrid,
  p: FlowParticles,
  i: number,
  slots: Int32Array,
  items: Int32Array | null,
): number {
  const { minX, minY, cell, cols, rows } = g;
  const x = p.x[i];
  const y = p.y[i];
  const r = p.curSize[i];
  const c0 = cellOf(x - r, minX, cell, cols);
  const c1 = cellOf(x + r, minX, cell, cols);
  const r0 = cellOf(y - r, minY, cell, rows);
  const r1 = cellOf(y + r, minY, cell, rows);
  let reached = 0;
  for (let row = r0; row <= r1; row++) {
    const cy = minY + row * cell;
    const dy = y < cy ? cy - y : y > cy + cell ? y - cy - cell : 0;
    for (let col = c0; col <= c1; col++) {
      const cx = minX + col * cell;
      const dx = x < cx ? cx - x : x > cx + cell ? x - cx - cell : 0;
      if (dx * dx + dy * dy > r * r) continue; // the disk misses this cell
      const c = row * cols + col;
      if (items) items[slots[c]++] = i;
      else slots[c + 1]++;
      reached++;
    }
  }
  return reached;
}

function cellOf(v: number, min: number, cell: number, count: number): number {
  const c = Math.floor((v - min) / cell);
  return c < 0 ? 0 : c >= count ? count - 1 : c;
}
