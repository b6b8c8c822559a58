import type { StrokeState } from './strokeState.ts';
import type { Vec } from '../math/fields.ts';

/**
 * Rigid bodies (an extension beyond the paper, whose method "does not support (near)
 * rigid object animations"): a stroke with `rigidBody` keeps its drawn shape exactly,
 * and the flow moves and turns it as a whole, like a leaf on water.
 *
 * After the flow, the elastic pull and the anchors have moved the vertices to fₖ,
 * they are replaced by the rigid motion g(z) = f̄ + ρ·(z − p̄) of the drawn ones pₖ
 * (the `home` positions: a line's samples, a mesh's outline and interior) that fits
 * fₖ best in least squares, all vertices weighing the same. With complex numbers
 * (x + iy), minimising Σ |f̄ + ρ·(pₖ − p̄) − fₖ|² over translations and unit ρ gives
 *   p̄, f̄ the centroids,  c = Σ conj(pₖ − p̄)·(fₖ − f̄),  ρ = c / |c|
 * (2D Kabsch: the rotation's angle is arg c; no scale, no reflection). ρ = 1 if c = 0.
 *
 * Pinned by one anchored vertex a (a lantern on its string): the translation is fixed
 * by it, p̄ = pₐ and f̄ = fₐ (the anchor stage put fₐ at its anchored place), and only
 * the turn about it is fitted, by the same formula. Two or more anchored vertices fix
 * both, so the body stays where it is anchored, moving only with the layer.
 *
 * Each frame starts again from the drawn shape, so no error accumulates: pairwise
 * distances hold to rounding however long it runs. The velocity stage measures the
 * fitted motion, so a swinging layer's momentum carries the body too.
 */
export function fitRigidBody(st: StrokeState, offset: Vec): void {
  const { xy, home, anchored } = st.s;
  const n = st.vertexCount;
  if (n === 0) return;
  if (st.anchoredCount >= 2) return placeDrawn(st, offset);
  let px = 0;
  let py = 0;
  let fx = 0;
  let fy = 0;
  if (st.anchoredCount === 1) {
    let a = 0;
    while (a < n - 1 && !anchored[a]) a++;
    px = home[a * 2];
    py = home[a * 2 + 1];
    fx = xy[a * 2];
    fy = xy[a * 2 + 1];
  } else {
    for (let i = 0; i < n; i++) {
      px += home[i * 2];
      py += home[i * 2 + 1];
      fx += xy[i * 2];
      fy += xy[i * 2 + 1];
    }
    px /= n;
    py /= n;
    fx /= n;
    fy /= n;
  }
  let cr = 0;
  let ci = 0;
  for (let i = 0; i < n; i++) {
    const ax = home[i * 2] - px;
    const ay = home[i * 2 + 1] - py;
    const bx = xy[i * 2] - fx;
    const by = xy[i * 2 + 1] - fy;
    cr += ax * bx + ay * by;
    ci += ax * by - ay * bx;
  }
  // A flow that made a vertex NaN or infinite: the body goes back to its drawn place.
  if (!Number.isFinite(fx + fy + cr + ci)) return placeDrawn(st, offset);
  const m = Math.hypot(cr, ci);
  const rr = m > 0 ? cr / m : 1;
  const ri = m > 0 ? ci / m : 0;
  for (let i = 0; i < n; i++) {
    const ax = home[i * 2] - px;
    const ay = home[i * 2 + 1] - py;
    xy[i * 2] = fx + rr * ax - ri * ay;
    xy[i * 2 + 1] = fy + ri * ax + rr * ay;
  }
}

/** Every vertex at its drawn place, moved with the layer. */
function placeDrawn(st: StrokeState, offset: Vec): void {
  const { xy, home } = st.s;
  for (let i = 0; i < st.vertexCount; i++) {
    xy[i * 2] = home[i * 2] + offset.x;
    xy[i * 2 + 1] = home[i * 2 + 1] + offset.y;
  }
}
