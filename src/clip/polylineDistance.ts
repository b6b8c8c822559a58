/** Segments either side of the arc-length match searched for the nearest point (≈ 100 px at 6 px spacing). */
const WINDOW = 16;

/**
 * Sum over polyline a's samples of the distance to the nearest point of polyline
 * b, searched among b's segments near the sample's relative arc-length match (see
 * matchByArcLength). Nearest, not matched, because sliding along its own line is
 * invisible for a stroke: only a change of shape or place shows, and resampling
 * slides samples every frame. The window keeps it linear in the samples and stops
 * a sample matching an unrelated part of a line that folds back near itself.
 */
export function polylineDistanceSum(
  a: ArrayLike<number>,
  na: number,
  b: ArrayLike<number>,
  nb: number,
  closed: boolean,
): number {
  if (na === 0 || nb === 0) return 0;
  const segments = closed && nb > 2 ? nb : nb - 1;
  const totalA = length(a, na, closed);
  const totalB = length(b, nb, closed);
  let sum = 0;
  let seg = 0;
  let segStart = 0;
  let segLength = segments > 0 ? dist(b, 0, 1 % nb) : 0;
  let along = 0;
  for (let i = 0; i < na; i++) {
    if (i > 0) along += dist(a, i - 1, i);
    const target = totalA > 0 ? (along / totalA) * totalB : 0;
    while (seg < segments - 1 && segStart + segLength < target) {
      segStart += segLength;
      seg++;
      segLength = dist(b, seg, (seg + 1) % nb);
    }
    const x = a[i * 2];
    const y = a[i * 2 + 1];
    if (segments <= 0) {
      sum += Math.sqrt((x - b[0]) ** 2 + (y - b[1]) ** 2);
      continue;
    }
    let best = Infinity;
    for (let k = seg - WINDOW; k <= seg + WINDOW; k++) {
      let s = k;
      if (closed) s = ((k % segments) + segments) % segments;
      else if (k < 0 || k >= segments) continue;
      best = Math.min(best, segmentDistanceSq(x, y, b, s, (s + 1) % nb));
    }
    sum += Math.sqrt(best);
  }
  return sum;
}

function segmentDistanceSq(
  x: number,
  y: number,
  p: ArrayLike<number>,
  i: number,
  j: number,
): number {
  const ax = p[i * 2];
  const ay = p[i * 2 + 1];
  const dx = p[j * 2] - ax;
  const dy = p[j * 2 + 1] - ay;
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
  return (ax + dx * t - x) ** 2 + (ay + dy * t - y) ** 2;
}

function length(p: ArrayLike<number>, n: number, closed: boolean): number {
  let total = 0;
  for (let i = 1; i < n; i++) total += dist(p, i - 1, i);
  if (closed && n > 2) total += dist(p, n - 1, 0);
  return total;
}

function dist(p: ArrayLike<number>, i: number, j: number): number {
  return Math.sqrt((p[j * 2] - p[i * 2]) ** 2 + (p[j * 2 + 1] - p[i * 2 + 1]) ** 2);
}
