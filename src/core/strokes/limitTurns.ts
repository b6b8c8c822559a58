import type { StrokeState } from './strokeState.ts';

/** The largest turn a sample may take that its drawn shape does not have: cos 60°. */
const MAX_TURN_COS = 0.5;
/**
 * What a projection opens a turn to: well under 60°, so the length restores and the
 * neighbours' projections, which close it a little again, leave it under 60°.
 */
const OPEN_TO = (40 * Math.PI) / 180;
/**
 * A drawn bend above this (px, for 6 px segments: a drawn turn of about 45°) marks a
 * corner the artist drew, which keeps its turn. For equal segments s turning by θ the
 * bend is (2/3)·s·sin(θ/2).
 */
const DRAWN_CORNER = 1.5;
const TURN_PASSES = 128;
/** The furthest one projection moves a sample, as a share of its shorter segment. */
const MAX_MOVE = 0.5;
/**
 * How far from a projected sample (in samples) the length restores reach: enough for
 * a fold to bend the arms beside it, not the whole line.
 */
const SPREAD = 4;

/** Segment lengths at the start of limitTurns (segment i: samples i, i + 1), reused. */
let restLength = new Float64Array(256);

/**
 * Limit each sample's turn to 60° where the drawn shape has no corner. Position-based,
 * for up to 128 passes over the samples still turning too much (forward and back in
 * turn; after the first, only near the last pass's, and a last one over the whole
 * line): each such sample i gets the projection of "its interior angle α is at least
 * 140°" (α = 180° − turn), then the segments within SPREAD samples of every sample
 * projected so far get their lengths back. A single fold opens in a dozen passes or
 * so; a curl (two folds of one sign a sample or two apart, some 360° in all) may not
 * within the 128, and the next steps go on with it. Samples of rigid runs move with
 * the weight 1 − `rigidity` (the layer's strength; an inverse mass): at 1 they hold
 * like anchors, the shape the rigidity stage gave them, and the free samples next to
 * them do the opening; at 0 they count as free.
 *
 * With e₁ = a − i, e₂ = b − i (a, b its neighbours) and n₁ ⊥ e₁ toward e₂ (n₂ likewise),
 *   ∇_a α = −n₁/l₁,  ∇_b α = −n₂/l₂,  ∇_i α = n₁/l₁ + n₂/l₂,
 * and each free sample moves by w·λ·∇, λ = (α_min − α)/Σ w|∇|² (w = 0 when anchored).
 * A V mostly moves its tip in toward its neighbours' chord; a hairpin (n₁ ≈ −n₂)
 * spreads its arms and leaves its tip; at an anchor the free neighbours do it all.
 * The turn handed on to the neighbours is theirs to open in the next pass, so a
 * fold opens over as many samples as it needs. The angle is linearized, which
 * overshoots on a fold of 100° or more, so no move goes beyond half the shorter
 * segment; and the lengths are restored, or the arms would lengthen pass by pass.
 *
 * Why: a flow that folds a line into a hairpin narrower than the sampling distance
 * leaves its tip at one sample, and resampling a fold puts a sample on each arm, so
 * the tip turns by 135° or more: a cusp that the bending term, which works by small
 * steps, cannot open within the frame. Sampled at 6 px a line cannot show a fold
 * tighter than that anyway; the limit makes its tip round, about a spacing wide.
 * (Moving only the tip toward the chord landed a hairpin's tip, which lies past the
 * chord's end, on its neighbour: a segment of a hundredth of a pixel, and the cusp
 * stayed; and at an anchor it fought the rule for the anchored sample.)
 * Runs after resampling, so what is drawn is what was limited.
 */
export function limitTurns(st: StrokeState, rigidity = 0): void {
  const n = st.count;
  if (n < 3) return;
  const { xy, bend, anchored, rigid } = st.s;
  // Weight of a rigid sample: NaN or out of range clamps (rigidity ≥ 1: held).
  const rw = rigidity > 0 ? Math.max(0, 1 - rigidity) : 1;
  const closed = st.closed;
  const first = closed ? 0 : 1;
  const last = closed ? n - 1 : n - 2;
  const segments = closed ? n : n - 1;
  let measured = false;
  // The samples a pass visits: all at first, then those near the last pass's limited
  // ones (a move turns samples up to two away; a window reaching past a loop's seam
  // is the whole loop).
  let lo = first;
  let hi = last;
  // The samples within SPREAD of any sample projected so far in this call, tLo … tHi
  // (or the whole loop, past its seam): their segments get their lengths back.
  let tLo = n;
  let tHi = -1;
  let wholeLoop = false;
  for (let pass = 0; pass < TURN_PASSES; pass++) {
    let limited = 0;
    let minI = n;
    let maxI = -1;
    for (let step = 0; step <= hi - lo; step++) {
      // Forward and backward in turn: a fold's excess moves both ways along the line.
      const i = pass % 2 === 0 ? lo + step : hi - step;
      if (bend[i] > DRAWN_CORNER) continue;
      const a = i === 0 ? n - 1 : i - 1;
      const b = i === n - 1 ? 0 : i + 1;
      const ax = xy[i * 2] - xy[a * 2];
      const ay = xy[i * 2 + 1] - xy[a * 2 + 1];
      const bx = xy[b * 2] - xy[i * 2];
      const by = xy[b * 2 + 1] - xy[i * 2 + 1];
      const la2 = ax * ax + ay * ay;
      const lb2 = bx * bx + by * by;
      if (!(la2 > 1e-18 && lb2 > 1e-18)) continue;
      // cos turn = dot/(la·lb) ≥ ½, without a square root for the samples that pass.
      const dot = ax * bx + ay * by;
      if (dot >= 0 && dot * dot >= MAX_TURN_COS * MAX_TURN_COS * la2 * lb2) continue;
      const la = Math.sqrt(la2);
      const lb = Math.sqrt(lb2);
      if (!measured) {
        if (restLength.length < segments) restLength = new Float64Array(2 * segments);
        for (let k = 0; k < segments; k++) restLength[k] = segmentLength(xy, k, (k + 1) % n);
        measured = true;
      }
      // (Within SPREAD of a loop's seam: its closing segment too, so all of it.)
      if (closed && (i <= SPREAD || i >= n - 1 - SPREAD)) wholeLoop = true;
      if (i - SPREAD < tLo) tLo = Math.max(0, i - SPREAD);
      if (i + SPREAD > tHi) tHi = Math.min(n - 1, i + SPREAD);
      const wi = anchored[i] ? 0 : rigid[i] ? rw : 1;
      const wa = anchored[a] ? 0 : rigid[a] ? rw : 1;
      const wb = anchored[b] ? 0 : rigid[b] ? rw : 1;
      const cross = ax * by - ay * bx;
      const turn = Math.atan2(Math.abs(cross), dot);
      // e₂ is e₁ turned by −side·α; n₁ is e₁ turned by −side·90°, n₂ is e₂ turned
      // back by side·90°. A straight reversal (cross 0) opens one way.
      const side = cross < 0 ? -1 : 1;
      const e1x = -ax / la;
      const e1y = -ay / la;
      const e2x = bx / lb;
      const e2y = by / lb;
      const gax = (-side * e1y) / la;
      const gay = (side * e1x) / la;
      const gbx = (side * e2y) / lb;
      const gby = (-side * e2x) / lb;
      const gix = -gax - gbx;
      const giy = -gay - gby;
      const ga2 = gax * gax + gay * gay;
      const gb2 = gbx * gbx + gby * gby;
      const gi2 = gix * gix + giy * giy;
      const norm = wa * ga2 + wb * gb2 + wi * gi2;
      // All three anchored: nothing can move (and nothing to pass on to).
      if (!(norm > 0)) continue;
      limited++;
      if (i < minI) minI = i;
      if (i > maxI) maxI = i;
      const reach = Math.sqrt(Math.max(wa * ga2, wb * gb2, wi * gi2));
      const lambda = Math.min((turn - OPEN_TO) / norm, (MAX_MOVE * Math.min(la, lb)) / reach);
      xy[a * 2] += wa * lambda * gax;
      xy[a * 2 + 1] += wa * lambda * gay;
      xy[b * 2] += wb * lambda * gbx;
      xy[b * 2 + 1] += wb * lambda * gby;
      xy[i * 2] += wi * lambda * gix;
      xy[i * 2 + 1] += wi * lambda * giy;
    }
    if (limited === 0) {
      // Done when a pass over the whole line finds nothing; the length restores
      // may have turned samples outside a window.
      if (lo === first && hi === last) break;
      lo = first;
      hi = last;
      continue;
    }
    // Their segments get their lengths back; a segment from one of them to a sample
    // outside moves only the inner end (else restoring it would move the outer one,
    // and lengthen the segment beyond, pass after pass).
    if (wholeLoop) {
      for (let k = 0; k < n; k++) {
        keepLength(xy, anchored, rigid, rw, k, (k + 1) % n, restLength[k], 1, 1);
      }
    } else {
      for (let k = Math.max(0, tLo - 1); k <= tHi && k < segments; k++) {
        const j = (k + 1) % n;
        keepLength(
          xy,
          anchored,
          rigid,
          rw,
          k,
          j,
          restLength[k],
          k < tLo ? 0 : 1,
          k === tHi ? 0 : 1,
        );
      }
    }
    lo = minI - 3;
    hi = maxI + 3;
    if (lo < first || hi > last) {
      if (closed) {
        lo = first;
        hi = last;
      } else {
        lo = Math.max(first, lo);
        hi = Math.min(last, hi);
      }
    }
  }
}

function segmentLength(xy: Float64Array, i: number, j: number): number {
  const dx = xy[j * 2] - xy[i * 2];
  const dy = xy[j * 2 + 1] - xy[i * 2 + 1];
  return Math.sqrt(dx * dx + dy * dy);
}

/**
 * Samples i and j moved apart or together to `length`: those free and allowed to
 * move (mi, mj: 1 or 0), a rigid one by its weight rw.
 */
function keepLength(
  xy: Float64Array,
  anchored: Uint8Array,
  rigid: Uint8Array,
  rw: number,
  i: number,
  j: number,
  length: number,
  mi: number,
  mj: number,
): void {
  const wi = anchored[i] ? 0 : rigid[i] ? rw * mi : mi;
  const wj = anchored[j] ? 0 : rigid[j] ? rw * mj : mj;
  if (!(wi + wj > 0)) return;
  const dx = xy[j * 2] - xy[i * 2];
  const dy = xy[j * 2 + 1] - xy[i * 2 + 1];
  const d = Math.sqrt(dx * dx + dy * dy);
  if (!(d > 1e-12)) return;
  const k = (d - length) / (d * (wi + wj));
  xy[i * 2] += wi * k * dx;
  xy[i * 2 + 1] += wi * k * dy;
  xy[j * 2] -= wj * k * dx;
  xy[j * 2 + 1] -= wj * k * dy;
}
