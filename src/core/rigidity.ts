import {
  addToBand,
  createBandMatrix,
  factorBand,
  solveBand,
  type BandMatrix,
} from './bandedCholesky.ts';
import { length } from './length.ts';

/**
 * The rigidity constraint: as-rigid-as-possible deformation (Igarashi, Moscovich and
 * Hughes 2005) of one rigid segment of a stroke.
 *
 * Control points are the segment's ends, its anchored samples, and its sharp turns
 * (more than SHARP_TURN_DEGREES between adjacent edges in the drawn shape). After
 * the flow particles have moved every sample, the free samples are placed where the
 * controls' new positions say the drawn shape should be, in Igarashi's two steps,
 * with a polyline's triples (i − 1, i, i + 1) standing in for a mesh's triangles:
 *
 * 1. Similarity. In the rest shape, sample i sits at local coordinates (xᵢ, yᵢ) of the
 *    frame of its neighbours: pᵢ = pᵢ₋₁ + xᵢ·e + yᵢ·R·e, e = pᵢ₊₁ − pᵢ₋₁, R the 90°
 *    rotation. Minimizing Σᵢ ‖vᵢ − vᵢ₋₁ − xᵢ·e′ − yᵢ·R·e′‖² over the free v (e′ from v)
 *    keeps every triple similar to its rest shape. Quadratic in v: a fixed matrix.
 * 2. Scale. Each edge of the step-1 result is rescaled to its rest length, tₖ, and
 *    Σₖ ‖vₖ₊₁ − vₖ − tₖ‖² is minimized over the free v: again a fixed matrix.
 *
 * Both matrices depend only on the rest shape and on which samples are controls, so
 * each is factorized once, when the segment is made (banded Cholesky, unknowns in
 * stroke order), and every step costs two banded solves. A tiny pull ε toward the
 * flow-moved positions keeps the systems definite whatever the controls.
 * The result is blended with the flow-moved positions by the rigidity strength.
 */
export const SHARP_TURN_DEGREES = 40;
const EPSILON = 1e-9;

export interface RigidSegment {
  /** Number of samples; the segment keeps them (resampling leaves rigid runs alone). */
  m: number;
  /** Free-unknown index per sample, or −1 for a control. */
  free: Int32Array;
  freeCount: number;
  /** Local coordinates (xᵢ, yᵢ) of each interior sample in its triple. */
  lx: Float64Array;
  ly: Float64Array;
  restLength: Float64Array;
  restEdge: Float64Array;
  step1: BandMatrix | null;
  step2: BandMatrix | null;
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
  const seg: RigidSegment = {
    m,
    free,
    freeCount,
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
 * place: free samples move toward the as-rigid-as-possible shape by `strength` (0..1).
 */
export function solveRigidSegment(
  seg: RigidSegment,
  xy: Float64Array,
  start: number,
  strength: number,
): void {
  const { m, free, freeCount, lx, ly, v, rhs1, rhsX, rhsY, t, restLength, restEdge } = seg;
  if (freeCount === 0 || strength <= 0 || !seg.step1 || !seg.step2) return;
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
