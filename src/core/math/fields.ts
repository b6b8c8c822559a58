/**
 * The normalized local velocity fields f(q) of the flow particles (paper, "Different
 * Flow Particles"). Each is defined on the unit disk in the particle's local frame,
 * where +y is the particle's direction of travel; outside r ≤ 1 a field is zero.
 * Each function writes f(x, y) into `out` and returns nothing, so the influence loop
 * allocates nothing.
 */

export interface Vec {
  x: number;
  y: number;
}

/** f_wind = (1 − r)·[0, 1]: along the travel direction, fading outward. */
export function windField(x: number, y: number, out: Vec): void {
  const r = Math.sqrt(x * x + y * y);
  out.x = 0;
  out.y = r < 1 ? 1 - r : 0;
}

/**
 * f_swirl = (−1)^ν · (1 − r)/r · [y, −x], and 0 at the origin.
 * The paper's frame has y up; ours has y down, so [y, −x] turns counter-clockwise on
 * screen. `clockwise` (ν = 1) flips it so it turns clockwise as seen on screen.
 * Magnitude (1 − r): continuous at the rim and divergence-free (a rotation with a
 * radial profile has no divergence).
 */
export function swirlField(x: number, y: number, clockwise: boolean, out: Vec): void {
  const r = Math.sqrt(x * x + y * y);
  if (r >= 1 || r === 0) {
    out.x = 0;
    out.y = 0;
    return;
  }
  const k = ((clockwise ? -1 : 1) * (1 - r)) / r;
  out.x = k * y;
  out.y = -k * x;
}

/**
 * f_smoke = Φ(r)·[0, 1] with Φ = (∇∇ᵀ − ∇²I)·e^{−r²}, i.e. [4xy, 2 − 4x²]·e^{−r²}.
 *
 * That field is the curl of the stream function ψ = ∂ₓe^{−r²} = −2x·e^{−r²}, which is
 * why it is divergence-free; but cut at r = 1 it jumps (e^{−1} ≈ 0.37 there), and the
 * jump makes samples twitch as a particle passes. We window the stream function,
 * ψ_w = ψ·(1 − r²)², and take its curl, so the field stays exactly divergence-free,
 * goes smoothly to 0 at the rim, and equals the paper's at the centre ([0, 2]):
 *   u =  ∂ψ_w/∂y = 4xy·g·(1 − r²)(3 − r²)
 *   v = −∂ψ_w/∂x = 2g·(1 − r²)·[(1 − r²)(1 − 2x²) − 4x²],   g = e^{−r²}
 */
export function smokeField(x: number, y: number, out: Vec): void {
  const r2 = x * x + y * y;
  if (r2 >= 1) {
    out.x = 0;
    out.y = 0;
    return;
  }
  const g = Math.exp(-r2);
  const w = 1 - r2;
  out.x = 4 * x * y * g * w * (3 - r2);
  out.y = 2 * g * w * (w * (1 - 2 * x * x) - 4 * x * x);
}

/** The paper's smoke field without the window, for comparison in tests. */
export function smokeFieldUnwindowed(x: number, y: number, out: Vec): void {
  const g = Math.exp(-(x * x + y * y));
  out.x = 4 * x * y * g;
  out.y = (2 - 4 * x * x) * g;
}

/**
 * Bilinear lookup in a custom particle's n×n grid over [−1, 1]², nodes at
 * x = −1 + 2i/(n − 1), y = −1 + 2j/(n − 1); `grid` holds [vx, vy] per node,
 * row-major, row j = 0 at local y = −1 (the back of the particle). Zero outside
 * the unit disk, as for the procedural fields.
 */
export function gridField(
  grid: ArrayLike<number>,
  n: number,
  x: number,
  y: number,
  out: Vec,
): void {
  if (x * x + y * y >= 1) {
    out.x = 0;
    out.y = 0;
    return;
  }
  const gx = ((x + 1) * (n - 1)) / 2;
  const gy = ((y + 1) * (n - 1)) / 2;
  const i = Math.min(n - 2, Math.max(0, Math.floor(gx)));
  const j = Math.min(n - 2, Math.max(0, Math.floor(gy)));
  const tx = gx - i;
  const ty = gy - j;
  const a = (j * n + i) * 2;
  const b = a + 2;
  const c = a + 2 * n;
  const d = c + 2;
  const w00 = (1 - tx) * (1 - ty);
  const w10 = tx * (1 - ty);
  const w01 = (1 - tx) * ty;
  const w11 = tx * ty;
  out.x = w00 * grid[a] + w10 * grid[b] + w01 * grid[c] + w11 * grid[d];
  out.y = w00 * grid[a + 1] + w10 * grid[b + 1] + w01 * grid[c + 1] + w11 * grid[d + 1];
}
