/**
 * Cholesky factorization A = L·Lᵀ of a symmetric positive definite matrix, or
 * A = L·L* of a Hermitian one, stored by its envelope (skyline): row r keeps columns
 * first[r] … r, the diagonal last, with first[r] its leftmost non-zero. L has the same
 * envelope as A (fill-in never leaves it), so the factor overwrites A in place.
 *
 * Why not bandedCholesky.ts: a mesh's rows in reverse Cuthill–McKee order have
 * widths from a few to the bandwidth (the envelope is ~¾ of the band), and the band's
 * back substitution reads by columns, a stride of a whole row per entry. Here every
 * inner loop runs along one row, contiguous: factorization and forward substitution
 * as dot products, back substitution as row updates (x_r = b_r / L_rr; b_k −= L_rk·x_r).
 * The Hermitian form is for 2D problems whose 2×2 blocks are all a·I + b·R (R the 90°
 * rotation), i.e. complex numbers: half the storage and loads of the real 2n × 2n.
 * On meshRigidity's matrices a Hermitian envelope solves fastest of the three forms
 * (bench/NOTES.md has the figures).
 */
export interface EnvelopeMatrix {
  n: number;
  /** Complex entries (re, im interleaved in values), factorized as L·L*. */
  complex: boolean;
  /** Leftmost stored column of each row. */
  first: Int32Array;
  /** Offset of row r's first stored entry in values; rowStart[n] = values.length. */
  rowStart: Int32Array;
  values: Float64Array;
  /** 1 / L_rr after factorization: the solves multiply (a division per row is slow). */
  inverseDiagonal: Float64Array;
}

/** An all-zero matrix with the given envelope (first[r] ≤ r), real or complex. */
export function createEnvelopeMatrix(first: Int32Array, complex = false): EnvelopeMatrix {
  const n = first.length;
  const rowStart = new Int32Array(n + 1);
  for (let r = 0; r < n; r++) rowStart[r + 1] = rowStart[r] + (r - first[r] + 1);
  const values = new Float64Array(rowStart[n] * (complex ? 2 : 1));
  return { n, complex, first, rowStart, values, inverseDiagonal: new Float64Array(n) };
}

/**
 * A[r][c] += re (+ i·im if complex), for c ≤ r (the upper half is implied: A[c][r] is
 * the conjugate); (r, c) must be in the envelope. A diagonal entry must be real.
 */
export function addToEnvelope(m: EnvelopeMatrix, r: number, c: number, re: number, im = 0): void {
  if (c > r || c < m.first[r]) throw new Error(`entry (${r}, ${c}) outside the lower envelope`);
  const at = m.rowStart[r] + (c - m.first[r]);
  if (m.complex) {
    m.values[at * 2] += re;
    m.values[at * 2 + 1] += im;
  } else {
    m.values[at] += re;
  }
}

/** Factor in place; returns false if the matrix is not positive definite. */
export function factorEnvelope(m: EnvelopeMatrix): boolean {
  if (m.complex) return factorHermitian(m);
  const { n, first, rowStart, values } = m;
  for (let r = 0; r < n; r++) {
    const fr = first[r];
    const or = rowStart[r] - fr; // values[or + c] is L[r][c]
    for (let c = fr; c < r; c++) {
      const oc = rowStart[c] - first[c];
      let sum = values[or + c];
      for (let k = Math.max(fr, first[c]); k < c; k++) sum -= values[or + k] * values[oc + k];
      values[or + c] = sum / values[oc + c];
    }
    let sum = values[or + r];
    for (let k = fr; k < r; k++) sum -= values[or + k] * values[or + k];
    if (!(sum > 0)) return false;
    values[or + r] = Math.sqrt(sum);
    m.inverseDiagonal[r] = 1 / values[or + r];
  }
  return true;
}

/**
 * A = L·L*: L_rc = (A_rc − Σₖ L_rk·conj(L_ck)) / L_cc, L_rr = √(A_rr − Σₖ |L_rk|²),
 * real and positive. Entry k of row r is at values[2·(o_r + k)], o_r = rowStart[r] − first[r].
 */
function factorHermitian(m: EnvelopeMatrix): boolean {
  const { n, first, rowStart, values } = m;
  for (let r = 0; r < n; r++) {
    const fr = first[r];
    const or = (rowStart[r] - fr) * 2;
    for (let c = fr; c < r; c++) {
      const oc = (rowStart[c] - first[c]) * 2;
      let re = values[or + c * 2];
      let im = values[or + c * 2 + 1];
      for (let k = Math.max(fr, first[c]); k < c; k++) {
        const ar = values[or + k * 2];
        const ai = values[or + k * 2 + 1];
        const br = values[oc + k * 2];
        const bi = values[oc + k * 2 + 1];
        // (ar + i·ai)·(br − i·bi)
        re -= ar * br + ai * bi;
        im -= ai * br - ar * bi;
      }
      const d = values[oc + c * 2];
      values[or + c * 2] = re / d;
      values[or + c * 2 + 1] = im / d;
    }
    let sum = values[or + r * 2];
    for (let k = fr; k < r; k++) {
      const ar = values[or + k * 2];
      const ai = values[or + k * 2 + 1];
      sum -= ar * ar + ai * ai;
    }
    if (!(sum > 0)) return false;
    values[or + r * 2] = Math.sqrt(sum);
    values[or + r * 2 + 1] = 0;
    m.inverseDiagonal[r] = 1 / values[or + r * 2];
  }
  return true;
}

/**
 * Solve A·z = b in place (b becomes z), b holding n pairs [x0, y0, x1, y1, …]: for a
 * complex matrix, z = x + i·y; for a real one, the two right-hand sides x and y at once
 * (one pass over L for both).
 */
export function solveEnvelopePairs(m: EnvelopeMatrix, b: Float64Array): void {
  const { n, first, rowStart, values, complex, inverseDiagonal } = m;
  // j walks row r's stored entries, k the matching pairs of b; the diagonal is last.
  if (complex) {
    for (let r = 0; r < n; r++) {
      let j = rowStart[r] * 2;
      let re = b[r * 2];
      let im = b[r * 2 + 1];
      for (let k = first[r] * 2; k < r * 2; k += 2, j += 2) {
        const lr = values[j];
        const li = values[j + 1];
        re -= lr * b[k] - li * b[k + 1];
        im -= lr * b[k + 1] + li * b[k];
      }
      b[r * 2] = re * inverseDiagonal[r];
      b[r * 2 + 1] = im * inverseDiagonal[r];
    }
    for (let r = n - 1; r >= 0; r--) {
      let j = rowStart[r] * 2;
      const xr = b[r * 2] * inverseDiagonal[r];
      const xi = b[r * 2 + 1] * inverseDiagonal[r];
      b[r * 2] = xr;
      b[r * 2 + 1] = xi;
      for (let k = first[r] * 2; k < r * 2; k += 2, j += 2) {
        // b_k −= conj(L_rk)·x_r
        const lr = values[j];
        const li = values[j + 1];
        b[k] -= lr * xr + li * xi;
        b[k + 1] -= lr * xi - li * xr;
      }
    }
    return;
  }
  for (let r = 0; r < n; r++) {
    let j = rowStart[r];
    let sx = b[r * 2];
    let sy = b[r * 2 + 1];
    for (let k = first[r] * 2; k < r * 2; k += 2, j++) {
      const l = values[j];
      sx -= l * b[k];
      sy -= l * b[k + 1];
    }
    b[r * 2] = sx * inverseDiagonal[r];
    b[r * 2 + 1] = sy * inverseDiagonal[r];
  }
  for (let r = n - 1; r >= 0; r--) {
    let j = rowStart[r];
    const x = b[r * 2] * inverseDiagonal[r];
    const y = b[r * 2 + 1] * inverseDiagonal[r];
    b[r * 2] = x;
    b[r * 2 + 1] = y;
    for (let k = first[r] * 2; k < r * 2; k += 2, j++) {
      const l = values[j];
      b[k] -= l * x;
      b[k + 1] -= l * y;
    }
  }
}

/** Solve L·Lᵀ x = b in place (b becomes x), for a real matrix. */
export function solveEnvelope(m: EnvelopeMatrix, b: Float64Array): void {
  if (m.complex) throw new Error('solveEnvelope: complex matrix, use solveEnvelopePairs');
  const { n, first, rowStart, values } = m;
  for (let r = 0; r < n; r++) {
    const or = rowStart[r] - first[r];
    let sum = b[r];
    for (let k = first[r]; k < r; k++) sum -= values[or + k] * b[k];
    b[r] = sum / values[or + r];
  }
  for (let r = n - 1; r >= 0; r--) {
    const or = rowStart[r] - first[r];
    const x = b[r] / values[or + r];
    b[r] = x;
    for (let k = first[r]; k < r; k++) b[k] -= values[or + k] * x;
  }
}
