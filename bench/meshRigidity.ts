/**
 * Timing of the mesh rigidity solver (src/core/strokes/meshRigidity.ts): creation (ordering,
 * assembly, both factorizations) and one solve, on flag-like meshes of ~500, 1,500,
 * 4,000 and 8,192 vertices, anchored along the left side (the pole).
 * Two meshes per size: a regular grid (two triangles per cell) and the Delaunay
 * triangulation of a jittered grid (Delaunator), the integrator's likely input.
 *
 *   npx tsx bench/meshRigidity.ts
 *
 * Prints medians (ms). Creation is timed cold (first call in this process, as a page
 * would see it) and warm (median of the later calls).
 */
import { performance } from 'node:perf_hooks';
import Delaunator from 'delaunator';
import { createMeshRigidity, solveMeshRigidity } from '../src/core/strokes/meshRigidity.ts';
import { stats } from './measure.ts';

interface Mesh {
  name: string;
  rest: Float64Array;
  n: number;
  triangles: Uint32Array;
  triangleCount: number;
  control: Uint8Array;
}

/** A 5:3 flag of about `target` vertices, pole on the left (x = 0). */
function flag(target: number, delaunay: boolean): Mesh {
  const ny = Math.max(2, Math.round(Math.sqrt((target * 3) / 5)));
  const nx = Math.max(2, Math.round(target / ny));
  const h = 300 / (nx - 1);
  const n = nx * ny;
  const rest = new Float64Array(n * 2);
  let seed = 12345;
  const rand = () => ((seed = (seed * 1103515245 + 12345) >>> 0) / 2 ** 32) * 2 - 1;
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      const inner = delaunay && i > 0 && i < nx - 1 && j > 0 && j < ny - 1;
      rest[(j * nx + i) * 2] = i * h + (inner ? rand() * 0.3 * h : 0);
      rest[(j * nx + i) * 2 + 1] = j * h + (inner ? rand() * 0.3 * h : 0);
    }
  }
  let triangles: Uint32Array;
  if (delaunay) {
    triangles = new Delaunator(rest).triangles;
  } else {
    const t: number[] = [];
    for (let j = 0; j < ny - 1; j++) {
      for (let i = 0; i < nx - 1; i++) {
        const a = j * nx + i;
        t.push(a, a + 1, a + nx + 1, a, a + nx + 1, a + nx);
      }
    }
    triangles = new Uint32Array(t);
  }
  const control = new Uint8Array(n);
  for (let j = 0; j < ny; j++) control[j * nx] = 1;
  return {
    name: `${delaunay ? 'delaunay' : 'grid'} ${nx}×${ny}`,
    rest,
    n,
    triangles,
    triangleCount: triangles.length / 3,
    control,
  };
}

function time(mesh: Mesh, first: boolean): void {
  const t0 = performance.now();
  const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, mesh.control);
  const cold = performance.now() - t0;
  const creates: number[] = [];
  for (let k = 0; k < 5; k++) {
    const t = performance.now();
    createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, mesh.control);
    creates.push(performance.now() - t);
  }
  // A waving flag: the flow has moved every vertex off the rest shape.
  const flow = new Float64Array(mesh.n * 2);
  const xy = new Float64Array(mesh.n * 2);
  const solves: number[] = [];
  for (let frame = 0; frame < 400; frame++) {
    for (let i = 0; i < mesh.n; i++) {
      const x = mesh.rest[i * 2];
      flow[i * 2] = x;
      flow[i * 2 + 1] = mesh.rest[i * 2 + 1] + 10 * Math.sin(x / 40 + frame / 10) * (x / 300);
    }
    xy.set(flow);
    const t = performance.now();
    solveMeshRigidity(r, xy, 1);
    if (frame >= 100) solves.push(performance.now() - t);
  }
  const c = stats(creates);
  const s = stats(solves);
  console.log(
    `${mesh.name.padEnd(16)} n ${String(mesh.n).padStart(5)}  tri ${String(mesh.triangleCount).padStart(5)}` +
      `  create ${first ? `cold ${cold.toFixed(1)} / ` : ''}warm ${c.median.toFixed(1)} ms` +
      `  solve ${s.median.toFixed(3)} ms (p10 ${s.p10.toFixed(3)}, p90 ${s.p90.toFixed(3)})`,
  );
}

let first = true;
for (const target of [500, 1500, 4000, 8192]) {
  for (const delaunay of [false, true]) {
    time(flag(target, delaunay), first);
    first = false;
  }
}
