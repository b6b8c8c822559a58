/**
 * Pressure projection of a custom particle's velocity grid (paper: "the velocity
 * field can be made divergence-free via the projection operation" [Stam 1999]).
 *
 * The grid is collocated: n×n nodes over [−1, 1]², spacing h = 2/(n − 1), values
 * [vx, vy] per node, row-major (see gridField). Divergence is measured with central
 * differences D, velocities beyond the grid being 0. The projection is the nearest
 * field (least squares) with D u′ = 0:
 *     u′ = u − Dᵀλ,  where (D Dᵀ) λ = D u,
 * solved by conjugate gradients (D Dᵀ is symmetric positive semi-definite and D u lies
 * in its range, so CG converges). Using Dᵀ rather than a separately discretized
 * gradient makes D u′ vanish to solver precision, not just to truncation error.
 */

/** D u: the central-difference divergence at every node (length n·n). */
export function gridDivergence(field: ArrayLike<number>, n: number): Float64Array {
  const out = new Float64Array(n * n);
  applyD(field, n, out);
  return out;
}

/** √(Σ div²): one number to compare before and after. */
export function divergenceNorm(field: ArrayLike<number>, n: number): number {
  const d = gridDivergence(field, n);
  let s = 0;
  for (let k = 0; k < d.length; k++) s += d[k] * d[k];
  return Math.sqrt(s);
}

export interface ProjectionOptions {
  /** Stop when ‖D u′‖ ≤ tolerance · ‖D u‖. */
  tolerance?: number;
  maxIterations?: number;
}

/** The divergence-free projection of `field`; the input is left unchanged. */
export function projectDivergenceFree(
  field: ArrayLike<number>,
  n: number,
  options: ProjectionOptions = {},
): Float64Array {
  const { tolerance = 1e-9, maxIterations = 4 * n * n } = options;
  const m = n * n;
  const u = Float64Array.from(field as ArrayLike<number>);
  const b = new Float64Array(m);
  applyD(u, n, b);
  const lambda = new Float64Array(m);
  const r = Float64Array.from(b); // residual b − Aλ with λ = 0
  const p = Float64Array.from(r);
  const ap = new Float64Array(m);
  const tmp = new Float64Array(2 * m);
  let rr = dot(r, r);
  const stop = tolerance * tolerance * rr;
  for (let it = 0; it < maxIterations && rr > stop && rr > 0; it++) {
    applyDt(p, n, tmp);
    applyD(tmp, n, ap);
    const pap = dot(p, ap);
    if (!(pap > 0)) break;
    const alpha = rr / pap;
    for (let k = 0; k < m; k++) {
      lambda[k] += alpha * p[k];
      r[k] -= alpha * ap[k];
    }
    const rrNew = dot(r, r);
    const beta = rrNew / rr;
    rr = rrNew;
    for (let k = 0; k < m; k++) p[k] = r[k] + beta * p[k];
  }
  applyDt(lambda, n, tmp);
  for (let k = 0; k < 2 * m; k++) u[k] -= tmp[k];
  return u;
}

function dot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let k = 0; k < a.length; k++) s += a[k] * b[k];
  return s;
}

/** out = D u (length n·n). */
function applyD(u: ArrayLike<number>, n: number, out: Float64Array): void {
  const k = (n - 1) / 4; // 1 / (2h) with h = 2 / (n − 1)
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const right = i + 1 < n ? u[(j * n + i + 1) * 2] : 0;
      const left = i > 0 ? u[(j * n + i - 1) * 2] : 0;
      const up = j + 1 < n ? u[((j + 1) * n + i) * 2 + 1] : 0;
      const down = j > 0 ? u[((j - 1) * n + i) * 2 + 1] : 0;
      out[j * n + i] = k * (right - left + up - down);
    }
  }
}

/** out = Dᵀ λ (length 2·n·n): the adjoint of applyD. */
function applyDt(lambda: ArrayLike<number>, n: number, out: Float64Array): void {
  const k = (n - 1) / 4;
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      // u(i, j) enters div(i − 1, j) with +k and div(i + 1, j) with −k; likewise v in j.
      const west = i > 0 ? lambda[j * n + i - 1] : 0;
      const east = i + 1 < n ? lambda[j * n + i + 1] : 0;
      const south = j > 0 ? lambda[(j - 1) * n + i] : 0;
      const north = j + 1 < n ? lambda[(j + 1) * n + i] : 0;
      out[(j * n + i) * 2] = k * (west - east);
      out[(j * n + i) * 2 + 1] = k * (south - north);
    }
  }
}
