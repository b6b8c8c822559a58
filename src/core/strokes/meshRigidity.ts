import { bandOrdering } from '../math/bandOrdering.ts';
import {
  addToEnvelope,
  createEnvelopeMatrix,
  factorEnvelope,
  solveEnvelopePairs,
  type EnvelopeMatrix,
} from '../math/envelopeCholesky.ts';
import { length } from '../math/length.ts';

/**
 * The rigidity constraint on a triangle mesh (a filled or textured stroke): the
 * as-rigid-as-possible shape manipulation of Igarashi, Moscovich and Hughes 2005, in
 * its two steps, with the mesh's control (anchored) vertices as the handles. After the
 * flow has moved every vertex, the free vertices are placed where the controls' new
 * positions say the rest shape should be, and blended toward there by the strength.
 * The polyline version, with triples for triangles, is rigidity.ts.
 *
 * Vectors are complex numbers below (x + iy; i·v is v turned by 90°), which is how
 * the 2×2 blocks of both steps look: a·I + b·R, R the 90° rotation.
 *
 * 1. Similarity. For each triangle and each of its three edges (i → j), the opposite
 *    vertex k sits at local coordinates (x, y) of the edge's frame in the rest shape:
 *    pₖ = pᵢ + x·(pⱼ − pᵢ) + y·i·(pⱼ − pᵢ). The step-1 shape minimizes
 *      E₁(v) = Σ w·|vₖ − vᵢ − (x + iy)(vⱼ − vᵢ)|²
 *    over the free v, the controls held: zero for any similarity of the rest shape,
 *    so every triangle stays as similar to its rest self as the controls allow.
 *    E₁ = v*·G·v with G Hermitian (G_ab = Σ w·conj(βₐ)·β_b, the term's coefficients
 *    β = 1, x − 1 + iy, −x − iy on k, i, j): fixed by the rest shape, so G′ (its free
 *    rows and columns) is factorized once, one complex unknown per free vertex.
 * 2. Fitting and scale. Each rest triangle is fitted to its step-1 triangle by the
 *    similarity z ↦ c·z + t of least squares (closed form, c = Σ conj(p̄ₖ)·qₖ / Σ|p̄ₖ|²,
 *    p̄ the rest triangle about its centroid, q the step-1 vertices), then scaled to
 *    rest size: the rotation c/|c|. The final shape minimizes
 *      E₂(v) = Σ over triangles, over their edges (i → j) |vⱼ − vᵢ − (c/|c|)(pⱼ − pᵢ)|²
 *    over the free v: a graph Laplacian H (edge weight = number of triangles on the
 *    edge), the same matrix for x and for y, factorized once.
 *
 * Both are sparse like the mesh: the free vertices are numbered in reverse
 * Cuthill–McKee order (bandOrdering.ts) and factorized by envelope
 * (envelopeCholesky.ts; G′ as a Hermitian matrix, half the work of its real 2n × 2n
 * form). A call is then two triangular solve pairs plus O(vertices + triangles).
 *
 * The pull. Both systems get ε·|v − f|² (f the flow-moved positions), as in
 * rigidity.ts: with no control (a loose blob), or one, E₁ and E₂ are blind to a whole
 * similarity (E₂: a translation) of the free vertices, and the pull picks the one
 * closest to the flow; the result is then the rest shape moved rigidly to fit f best
 * (about the control, if there is one). A plain ε·I pull is a poor way to decide that:
 * those directions have pivots ≈ ε, so the solver's rounding (≈ 1e-16·‖G‖·|v|) comes
 * back multiplied by 1/ε (measured with ε = 1e-9, before the predictor below knew of
 * controls: 1.6e-4 px on one-control clouds 200 px wide, growing as 1/ε). So both systems are solved for the offset d = v − s from a
 * predictor s that is, per piece of the mesh (vertices joined through triangles), the
 * similarity (step 1) or rigid motion (step 2) of the rest piece that fits f best, with
 * the piece's control held at f_c if it has exactly one (closed form, predict()). For a
 * piece with fewer than two controls that is the exact answer (as ε → 0), and as
 * E₁(s) = 0 and s_c = f_c, the step-1 system is
 *   (G′ + εI)·d = ε·(f − s) − G_fc·(f_c − s_c)
 * and the step-2 one (r the rigid predictor, rotation ρ, so rⱼ − rᵢ = ρ·(pⱼ − pᵢ)):
 *   (H′ + εI)·d = ε·(f − r) + Σ ±(c/|c| − ρ)(pⱼ − pᵢ) − H_fc·(f_c − r_c)
 * — the same solutions as without the predictor, but the part of d that only ε decides
 * is ≈ 0, so its rounding no longer matters, and every right-hand side is a small
 * difference (nothing scales with the distance from the origin).
 * That leaves ε two jobs. It must dominate the rounding in G′ so the factorization
 * succeeds: on 200 random Delaunay clouds (slivers and all) the first failures came at
 * ε = 1e-14. And it biases the result toward f by ≈ ε / λ_min (λ_min: the smallest
 * eigenvalue of G′ or H′, ~1e-4 at 8,100 vertices) of |f − result|: every error
 * measured scaled with ε from 1e-9 down to 1e-13. ε = 1e-11 keeps a 1000× margin on the
 * first and makes the second ~1e-7 of the distance. If a factorization fails anyway, it
 * is retried with ε × 1000, twice. (Parts of a piece that hinge on one shared vertex,
 * with fewer than two controls each, turn about it by an amount only ε decides, which
 * the predictor does not foresee: each part still comes out rigid, to ~1e-9 px.)
 *
 * Degenerate input. A triangle with (near) zero area, or an index out of range, or a
 * non-finite rest vertex, is left out of both energies. A vertex in no remaining
 * triangle is pinned: it keeps its flow position, like a control. A needle (one very
 * short edge) gives some term coefficients ≈ (long / short edge)², which would swamp
 * G′'s conditioning; such a term's weight w is capped so its Σ|β|² ≤ 1e4 (w = 1 for
 * every triangle with an aspect up to ~70:1, i.e. any mesh worth the name).
 */
const EPSILON = 1e-11;
const EPSILON_RETRIES = 2;
/** Largest w·Σ|β|² of a step-1 term (see the needle guard above). */
const MAX_TERM_WEIGHT = 1e4;
/** A triangle with |2·area| ≤ FLAT·(longest edge)² counts as zero-area. */
const FLAT = 1e-12;

export interface MeshRigidity {
  /** Number of mesh vertices the solver was made for. */
  readonly vertexCount: number;
  /** Number of vertices it moves (neither controls nor outside every triangle). */
  readonly freeCount: number;
}

/** What the solver keeps; callers see only MeshRigidity. */
interface MeshRigidityState extends MeshRigidity {
  /** Unknown index (position in band order) per vertex, or −1 if pinned. */
  unknown: Int32Array;
  /** Piece of the mesh (vertices joined through triangles) per vertex, −1 if unused. */
  comp: Int32Array;
  compCount: number;
  compSize: Float64Array;
  /** A piece's only control, or −1 if it has none or several. */
  compAnchor: Int32Array;
  /** Σ |restC|² over a piece. */
  compNorm2: Float64Array;
  /** Rest positions about their piece's predictor origin (its one control, or centroid). */
  restC: Float64Array;
  /** Triangles of the energies: vertex indices, 3 each. */
  tri: Int32Array;
  triCount: number;
  /** Their vertices' unknowns (−1 if pinned), 3 each. */
  triUnknown: Int32Array;
  /**
   * Their rest vertices about the centroid, times 3 (= 2pₐ − p_prev − p_next: in step 2
   * the in-edge minus the out-edge at a), 6 each.
   */
  triRest: Float64Array;
  /** Step 1, −G_fc: per entry, the free unknown, the control vertex, G_ac = re + i·im. */
  c1Unknown: Int32Array;
  c1Vertex: Int32Array;
  c1Re: Float64Array;
  c1Im: Float64Array;
  /** Step 2, −H_fc: the free unknown, the control vertex, the edge weight. */
  c2Unknown: Int32Array;
  c2Vertex: Int32Array;
  c2Weight: Float64Array;
  step1: EnvelopeMatrix | null;
  step2: EnvelopeMatrix | null;
  epsilon1: number;
  epsilon2: number;
  // Scratch, allocated once. Per piece: the predictors s = (sA + i·sB)·restC + t and
  // r = (rA + i·rB)·restC + t.
  sA: Float64Array;
  sB: Float64Array;
  rA: Float64Array;
  rB: Float64Array;
  tX: Float64Array;
  tY: Float64Array;
  v1: Float64Array;
  rhs1: Float64Array;
  /** Step 2's right-hand sides, x and y interleaved (one pass of the solve for both). */
  rhs2: Float64Array;
}

/**
 * Build the solver for a mesh at rest. rest: [x0, y0, …] of n vertices; triangles: 3
 * indices each (triangleCount of them); control[i] = 1 for a control (anchored) vertex.
 * Never throws; degenerate triangles and unused vertices are handled as above.
 */
export function createMeshRigidity(
  rest: Float64Array,
  n: number,
  triangles: Uint32Array,
  triangleCount: number,
  control: Uint8Array,
): MeshRigidity {
  n = n > 0 ? Math.floor(n) : 0;
  triangleCount = triangleCount > 0 ? Math.floor(triangleCount) : 0;
  triangleCount = Math.min(triangleCount, Math.floor(triangles.length / 3));

  // Triangles that take part: in range, finite, not flat.
  const tri = new Int32Array(triangleCount * 3);
  let triCount = 0;
  for (let t = 0; t < triangleCount; t++) {
    const a = triangles[t * 3];
    const b = triangles[t * 3 + 1];
    const c = triangles[t * 3 + 2];
    if (a >= n || b >= n || c >= n || a === b || b === c || c === a) continue;
    if (!(2 * Math.max(a, b, c) + 1 < rest.length)) continue;
    const e1x = rest[b * 2] - rest[a * 2];
    const e1y = rest[b * 2 + 1] - rest[a * 2 + 1];
    const e2x = rest[c * 2] - rest[a * 2];
    const e2y = rest[c * 2 + 1] - rest[a * 2 + 1];
    const e3x = e2x - e1x;
    const e3y = e2y - e1y;
    const longest2 = Math.max(e1x * e1x + e1y * e1y, e2x * e2x + e2y * e2y, e3x * e3x + e3y * e3y);
    const area2 = e1x * e2y - e1y * e2x;
    // Also false for NaN and ±∞ (non-finite rest) and for an overflowing longest².
    if (!(Math.abs(area2) > FLAT * longest2) || !(longest2 < Infinity)) continue;
    tri[triCount * 3] = a;
    tri[triCount * 3 + 1] = b;
    tri[triCount * 3 + 2] = c;
    triCount++;
  }

  const used = new Uint8Array(n);
  for (let k = 0; k < triCount * 3; k++) used[tri[k]] = 1;
  const freeMask = new Uint8Array(n);
  for (let i = 0; i < n; i++) if (used[i] && !control[i]) freeMask[i] = 1;

  // Pieces of the mesh (vertices joined by triangles), each with its own predictor.
  const comp = new Int32Array(n).fill(-1);
  const compCount = pieces(n, tri, triCount, comp);
  const compSize = new Float64Array(compCount);
  const compControls = new Int32Array(compCount);
  const compAnchor = new Int32Array(compCount).fill(-1);
  for (let i = 0; i < n; i++) {
    const k = comp[i];
    if (k < 0) continue;
    compSize[k]++;
    if (control[i]) {
      compControls[k]++;
      if (compAnchor[k] < 0) compAnchor[k] = i;
    }
  }
  for (let k = 0; k < compCount; k++) if (compControls[k] !== 1) compAnchor[k] = -1;
  // The predictor's origin: the one control of a piece that has one, else the centroid.
  const originX = new Float64Array(compCount);
  const originY = new Float64Array(compCount);
  for (let i = 0; i < n; i++) {
    const k = comp[i];
    if (k < 0 || compAnchor[k] >= 0) continue;
    originX[k] += rest[i * 2];
    originY[k] += rest[i * 2 + 1];
  }
  for (let k = 0; k < compCount; k++) {
    const a = compAnchor[k];
    originX[k] = a >= 0 ? rest[a * 2] : originX[k] / compSize[k];
    originY[k] = a >= 0 ? rest[a * 2 + 1] : originY[k] / compSize[k];
  }
  const restC = new Float64Array(n * 2);
  const compNorm2 = new Float64Array(compCount);
  for (let i = 0; i < n; i++) {
    const k = comp[i];
    if (k < 0) continue;
    restC[i * 2] = rest[i * 2] - originX[k];
    restC[i * 2 + 1] = rest[i * 2 + 1] - originY[k];
    compNorm2[k] += restC[i * 2] * restC[i * 2] + restC[i * 2 + 1] * restC[i * 2 + 1];
  }

  const triRest = new Float64Array(triCount * 6);
  for (let t = 0; t < triCount; t++) {
    for (let e = 0; e < 3; e++) {
      const a = tri[t * 3 + e];
      const next = tri[t * 3 + ((e + 1) % 3)];
      const prev = tri[t * 3 + ((e + 2) % 3)];
      triRest[t * 6 + e * 2] = rest[a * 2] - rest[prev * 2] + (rest[a * 2] - rest[next * 2]);
      triRest[t * 6 + e * 2 + 1] =
        rest[a * 2 + 1] - rest[prev * 2 + 1] + (rest[a * 2 + 1] - rest[next * 2 + 1]);
    }
  }

  const { start, neighbors } = edgeGraph(n, tri, triCount);
  const order = bandOrdering(start, neighbors, freeMask);
  const freeCount = order.length;
  const unknown = new Int32Array(n).fill(-1);
  for (let k = 0; k < freeCount; k++) unknown[order[k]] = k;
  const triUnknown = new Int32Array(triCount * 3);
  for (let k = 0; k < triCount * 3; k++) triUnknown[k] = unknown[tri[k]];

  // G and H on the edge graph: per slot (directed edge) and per vertex (diagonal).
  const slots = neighbors.length;
  const gRe = new Float64Array(slots);
  const gIm = new Float64Array(slots);
  const gDiag = new Float64Array(n);
  const hW = new Float64Array(slots);
  const hDiag = new Float64Array(n);
  const slot = (a: number, b: number): number => {
    for (let s = start[a]; s < start[a + 1]; s++) if (neighbors[s] === b) return s;
    return -1; // unreachable: every triangle edge is in the graph
  };
  const vs = new Int32Array(3);
  const re = new Float64Array(3);
  const im = new Float64Array(3);
  for (let t = 0; t < triCount; t++) {
    for (let e = 0; e < 3; e++) {
      // Edge i → j, opposite vertex k.
      const i = tri[t * 3 + e];
      const j = tri[t * 3 + ((e + 1) % 3)];
      const k = tri[t * 3 + ((e + 2) % 3)];
      const ex = rest[j * 2] - rest[i * 2];
      const ey = rest[j * 2 + 1] - rest[i * 2 + 1];
      const dx = rest[k * 2] - rest[i * 2];
      const dy = rest[k * 2 + 1] - rest[i * 2 + 1];
      const e2 = ex * ex + ey * ey;
      const x = (dx * ex + dy * ey) / e2;
      const y = (dy * ex - dx * ey) / e2;
      vs[0] = k;
      vs[1] = i;
      vs[2] = j;
      re[0] = 1;
      im[0] = 0;
      re[1] = x - 1;
      im[1] = y;
      re[2] = -x;
      im[2] = -y;
      const norm = 1 + (x - 1) * (x - 1) + x * x + 2 * y * y;
      const w = norm > MAX_TERM_WEIGHT ? MAX_TERM_WEIGHT / norm : 1;
      for (let p = 0; p < 3; p++) {
        gDiag[vs[p]] += w * (re[p] * re[p] + im[p] * im[p]);
        for (let q = 0; q < 3; q++) {
          if (q === p) continue;
          const s = slot(vs[p], vs[q]);
          // conj(βₚ)·β_q
          gRe[s] += w * (re[p] * re[q] + im[p] * im[q]);
          gIm[s] += w * (re[p] * im[q] - im[p] * re[q]);
        }
      }
      // Step 2's edge term |vⱼ − vᵢ − tᵢⱼ|².
      hDiag[i] += 1;
      hDiag[j] += 1;
      hW[slot(i, j)] += 1;
      hW[slot(j, i)] += 1;
    }
  }

  // Envelope of the free unknowns in band order: the lowest neighbour of each.
  const first = new Int32Array(freeCount);
  let coupled = 0;
  for (let a = 0; a < n; a++) {
    const ua = unknown[a];
    if (ua < 0) continue;
    first[ua] = ua;
    for (let s = start[a]; s < start[a + 1]; s++) {
      const ub = unknown[neighbors[s]];
      if (ub >= 0) first[ua] = Math.min(first[ua], ub);
      else if (used[neighbors[s]]) coupled++;
    }
  }
  const c1Unknown = new Int32Array(coupled);
  const c1Vertex = new Int32Array(coupled);
  const c1Re = new Float64Array(coupled);
  const c1Im = new Float64Array(coupled);
  const c2Weight = new Float64Array(coupled);
  let c = 0;
  for (let a = 0; a < n; a++) {
    const ua = unknown[a];
    if (ua < 0) continue;
    for (let s = start[a]; s < start[a + 1]; s++) {
      const b = neighbors[s];
      if (unknown[b] >= 0 || !used[b]) continue;
      c1Unknown[c] = ua;
      c1Vertex[c] = b;
      c1Re[c] = gRe[s];
      c1Im[c] = gIm[s];
      c2Weight[c] = hW[s];
      c++;
    }
  }

  let step1: EnvelopeMatrix | null = null;
  let step2: EnvelopeMatrix | null = null;
  let epsilon1 = EPSILON;
  let epsilon2 = EPSILON;
  if (freeCount > 0) {
    for (let attempt = 0; attempt <= EPSILON_RETRIES && !step1; attempt++) {
      step1 = buildStep1(n, start, neighbors, unknown, gRe, gIm, gDiag, first, epsilon1);
      if (!step1) epsilon1 *= 1000;
    }
    for (let attempt = 0; attempt <= EPSILON_RETRIES && !step2; attempt++) {
      step2 = buildStep2(n, start, neighbors, unknown, hW, hDiag, first, epsilon2);
      if (!step2) epsilon2 *= 1000;
    }
  }

  const state: MeshRigidityState = {
    vertexCount: n,
    freeCount: step1 && step2 ? freeCount : 0,
    unknown,
    comp,
    compCount,
    compSize,
    compAnchor,
    compNorm2,
    restC,
    tri,
    triUnknown,
    triCount,
    triRest,
    c1Unknown,
    c1Vertex,
    c1Re,
    c1Im,
    c2Unknown: c1Unknown,
    c2Vertex: c1Vertex,
    c2Weight,
    step1,
    step2,
    epsilon1,
    epsilon2,
    sA: new Float64Array(compCount),
    sB: new Float64Array(compCount),
    rA: new Float64Array(compCount),
    rB: new Float64Array(compCount),
    tX: new Float64Array(compCount),
    tY: new Float64Array(compCount),
    v1: new Float64Array(n * 2),
    rhs1: new Float64Array(freeCount * 2),
    rhs2: new Float64Array(freeCount * 2),
  };
  return state;
}

/** The mesh's vertex adjacency (triangle edges), in compressed rows, neighbours ascending. */
function edgeGraph(
  n: number,
  tri: Int32Array,
  triCount: number,
): { start: Int32Array; neighbors: Int32Array } {
  const count = new Int32Array(n + 1);
  for (let k = 0; k < triCount * 3; k++) count[tri[k]] += 2;
  const rawStart = new Int32Array(n + 1);
  for (let i = 0; i < n; i++) rawStart[i + 1] = rawStart[i] + count[i];
  const raw = new Int32Array(rawStart[n]);
  const fill = rawStart.slice(0, n);
  for (let t = 0; t < triCount; t++) {
    for (let e = 0; e < 3; e++) {
      const i = tri[t * 3 + e];
      const j = tri[t * 3 + ((e + 1) % 3)];
      raw[fill[i]++] = j;
      raw[fill[j]++] = i;
    }
  }
  // Sort each row and drop repeats (an inner edge is listed by both its triangles).
  const start = new Int32Array(n + 1);
  let m = 0;
  for (let i = 0; i < n; i++) {
    const row = raw.subarray(rawStart[i], rawStart[i + 1]).sort();
    start[i] = m;
    for (let k = 0; k < row.length; k++) if (k === 0 || row[k] !== row[k - 1]) raw[m++] = row[k];
  }
  start[n] = m;
  return { start, neighbors: raw.slice(0, m) };
}

/** Label the pieces (vertex-connected through triangles) 0, 1, … in order of lowest vertex. */
function pieces(n: number, tri: Int32Array, triCount: number, comp: Int32Array): number {
  const parent = new Int32Array(n);
  for (let i = 0; i < n; i++) parent[i] = i;
  const root = (i: number): number => {
    while (parent[i] !== i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (let t = 0; t < triCount; t++) {
    for (let e = 0; e < 2; e++) {
      const a = root(tri[t * 3 + e]);
      const b = root(tri[t * 3 + e + 1]);
      if (a !== b) parent[Math.max(a, b)] = Math.min(a, b);
    }
  }
  const used = new Uint8Array(n);
  for (let k = 0; k < triCount * 3; k++) used[tri[k]] = 1;
  let count = 0;
  for (let i = 0; i < n; i++) {
    if (!used[i]) continue;
    const r = root(i);
    comp[i] = r === i ? count++ : comp[r];
  }
  return count;
}

/** G′ + εI (complex Hermitian, one unknown per free vertex), factorized; null if not definite. */
function buildStep1(
  n: number,
  start: Int32Array,
  neighbors: Int32Array,
  unknown: Int32Array,
  gRe: Float64Array,
  gIm: Float64Array,
  gDiag: Float64Array,
  first: Int32Array,
  epsilon: number,
): EnvelopeMatrix | null {
  const mat = createEnvelopeMatrix(first.slice(), true);
  for (let a = 0; a < n; a++) {
    const ua = unknown[a];
    if (ua < 0) continue;
    addToEnvelope(mat, ua, ua, gDiag[a] + epsilon);
    for (let s = start[a]; s < start[a + 1]; s++) {
      const ub = unknown[neighbors[s]];
      // Lower half; (b, a) is the conjugate of (a, b).
      if (ub >= 0 && ub < ua) addToEnvelope(mat, ua, ub, gRe[s], gIm[s]);
    }
  }
  return factorEnvelope(mat) ? mat : null;
}

/** H′ + εI, factorized; null if not definite. */
function buildStep2(
  n: number,
  start: Int32Array,
  neighbors: Int32Array,
  unknown: Int32Array,
  hW: Float64Array,
  hDiag: Float64Array,
  first: Int32Array,
  epsilon: number,
): EnvelopeMatrix | null {
  const mat = createEnvelopeMatrix(first.slice());
  for (let a = 0; a < n; a++) {
    const ua = unknown[a];
    if (ua < 0) continue;
    addToEnvelope(mat, ua, ua, hDiag[a] + epsilon);
    for (let s = start[a]; s < start[a + 1]; s++) {
      const ub = unknown[neighbors[s]];
      if (ub >= 0 && ub < ua) addToEnvelope(mat, ua, ub, -hW[s]);
    }
  }
  return factorEnvelope(mat) ? mat : null;
}

/**
 * Apply the constraint in place on xy ([x, y, …], the mesh's n vertices as the flow
 * moved them): controls and pinned vertices stay as they are; each free vertex moves
 * toward the as-rigid-as-possible result by `strength` (0..1, clamped). Allocates
 * nothing. A vertex whose result is not finite (input near overflow) is left alone.
 */
export function solveMeshRigidity(r: MeshRigidity, xy: Float64Array, strength: number): void {
  const st = r as MeshRigidityState;
  const { vertexCount: n, freeCount, unknown, comp, restC, v1, rhs1, rhs2 } = st;
  if (freeCount === 0 || !(strength > 0) || xy.length < n * 2 || !st.step1 || !st.step2) return;
  if (strength > 1) strength = 1;
  const { sA, sB, rA, rB, tX, tY } = st;
  predict(st, xy);

  // Step 1: (G′ + εI)·d = ε·(f − s) − G_fc·(f_c − s_c); v₁ = s + d.
  const eps1 = st.epsilon1;
  for (let i = 0; i < n; i++) {
    const u = unknown[i];
    if (u < 0) continue;
    const k = comp[i];
    const px = restC[i * 2];
    const py = restC[i * 2 + 1];
    rhs1[u * 2] = eps1 * (xy[i * 2] - (sA[k] * px - sB[k] * py + tX[k]));
    rhs1[u * 2 + 1] = eps1 * (xy[i * 2 + 1] - (sB[k] * px + sA[k] * py + tY[k]));
  }
  const { c1Unknown, c1Vertex, c1Re, c1Im } = st;
  for (let j = 0; j < c1Unknown.length; j++) {
    const u = c1Unknown[j];
    const c = c1Vertex[j];
    const k = comp[c];
    const px = restC[c * 2];
    const py = restC[c * 2 + 1];
    const dx = xy[c * 2] - (sA[k] * px - sB[k] * py + tX[k]);
    const dy = xy[c * 2 + 1] - (sB[k] * px + sA[k] * py + tY[k]);
    rhs1[u * 2] -= c1Re[j] * dx - c1Im[j] * dy;
    rhs1[u * 2 + 1] -= c1Im[j] * dx + c1Re[j] * dy;
  }
  solveEnvelopePairs(st.step1, rhs1);
  for (let i = 0; i < n; i++) {
    const u = unknown[i];
    if (u < 0) {
      v1[i * 2] = xy[i * 2];
      v1[i * 2 + 1] = xy[i * 2 + 1];
      continue;
    }
    const k = comp[i];
    const px = restC[i * 2];
    const py = restC[i * 2 + 1];
    v1[i * 2] = sA[k] * px - sB[k] * py + tX[k] + rhs1[u * 2];
    v1[i * 2 + 1] = sB[k] * px + sA[k] * py + tY[k] + rhs1[u * 2 + 1];
  }

  // Step 2: (H′ + εI)·d = ε·(f − r) + Σ ±(c/|c| − ρ)·e − H_fc·(f_c − r_c); v = r + d.
  const eps2 = st.epsilon2;
  for (let i = 0; i < n; i++) {
    const u = unknown[i];
    if (u < 0) continue;
    const k = comp[i];
    const px = restC[i * 2];
    const py = restC[i * 2 + 1];
    rhs2[u * 2] = eps2 * (xy[i * 2] - (rA[k] * px - rB[k] * py + tX[k]));
    rhs2[u * 2 + 1] = eps2 * (xy[i * 2 + 1] - (rB[k] * px + rA[k] * py + tY[k]));
  }
  const { c2Unknown, c2Vertex, c2Weight } = st;
  for (let j = 0; j < c2Unknown.length; j++) {
    const u = c2Unknown[j];
    const c = c2Vertex[j];
    const k = comp[c];
    const px = restC[c * 2];
    const py = restC[c * 2 + 1];
    rhs2[u * 2] += c2Weight[j] * (xy[c * 2] - (rA[k] * px - rB[k] * py + tX[k]));
    rhs2[u * 2 + 1] += c2Weight[j] * (xy[c * 2 + 1] - (rB[k] * px + rA[k] * py + tY[k]));
  }
  // Each triangle's rotation c/|c| fitted to v₁, and its edges' residuals (c/|c| − ρ)·e:
  // at vertex a, in-edge minus out-edge, (c/|c| − ρ)·P_a with P = 3·(p − centroid).
  const { tri, triUnknown, triRest, triCount } = st;
  for (let t = 0; t < triCount; t++) {
    const i0 = tri[t * 3];
    const i1 = tri[t * 3 + 1];
    const i2 = tri[t * 3 + 2];
    const k = comp[i0];
    const p0x = triRest[t * 6];
    const p0y = triRest[t * 6 + 1];
    const p1x = triRest[t * 6 + 2];
    const p1y = triRest[t * 6 + 3];
    const p2x = triRest[t * 6 + 4];
    const p2y = triRest[t * 6 + 5];
    // c ∝ Σ conj(Pₐ)·(qₐ − q₀), which is Σ conj(Pₐ)·qₐ as Σ Pₐ = 0 (and a = 0 adds 0).
    const q1x = v1[i1 * 2] - v1[i0 * 2];
    const q1y = v1[i1 * 2 + 1] - v1[i0 * 2 + 1];
    const q2x = v1[i2 * 2] - v1[i0 * 2];
    const q2y = v1[i2 * 2 + 1] - v1[i0 * 2 + 1];
    const fa = p1x * q1x + p1y * q1y + p2x * q2x + p2y * q2y;
    const fb = p1x * q1y - p1y * q1x + p2x * q2y - p2y * q2x;
    const fLen = length(fa, fb);
    // A collapsed step-1 triangle has no rotation: it takes the predictor's (residual 0).
    if (!(fLen > 0 && fLen < Infinity)) continue;
    const da = fa / fLen - rA[k];
    const db = fb / fLen - rB[k];
    let u = triUnknown[t * 3];
    if (u >= 0) {
      rhs2[u * 2] += da * p0x - db * p0y;
      rhs2[u * 2 + 1] += db * p0x + da * p0y;
    }
    u = triUnknown[t * 3 + 1];
    if (u >= 0) {
      rhs2[u * 2] += da * p1x - db * p1y;
      rhs2[u * 2 + 1] += db * p1x + da * p1y;
    }
    u = triUnknown[t * 3 + 2];
    if (u >= 0) {
      rhs2[u * 2] += da * p2x - db * p2y;
      rhs2[u * 2 + 1] += db * p2x + da * p2y;
    }
  }
  solveEnvelopePairs(st.step2, rhs2);

  for (let i = 0; i < n; i++) {
    const u = unknown[i];
    if (u < 0) continue;
    const k = comp[i];
    const px = restC[i * 2];
    const py = restC[i * 2 + 1];
    const x = rA[k] * px - rB[k] * py + tX[k] + rhs2[u * 2];
    const y = rB[k] * px + rA[k] * py + tY[k] + rhs2[u * 2 + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    // At full strength, the result itself (f + (x − f)·1 could be off by an ulp).
    xy[i * 2] = strength === 1 ? x : xy[i * 2] + (x - xy[i * 2]) * strength;
    xy[i * 2 + 1] = strength === 1 ? y : xy[i * 2 + 1] + (y - xy[i * 2 + 1]) * strength;
  }
}

/**
 * The predictors, per piece: s = c·restC + t, the similarity of the rest piece that
 * fits f best with its one control (if it has exactly one) held at f_c, and r, the same
 * with c/|c|. For a piece with fewer than two controls these are the exact answers of
 * step 1 and step 2 (as ε → 0), which is what keeps the solves accurate (see above).
 * c = Σ conj(restC)·(f − t) / Σ |restC|², t = f_c or the mean of f.
 */
function predict(st: MeshRigidityState, xy: Float64Array): void {
  const { vertexCount: n, comp, compCount, compSize, compAnchor, compNorm2, restC } = st;
  const { sA, sB, rA, rB, tX, tY } = st;
  tX.fill(0);
  tY.fill(0);
  for (let i = 0; i < n; i++) {
    const k = comp[i];
    if (k < 0 || compAnchor[k] >= 0) continue;
    tX[k] += xy[i * 2];
    tY[k] += xy[i * 2 + 1];
  }
  for (let k = 0; k < compCount; k++) {
    const a = compAnchor[k];
    tX[k] = a >= 0 ? xy[a * 2] : tX[k] / compSize[k];
    tY[k] = a >= 0 ? xy[a * 2 + 1] : tY[k] / compSize[k];
  }
  sA.fill(0);
  sB.fill(0);
  for (let i = 0; i < n; i++) {
    const k = comp[i];
    if (k < 0) continue;
    const px = restC[i * 2];
    const py = restC[i * 2 + 1];
    const fx = xy[i * 2] - tX[k];
    const fy = xy[i * 2 + 1] - tY[k];
    sA[k] += px * fx + py * fy;
    sB[k] += px * fy - py * fx;
  }
  for (let k = 0; k < compCount; k++) {
    let a = sA[k] / compNorm2[k];
    let b = sB[k] / compNorm2[k];
    if (!Number.isFinite(a) || !Number.isFinite(b)) {
      a = 1;
      b = 0;
    }
    sA[k] = a;
    sB[k] = b;
    const len = length(a, b);
    rA[k] = len > 0 ? a / len : 1;
    rB[k] = len > 0 ? b / len : 0;
  }
}
