import { length } from './length.ts';
import { createMeshRigidity, solveMeshRigidity, type MeshRigidity } from './meshRigidity.ts';

/**
 * The mesh of a filled or textured stroke: its outline samples and interior
 * vertices, triangulated once when the stroke is compiled and kept while it
 * animates (DESIGN §3, the direction from turn 2). Every vertex is a point of the
 * material: the flow moves all of them, a texture's coordinates stay on them, and
 * the outline is never resampled, so the picture cannot slide along it.
 *
 * Shape keeping acts on the mesh: stretch over its edges (each edge toward its rest
 * length, as the paper's stretch does for a line's pairs), and rigidity as Igarashi
 * et al. 2005 over its triangles (meshRigidity.ts), both set up from the rest shape.
 */
export interface StrokeMesh {
  /** Unique edges of the triangles, [a, b, …] with a < b. */
  edges: Uint32Array;
  edgeRest: Float64Array;
  /** The as-rigid-as-possible solver, factorized once; null with no free vertex. */
  rigidity: MeshRigidity | null;
}

/**
 * Edges and solver for `vertexCount` vertices at rest positions `rest`, with
 * `triangleCount` triangles; `anchored` vertices are the rigidity's controls.
 */
export function createStrokeMesh(
  rest: Float64Array,
  vertexCount: number,
  triangles: Uint32Array,
  triangleCount: number,
  anchored: Uint8Array,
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
  let free = 0;
  for (let i = 0; i < vertexCount; i++) if (!anchored[i]) free++;
  const rigidity =
    free > 0 && triangleCount > 0
      ? createMeshRigidity(rest, vertexCount, triangles, triangleCount, anchored)
      : null;
  return { edges: edgeArr, edgeRest, rigidity };
}

/**
 * Stretch over the mesh's edges: for `iterations` sweeps, each edge's ends move
 * toward or away from each other by 0.5·(l′ − l) (all of it on the free end when
 * the other is anchored), as for a line's adjacent samples (stretch.ts).
 */
export function stretchMesh(
  mesh: StrokeMesh,
  xy: Float64Array,
  anchored: Uint8Array,
  iterations: number,
): void {
  const { edges, edgeRest } = mesh;
  const m = edgeRest.length;
  for (let it = 0; it < iterations; it++) {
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
      const c = (d - edgeRest[e]) / (d * w);
      xy[i * 2] += dx * c * wi;
      xy[i * 2 + 1] += dy * c * wi;
      xy[j * 2] -= dx * c * wj;
      xy[j * 2 + 1] -= dy * c * wj;
    }
  }
}

/** Rigidity over the mesh's triangles, blended with the flow-moved positions by `strength`. */
export function stiffenMesh(mesh: StrokeMesh, xy: Float64Array, strength: number): void {
  if (mesh.rigidity && strength > 0) solveMeshRigidity(mesh.rigidity, xy, strength);
}
