/**
 * Cholesky factorization A = L·Lᵀ of a symmetric positive definite band matrix,
 * stored as its lower band: entry (r, c) with r − bw ≤ c ≤ r at band[r·(bw + 1) + (r − c)].
 * Cost O(n·bw²) to factor and O(n·bw) to solve, which is why the rigidity solver
 * orders its unknowns along the stroke: its matrices are then narrow bands.
 */
export interface BandMatrix {
  n: number;
  bw: number;
  band: Float64Array;
}

export function createBandMatrix(n: number, bw: number): BandMatrix {
  return { n, bw, band: new Float64Array(n * (bw + 1)) };
}

/** A[r][c] += value, for |r − c| ≤ bw (the upper half is implied). */
export function addToBand(m: BandMatrix, r: number, c: number, value: number): void {
  if (c > r) [r, c] = [c, r];
  if (r - c > m.bw) throw new Error(`entry (${r}, ${c}) outside the band ${m.bw}`);
  m.band[r * (m.bw + 1) + (r - c)] += value;
}

/** Factor in place; returns false if the matrix is not positive definite. */
export function factorBand(m: BandMatrix): boolean {
  const { n, bw, band } = m;
  const w = bw + 1;
  for (let r = 0; r < n; r++) {
    const c0 = Math.max(0, r - bw);
    for (let c = c0; c <= r; c++) {
      let sum = band[r * w + (r - c)];
      const k0 = Math.max(c0, c - bw);
      for (let k = k0; k < c; k++) sum -= band[r * w + (r - k)] * band[c * w + (c - k)];
      if (c === r) {
        if (!(sum > 0)) return false;
        band[r * w] = Math.sqrt(sum);
      } else {
        band[r * w + (r - c)] = sum / band[c * w];
      }
    }
  }
  return true;
}

/** Solve L·Lᵀ x = b in place (b becomes x). */
export function solveBand(m: BandMatrix, b: Float64Array): void {
  const { n, bw, band } = m;
  const w = bw + 1;
  for (let r = 0; r < n; r++) {
    let sum = b[r];
    for (let k = Math.max(0, r - bw); k < r; k++) sum -= band[r * w + (r - k)] * b[k];
    b[r] = sum / band[r * w];
  }
  for (let r = n - 1; r >= 0; r--) {
    let sum = b[r];
    for (let k = r + 1; k <= Math.min(n - 1, r + bw); k++) sum -= band[k * w + (k - r)] * b[k];
    b[r] = sum / band[r * w];
  }
}
