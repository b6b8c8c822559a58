import type { StrokeState } from './strokeState.ts';

/**
 * How far each bending correction goes toward its target, per stretch iteration.
 * Below 1 so the term damps sample-scale bends without locking a stroke's larger
 * curves (see applyBend).
 */
export const BEND_STIFFNESS = 0.5;

/**
 * The bending term that goes with the stretch constraint (an addition to the paper,
 * after Kelager, Niebe and Erleben 2010, "A triangle bending constraint model for
 * position-based dynamics").
 *
 * Why: stretch keeps only distances, so nothing resists bending. A run the flow
 * compresses takes up the slack by buckling, and the buckling mode that needs the
 * smallest displacement — the one a projection picks — is the shortest, a sawtooth
 * of alternate samples; each projection of a compressed pair pushes a sample that
 * sits off its neighbours' line further off it. A flow that folds a stroke sharpens
 * the fold's tip until it turns at one sample (a cusp), and a free sample next to an
 * anchor swings about it like a hinge. All three are bends at the scale of one sample.
 *
 * The constraint, per sample i with neighbours a = i − 1, b = i + 1:
 *   C = ‖pᵢ − c‖ − hᵢ,   c = (p_a + pᵢ + p_b)/3,
 * the distance of the sample from its triple's centroid against its value hᵢ in the
 * drawn shape (0 on a straight run; a drawn corner keeps its own, so it stays).
 * With n = (pᵢ − c)/‖pᵢ − c‖: ∇ᵢC = (2/3)n, ∇_aC = ∇_bC = −(1/3)n, and the
 * position-based projection with inverse masses w (0 for anchored samples) is
 *   s = C / ((4wᵢ + w_a + w_b)/9),  Δpᵢ = −wᵢ·s·(2/3)n,  Δp_{a,b} = +w_{a,b}·s·(1/3)n,
 * scaled by BEND_STIFFNESS. The corrections sum to zero (no net push), are
 * invariant under rotation, and, summed over neighbouring triples, cancel on an
 * evenly curved run: the term resists changes of curvature from sample to sample,
 * strongest on the sawtooth (alternating) mode, about (kh)⁴/16 as strong on a wave of
 * k radians per sample spacing h, so curls and waves many samples long keep moving.
 *
 * The triples are corrected together (Jacobi): every correction is worked out from the
 * same positions and their sum applied. An ordered sweep leaves a pattern of its own:
 * three interleaved passes (triples i, i + 3, … share no sample) gave the banner's
 * tensed edge a period-3 ripple (7.8% of its samples kinked), one sweep in stroke
 * order 6.9%; together, none. Summed corrections are stable while the stiffness is
 * below 3/4 (the alternating mode's offset changes by −(8/3)·stiffness of itself).
 */
export function applyBend(st: StrokeState): void {
  if (st.closed) applyBendJacobi(st);
  else applyBendOpen(st);
}

/**
 * applyBend for an open stroke, in one pass with no scratch: the same corrections
 * (addCorrection's arithmetic), summed per sample in the same order (triple i − 1's,
 * then i's, then i + 1's), so the same bits as applyBendJacobi. Sample i − 1 has all
 * its corrections once triple i is done, and no later triple reads it, so it moves
 * then; only two samples' sums are pending at a time. Faster than the scratch
 * version: no zeroing, no read-modify-write of six scratch entries per triple, no
 * final pass. test/bend.test.ts checks it against applyBendJacobi.
 */
function applyBendOpen(st: StrokeState): void {
  const n = st.count;
  if (n < 3) return;
  const { xy, bend, anchored } = st.s;
  const stiffness = BEND_STIFFNESS;
  // Pending sums of sample i − 1 (a*) and sample i (c*); positions of i − 1 and i.
  let ax = 0;
  let ay = 0;
  let cx = 0;
  let cy = 0;
  let pax = xy[0];
  let pay = xy[1];
  let pix = xy[2];
  let piy = xy[3];
  let wa = anchored[0] ? 0 : 1;
  let wi = anchored[1] ? 0 : 1;
  for (let i = 1; i <= n - 2; i++) {
    const b = i + 1;
    const pbx = xy[b * 2];
    const pby = xy[b * 2 + 1];
    const wb = anchored[b] ? 0 : 1;
    let nx = 0;
    let ny = 0;
    const w = (4 * wi + wa + wb) / 9;
    if (w !== 0) {
      const dx = pix - (pax + pix + pbx) / 3;
      const dy = piy - (pay + piy + pby) / 3;
      const d = Math.sqrt(dx * dx + dy * dy);
      if (!(d < 1e-12)) {
        const k = (stiffness * (d - bend[i])) / (w * d);
        const mi = (wi * k * 2) / 3;
        const mn = k / 3;
        cx -= mi * dx;
        cy -= mi * dy;
        ax += wa * mn * dx;
        ay += wa * mn * dy;
        nx += wb * mn * dx;
        ny += wb * mn * dy;
      }
    }
    xy[(i - 1) * 2] += ax;
    xy[(i - 1) * 2 + 1] += ay;
    ax = cx;
    ay = cy;
    cx = nx;
    cy = ny;
    pax = pix;
    pay = piy;
    pix = pbx;
    piy = pby;
    wa = wi;
    wi = wb;
  }
  xy[(n - 2) * 2] += ax;
  xy[(n - 2) * 2 + 1] += ay;
  xy[(n - 1) * 2] += cx;
  xy[(n - 1) * 2 + 1] += cy;
}

/**
 * applyBend as first written: every triple's correction into a zeroed scratch, then
 * the sum applied. Used for loops (their first and last samples wrap), and the
 * reference that applyBendOpen must equal.
 */
export function applyBendJacobi(st: StrokeState): void {
  const n = st.count;
  if (n < 3) return;
  const { xy, bend, anchored } = st.s;
  const d = bendScratch(n);
  const first = st.closed ? 0 : 1;
  const last = st.closed ? n - 1 : n - 2;
  for (let i = first; i <= last; i++) addCorrection(xy, bend, anchored, n, i, d);
  for (let k = 0; k < n * 2; k++) xy[k] += d[k];
}

let scratch = new Float64Array(2048);

/** Zeroed room for `count` samples' corrections [dx, dy, …], reused by every stroke. */
function bendScratch(count: number): Float64Array {
  if (scratch.length < count * 2) scratch = new Float64Array(count * 4);
  scratch.fill(0, 0, count * 2);
  return scratch;
}

/** Triple (i − 1, i, i + 1)'s correction, added to `out`; a loop's triples wrap around. */
function addCorrection(
  xy: Float64Array,
  bend: Float64Array,
  anchored: Uint8Array,
  n: number,
  i: number,
  out: Float64Array,
): void {
  const a = i === 0 ? n - 1 : i - 1;
  const b = i === n - 1 ? 0 : i + 1;
  const wi = anchored[i] ? 0 : 1;
  const wa = anchored[a] ? 0 : 1;
  const wb = anchored[b] ? 0 : 1;
  const w = (4 * wi + wa + wb) / 9;
  if (w === 0) return;
  const dx = xy[i * 2] - (xy[a * 2] + xy[i * 2] + xy[b * 2]) / 3;
  const dy = xy[i * 2 + 1] - (xy[a * 2 + 1] + xy[i * 2 + 1] + xy[b * 2 + 1]) / 3;
  const d = Math.sqrt(dx * dx + dy * dy);
  // A straight triple has no direction to push along (and nothing to straighten).
  if (d < 1e-12) return;
  // s/d: the projection's multiplier over d, so (dx, dy) stands in for n.
  const k = (BEND_STIFFNESS * (d - bend[i])) / (w * d);
  const mi = (wi * k * 2) / 3;
  const mn = k / 3;
  out[i * 2] -= mi * dx;
  out[i * 2 + 1] -= mi * dy;
  out[a * 2] += wa * mn * dx;
  out[a * 2 + 1] += wa * mn * dy;
  out[b * 2] += wb * mn * dx;
  out[b * 2 + 1] += wb * mn * dy;
}
