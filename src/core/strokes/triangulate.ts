import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import earcut from 'earcut';
import { isSimplePolygon } from '../math/isSimplePolygon.ts';

/**
 * Triangulate the region inside a stroke's outline (its first n samples, in order,
 * closed implicitly, then `interior` vertices inside it): a constrained Delaunay
 * triangulation of the samples (Delaunator, then
 * Constrainautor forces every outline edge in), keeping the triangles an odd number
 * of outline edges away from the outside (even–odd rule, by a flood fill across the
 * triangle graph). Constrainautor needs outline edges that do not cross (a fold or
 * a crossing makes it throw or even loop), so a self-intersecting or degenerate
 * outline goes to earcut instead, which tolerates such input.
 * Writes triangles to `out`; returns their count.
 */
export function triangulateOutline(
  xy: Float64Array,
  n: number,
  out: Uint32Array,
  interior = 0,
): number {
  if (n < 3) return 0;
  const coords = snapped(xy, n + interior);
  if (!isSimplePolygon(coords, n)) return earcutFallback(coords.subarray(0, n * 2), n, out);
  try {
    return constrainedDelaunay(coords, n, out);
  } catch {
    return earcutFallback(coords.subarray(0, n * 2), n, out);
  }
}

/** The grid coordinates are snapped to before triangulating: 2⁻³⁰ px, exact in binary. */
const SNAP = 2 ** 30;
let scratch = new Float64Array(0);

/**
 * The outline's coordinates on a grid of 2⁻³⁰ px (a billionth of a pixel: nothing the
 * triangles' shape could show). Coordinates within a few hundred orders of magnitude
 * of zero (1e-100, which a random document once held) sent Constrainautor's edge
 * flipping into an endless loop; on the grid they are 0.
 */
function snapped(xy: Float64Array, n: number): Float64Array {
  if (scratch.length < n * 2) scratch = new Float64Array(n * 2);
  for (let i = 0; i < n * 2; i++) scratch[i] = Math.round(xy[i] * SNAP) / SNAP;
  return scratch.subarray(0, n * 2);
}

function constrainedDelaunay(coords: Float64Array, n: number, out: Uint32Array): number {
  const del = new Delaunator(coords);
  if (del.triangles.length === 0) return 0; // collinear
  const con = new Constrainautor(del);
  for (let i = 0; i < n; i++) con.constrainOne(i, (i + 1) % n);
  const tris = del.triangles;
  const half = del.halfedges;
  const nt = tris.length / 3;
  // Parity of outline crossings from the outside: −1 = not reached yet.
  const parity = new Int8Array(nt).fill(-1);
  const queue = new Int32Array(nt);
  let head = 0;
  let tail = 0;
  for (let e = 0; e < tris.length; e++) {
    if (half[e] !== -1) continue;
    const t = (e / 3) | 0;
    if (parity[t] !== -1) continue;
    parity[t] = con.isConstrained(e) ? 1 : 0;
    queue[tail++] = t;
  }
  while (head < tail) {
    const t = queue[head++];
    for (let k = 0; k < 3; k++) {
      const e = t * 3 + k;
      const o = half[e];
      if (o === -1) continue;
      const u = (o / 3) | 0;
      if (parity[u] !== -1) continue;
      parity[u] = parity[t] ^ (con.isConstrained(e) ? 1 : 0);
      queue[tail++] = u;
    }
  }
  let count = 0;
  const room = Math.floor(out.length / 3);
  for (let t = 0; t < nt && count < room; t++) {
    if (parity[t] !== 1) continue;
    out[count * 3] = tris[t * 3];
    out[count * 3 + 1] = tris[t * 3 + 1];
    out[count * 3 + 2] = tris[t * 3 + 2];
    count++;
  }
  return count;
}

function earcutFallback(coords: Float64Array, n: number, out: Uint32Array): number {
  const tri = earcut(coords);
  const count = Math.min(tri.length / 3, Math.floor(out.length / 3));
  for (let k = 0; k < count * 3; k++) out[k] = tri[k];
  return count;
}
