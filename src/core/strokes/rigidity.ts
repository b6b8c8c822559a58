import {
  addToBand,
  createBandMatrix,
  factorBand,
  solveBand,
  type BandMatrix,
} from '../math/bandedCholesky.ts';
import { length } from '../math/length.ts';

/**
 * The rigidity constraint on one rigid segment (a run of painted samples) of a line:
 * at strength s = 1 the run keeps its drawn shape as one piece, which the flow may
 * carry and turn but not bend; below 1 it is blended toward the flow-moved positions.
 *
 * Why not the paper's ARAP alone. Igarashi et al. 2005 place the free samples where
 * the control points say the drawn shape should be; the paper's controls are the
 * run's ends and sharp turns, and those the flow moves as freely as any sample, so
 * ARAP between them bends the run wherever the flow moves its controls apart (a V
 * under a swirl, anchored at its start: pairwise distances off by 37 %, its second
 * leg folded over the first). ARAP keeps the detail between the controls; what keeps
 * the whole is a rigid fit after it. Per step, with f the flow-moved samples:
 *
 * 1. ARAP, as the paper (Igarashi's two steps, a polyline's triples (i − 1, i, i + 1)
 *    standing in for a mesh's triangles), controls where the flow left them:
 *    a. Similarity. In the rest shape, sample i sits at local coordinates (xᵢ, yᵢ) of
 *       the frame of its neighbours: pᵢ = pᵢ₋₁ + xᵢ·e + yᵢ·R·e, e = pᵢ₊₁ − pᵢ₋₁, R the
 *       90° rotation. Minimizing Σᵢ ‖vᵢ − vᵢ₋₁ − xᵢ·e′ − yᵢ·R·e′‖² over the free v (e′
 *       from v) keeps every triple similar to its rest shape: a fixed matrix.
 *    b. Scale. Each edge of the step-a result is rescaled to its rest length, tₖ, and
 *       Σₖ ‖vₖ₊₁ − vₖ − tₖ‖² is minimized over the free v: again a fixed matrix.
 *    Each free sample then moves from fₖ toward its ARAP place by s, giving a.
 * 2. Rigid fit (2-D Procrustes; the shape matching of Müller et al. 2005). With complex
 *    numbers (x + iy) and the drawn samples pₖ, the rigid motion g(z) = ā + ρ·(z − p̄)
 *    minimizing Σ |g(pₖ) − aₖ|² has
 *      p̄, ā the centroids of p and a,  ρ = c / |c|,  c = Σ conj(pₖ − p̄)·(aₖ − ā)
 *    (ρ = 1 if c = 0: no turn can be read). Its translation and turn are the flow's
 *    net push and twist on the run, including the pull of the free line beyond its
 *    ends (through the stretch stage before this one). Anchored samples must not
 *    move, so they count infinitely more (the limit of a weight → ∞): p̄ and ā are the
 *    anchored samples' centroids, and ρ their own fit if they are spread out (then
 *    ρ = 1: the anchor stage put them at their drawn places, moved with the layer),
 *    else the fit of all samples turning about them. Every sample that is not
 *    anchored then moves from aₖ toward g(pₖ) by s.
 *
 * Both steps blend between two whole shapes (f and ARAP's; a and the rigid one), so
 * neighbours move alike and the blend never tears an edge. (Blending the controls
 * toward g and the free samples toward an ARAP of those did: the edges at a control
 * grew every frame.) At s = 1 the result is g(p) exactly; below 1 a run keeps at
 * most 1 − s of the bend a frame gives it (less: ARAP has first smoothed it between
 * the controls); as s → 0 nothing changes.
 *
 * Both ARAP matrices depend only on the rest shape and on which samples are controls,
 * so each is factorized once, when the segment is made (banded Cholesky, unknowns in
 * stroke order); a step costs two banded solves and the fit, O(m), and allocates
 * nothing. A tiny pull ε toward the flow-moved positions keeps the systems definite
 * whatever the controls. A run of one sample has no shape to keep.
 */
export const SHARP_TURN_DEGREES = 40;
const EPSILON = 1e-9;

export interface RigidSegment {
  /** Number of samples; the segment keeps them (resampling leaves rigid runs alone). */
  m: number;
  /** Free-unknown index per sample, or −1 for a control. */
  free: Int32Array;
  freeCount: number;
  /** The drawn shape about p̄ (its anchored samples' centroid if any, else all's): pₖ − p̄. */
  restC: Float64Array;
  /** Anchored samples in the run. */
  anchoredCount: number;
  /** Whether those are spread out, so that they alone fix the run's turn. */
  anchorsTurn: boolean;
  /** Local coordinates (xᵢ, yᵢ) of each interior sample in its triple. */
  lx: Float64Array;
  ly: Float64Array;
  restLength: Float64Array;
  restEdge: Float64Array;
  step1: BandMatrix | null;
  step2: BandMatrix | null;
  /** Anchored samples, which nothing here moves. */
  anchored: Uint8Array;
  // Scratch, allocated once.
  v: Float64Array;
  rhs1: Float64Array;
  rhsX: Float64Array;
  rhsY: Float64Array;
  t: Float64Array;
}

/** Build the solver for samples i0..i1 (inclusive) of a stroke, as they stand now. */
export function createRigidSegment(
  xy: Float64Array,
  anchored: Uint8Array,
  i0: number,
  i1: number,
): RigidSegment {
  const m = i1 - i0 + 1;
  const p = xy.slice(i0 * 2, (i1 + 1) * 2);
  const free = new Int32Array(m).fill(-1);
  const cosSharp = Math.cos((SHARP_TURN_DEGREES * Math.PI) / 180);
  let freeCount = 0;
  for (let k = 1; k < m - 1; k++) {
    if (anchored[i0 + k]) continue;
    const ax = p[k * 2] - p[k * 2 - 2];
    const ay = p[k * 2 + 1] - p[k * 2 - 1];
    const bx = p[k * 2 + 2] - p[k * 2];
    const by = p[k * 2 + 3] - p[k * 2 + 1];
    const la = length(ax, ay);
    const lb = length(bx, by);
    const sharp = la > 0 && lb > 0 && (ax * bx + ay * by) / (la * lb) < cosSharp;
    if (!sharp) free[k] = freeCount++;
  }
  const lx = new Float64Array(m);
  const ly = new Float64Array(m);
  for (let k = 1; k < m - 1; k++) {
    const ex = p[k * 2 + 2] - p[k * 2 - 2];
    const ey = p[k * 2 + 3] - p[k * 2 - 1];
    const dx = p[k * 2] - p[k * 2 - 2];
    const dy = p[k * 2 + 1] - p[k * 2 - 1];
    const e2 = ex * ex + ey * ey;
    if (e2 < 1e-12) continue; // a folded triple says nothing about shape
    lx[k] = (dx * ex + dy * ey) / e2;
    ly[k] = (dx * -ey + dy * ex) / e2;
  }
  const restLength = new Float64Array(Math.max(0, m - 1));
  const restEdge = new Float64Array(Math.max(0, m - 1) * 2);
  for (let k = 0; k < m - 1; k++) {
    restEdge[k * 2] = p[k * 2 + 2] - p[k * 2];
    restEdge[k * 2 + 1] = p[k * 2 + 3] - p[k * 2 + 1];
    restLength[k] = length(restEdge[k * 2], restEdge[k * 2 + 1]);
  }
  const anchoredHere = anchored.slice(i0, i1 + 1);
  let anchoredCount = 0;
  for (let k = 0; k < m; k++) anchoredCount += anchoredHere[k] ? 1 : 0;
  let cx = 0;
  let cy = 0;
  for (let k = 0; k < m; k++) {
    if (anchoredCount > 0 && !anchoredHere[k]) continue;
    cx += p[k * 2];
    cy += p[k * 2 + 1];
  }
  cx /= anchoredCount > 0 ? anchoredCount : m;
  cy /= anchoredCount > 0 ? anchoredCount : m;
  const restC = new Float64Array(m * 2);
  let anchorSpread = 0;
  for (let k = 0; k < m; k++) {
    restC[k * 2] = p[k * 2] - cx;
    restC[k * 2 + 1] = p[k * 2 + 1] - cy;
    if (anchoredHere[k]) anchorSpread += restC[k * 2] ** 2 + restC[k * 2 + 1] ** 2;
  }
  const seg: RigidSegment = {
    m,
    free,
    freeCount,
    restC,
    anchoredCount,
    // A spread below a millionth of a px² is one point: it fixes no turn.
    anchorsTurn: anchorSpread > 1e-12,
    anchored: anchoredHere,
    lx,
    ly,
    restLength,
    restEdge,
    step1: null,
    step2: null,
    v: new Float64Array(m * 2),
    rhs1: new Float64Array(freeCount * 2),
    rhsX: new Float64Array(freeCount),
    rhsY: new Float64Array(freeCount),
    t: new Float64Array(Math.max(0, m - 1) * 2),
  };
  if (freeCount > 0) {
    seg.step1 = buildStep1(seg);
    seg.step2 = buildStep2(seg);
  }
  return seg;
}

/**
 * The 2×2 block Bₐ of the triple term Eₖ = Σₐ Bₐ·vₐ for a = k − 1, k, k + 1 (index
 * 0, 1, 2), row-major [b00, b01, b10, b11]; from Eₖ = vₖ − vₖ₋₁ − x·e − y·R·e with
 * R = [[0, −1], [1, 0]] and e = vₖ₊₁ − vₖ₋₁.
 */
function tripleBlock(x: number, y: number, a: number, out: Float64Array): void {
  if (a === 0) {
    out[0] = out[3] = x - 1;
    out[1] = -y;
    out[2] = y;
  } else if (a === 1) {
    out[0] = out[3] = 1;
    out[1] = out[2] = 0;
  } else {
    out[0] = out[3] = -x;
    out[1] = y;
    out[2] = -y;
  }
}

const blockA = new Float64Array(4);
const blockB = new Float64Array(4);

function buildStep1(seg: RigidSegment): BandMatrix {
  const { m, free, freeCount, lx, ly } = seg;
  const mat = createBandMatrix(freeCount * 2, 5);
  for (let f = 0; f < freeCount * 2; f++) addToBand(mat, f, f, EPSILON);
  for (let k = 1; k < m - 1; k++) {
    for (let a = 0; a < 3; a++) {
      const fa = free[k - 1 + a];
      if (fa < 0) continue;
      tripleBlock(lx[k], ly[k], a, blockA);
      for (let b = 0; b < 3; b++) {
        const fb = free[k - 1 + b];
        if (fb < 0 || fb > fa) continue; // lower half only; the block (a, b) = (b, a)ᵀ
        tripleBlock(lx[k], ly[k], b, blockB);
        // (Bₐᵀ B_b)[r][c] = Σ_q Bₐ[q][r] · B_b[q][c]
        for (let r = 0; r < 2; r++) {
          for (let c = 0; c < 2; c++) {
            const v = blockA[r] * blockB[c] + blockA[2 + r] * blockB[2 + c];
            const row = fa * 2 + r;
            const col = fb * 2 + c;
            if (fa === fb && col > row) continue;
            addToBand(mat, row, col, v);
          }
        }
      }
    }
  }
  if (!factorBand(mat)) throw new Error('rigidity: step-1 matrix is not definite');
  return mat;
}

function buildStep2(seg: RigidSegment): BandMatrix {
  const { m, free, freeCount } = seg;
  const mat = createBandMatrix(freeCount, 1);
  for (let f = 0; f < freeCount; f++) addToBand(mat, f, f, EPSILON);
  for (let k = 0; k < m - 1; k++) {
    const fa = free[k];
    const fb = free[k + 1];
    if (fa >= 0) addToBand(mat, fa, fa, 1);
    if (fb >= 0) addToBand(mat, fb, fb, 1);
    if (fa >= 0 && fb >= 0) addToBand(mat, fb, fa, -1);
  }
  if (!factorBand(mat)) throw new Error('rigidity: step-2 matrix is not definite');
  return mat;
}

/**
 * Apply the constraint to the segment's samples starting at `start` in `xy`, in
 * place: the run moves toward one rigid placement of its drawn shape by `strength`
 * (0..1); anchored samples stay. Allocates nothing.
 */
export function solveRigidSegment(
  seg: RigidSegment,
  xy: Float64Array,
  start: number,
  strength: number,
): void {
  if (seg.m < 2 || !(strength > 0)) return;
  if (strength > 1) strength = 1;
  if (seg.freeCount > 0) solveArap(seg, xy, start, strength);
  fitRigid(seg, xy, start, strength);
}

/** Step 1 of the comment above: the paper's ARAP, blended in xy by `strength`. */
function solveArap(seg: RigidSegment, xy: Float64Array, start: number, strength: number): void {
  const { m, free, lx, ly, v, rhs1, rhsX, rhsY, t, restLength, restEdge } = seg;
  if (!seg.step1 || !seg.step2) return;
  for (let k = 0; k < m * 2; k++) v[k] = xy[start * 2 + k];

  // Step 1: similarity. RHS = ε·v_now − Σ Bₐᵀ·B_c·v_c over control vertices c.
  for (let k = 0; k < m; k++) {
    const f = free[k];
    if (f < 0) continue;
    rhs1[f * 2] = EPSILON * v[k * 2];
    rhs1[f * 2 + 1] = EPSILON * v[k * 2 + 1];
  }
  for (let k = 1; k < m - 1; k++) {
    for (let a = 0; a < 3; a++) {
      const fa = free[k - 1 + a];
      if (fa < 0) continue;
      tripleBlock(lx[k], ly[k], a, blockA);
      for (let b = 0; b < 3; b++) {
        const c = k - 1 + b;
        if (free[c] >= 0) continue;
        tripleBlock(lx[k], ly[k], b, blockB);
        const cx = v[c * 2];
        const cy = v[c * 2 + 1];
        // Bₐᵀ (B_c v_c)
        const bx = blockB[0] * cx + blockB[1] * cy;
        const by = blockB[2] * cx + blockB[3] * cy;
        rhs1[fa * 2] -= blockA[0] * bx + blockA[2] * by;
        rhs1[fa * 2 + 1] -= blockA[1] * bx + blockA[3] * by;
      }
    }
  }
  solveBand(seg.step1, rhs1);
  // v1: controls as they are, free samples from step 1.
  for (let k = 0; k < m; k++) {
    const f = free[k];
    if (f >= 0) {
      v[k * 2] = rhs1[f * 2];
      v[k * 2 + 1] = rhs1[f * 2 + 1];
    }
  }

  // Step 2: each edge of v1 rescaled to its rest length.
  for (let k = 0; k < m - 1; k++) {
    let ex = v[k * 2 + 2] - v[k * 2];
    let ey = v[k * 2 + 3] - v[k * 2 + 1];
    const len = length(ex, ey);
    if (len > 1e-12) {
      ex *= restLength[k] / len;
      ey *= restLength[k] / len;
    } else {
      ex = restEdge[k * 2];
      ey = restEdge[k * 2 + 1];
    }
    t[k * 2] = ex;
    t[k * 2 + 1] = ey;
  }
  for (let k = 0; k < m; k++) {
    const f = free[k];
    if (f < 0) continue;
    rhsX[f] = EPSILON * xy[(start + k) * 2];
    rhsY[f] = EPSILON * xy[(start + k) * 2 + 1];
  }
  for (let k = 0; k < m - 1; k++) {
    const fa = free[k];
    const fb = free[k + 1];
    if (fb >= 0) {
      rhsX[fb] += t[k * 2] + (fa < 0 ? v[k * 2] : 0);
      rhsY[fb] += t[k * 2 + 1] + (fa < 0 ? v[k * 2 + 1] : 0);
    }
    if (fa >= 0) {
      rhsX[fa] += -t[k * 2] + (fb < 0 ? v[k * 2 + 2] : 0);
      rhsY[fa] += -t[k * 2 + 1] + (fb < 0 ? v[k * 2 + 3] : 0);
    }
  }
  solveBand(seg.step2, rhsX);
  solveBand(seg.step2, rhsY);

  for (let k = 0; k < m; k++) {
    const f = free[k];
    if (f < 0) continue;
    const i = (start + k) * 2;
    xy[i] += (rhsX[f] - xy[i]) * strength;
    xy[i + 1] += (rhsY[f] - xy[i + 1]) * strength;
  }
}

/**
 * Step 2 of the comment above: the rigid motion g of the drawn run that fits its
 * samples in xy best (Procrustes, about the anchors if any), and every sample that is
 * not anchored moved toward g(p) by `strength`.
 */
function fitRigid(seg: RigidSegment, xy: Float64Array, start: number, strength: number): void {
  const { m, restC, anchored, anchoredCount, anchorsTurn } = seg;
  const o = start * 2;
  // f̄: the anchored samples' centroid, or all samples'.
  let fx = 0;
  let fy = 0;
  for (let k = 0; k < m; k++) {
    if (anchoredCount > 0 && !anchored[k]) continue;
    fx += xy[o + k * 2];
    fy += xy[o + k * 2 + 1];
  }
  fx /= anchoredCount > 0 ? anchoredCount : m;
  fy /= anchoredCount > 0 ? anchoredCount : m;
  // c = Σ conj(p − p̄)·(f − f̄), over the anchored samples if they fix the turn.
  let ca = 0;
  let cb = 0;
  for (let k = 0; k < m; k++) {
    if (anchorsTurn && !anchored[k]) continue;
    const px = restC[k * 2];
    const py = restC[k * 2 + 1];
    const qx = xy[o + k * 2] - fx;
    const qy = xy[o + k * 2 + 1] - fy;
    ca += px * qx + py * qy;
    cb += px * qy - py * qx;
  }
  const len = length(ca, cb);
  const ok = len > 0 && len < Infinity;
  const ra = ok ? ca / len : 1;
  const rb = ok ? cb / len : 0;
  for (let k = 0; k < m; k++) {
    if (anchored[k]) continue;
    const px = restC[k * 2];
    const py = restC[k * 2 + 1];
    const gx = fx + ra * px - rb * py;
    const gy = fy + rb * px + ra * py;
    // Non-finite input (near overflow) is left as it is.
    if (!Number.isFinite(gx) || !Number.isFinite(gy)) continue;
    const i = o + k * 2;
    // At full strength, g itself (f + (g − f)·1 could be off by an ulp).
    xy[i] = strength === 1 ? gx : xy[i] + (gx - xy[i]) * strength;
    xy[i + 1] = strength === 1 ? gy : xy[i + 1] + (gy - xy[i + 1]) * strength;
  }
}
