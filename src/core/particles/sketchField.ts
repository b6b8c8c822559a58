/**
 * Sketching a custom particle's velocity grid (paper: "Designing New Flow
 * Particles", Figure 16a): a stroke drawn over the unit disk deposits its
 * direction into the grid nodes near it, with a soft radius; an eraser stroke
 * fades them back to zero. Coordinates are the particle's local frame, [−1, 1]²,
 * the grid's layout that of `gridField` (n×n nodes, [vx, vy] per node, row-major,
 * row 0 at local y = −1).
 *
 * A node is pulled toward the stroke's unit direction rather than summed into,
 * v ← v + w·(d − v) with w ≤ 1: going over a place again sets its direction anew
 * instead of growing without bound, so a sketch stays a normalized field (|v| ≤ 1).
 */

/** Nodes further than this from the centre are never sketched: the field is zero there. */
const RIM = 1;

/** The soft brush's weight at distance `dist` of a radius `radius`: 1 at the centre, smooth to 0. */
function falloff(dist: number, radius: number): number {
  if (dist >= radius) return 0;
  const q = 1 - (dist * dist) / (radius * radius);
  return q * q;
}

/** Distance from (px, py) to the segment a→b. */
function segmentDistance(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
): number {
  const ex = bx - ax;
  const ey = by - ay;
  const len2 = ex * ex + ey * ey;
  const t = len2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * ex + (py - ay) * ey) / len2)) : 0;
  return Math.hypot(px - ax - t * ex, py - ay - t * ey);
}

/** Visits the nodes within `radius` of the segment a→b, inside the disk, with their weight. */
function eachNodeNear(
  n: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  radius: number,
  visit: (k: number, w: number) => void,
): void {
  const h = 2 / (n - 1);
  const toIndex = (v: number) => (v + 1) / h;
  const i0 = Math.max(0, Math.floor(toIndex(Math.min(ax, bx) - radius)));
  const i1 = Math.min(n - 1, Math.ceil(toIndex(Math.max(ax, bx) + radius)));
  const j0 = Math.max(0, Math.floor(toIndex(Math.min(ay, by) - radius)));
  const j1 = Math.min(n - 1, Math.ceil(toIndex(Math.max(ay, by) + radius)));
  for (let j = j0; j <= j1; j++) {
    const y = -1 + j * h;
    for (let i = i0; i <= i1; i++) {
      const x = -1 + i * h;
      if (x * x + y * y > RIM * RIM) continue;
      const w = falloff(segmentDistance(x, y, ax, ay, bx, by), radius);
      if (w > 0) visit(j * n + i, w);
    }
  }
}

/**
 * Deposit the direction of the sketch segment a→b (local coordinates) into `field`,
 * in place. `strength` (0..1] is how far one pass pulls a node at the brush's centre.
 * A segment of zero length has no direction and changes nothing.
 */
export function depositSegment(
  field: Float64Array | number[],
  n: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  radius: number,
  strength = 1,
): void {
  const len = Math.hypot(bx - ax, by - ay);
  if (!(len > 0) || !(radius > 0)) return;
  const dx = (bx - ax) / len;
  const dy = (by - ay) / len;
  const s = Math.max(0, Math.min(1, strength));
  eachNodeNear(n, ax, ay, bx, by, radius, (k, w) => {
    const a = s * w;
    field[2 * k] += a * (dx - field[2 * k]);
    field[2 * k + 1] += a * (dy - field[2 * k + 1]);
  });
}

/** Fade the field toward zero along the segment a→b (the eraser), in place. */
export function eraseSegment(
  field: Float64Array | number[],
  n: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  radius: number,
  strength = 1,
): void {
  if (!(radius > 0)) return;
  const s = Math.max(0, Math.min(1, strength));
  eachNodeNear(n, ax, ay, bx, by, radius, (k, w) => {
    const keep = 1 - s * w;
    field[2 * k] *= keep;
    field[2 * k + 1] *= keep;
  });
}

/** Deposit a whole sketch stroke, [x, y] points in local coordinates, segment by segment. */
export function depositStroke(
  field: Float64Array | number[],
  n: number,
  points: readonly (readonly [number, number])[],
  radius: number,
  strength = 1,
): void {
  for (let k = 1; k < points.length; k++) {
    const [ax, ay] = points[k - 1];
    const [bx, by] = points[k];
    depositSegment(field, n, ax, ay, bx, by, radius, strength);
  }
}
