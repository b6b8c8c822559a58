import type { StrokeState } from './strokeState.ts';
import { applyBend } from './bend.ts';

/**
 * The stretch constraint (paper, Figure 21): for each pair of adjacent samples whose
 * distance l′ differs from its target l, move them toward or away from each other by
 * 0.5·(l′ − l) each, so together they close the gap. An anchored sample does not
 * move (its inverse mass is 0, as in position-based dynamics); its partner then
 * moves the whole way. Repeated `iterations` times; each iteration corrects the
 * even pairs, then the odd ones. (Pairs of one parity share no sample, so their
 * corrections do not wait on each other; in stroke order each pair would need the
 * sample the previous pair just moved, which made the loop slower with no better
 * result.) Each iteration ends with the bending term (bend.ts), which keeps
 * the pushes of compressed pairs from buckling the stroke into a sample-level sawtooth.
 */
export function applyStretch(st: StrokeState, iterations: number): void {
  const { xy, rest, anchored } = st.s;
  const n = st.count;
  if (n < 2) return;
  const pairs = st.closed ? n : n - 1;
  for (let it = 0; it < iterations; it++) {
    for (let k = 0; k < pairs; k += 2) correctPair(xy, rest, anchored, n, k);
    for (let k = 1; k < pairs; k += 2) correctPair(xy, rest, anchored, n, k);
    applyBend(st);
  }
}

/** One pair's correction: pair (k, k + 1), or the closing pair (n − 1, 0) of a loop. */
function correctPair(
  xy: Float64Array,
  rest: Float64Array,
  anchored: Uint8Array,
  n: number,
  k: number,
): void {
  // Pair (i, j) = (k, k + 1), its target stored at rest[j]; the closing pair at rest[0].
  const i = k;
  const j = k + 1 === n ? 0 : k + 1;
  const wi = anchored[i] ? 0 : 1;
  const wj = anchored[j] ? 0 : 1;
  const w = wi + wj;
  if (w === 0) return;
  const dx = xy[j * 2] - xy[i * 2];
  const dy = xy[j * 2 + 1] - xy[i * 2 + 1];
  const d = Math.sqrt(dx * dx + dy * dy);
  if (d < 1e-12) return;
  const c = (d - rest[j]) / (d * w);
  xy[i * 2] += dx * c * wi;
  xy[i * 2 + 1] += dy * c * wi;
  xy[j * 2] -= dx * c * wj;
  xy[j * 2 + 1] -= dy * c * wj;
}
