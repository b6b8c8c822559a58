import type { FlowParticles } from './flowParticles.ts';

/**
 * A uniform grid over the live particles' disks, so each sample meets only the
 * particles whose range can reach it (never all pairs). A particle is listed in
 * every cell its bounding square overlaps; a sample looks in its one cell.
 * Cells are about one particle diameter wide; the grid has at most MAX_CELLS cells
 * per side, so one huge particle cannot make it huge.
 */
const MAX_CELLS = 256;

export interface ParticleGrid {
  minX: number;
  minY: number;
  cell: number;
  cols: number;
  rows: number;
  /** Particles of cell c are items[start[c] .. start[c + 1]). */
  start: Int32Array;
  items: Int32Array;
  /** Scratch: the next free slot of each cell while filling. */
  cursor: Int32Array;
}

export function createParticleGrid(): ParticleGrid {
  return {
    minX: 0,
    minY: 0,
    cell: 1,
    cols: 0,
    rows: 0,
    start: new Int32Array(1),
    items: new Int32Array(64),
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
  const cell = Math.max((2 * sumSize) / n, span / MAX_CELLS, 1e-3);
  const cols = Math.min(MAX_CELLS, Math.floor((maxX - minX) / cell) + 1);
  const rows = Math.min(MAX_CELLS, Math.floor((maxY - minY) / cell) + 1);
  g.minX = minX;
  g.minY = minY;
  g.cell = cell;
  g.cols = cols;
  g.rows = rows;
  const cells = cols * rows;
  if (g.start.length < cells + 1) g.start = new Int32Array(cells + 1);
  const start = g.start;
  start.fill(0, 0, cells + 1);
  // Counting sort: count per cell, prefix sums, then place.
  let total = 0;
  for (let i = 0; i < n; i++) {
    const r = p.curSize[i];
    const c0 = cellOf(p.x[i] - r, minX, cell, cols);
    const c1 = cellOf(p.x[i] + r, minX, cell, cols);
    const r0 = cellOf(p.y[i] - r, minY, cell, rows);
    const r1 = cellOf(p.y[i] + r, minY, cell, rows);
    for (let row = r0; row <= r1; row++)
      for (let col = c0; col <= c1; col++) start[row * cols + col + 1]++;
    total += (c1 - c0 + 1) * (r1 - r0 + 1);
  }
  for (let c = 0; c < cells; c++) start[c + 1] += start[c];
  if (g.items.length < total) g.items = new Int32Array(total * 2);
  if (g.cursor.length < cells) g.cursor = new Int32Array(g.start.length);
  const items = g.items;
  const cursor = g.cursor;
  cursor.set(start.subarray(0, cells));
  for (let i = 0; i < n; i++) {
    const r = p.curSize[i];
    const c0 = cellOf(p.x[i] - r, minX, cell, cols);
    const c1 = cellOf(p.x[i] + r, minX, cell, cols);
    const r0 = cellOf(p.y[i] - r, minY, cell, rows);
    const r1 = cellOf(p.y[i] + r, minY, cell, rows);
    for (let row = r0; row <= r1; row++)
      for (let col = c0; col <= c1; col++) items[cursor[row * cols + col]++] = i;
  }
}

function cellOf(v: number, min: number, cell: number, count: number): number {
  const c = Math.floor((v - min) / cell);
  return c < 0 ? 0 : c >= count ? count - 1 : c;
}
