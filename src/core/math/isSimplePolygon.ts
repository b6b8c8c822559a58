/**
 * Whether the closed polygon through the n points of `xy` is simple: no two edges
 * cross, touch or overlap except adjacent edges at their shared vertex (and those
 * must not fold back onto each other). Constrained triangulation requires it; a
 * fold or a crossing otherwise makes Constrainautor throw or loop.
 *
 * Edges are bucketed in a uniform grid about two edges long per cell, so only
 * nearby edges are compared: about linear time for the strokes we meet.
 */
export function isSimplePolygon(xy: ArrayLike<number>, n: number): boolean {
  if (n < 3) return false;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let total = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    minX = Math.min(minX, xy[i * 2]);
    maxX = Math.max(maxX, xy[i * 2]);
    minY = Math.min(minY, xy[i * 2 + 1]);
    maxY = Math.max(maxY, xy[i * 2 + 1]);
    total += Math.abs(xy[j * 2] - xy[i * 2]) + Math.abs(xy[j * 2 + 1] - xy[i * 2 + 1]);
  }
  if (!(maxX - minX > 1e-6 && maxY - minY > 1e-6)) return false;
  const cell = Math.max((2 * total) / n, (maxX - minX) / 512, (maxY - minY) / 512);
  const cols = Math.floor((maxX - minX) / cell) + 1;
  const buckets = new Map<number, number[]>();
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const c0 = Math.floor((Math.min(xy[i * 2], xy[j * 2]) - minX) / cell);
    const c1 = Math.floor((Math.max(xy[i * 2], xy[j * 2]) - minX) / cell);
    const r0 = Math.floor((Math.min(xy[i * 2 + 1], xy[j * 2 + 1]) - minY) / cell);
    const r1 = Math.floor((Math.max(xy[i * 2 + 1], xy[j * 2 + 1]) - minY) / cell);
    for (let r = r0; r <= r1; r++) {
      for (let c = c0; c <= c1; c++) {
        const key = r * cols + c;
        let list = buckets.get(key);
        if (!list) buckets.set(key, (list = []));
        for (const k of list) if (edgesMeet(xy, n, i, k)) return false;
        list.push(i);
      }
    }
  }
  return true;
}

function orient(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

function onSegment(
  ax: number,
  ay: number,
  bx: number,
  by: number,
  px: number,
  py: number,
): boolean {
  return (
    Math.min(ax, bx) <= px &&
    px <= Math.max(ax, bx) &&
    Math.min(ay, by) <= py &&
    py <= Math.max(ay, by)
  );
}

/** Whether edges i and k (from point i to i + 1, and k to k + 1) meet improperly. */
function edgesMeet(xy: ArrayLike<number>, n: number, i: number, k: number): boolean {
  const i2 = (i + 1) % n;
  const k2 = (k + 1) % n;
  const ax = xy[i * 2],
    ay = xy[i * 2 + 1],
    bx = xy[i2 * 2],
    by = xy[i2 * 2 + 1];
  const cx = xy[k * 2],
    cy = xy[k * 2 + 1],
    dx = xy[k2 * 2],
    dy = xy[k2 * 2 + 1];
  if (i2 === k || k2 === i) {
    // Adjacent: they share a vertex; they meet badly only if they fold back collinearly.
    const [px, py, qx, qy, rx, ry] = i2 === k ? [ax, ay, bx, by, dx, dy] : [cx, cy, dx, dy, bx, by];
    if (orient(px, py, qx, qy, rx, ry) !== 0) return false;
    return (qx - px) * (rx - qx) + (qy - py) * (ry - qy) <= 0;
  }
  const o1 = orient(ax, ay, bx, by, cx, cy);
  const o2 = orient(ax, ay, bx, by, dx, dy);
  const o3 = orient(cx, cy, dx, dy, ax, ay);
  const o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  if (o1 === 0 && onSegment(ax, ay, bx, by, cx, cy)) return true;
  if (o2 === 0 && onSegment(ax, ay, bx, by, dx, dy)) return true;
  if (o3 === 0 && onSegment(cx, cy, dx, dy, ax, ay)) return true;
  if (o4 === 0 && onSegment(cx, cy, dx, dy, bx, by)) return true;
  return false;
}
