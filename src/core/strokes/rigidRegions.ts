import { length } from '../math/length.ts';

/**
 * Rigidity painted on a mesh (a filled or textured stroke): the parts of the mesh
 * under the painted ranges of its outline keep their drawn form, each as one piece,
 * while the rest of the mesh moves freely.
 *
 * Which vertices. The artist paints arc-length ranges of the outline (`stroke.rigid`);
 * the interior has no paint of its own, so each interior vertex goes with the outline
 * sample nearest to it in the rest shape: a painted run claims the part of the shape
 * that lies closer to it than to any other part of the outline (its cells of the
 * outline's Voronoi diagram, cut off where they meet the other sides' at the medial
 * axis). Painting a flag's pole side and a quarter of its top and bottom makes its
 * pole-side quarter rigid; painting its top edge, the strip above the line where it is
 * as near the top as the other sides. A region is a connected piece (through mesh
 * edges) of those vertices, so two painted runs far apart hold two pieces.
 *
 * How. Each region is placed by shape matching (Müller et al. 2005): the rigid motion
 * g(z) = f̄ + ρ·(z − p̄) of its rest vertices pₖ that fits the flow-moved ones fₖ best,
 * with complex numbers (x + iy),
 *   p̄, f̄ the centroids,  ρ = c / |c|,  c = Σ conj(pₖ − p̄)·(fₖ − f̄)   (ρ = 1 if c = 0),
 * and every vertex not anchored moves toward g(pₖ) by the layer's rigidity strength s:
 * at s = 1 the region is its drawn shape exactly, moved and turned as the flow and the
 * free cloth around it pull it (through the stretch stage before this one). Anchored
 * vertices must not move, so they count infinitely more: p̄ and f̄ are the anchored
 * vertices' centroids, and ρ their own fit if they are spread out (then 1), else the
 * fit of all the region's vertices turning about them; a region along an anchored
 * pole therefore stays where it was drawn, moving only with the layer.
 *
 * Regions are found once, when the mesh is made; a step is O(region vertices) and
 * allocates nothing.
 */
export interface RigidRegions {
  /** Number of regions. */
  readonly count: number;
  /** Vertices of region r: vertex[start[r] .. start[r + 1]). */
  readonly start: Int32Array;
  readonly vertex: Int32Array;
  /** Per listed vertex: its rest place about its region's p̄, and whether it is anchored. */
  readonly restC: Float64Array;
  readonly anchored: Uint8Array;
  /** Per region: anchored vertices, and whether they are spread out enough to fix its turn. */
  readonly anchoredCount: Int32Array;
  readonly anchorsTurn: Uint8Array;
  /** Per mesh vertex: 1 if it is in a region. */
  readonly inRegion: Uint8Array;
}

/**
 * The rigid regions of a mesh: `rest` its vertices' rest places ([x, y, …],
 * vertexCount of them, the first `outlineCount` its outline's samples), `rigid` the
 * outline samples painted rigid, `edges` its unique edges [a, b, …]. Null if no outline
 * sample is painted.
 */
export function createRigidRegions(
  rest: Float64Array,
  vertexCount: number,
  outlineCount: number,
  rigid: Uint8Array,
  anchored: Uint8Array,
  edges: Uint32Array,
): RigidRegions | null {
  const n = vertexCount;
  const inRegion = new Uint8Array(n);
  let painted = 0;
  for (let i = 0; i < outlineCount; i++) {
    if (!rigid[i]) continue;
    inRegion[i] = 1;
    painted++;
  }
  if (painted === 0) return null;
  // Each interior vertex with its nearest outline sample (O(interior × outline), once).
  for (let i = outlineCount; i < n; i++) {
    const x = rest[i * 2];
    const y = rest[i * 2 + 1];
    let best = Infinity;
    let nearest = -1;
    for (let k = 0; k < outlineCount; k++) {
      const dx = rest[k * 2] - x;
      const dy = rest[k * 2 + 1] - y;
      const d2 = dx * dx + dy * dy;
      if (d2 < best) {
        best = d2;
        nearest = k;
      }
    }
    if (nearest >= 0 && rigid[nearest]) inRegion[i] = 1;
  }

  // Regions: connected pieces of the marked vertices through edges with both ends marked.
  const parent = new Int32Array(n);
  for (let i = 0; i < n; i++) parent[i] = i;
  const root = (i: number): number => {
    while (parent[i] !== i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (let e = 0; e < edges.length; e += 2) {
    const a = edges[e];
    const b = edges[e + 1];
    if (!inRegion[a] || !inRegion[b]) continue;
    const ra = root(a);
    const rb = root(b);
    if (ra !== rb) parent[Math.max(ra, rb)] = Math.min(ra, rb);
  }
  const label = new Int32Array(n).fill(-1);
  let count = 0;
  const size: number[] = [];
  for (let i = 0; i < n; i++) {
    if (!inRegion[i]) continue;
    const r = root(i);
    if (label[r] < 0) {
      label[r] = count++;
      size.push(0);
    }
    label[i] = label[r];
    size[label[i]]++;
  }
  const start = new Int32Array(count + 1);
  for (let r = 0; r < count; r++) start[r + 1] = start[r] + size[r];
  const vertex = new Int32Array(start[count]);
  const fill = start.slice(0, count);
  for (let i = 0; i < n; i++) if (label[i] >= 0) vertex[fill[label[i]]++] = i;

  const restC = new Float64Array(vertex.length * 2);
  const anch = new Uint8Array(vertex.length);
  const anchoredCount = new Int32Array(count);
  const anchorsTurn = new Uint8Array(count);
  for (let r = 0; r < count; r++) {
    const a = start[r];
    const b = start[r + 1];
    for (let k = a; k < b; k++) {
      anch[k] = anchored[vertex[k]] ? 1 : 0;
      anchoredCount[r] += anch[k];
    }
    // p̄: the anchored vertices' centroid if any, else all's.
    let cx = 0;
    let cy = 0;
    let w = 0;
    for (let k = a; k < b; k++) {
      if (anchoredCount[r] > 0 && !anch[k]) continue;
      cx += rest[vertex[k] * 2];
      cy += rest[vertex[k] * 2 + 1];
      w++;
    }
    cx /= w;
    cy /= w;
    let spread = 0;
    for (let k = a; k < b; k++) {
      restC[k * 2] = rest[vertex[k] * 2] - cx;
      restC[k * 2 + 1] = rest[vertex[k] * 2 + 1] - cy;
      if (anch[k]) spread += restC[k * 2] ** 2 + restC[k * 2 + 1] ** 2;
    }
    // A spread below a millionth of a px² is one point: it fixes no turn.
    anchorsTurn[r] = spread > 1e-12 ? 1 : 0;
  }
  return { count, start, vertex, restC, anchored: anch, anchoredCount, anchorsTurn, inRegion };
}

/**
 * Shape matching of every region, in place on xy (the mesh's vertices as the flow
 * moved them): each vertex that is not anchored moves toward its region's best rigid
 * placement by `strength` (0..1, clamped). Non-finite results leave a vertex alone.
 */
export function holdRigidRegions(rr: RigidRegions, xy: Float64Array, strength: number): void {
  if (!(strength > 0)) return;
  if (strength > 1) strength = 1;
  const { count, start, vertex, restC, anchored, anchoredCount, anchorsTurn } = rr;
  for (let r = 0; r < count; r++) {
    const a = start[r];
    const b = start[r + 1];
    const byAnchors = anchoredCount[r] > 0;
    let fx = 0;
    let fy = 0;
    for (let k = a; k < b; k++) {
      if (byAnchors && !anchored[k]) continue;
      fx += xy[vertex[k] * 2];
      fy += xy[vertex[k] * 2 + 1];
    }
    const w = byAnchors ? anchoredCount[r] : b - a;
    fx /= w;
    fy /= w;
    let ca = 0;
    let cb = 0;
    for (let k = a; k < b; k++) {
      if (anchorsTurn[r] && !anchored[k]) continue;
      const px = restC[k * 2];
      const py = restC[k * 2 + 1];
      const qx = xy[vertex[k] * 2] - fx;
      const qy = xy[vertex[k] * 2 + 1] - fy;
      ca += px * qx + py * qy;
      cb += px * qy - py * qx;
    }
    const len = length(ca, cb);
    const ok = len > 0 && len < Infinity;
    const ra = ok ? ca / len : 1;
    const rb = ok ? cb / len : 0;
    for (let k = a; k < b; k++) {
      if (anchored[k]) continue;
      const px = restC[k * 2];
      const py = restC[k * 2 + 1];
      const gx = fx + ra * px - rb * py;
      const gy = fy + rb * px + ra * py;
      if (!Number.isFinite(gx) || !Number.isFinite(gy)) continue;
      const i = vertex[k] * 2;
      // At full strength, g itself (f + (g − f)·1 could be off by an ulp).
      xy[i] = strength === 1 ? gx : xy[i] + (gx - xy[i]) * strength;
      xy[i + 1] = strength === 1 ? gy : xy[i + 1] + (gy - xy[i + 1]) * strength;
    }
  }
}
