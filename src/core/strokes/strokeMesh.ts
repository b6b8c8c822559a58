import { length } from '../math/length.ts';
import { createMeshRigidity, solveMeshRigidity, type MeshRigidity } from './meshRigidity.ts';
import { createRigidRegions, holdRigidRegions, type RigidRegions } from './rigidRegions.ts';

/**
 * The mesh of a filled or textured stroke: its outline samples and interior
 * vertices, triangulated once when the stroke is compiled and kept while it
 * animates. Every vertex is a point of the material: the flow moves all of them, a
 * texture's coordinates stay on them, and the outline is never resampled, so the
 * picture cannot slide along it.
 *
 * Shape keeping acts on the mesh: stretch over its edges (each edge toward its rest
 * length, as the paper's stretch does for a line's pairs), and rigidity as Igarashi
 * et al. 2005 over its triangles (meshRigidity.ts), both set up from the rest shape.
 * The layer's fold (an extension) makes it cloth rather than card: see stretchMesh.
 */
export interface StrokeMesh {
  /** Unique edges of the triangles, [a, b, …] with a < b. */
  edges: Uint32Array;
  edgeRest: Float64Array;
  /** 1 for an edge inside the shape, 0 for one of its outline (fold leaves those whole). */
  edgeInner: Uint8Array;
  /** The triangles [a, b, c, …] and their signed rest areas, for fold's area constraint. */
  triangles: Uint32Array;
  restArea: Float64Array;
  /**
   * Tethers (fold's), per vertex: the anchored vertex nearest it at rest, or −1, and
   * how far from it the vertex may get (its rest distance × TETHER_SLACK).
   */
  tetherTo: Int32Array;
  tetherLength: Float64Array;
  /**
   * The as-rigid-as-possible solver of the whole mesh, factorized once; null with no
   * free vertex, or where rigidity is painted (then `regions` acts instead).
   */
  rigidity: MeshRigidity | null;
  /** The painted rigid regions; null if nothing of the outline is painted rigid. */
  regions: RigidRegions | null;
}

/**
 * Edges and solver for `vertexCount` vertices at rest positions `rest`, with
 * `triangleCount` triangles; `anchored` vertices are the rigidity's controls, and the
 * first `outlineCount` vertices (the outline, in order around it, a closed loop) are
 * painted rigid where `rigid` says.
 */
export function createStrokeMesh(
  rest: Float64Array,
  vertexCount: number,
  triangles: Uint32Array,
  triangleCount: number,
  anchored: Uint8Array,
  rigid: Uint8Array | null = null,
  outlineCount = 0,
): StrokeMesh {
  const seen = new Set<number>();
  const edges: number[] = [];
  for (let t = 0; t < triangleCount; t++) {
    for (let k = 0; k < 3; k++) {
      const u = triangles[t * 3 + k];
      const v = triangles[t * 3 + ((k + 1) % 3)];
      const a = Math.min(u, v);
      const b = Math.max(u, v);
      const key = a * vertexCount + b;
      if (seen.has(key)) continue;
      seen.add(key);
      edges.push(a, b);
    }
  }
  const edgeArr = Uint32Array.from(edges);
  const edgeRest = new Float64Array(edgeArr.length / 2);
  for (let e = 0; e < edgeRest.length; e++) {
    const a = edgeArr[e * 2];
    const b = edgeArr[e * 2 + 1];
    edgeRest[e] = length(rest[b * 2] - rest[a * 2], rest[b * 2 + 1] - rest[a * 2 + 1]);
  }
  const regions = rigid
    ? createRigidRegions(rest, vertexCount, outlineCount, rigid, anchored, edgeArr)
    : null;
  let free = 0;
  for (let i = 0; i < vertexCount; i++) if (!anchored[i]) free++;
  const edgeInner = new Uint8Array(edgeRest.length);
  for (let e = 0; e < edgeRest.length; e++) {
    const a = edgeArr[e * 2];
    const b = edgeArr[e * 2 + 1];
    const outline = b < outlineCount && (b - a === 1 || (a === 0 && b === outlineCount - 1));
    edgeInner[e] = outline ? 0 : 1;
  }
  const tris = triangles.slice(0, triangleCount * 3);
  const restArea = new Float64Array(triangleCount);
  for (let t = 0; t < triangleCount; t++)
    restArea[t] = signedArea(rest, tris[t * 3], tris[t * 3 + 1], tris[t * 3 + 2]);
  const { tetherTo, tetherLength } = createTethers(rest, vertexCount, anchored);
  const rigidity =
    free > 0 && triangleCount > 0 && !regions
      ? createMeshRigidity(rest, vertexCount, triangles, triangleCount, anchored)
      : null;
  return {
    edges: edgeArr,
    edgeRest,
    edgeInner,
    triangles: tris,
    restArea,
    tetherTo,
    tetherLength,
    rigidity,
    regions,
  };
}

/**
 * Stretch over the mesh's edges: for `iterations` sweeps, each edge's ends move
 * toward or away from each other by 0.5·(l′ − l) (all of it on the free end when
 * the other is anchored), as for a line's adjacent samples (stretch.ts).
 *
 * Fold (0..1, the layer's): cloth, not card. With every edge held both ways a mesh
 * cannot bend in its own plane (one side of the bend would have to stretch and the
 * other shrink), so a flag only turns about its pole as a stiff board. Drawn, a
 * waving flag's cloth folds and is foreshortened: its inner edges shorten freely. So
 * with fold f an inner edge that is shorter than its rest takes only (1 − f) of its
 * correction (outline edges and stretched inner edges keep all of theirs), and each
 * sweep begins by taking every triangle f of the way back to its rest area, the
 * position-based area constraint C = A − A₀ (∇ₐA = ½·(p_c − p_b)⊥, and so on round
 * the triangle; Müller et al. 2007), so nothing that shortens can collapse or flip
 * (taken every other sweep, a wind of strength 1 flipped 158 triangles of the test
 * flag in 20 s and its outline crossed itself). And every fourth sweep each vertex is held on its tether (holdTethers): a cloth
 * of few sweeps keeps its length, so its parts can move on their own and waves run
 * along it instead of the whole flag turning about its pole.
 * Fold 0 is the stretch above, bit for bit.
 */
export function stretchMesh(
  mesh: StrokeMesh,
  xy: Float64Array,
  anchored: Uint8Array,
  iterations: number,
  fold = 0,
): void {
  const { edges, edgeRest, edgeInner } = mesh;
  const m = edgeRest.length;
  const give = 1 - fold;
  for (let it = 0; it < iterations; it++) {
    if (fold > 0) keepAreas(mesh, xy, anchored, fold);
    if (fold > 0 && it % 4 === 0) holdTethers(mesh, xy);
    for (let e = 0; e < m; e++) {
      const i = edges[e * 2];
      const j = edges[e * 2 + 1];
      const wi = anchored[i] ? 0 : 1;
      const wj = anchored[j] ? 0 : 1;
      const w = wi + wj;
      if (w === 0) continue;
      const dx = xy[j * 2] - xy[i * 2];
      const dy = xy[j * 2 + 1] - xy[i * 2 + 1];
      const d = Math.sqrt(dx * dx + dy * dy);
      if (d < 1e-12) continue;
      let c = (d - edgeRest[e]) / (d * w);
      if (fold > 0 && edgeInner[e] && d < edgeRest[e]) c *= give;
      xy[i * 2] += dx * c * wi;
      xy[i * 2 + 1] += dy * c * wi;
      xy[j * 2] -= dx * c * wj;
      xy[j * 2 + 1] -= dy * c * wj;
    }
  }
}

/**
 * Rigidity on the mesh, blended with the flow-moved positions by `strength` (s): its
 * painted regions held in their drawn form, or with none painted the whole mesh pulled
 * toward the as-rigid-as-possible shape its anchors give (by s, as the paper blends).
 *
 * A painted region is blended by 1 − (1 − s)^n, n the layer's stretch iterations (at
 * least 1). Why: the stretch stage before this one has just pulled every edge along
 * the region's border toward the free cloth n times; in position-based dynamics a
 * constraint of stiffness s projected in each of n iterations has the effect
 * 1 − (1 − s)^n (Müller et al. 2007), so this lets the region stand against the
 * stretch as one more constraint of the same solver would. Blended by s alone, a
 * region on the Cloth recipe (s = 0.1, n = 14) bent more than the same part of a flag
 * with nothing painted (13.4 against 5.3 px). A line's rigid run feels the stretch at
 * its two ends only, and keeps the paper's s (rigidity.ts).
 */
export function stiffenMesh(
  mesh: StrokeMesh,
  xy: Float64Array,
  strength: number,
  iterations = 1,
): void {
  if (!(strength > 0)) return;
  if (mesh.regions) {
    const n = iterations >= 1 ? Math.floor(iterations) : 1;
    const s = strength >= 1 ? 1 : 1 - (1 - strength) ** n;
    holdRigidRegions(mesh.regions, xy, s);
  } else if (mesh.rigidity) solveMeshRigidity(mesh.rigidity, xy, strength);
}

/** The signed area of triangle (a, b, c) of the points xy. */
function signedArea(xy: ArrayLike<number>, a: number, b: number, c: number): number {
  return (
    ((xy[b * 2] - xy[a * 2]) * (xy[c * 2 + 1] - xy[a * 2 + 1]) -
      (xy[b * 2 + 1] - xy[a * 2 + 1]) * (xy[c * 2] - xy[a * 2])) /
    2
  );
}

/**
 * One sweep of the area constraint (see stretchMesh): each triangle's free vertices
 * move along the area's gradient, Δpₖ = −k·C·∇ₖA / Σ|∇A|² over the free ones.
 */
function keepAreas(mesh: StrokeMesh, xy: Float64Array, anchored: Uint8Array, k: number): void {
  const { triangles, restArea } = mesh;
  for (let t = 0; t < restArea.length; t++) {
    const a = triangles[t * 3];
    const b = triangles[t * 3 + 1];
    const c = triangles[t * 3 + 2];
    const C = signedArea(xy, a, b, c) - restArea[t];
    // ∇ₐA = ½·(y_b − y_c, x_c − x_b), and round the triangle.
    const gax = 0.5 * (xy[b * 2 + 1] - xy[c * 2 + 1]);
    const gay = 0.5 * (xy[c * 2] - xy[b * 2]);
    const gbx = 0.5 * (xy[c * 2 + 1] - xy[a * 2 + 1]);
    const gby = 0.5 * (xy[a * 2] - xy[c * 2]);
    const gcx = 0.5 * (xy[a * 2 + 1] - xy[b * 2 + 1]);
    const gcy = 0.5 * (xy[b * 2] - xy[a * 2]);
    const fa = anchored[a] ? 0 : 1;
    const fb = anchored[b] ? 0 : 1;
    const fc = anchored[c] ? 0 : 1;
    const den =
      fa * (gax * gax + gay * gay) + fb * (gbx * gbx + gby * gby) + fc * (gcx * gcx + gcy * gcy);
    if (!(den > 1e-12)) continue;
    const s = (-k * C) / den;
    xy[a * 2] += fa * s * gax;
    xy[a * 2 + 1] += fa * s * gay;
    xy[b * 2] += fb * s * gbx;
    xy[b * 2 + 1] += fb * s * gby;
    xy[c * 2] += fc * s * gcx;
    xy[c * 2 + 1] += fc * s * gcy;
  }
}

/** A tethered vertex may get this much farther from its anchor than at rest. */
export const TETHER_SLACK = 1.02;

/**
 * Each free vertex's tether: the anchored vertex nearest it at rest (straight-line
 * distance; a mesh with no anchor has none), and the length it may reach.
 */
function createTethers(
  rest: Float64Array,
  vertexCount: number,
  anchored: Uint8Array,
): { tetherTo: Int32Array; tetherLength: Float64Array } {
  const tetherTo = new Int32Array(vertexCount).fill(-1);
  const tetherLength = new Float64Array(vertexCount);
  const anchors: number[] = [];
  for (let i = 0; i < vertexCount; i++) if (anchored[i]) anchors.push(i);
  if (anchors.length === 0) return { tetherTo, tetherLength };
  for (let i = 0; i < vertexCount; i++) {
    if (anchored[i]) continue;
    let best = -1;
    let bestD = Infinity;
    for (const a of anchors) {
      const d = length(rest[i * 2] - rest[a * 2], rest[i * 2 + 1] - rest[a * 2 + 1]);
      if (d < bestD) {
        bestD = d;
        best = a;
      }
    }
    tetherTo[i] = best;
    tetherLength[i] = bestD * TETHER_SLACK;
  }
  return { tetherTo, tetherLength };
}

/**
 * Long-range attachments (Kim, Chentanez and Müller 2012): a vertex farther from its
 * anchor than its tether's length is put back on the tether's circle. Stretch needs
 * many sweeps to carry an anchor's hold across a mesh; a tether holds at once, so few
 * sweeps keep a flag its length while its parts still move on their own.
 */
function holdTethers(mesh: StrokeMesh, xy: Float64Array): void {
  const { tetherTo, tetherLength } = mesh;
  for (let i = 0; i < tetherTo.length; i++) {
    const a = tetherTo[i];
    if (a < 0) continue;
    const dx = xy[i * 2] - xy[a * 2];
    const dy = xy[i * 2 + 1] - xy[a * 2 + 1];
    const d = length(dx, dy);
    const l = tetherLength[i];
    if (!(d > l)) continue;
    const k = l / d;
    xy[i * 2] = xy[a * 2] + dx * k;
    xy[i * 2 + 1] = xy[a * 2 + 1] + dy * k;
  }
}
