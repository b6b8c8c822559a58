/**
 * Writes into `out` (2·na numbers) the points of polyline b found at the relative
 * arc-length positions of polyline a's samples: the correspondence between two
 * frames of one stroke. Samples are not kept from frame to frame (resampling adds
 * and drops them), but a stroke's relative arc length is: its start stays its start,
 * its middle its middle. Closed strokes include their closing segment; resampling
 * keeps index 0 of a loop in place, so both start there.
 */
export function matchByArcLength(
  a: ArrayLike<number>,
  na: number,
  b: ArrayLike<number>,
  nb: number,
  closed: boolean,
  out: Float64Array,
): Float64Array {
  if (nb === 0) {
    for (let i = 0; i < na * 2; i++) out[i] = a[i];
    return out;
  }
  const totalA = polylineLength(a, na, closed);
  const totalB = polylineLength(b, nb, closed);
  // Segments of b, walked once in step with a's samples (both are in arc-length order).
  const segments = closed ? nb : nb - 1;
  let seg = 0;
  let segStart = 0;
  let segLength = segments > 0 ? distance(b, 0, 1 % nb) : 0;
  let along = 0;
  for (let i = 0; i < na; i++) {
    if (i > 0) along += distance(a, i - 1, i);
    const target = totalA > 0 ? (along / totalA) * totalB : 0;
    while (seg < segments - 1 && segStart + segLength < target) {
      segStart += segLength;
      seg++;
      segLength = distance(b, seg, (seg + 1) % nb);
    }
    if (segments === 0) {
      out[i * 2] = b[0];
      out[i * 2 + 1] = b[1];
      continue;
    }
    const t = segLength > 0 ? Math.min(1, Math.max(0, (target - segStart) / segLength)) : 0;
    const j = (seg + 1) % nb;
    out[i * 2] = b[seg * 2] + (b[j * 2] - b[seg * 2]) * t;
    out[i * 2 + 1] = b[seg * 2 + 1] + (b[j * 2 + 1] - b[seg * 2 + 1]) * t;
  }
  return out;
}

function polylineLength(p: ArrayLike<number>, n: number, closed: boolean): number {
  let total = 0;
  for (let i = 1; i < n; i++) total += distance(p, i - 1, i);
  if (closed && n > 2) total += distance(p, n - 1, 0);
  return total;
}

function distance(p: ArrayLike<number>, i: number, j: number): number {
  const dx = p[j * 2] - p[i * 2];
  const dy = p[j * 2 + 1] - p[i * 2 + 1];
  return Math.sqrt(dx * dx + dy * dy);
}
