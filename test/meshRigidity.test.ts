import { describe, expect, it } from 'vitest';
import { fc, test } from '@fast-check/vitest';
import Delaunator from 'delaunator';
import { createMeshRigidity, solveMeshRigidity } from '../src/core/strokes/meshRigidity.ts';
import { bandOrdering } from '../src/core/math/bandOrdering.ts';
import {
  addToEnvelope,
  createEnvelopeMatrix,
  factorEnvelope,
  solveEnvelopePairs,
} from '../src/core/math/envelopeCholesky.ts';

interface Mesh {
  rest: Float64Array;
  n: number;
  triangles: Uint32Array;
  triangleCount: number;
}

/** nx × ny vertices h apart, two triangles per cell (counter-clockwise, y up). */
function grid(nx: number, ny: number, h: number): Mesh {
  const rest = new Float64Array(nx * ny * 2);
  for (let j = 0; j < ny; j++) {
    for (let i = 0; i < nx; i++) {
      rest[(j * nx + i) * 2] = i * h;
      rest[(j * nx + i) * 2 + 1] = j * h;
    }
  }
  const t: number[] = [];
  for (let j = 0; j < ny - 1; j++) {
    for (let i = 0; i < nx - 1; i++) {
      const a = j * nx + i;
      t.push(a, a + 1, a + nx + 1, a, a + nx + 1, a + nx);
    }
  }
  return { rest, n: nx * ny, triangles: new Uint32Array(t), triangleCount: t.length / 3 };
}

/** Deterministic uniform numbers in [−1, 1) (mulberry32). */
function rng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) / 2 ** 32) * 2 - 1;
  };
}

/** p ↦ R(θ)·p + (tx, ty), on every vertex. */
function rigid(xy: Float64Array, theta: number, tx: number, ty: number): Float64Array {
  const c = Math.cos(theta);
  const s = Math.sin(theta);
  const out = new Float64Array(xy.length);
  for (let i = 0; i < xy.length; i += 2) {
    out[i] = c * xy[i] - s * xy[i + 1] + tx;
    out[i + 1] = s * xy[i] + c * xy[i + 1] + ty;
  }
  return out;
}

function maxDiff(a: Float64Array, b: Float64Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

/** Largest |edge length − rest edge length| over the mesh's triangle edges. */
function edgeLengthError(mesh: Mesh, xy: Float64Array): number {
  let d = 0;
  for (let t = 0; t < mesh.triangleCount; t++) {
    for (let e = 0; e < 3; e++) {
      const a = mesh.triangles[t * 3 + e];
      const b = mesh.triangles[t * 3 + ((e + 1) % 3)];
      const l0 = Math.sqrt(
        (mesh.rest[b * 2] - mesh.rest[a * 2]) ** 2 +
          (mesh.rest[b * 2 + 1] - mesh.rest[a * 2 + 1]) ** 2,
      );
      const l1 = Math.sqrt((xy[b * 2] - xy[a * 2]) ** 2 + (xy[b * 2 + 1] - xy[a * 2 + 1]) ** 2);
      d = Math.max(d, Math.abs(l1 - l0));
    }
  }
  return d;
}

/** Twice the signed area of each triangle. */
function signedAreas(mesh: Mesh, xy: Float64Array): Float64Array {
  const out = new Float64Array(mesh.triangleCount);
  for (let t = 0; t < mesh.triangleCount; t++) {
    const a = mesh.triangles[t * 3];
    const b = mesh.triangles[t * 3 + 1];
    const c = mesh.triangles[t * 3 + 2];
    out[t] =
      (xy[b * 2] - xy[a * 2]) * (xy[c * 2 + 1] - xy[a * 2 + 1]) -
      (xy[b * 2 + 1] - xy[a * 2 + 1]) * (xy[c * 2] - xy[a * 2]);
  }
  return out;
}

/** The rigid motion of rest that fits xy best (least squares, closed form), applied to rest. */
function bestRigidFit(rest: Float64Array, xy: Float64Array): Float64Array {
  const n = rest.length / 2;
  let px = 0;
  let py = 0;
  let qx = 0;
  let qy = 0;
  for (let i = 0; i < n; i++) {
    px += rest[i * 2] / n;
    py += rest[i * 2 + 1] / n;
    qx += xy[i * 2] / n;
    qy += xy[i * 2 + 1] / n;
  }
  let dot = 0;
  let cross = 0;
  for (let i = 0; i < n; i++) {
    const ax = rest[i * 2] - px;
    const ay = rest[i * 2 + 1] - py;
    const bx = xy[i * 2] - qx;
    const by = xy[i * 2 + 1] - qy;
    dot += ax * bx + ay * by;
    cross += ax * by - ay * bx;
  }
  const theta = Math.atan2(cross, dot);
  const out = rigid(rest, theta, 0, 0);
  const c = rigid(new Float64Array([px, py]), theta, 0, 0);
  for (let i = 0; i < n; i++) {
    out[i * 2] += qx - c[0];
    out[i * 2 + 1] += qy - c[1];
  }
  return out;
}

/** A 300 × 180 flag at 10 px, anchored along its left side (the pole). */
function flag() {
  const mesh = grid(31, 19, 10);
  const control = new Uint8Array(mesh.n);
  for (let j = 0; j < 19; j++) control[j * 31] = 1;
  return { mesh, control };
}

describe('mesh rigidity (as-rigid-as-possible, Igarashi et al. 2005)', () => {
  it('brings randomly perturbed free vertices back to rest when the controls are at rest', () => {
    const { mesh, control } = flag();
    const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
    expect(r.vertexCount).toBe(mesh.n);
    expect(r.freeCount).toBe(mesh.n - 19);
    const rand = rng(1);
    const xy = mesh.rest.slice();
    for (let i = 0; i < mesh.n; i++) {
      if (control[i]) continue;
      xy[i * 2] += rand() * 4;
      xy[i * 2 + 1] += rand() * 4;
    }
    solveMeshRigidity(r, xy, 1);
    expect(maxDiff(xy, mesh.rest)).toBeLessThan(1e-6);
  });

  it('makes every vertex follow a rigid motion of the controls', () => {
    const { mesh, control } = flag();
    const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
    const target = rigid(mesh.rest, 2.1, 640, -310);
    const rand = rng(2);
    // The flow moved everything along, the free vertices with some jitter.
    const near = target.map((v, i) => (control[i >> 1] ? v : v + rand() * 5));
    solveMeshRigidity(r, near, 1);
    expect(maxDiff(near, target)).toBeLessThan(1e-6);
    // The flow left the free vertices 700 px behind: the ε pull toward them is then
    // seen, ~1e-8 of the distance (ε / smallest eigenvalue), still far below a pixel.
    const behind = target.map((v, i) => (control[i >> 1] ? v : mesh.rest[i] + rand() * 5));
    solveMeshRigidity(r, behind, 1);
    expect(maxDiff(behind, target)).toBeLessThan(2e-5);
  });

  it('moves a loose blob (no control) rigidly: the rest shape fitted to the flow', () => {
    const mesh = grid(40, 25, 8);
    const r = createMeshRigidity(
      mesh.rest,
      mesh.n,
      mesh.triangles,
      mesh.triangleCount,
      new Uint8Array(mesh.n),
    );
    expect(r.freeCount).toBe(mesh.n);
    const rand = rng(3);
    // Far from the origin, so any loss of precision in the pull's direction would show.
    const xy = rigid(mesh.rest, -0.8, 5000, 3000);
    for (let i = 0; i < xy.length; i++) xy[i] += rand() * 3;
    const flow = xy.slice();
    solveMeshRigidity(r, xy, 1);
    expect(edgeLengthError(mesh, xy)).toBeLessThan(1e-6);
    expect(maxDiff(xy, bestRigidFit(mesh.rest, flow))).toBeLessThan(1e-6);
  });

  it('holds that at the integrator’s size cap (8,100 vertices) too', () => {
    const mesh = grid(90, 90, 6);
    const r = createMeshRigidity(
      mesh.rest,
      mesh.n,
      mesh.triangles,
      mesh.triangleCount,
      new Uint8Array(mesh.n),
    );
    const rand = rng(4);
    const xy = rigid(mesh.rest, 2.5, -2000, 700);
    for (let i = 0; i < xy.length; i++) xy[i] += rand() * 2;
    const flow = xy.slice();
    solveMeshRigidity(r, xy, 1);
    expect(edgeLengthError(mesh, xy)).toBeLessThan(1e-6);
    expect(maxDiff(xy, bestRigidFit(mesh.rest, flow))).toBeLessThan(1e-5);
  });

  it('turns a blob with one control rigidly about that control', () => {
    const mesh = grid(20, 12, 8);
    const control = new Uint8Array(mesh.n);
    control[0] = 1;
    const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
    const rand = rng(5);
    const xy = rigid(mesh.rest, 0.6, 30, 40);
    for (let i = 2; i < xy.length; i++) xy[i] += rand() * 3;
    const pinned = [xy[0], xy[1]];
    solveMeshRigidity(r, xy, 1);
    expect([xy[0], xy[1]]).toEqual(pinned);
    expect(edgeLengthError(mesh, xy)).toBeLessThan(1e-6);
  });

  it('bends a flag pulled by one corner without folding or crushing a triangle', () => {
    const { mesh, control } = flag();
    // The handle: the top right corner's 3 × 3 vertices (y up), opposite the pole. (A
    // single-vertex handle crushes the triangles around it on a mesh this fine: point
    // constraints are singular for this energy, as for any membrane.)
    const handle: number[] = [];
    for (let j = 16; j < 19; j++) for (let i = 28; i < 31; i++) handle.push(j * 31 + i);
    for (const v of handle) control[v] = 1;
    const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
    const rest = signedAreas(mesh, mesh.rest);
    for (const [dx, dy] of [
      [30, 30],
      [60, 0],
      [40, 90],
      [0, -80],
      [-30, 40],
    ]) {
      const xy = mesh.rest.slice();
      for (const v of handle) {
        xy[v * 2] += dx;
        xy[v * 2 + 1] += dy;
      }
      const flow = xy.slice();
      solveMeshRigidity(r, xy, 1);
      const areas = signedAreas(mesh, xy);
      for (let t = 0; t < mesh.triangleCount; t++) {
        expect(Math.sign(areas[t])).toBe(Math.sign(rest[t]));
        expect(areas[t] / rest[t]).toBeGreaterThan(0.5);
        expect(areas[t] / rest[t]).toBeLessThan(2);
      }
      // The controls are where the flow put them, and the rest moved.
      for (let i = 0; i < mesh.n; i++) {
        if (control[i]) expect([xy[i * 2], xy[i * 2 + 1]]).toEqual([flow[i * 2], flow[i * 2 + 1]]);
      }
      expect(maxDiff(xy, mesh.rest)).toBeGreaterThan(10);
    }
  });

  it('blends by strength: 0 changes nothing, 0.5 is the midpoint', () => {
    const { mesh, control } = flag();
    const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
    const rand = rng(6);
    const flow = mesh.rest.slice();
    for (let i = 0; i < flow.length; i++) flow[i] += rand() * 6;
    const none = flow.slice();
    solveMeshRigidity(r, none, 0);
    expect(none).toEqual(flow);
    const nan = flow.slice();
    solveMeshRigidity(r, nan, NaN);
    expect(nan).toEqual(flow);
    const full = flow.slice();
    solveMeshRigidity(r, full, 1);
    const half = flow.slice();
    solveMeshRigidity(r, half, 0.5);
    for (let i = 0; i < flow.length; i++) {
      expect(half[i]).toBeCloseTo((flow[i] + full[i]) / 2, 12);
      if (control[i >> 1]) expect(half[i]).toBe(flow[i]);
    }
    const over = flow.slice();
    solveMeshRigidity(r, over, 3);
    expect(over).toEqual(full);
  });

  it('is deterministic: same input, same output bit for bit', () => {
    const { mesh, control } = flag();
    const rand = rng(7);
    const flow = mesh.rest.slice();
    for (let i = 0; i < flow.length; i++) flow[i] += rand() * 10;
    const run = () => {
      const r = createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, mesh.triangleCount, control);
      const xy = flow.slice();
      for (let frame = 0; frame < 5; frame++) solveMeshRigidity(r, xy, 0.7);
      return xy;
    };
    const a = run();
    const b = run();
    for (let i = 0; i < a.length; i++) expect(Object.is(a[i], b[i])).toBe(true);
  });

  describe('degenerate input', () => {
    it('leaves out zero-area triangles and still works on the rest', () => {
      const { mesh, control } = flag();
      const n = mesh.n;
      // Three extra vertices on a line, one duplicate of vertex 40, and triangles
      // through them: collinear, repeated index, coincident vertices.
      const rest = new Float64Array((n + 4) * 2);
      rest.set(mesh.rest);
      rest.set([0, -10, 10, -10, 20, -10, mesh.rest[80], mesh.rest[81]], n * 2);
      const extra = [n, n + 1, n + 2, 40, 40, 41, 40, n + 3, 41];
      const triangles = new Uint32Array([...mesh.triangles, ...extra]);
      const r = createMeshRigidity(rest, n + 4, triangles, mesh.triangleCount + 3, control);
      // The collinear three and the duplicate are in no triangle that counts: pinned.
      expect(r.freeCount).toBe(n - 19);
      const rand = rng(8);
      const xy = rest.slice();
      for (let i = 0; i < xy.length; i++) if (!control[i >> 1]) xy[i] += rand() * 3;
      const flow = xy.slice();
      solveMeshRigidity(r, xy, 1);
      expect(maxDiff(xy.subarray(0, n * 2), mesh.rest)).toBeLessThan(1e-6);
      expect(xy.subarray(n * 2)).toEqual(flow.subarray(n * 2));
    });

    it('pins vertices outside every triangle to their flow position', () => {
      const mesh = grid(6, 5, 10);
      const rest = new Float64Array((mesh.n + 2) * 2);
      rest.set(mesh.rest);
      rest.set([500, 500, -70, 3], mesh.n * 2);
      const r = createMeshRigidity(
        rest,
        mesh.n + 2,
        mesh.triangles,
        mesh.triangleCount,
        new Uint8Array(mesh.n + 2),
      );
      expect(r.freeCount).toBe(mesh.n);
      const xy = rest.slice();
      for (let i = 0; i < xy.length; i++) xy[i] += Math.sin(i) * 2;
      const flow = xy.slice();
      solveMeshRigidity(r, xy, 1);
      expect(xy.subarray(mesh.n * 2)).toEqual(flow.subarray(mesh.n * 2));
      expect(maxDiff(xy.subarray(0, mesh.n * 2), flow.subarray(0, mesh.n * 2))).toBeGreaterThan(0);
    });

    it('does nothing with no triangle, all controls, no vertex, or bad indices', () => {
      const mesh = grid(5, 4, 10);
      const xy = mesh.rest.map((v, i) => v + Math.cos(i));
      const cases = [
        createMeshRigidity(mesh.rest, mesh.n, mesh.triangles, 0, new Uint8Array(mesh.n)),
        createMeshRigidity(
          mesh.rest,
          mesh.n,
          mesh.triangles,
          mesh.triangleCount,
          new Uint8Array(mesh.n).fill(1),
        ),
        createMeshRigidity(new Float64Array(0), 0, new Uint32Array(0), 0, new Uint8Array(0)),
        createMeshRigidity(
          mesh.rest,
          mesh.n,
          new Uint32Array([0, 1, 99, 2, 2, 2]),
          2,
          new Uint8Array(mesh.n),
        ),
        // More triangles claimed than given.
        createMeshRigidity(mesh.rest, mesh.n, new Uint32Array(0), 10, new Uint8Array(mesh.n)),
      ];
      for (const r of cases) {
        expect(r.freeCount).toBe(0);
        const out = xy.slice();
        solveMeshRigidity(r, out, 1);
        expect(out).toEqual(xy);
      }
    });

    it('never throws or gives NaN, from non-finite rest to huge flow positions', () => {
      const mesh = grid(8, 6, 10);
      const rest = mesh.rest.slice();
      rest[10] = NaN;
      rest[21] = Infinity;
      const needle = new Float64Array([0, 0, 1e-9, 0, 100, 50]);
      const inputs: [Float64Array, number, Uint32Array, number][] = [
        [rest, mesh.n, mesh.triangles, mesh.triangleCount],
        [needle, 3, new Uint32Array([0, 1, 2]), 1],
        [mesh.rest.map((v) => v * 1e-150), mesh.n, mesh.triangles, mesh.triangleCount],
        [mesh.rest.map((v) => v * 1e150), mesh.n, mesh.triangles, mesh.triangleCount],
      ];
      for (const [re, n, tri, tc] of inputs) {
        const control = new Uint8Array(n);
        control[0] = 1;
        for (const flowScale of [0, 1, 1e-300, 1e300, -1e308]) {
          const r = createMeshRigidity(re, n, tri, tc, control);
          const xy = new Float64Array(n * 2).map((_, i) => Math.sin(i) * flowScale);
          solveMeshRigidity(r, xy, 1);
          for (const v of xy) expect(Number.isFinite(v)).toBe(true);
        }
      }
    });
  });

  // Random point sets, meshed by Delaunay: finite output, and equivariance under rigid
  // motions (moving the flow positions by T moves the result by T). The points are on
  // a whole-pixel grid, distinct, as a mesh's vertices are (a lattice 9 px apart and
  // the outline's 6 px samples): points 1e-30 apart made sliver triangles whose solve
  // is too ill-conditioned for the 1e-6 bound (seed −28769689).
  const cloud = fc
    .uniqueArray(
      fc.tuple(
        fc.integer({ min: 0, max: 200 }),
        fc.integer({ min: 0, max: 120 }),
        fc.boolean(),
        fc.double({ min: -8, max: 8, noNaN: true }),
        fc.double({ min: -8, max: 8, noNaN: true }),
      ),
      { minLength: 3, maxLength: 60, selector: (p) => `${p[0]},${p[1]}` },
    )
    .map((pts) => ({
      rest: Float64Array.from(pts.flatMap((p) => [p[0], p[1]])),
      control: Uint8Array.from(pts.map((p) => (p[2] ? 1 : 0))),
      jitter: Float64Array.from(pts.flatMap((p) => [p[3], p[4]])),
    }));

  test.prop([
    cloud,
    fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
    fc.double({ min: -1000, max: 1000, noNaN: true }),
    fc.double({ min: -1000, max: 1000, noNaN: true }),
    fc.double({ min: 0, max: 1, noNaN: true }),
  ])('random meshes: finite output, rigid-motion equivariant', (m, theta, tx, ty, strength) => {
    const n = m.rest.length / 2;
    const triangles = new Delaunator(m.rest).triangles;
    const r = createMeshRigidity(m.rest, n, triangles, triangles.length / 3, m.control);
    const flow = m.rest.map((v, i) => v + m.jitter[i]);
    const a = flow.slice();
    solveMeshRigidity(r, a, strength);
    const b = rigid(flow, theta, tx, ty);
    solveMeshRigidity(r, b, strength);
    const moved = rigid(a, theta, tx, ty);
    for (let i = 0; i < a.length; i++) {
      expect(Number.isFinite(a[i])).toBe(true);
      expect(Math.abs(b[i] - moved[i])).toBeLessThan(1e-6);
    }
  });
});

describe('the sparse machinery under it', () => {
  it('envelope Cholesky solves real and Hermitian systems like a dense solve', () => {
    const rand = rng(11);
    const n = 40;
    const first = Int32Array.from({ length: n }, (_, r) => Math.max(0, r - 1 - ((r * 7) % 6)));
    for (const complex of [false, true]) {
      // A = diagonally dominant, entries only inside the envelope.
      const re = new Float64Array(n * n);
      const im = new Float64Array(n * n);
      const m = createEnvelopeMatrix(first, complex);
      for (let r = 0; r < n; r++) {
        for (let c = first[r]; c < r; c++) {
          const a = rand();
          const b = complex ? rand() : 0;
          addToEnvelope(m, r, c, a, b);
          re[r * n + c] = re[c * n + r] = a;
          im[r * n + c] = b;
          im[c * n + r] = -b;
        }
        addToEnvelope(m, r, r, 20);
        re[r * n + r] = 20;
      }
      expect(factorEnvelope(m)).toBe(true);
      const z = Float64Array.from({ length: n * 2 }, () => rand());
      // b = A·z, complex or as two real right-hand sides (x and y of each pair).
      const b = new Float64Array(n * 2);
      for (let r = 0; r < n; r++) {
        for (let c = 0; c < n; c++) {
          const zr = z[c * 2];
          const zi = z[c * 2 + 1];
          b[r * 2] += re[r * n + c] * zr - im[r * n + c] * zi;
          b[r * 2 + 1] += re[r * n + c] * zi + im[r * n + c] * zr;
        }
      }
      solveEnvelopePairs(m, b);
      expect(maxDiff(b, z)).toBeLessThan(1e-12);
    }
    const bad = createEnvelopeMatrix(new Int32Array([0, 0]));
    addToEnvelope(bad, 0, 0, 1);
    addToEnvelope(bad, 1, 0, 2);
    addToEnvelope(bad, 1, 1, 1);
    expect(factorEnvelope(bad)).toBe(false);
  });

  it('orders a grid’s vertices for a band about as wide as its short side', () => {
    const mesh = grid(50, 12, 1);
    const n = mesh.n;
    const sets: number[][] = Array.from({ length: n }, () => []);
    for (let k = 0; k < mesh.triangles.length; k += 3) {
      for (let e = 0; e < 3; e++) {
        const a = mesh.triangles[k + e];
        const b = mesh.triangles[k + ((e + 1) % 3)];
        if (!sets[a].includes(b)) sets[a].push(b);
        if (!sets[b].includes(a)) sets[b].push(a);
      }
    }
    const start = new Int32Array(n + 1);
    for (let i = 0; i < n; i++) start[i + 1] = start[i] + sets[i].length;
    const neighbors = Int32Array.from(sets.flatMap((s) => s.sort((a, b) => a - b)));
    const include = new Uint8Array(n).fill(1);
    include[0] = include[n - 1] = 0;
    const order = bandOrdering(start, neighbors, include);
    expect([...order].sort((a, b) => a - b)).toEqual([...Array(n).keys()].slice(1, n - 1));
    const pos = new Int32Array(n).fill(-1);
    order.forEach((v, k) => (pos[v] = k));
    let bw = 0;
    for (let i = 0; i < n; i++) {
      for (let s = start[i]; s < start[i + 1]; s++) {
        if (pos[i] >= 0 && pos[neighbors[s]] >= 0) bw = Math.max(bw, pos[i] - pos[neighbors[s]]);
      }
    }
    expect(bw).toBeLessThanOrEqual(14); // natural row order: 13
  });
});
