import { describe, expect, it } from 'vitest';
import { meshInterior, signedArea } from '../src/core/strokes/meshInterior.ts';
import { stretchMesh } from '../src/core/strokes/strokeMesh.ts';
import { sampleStroke } from '../src/core/strokes/sampleStroke.ts';
import { compileStrokeAt, compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { triangulateOutline } from '../src/core/strokes/triangulate.ts';
import { isSimplePolygon } from '../src/core/math/isSimplePolygon.ts';
import { motionOffset } from '../src/core/sim/motion.ts';
import { blendFrame } from '../src/clip/blendFrame.ts';
import { captureShape } from '../src/clip/frameShape.ts';
import type { Layer, Point, Scene, Stroke } from '../src/core/format/scene.ts';
import type { StrokeView } from '../src/core/sim/frame.ts';
import { brush, layer, scene, stroke } from './support/makeScene.ts';

/** The corners of an axis-aligned rectangle, clockwise on screen (y down). */
function rect(x: number, y: number, w: number, h: number): Point[] {
  return [
    [x, y],
    [x + w, y],
    [x + w, y + h],
    [x, y + h],
  ];
}

/**
 * The Cloth recipe as the flag was tuned with it (commit 0fbf6a0), written out rather
 * than read from MATERIALS so that a re-tuned recipe does not change what is tested.
 */
const CLOTH = { material: 'cloth', stretch: 14, rigidity: 0.02, elasticity: 0.005 };
/** Fire's recipe (the constraint values matter little: the fill is an outline). */
const FIRE = { material: 'fire', stretch: 3, rigidity: 0, elasticity: 0.04 };

/** The flag's cloth: 300 × 180 px, filled. */
const RECT = rect(200, 140, 300, 180);
const RECT_AREA = 300 * 180;

function filled(over: Partial<Stroke> = {}): Stroke {
  return stroke({ id: 'cloth', points: RECT, closed: true, fill: '#dc2626', ...over });
}

/** A wind brush blowing left to right across the rectangle's middle. */
const gust = brush({
  id: 'gust',
  particle: 'wind',
  path: [
    [120, 230],
    [760, 230],
  ],
  interval: 14,
  speed: 4,
  strength: 0.05,
  size: 130,
});

function oneLayer(over: Partial<Layer>): Scene {
  return scene({ width: 800, height: 600, layers: [layer(over)] });
}

function run(w: World, frames: number): void {
  for (let i = 0; i < frames; i++) step(w);
}

const view = (w: World, l = 0, s = 0): StrokeView => frameOf(w).layers[l].strokes[s];

/** Signed area of triangle t of `tris` over positions `xy`. */
function triArea(xy: ArrayLike<number>, tris: ArrayLike<number>, t: number): number {
  const a = tris[t * 3];
  const b = tris[t * 3 + 1];
  const c = tris[t * 3 + 2];
  const abx = xy[b * 2] - xy[a * 2];
  const aby = xy[b * 2 + 1] - xy[a * 2 + 1];
  const acx = xy[c * 2] - xy[a * 2];
  const acy = xy[c * 2 + 1] - xy[a * 2 + 1];
  return (abx * acy - aby * acx) / 2;
}

/** Even–odd point in polygon (written independently of meshInterior's). */
function insidePolygon(xy: Float64Array, n: number, x: number, y: number): boolean {
  let odd = false;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const [xi, yi, xj, yj] = [xy[i * 2], xy[i * 2 + 1], xy[j * 2], xy[j * 2 + 1]];
    if (yi > y !== yj > y && x < xi + ((y - yi) * (xj - xi)) / (yj - yi)) odd = !odd;
  }
  return odd;
}

function distanceToPolygon(xy: Float64Array, n: number, x: number, y: number): number {
  let best = Infinity;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    const ax = xy[i * 2];
    const ay = xy[i * 2 + 1];
    const dx = xy[j * 2] - ax;
    const dy = xy[j * 2 + 1] - ay;
    const l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return best;
}

/** Smallest distance between two of the points [x, y, …]. */
function minPairDistance(pts: Float64Array): number {
  let best = Infinity;
  for (let i = 0; i < pts.length; i += 2)
    for (let j = i + 2; j < pts.length; j += 2)
      best = Math.min(best, Math.hypot(pts[j] - pts[i], pts[j + 1] - pts[i + 1]));
  return best;
}

/** Deterministic uniform numbers in [−1, 1) (mulberry32). */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return (((t ^ (t >>> 14)) >>> 0) / 4294967296) * 2 - 1;
  };
}

describe('meshInterior', () => {
  const smp = sampleStroke(RECT, true);
  const n = smp.u.length;

  it('puts every point inside the outline and at least h/2 from it', () => {
    expect(smp.spacing).toBeCloseTo(6, 9);
    const h = 1.5 * smp.spacing;
    const pts = meshInterior(smp.xy, n, smp.spacing, 4096);
    // About one point per lattice cell of (√3/2)·h² (minus the h/2 margin).
    const cells = RECT_AREA / ((Math.sqrt(3) / 2) * h * h);
    expect(pts.length / 2).toBeGreaterThan(0.8 * cells);
    expect(pts.length / 2).toBeLessThanOrEqual(cells);
    for (let k = 0; k < pts.length; k += 2) {
      expect(insidePolygon(smp.xy, n, pts[k], pts[k + 1])).toBe(true);
      expect(distanceToPolygon(smp.xy, n, pts[k], pts[k + 1])).toBeGreaterThanOrEqual(h / 2 - 1e-9);
    }
    // A lattice of pitch h: no two points closer than that.
    expect(minPairDistance(pts)).toBeGreaterThanOrEqual(h - 1e-9);
  });

  it('puts none in the notch of an L', () => {
    const L: Point[] = [
      [0, 0],
      [300, 0],
      [300, 100],
      [100, 100],
      [100, 300],
      [0, 300],
    ];
    const l = sampleStroke(L, true);
    const m = l.u.length;
    const h = 1.5 * l.spacing;
    const pts = meshInterior(l.xy, m, l.spacing, 4096);
    expect(pts.length).toBeGreaterThan(0);
    let arm = 0;
    for (let k = 0; k < pts.length; k += 2) {
      const [x, y] = [pts[k], pts[k + 1]];
      // The notch is x > 100, y > 100; nothing there, nor within h/2 of its sides.
      expect(x <= 100 - h / 2 + 1e-9 || y <= 100 - h / 2 + 1e-9).toBe(true);
      expect(x > 0 && x < 300 && y > 0 && y < 300).toBe(true);
      if (x > 150 || y > 150) arm++;
    }
    // Both arms are filled, not just the corner square.
    expect(arm).toBeGreaterThan(0);
  });

  it('coarsens the lattice so that at most `room` points fit a big rectangle', () => {
    const big = sampleStroke(rect(0, 0, 2000, 1500), true);
    const m = big.u.length;
    const h = 1.5 * big.spacing;
    // Uncapped, a lattice of pitch h would hold some 42,000 points.
    expect(3e6 / ((Math.sqrt(3) / 2) * h * h)).toBeGreaterThan(40_000);
    for (const room of [4096 - m, 1000, 100]) {
      const pts = meshInterior(big.xy, m, big.spacing, room);
      expect(pts.length / 2).toBeLessThanOrEqual(room);
      // Coarsened, not cut off: the points still spread over the whole rectangle.
      expect(pts.length / 2).toBeGreaterThan(0.5 * room);
      expect(minPairDistance(pts)).toBeGreaterThan(h);
      let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
      for (let k = 0; k < pts.length; k += 2) {
        x0 = Math.min(x0, pts[k]);
        x1 = Math.max(x1, pts[k]);
        y0 = Math.min(y0, pts[k + 1]);
        y1 = Math.max(y1, pts[k + 1]);
      }
      expect(x1 - x0).toBeGreaterThan(1500);
      expect(y1 - y0).toBeGreaterThan(1000);
    }
  });

  it('keeps to `room` when the area misjudges the count (a bow tie’s lobes cancel)', () => {
    const bow = sampleStroke(
      [
        [0, 0],
        [400, 300],
        [400, 0],
        [0, 300],
      ],
      true,
    );
    const m = bow.u.length;
    // Lobes of 30,000 px² each, of opposite signs.
    expect(Math.abs(signedArea(bow.xy, m))).toBeLessThan(100);
    const all = meshInterior(bow.xy, m, bow.spacing, 4096);
    expect(all.length / 2).toBeGreaterThan(500);
    for (const room of [50, 200]) {
      const pts = meshInterior(bow.xy, m, bow.spacing, room);
      expect(pts.length / 2).toBeLessThanOrEqual(room);
      expect(pts.length / 2).toBeGreaterThan(0);
    }
  });

  it('gives none for a degenerate outline or no room', () => {
    const collinear = Float64Array.of(0, 0, 100, 100, 200, 200, 300, 300);
    expect(meshInterior(collinear, 4, 6, 4096).length).toBe(0);
    const flat = Float64Array.of(0, 50, 100, 50, 200, 50);
    expect(meshInterior(flat, 3, 6, 4096).length).toBe(0);
    const pair = Float64Array.of(0, 0, 300, 0, 300, 180, 0, 180);
    expect(meshInterior(pair, 2, 6, 4096).length).toBe(0);
    expect(meshInterior(smp.xy, 0, 6, 4096).length).toBe(0);
    expect(meshInterior(smp.xy, n, smp.spacing, 0).length).toBe(0);
  });

  it('is deterministic', () => {
    const a = meshInterior(smp.xy, n, smp.spacing, 4096);
    const b = meshInterior(smp.xy.slice(), n, smp.spacing, 4096);
    expect(Array.from(b)).toEqual(Array.from(a));
    const c = meshInterior(smp.xy, n, smp.spacing, 300);
    const d = meshInterior(smp.xy, n, smp.spacing, 300);
    expect(Array.from(d)).toEqual(Array.from(c));
  });
});

describe('a meshed stroke', () => {
  it.each([
    ['custom', { material: 'custom' }],
    ['absent', {}],
    ['cloth', { material: 'cloth' }],
  ] as const)(
    'material %s: compiles with interior vertices, triangles covering the drawn area',
    (_, over) => {
      const w = compile(oneLayer({ ...over, strokes: [filled()] }));
      const v = view(w);
      const vertices = v.vertices;
      expect(vertices).not.toBeNull();
      if (!vertices) return;
      const vc = vertices.length / 2;
      expect(vc).toBeGreaterThan(v.count);
      // The outline comes first, and is the frame's xy.
      expect(Array.from(vertices.subarray(0, v.count * 2))).toEqual(Array.from(v.xy));
      const poly = Math.abs(signedArea(v.xy, v.count));
      expect(poly).toBeCloseTo(RECT_AREA, 6);
      const tris = v.triangles;
      expect(tris).not.toBeNull();
      if (!tris) return;
      expect(tris.length % 3).toBe(0);
      const nt = tris.length / 3;
      let sum = 0;
      const sign = Math.sign(triArea(vertices, tris, 0));
      const used = new Uint8Array(vc);
      for (let t = 0; t < nt; t++) {
        const [a, b, c] = [tris[t * 3], tris[t * 3 + 1], tris[t * 3 + 2]];
        expect(a < vc && b < vc && c < vc).toBe(true);
        expect(a !== b && b !== c && a !== c).toBe(true);
        const area = triArea(vertices, tris, t);
        // Not degenerate (the smallest cell of a 6 px outline and 9 px lattice is far bigger).
        expect(Math.abs(area)).toBeGreaterThan(1e-3);
        // One orientation throughout: no triangle is folded over another.
        expect(Math.sign(area)).toBe(sign);
        sum += Math.abs(area);
        used[a] = used[b] = used[c] = 1;
      }
      expect(Math.abs(sum - poly) / poly).toBeLessThan(1e-6);
      // Every vertex is part of the mesh.
      expect(used.every((u) => u === 1)).toBe(true);
    },
  );

  it('gives each vertex its texture coordinates from the placement, fixed as it moves', () => {
    const tex = { image: 'data:image/png;base64,', x: 180, y: 120, width: 400, height: 250 };
    const w = compile(
      oneLayer({
        ...CLOTH,
        strokes: [filled({ fill: null, texture: tex, anchors: [[0, 0.01]] })],
        brushes: [gust],
      }),
    );
    const v0 = view(w);
    const drawn = v0.vertices?.slice();
    const uv0 = v0.texture?.uv.slice();
    expect(drawn).toBeDefined();
    expect(uv0).toBeDefined();
    if (!drawn || !uv0) return;
    expect(drawn.length / 2).toBeGreaterThan(v0.count);
    expect(uv0.length).toBe(drawn.length);
    for (let i = 0; i < drawn.length; i += 2) {
      expect(uv0[i]).toBeCloseTo((drawn[i] - tex.x) / tex.width, 12);
      expect(uv0[i + 1]).toBeCloseTo((drawn[i + 1] - tex.y) / tex.height, 12);
    }
    run(w, 60);
    const v1 = view(w);
    expect(Array.from(v1.texture?.uv ?? [])).toEqual(Array.from(uv0));
    // The vertices did move: the coordinates travel with them.
    let moved = 0;
    const now = v1.vertices ?? new Float64Array(0);
    for (let i = 0; i < drawn.length; i++) moved = Math.max(moved, Math.abs(now[i] - drawn[i]));
    expect(moved).toBeGreaterThan(0.5);
  });

  it('stays a mesh when textured on a fluid layer', () => {
    const tex = { image: 'data:image/png;base64,', x: 200, y: 140, width: 300, height: 180 };
    const w = compile(oneLayer({ material: 'fire', strokes: [filled({ texture: tex })] }));
    const v = view(w);
    expect(v.vertices).not.toBeNull();
    expect((v.vertices?.length ?? 0) / 2).toBeGreaterThan(v.count);
  });
});

describe('stretchMesh', () => {
  it('brings every edge toward its rest length and never moves anchored vertices', () => {
    const st = compileStrokeAt(filled({ anchors: [[0, 0.1]] }), { x: 0, y: 0 });
    const mesh = st.mesh;
    expect(mesh).not.toBeNull();
    if (!mesh) return;
    const n = st.vertexCount;
    const anchored = st.s.anchored.subarray(0, n);
    expect(anchored.reduce((a, b) => a + b, 0)).toBeGreaterThan(0);
    const maxError = (xy: Float64Array): number => {
      let worst = 0;
      for (let e = 0; e < mesh.edgeRest.length; e++) {
        const i = mesh.edges[e * 2];
        const j = mesh.edges[e * 2 + 1];
        const d = Math.hypot(xy[j * 2] - xy[i * 2], xy[j * 2 + 1] - xy[i * 2 + 1]);
        worst = Math.max(worst, Math.abs(d - mesh.edgeRest[e]) / mesh.edgeRest[e]);
      }
      return worst;
    };
    // At rest the constraint is satisfied: nothing moves.
    const rest = st.s.home.slice(0, n * 2);
    const still = rest.slice();
    stretchMesh(mesh, still, anchored, 5);
    expect(maxError(still)).toBeLessThan(1e-12);
    for (let i = 0; i < still.length; i++) expect(still[i]).toBeCloseTo(rest[i], 9);

    const random = rng(7);
    const xy = rest.slice();
    // Free vertices only: the step never moves anchored ones, so an edge between two
    // anchored vertices keeps its rest length.
    for (let i = 0; i < n; i++) {
      if (anchored[i]) continue;
      xy[i * 2] += 2 * random();
      xy[i * 2 + 1] += 2 * random();
    }
    const pinned = Array.from(anchored, (a, i) => (a ? [xy[i * 2], xy[i * 2 + 1]] : null));
    const errors = [maxError(xy)];
    for (const iterations of [1, 5, 20, 100]) {
      stretchMesh(mesh, xy, anchored, iterations);
      errors.push(maxError(xy));
      pinned.forEach((p, i) => {
        if (!p) return;
        expect(xy[i * 2]).toBe(p[0]);
        expect(xy[i * 2 + 1]).toBe(p[1]);
      });
    }
    for (let k = 1; k < errors.length; k++) expect(errors[k]).toBeLessThan(errors[k - 1]);
    // Each projection puts its edge at its rest length: after a sweep the last edge
    // projected is exact.
    const last = mesh.edgeRest.length - 1;
    const once = rest.slice();
    for (let i = 0; i < n; i++) {
      if (anchored[i]) continue;
      once[i * 2] += 3 * random();
      once[i * 2 + 1] += 3 * random();
    }
    stretchMesh(mesh, once, anchored, 1);
    const [a, b] = [mesh.edges[last * 2], mesh.edges[last * 2 + 1]];
    const d = Math.hypot(once[b * 2] - once[a * 2], once[b * 2 + 1] - once[a * 2 + 1]);
    expect(d).toBeCloseTo(mesh.edgeRest[last], 9);
    expect(errors[errors.length - 1]).toBeLessThan(0.2 * errors[0]);
    expect(xy.every(Number.isFinite)).toBe(true);
  });
});

describe('the Cloth recipe on a flag', () => {
  it('keeps anchors in place, flips no triangle and keeps the area over 600 frames', () => {
    const w = compile(
      oneLayer({
        ...CLOTH,
        strokes: [
          filled({
            anchors: [
              [0, 0.01],
              [0.76, 1],
            ],
          }),
        ],
        brushes: [gust],
      }),
    );
    const mesh = w.layers[0].strokes[0].mesh;
    expect(mesh).not.toBeNull();
    if (!mesh) return;
    const v0 = view(w);
    const drawn = v0.vertices?.slice() ?? new Float64Array(0);
    const tris = v0.triangles?.slice() ?? new Uint32Array(0);
    const n = v0.count;
    expect(drawn.length / 2).toBeGreaterThan(n);
    const anchored = Array.from(v0.anchored);
    // The pole side: x = 200 from top to bottom.
    expect(anchored.filter((a) => a).length).toBeGreaterThan(20);
    const signs = Array.from({ length: tris.length / 3 }, (_, t) =>
      Math.sign(triArea(drawn, tris, t)),
    );
    let moved = 0;
    for (let f = 1; f <= 600; f++) {
      step(w);
      const v = view(w);
      const xy = v.vertices ?? new Float64Array(0);
      expect(xy.length).toBe(drawn.length);
      // Counted, then one expectation: an expect per vertex and frame would take seconds.
      let off = 0;
      for (let i = 0; i < n; i++)
        if (anchored[i] && (xy[i * 2] !== drawn[i * 2] || xy[i * 2 + 1] !== drawn[i * 2 + 1]))
          off++;
      expect(off).toBe(0);
      if (f % 10 !== 0 && f !== 600) continue;
      expect(xy.every(Number.isFinite)).toBe(true);
      expect(Array.from(v.triangles ?? [])).toEqual(Array.from(tris));
      let flipped = 0;
      for (let t = 0; t < signs.length; t++)
        if (Math.sign(triArea(xy, tris, t)) !== signs[t]) flipped++;
      expect(flipped).toBe(0);
      // Stretch keeps the edges: none strays far from its rest length (without the
      // stretch stage some reach 12× theirs while the area still looks right).
      let worstEdge = 0;
      for (let e = 0; e < mesh.edgeRest.length; e++) {
        const i = mesh.edges[e * 2];
        const j = mesh.edges[e * 2 + 1];
        const len = Math.hypot(xy[j * 2] - xy[i * 2], xy[j * 2 + 1] - xy[i * 2 + 1]);
        worstEdge = Math.max(worstEdge, Math.abs(len - mesh.edgeRest[e]) / mesh.edgeRest[e]);
      }
      expect(worstEdge).toBeLessThan(0.5);
      const area = Math.abs(signedArea(v.xy, n));
      expect(area).toBeGreaterThan(0.85 * RECT_AREA);
      expect(area).toBeLessThan(1.15 * RECT_AREA);
      for (let i = 0; i < xy.length; i++) moved = Math.max(moved, Math.abs(xy[i] - drawn[i]));
    }
    // The wind did move the cloth (else the rest would hold trivially).
    expect(moved).toBeGreaterThan(2);
  });
});

describe('a fluid fill', () => {
  const fire = () => compile(oneLayer({ ...FIRE, strokes: [filled()], brushes: [gust] }));

  it('is an outline: no vertices, the outline’s triangles, remade as it moves', () => {
    const w = fire();
    const v0 = view(w);
    expect(v0.vertices).toBeNull();
    const count0 = v0.count;
    let changed = false;
    for (let f = 0; f <= 120; f++) {
      if (f > 0) step(w);
      const v = view(w);
      expect(v.vertices).toBeNull();
      if (v.count !== count0) changed = true;
      if (f % 20 !== 0) continue;
      const tris = v.triangles;
      expect(tris).not.toBeNull();
      if (!tris) return;
      expect(tris.length / 3).toBeGreaterThan(0);
      expect(tris.every((i) => i < v.count)).toBe(true);
      // Made from the outline as it is now (not kept from an earlier shape).
      const expected = new Uint32Array(Math.max(0, v.count - 2) * 3);
      const nt = triangulateOutline(v.xy.slice(), v.count, expected);
      expect(Array.from(tris)).toEqual(Array.from(expected.subarray(0, nt * 3)));
      if (isSimplePolygon(v.xy, v.count)) {
        let sum = 0;
        for (let t = 0; t < tris.length / 3; t++) sum += Math.abs(triArea(v.xy, tris, t));
        const poly = Math.abs(signedArea(v.xy, v.count));
        expect(Math.abs(sum - poly) / poly).toBeLessThan(1e-6);
      }
    }
    // Resampled like a line: the sample count follows the outline's length.
    expect(changed).toBe(true);
  });
});

describe('patchWorld and meshes', () => {
  it('switching material recompiles filled strokes as fluid, then as meshes again', () => {
    const doc = oneLayer({ material: 'custom', strokes: [filled()], brushes: [gust] });
    const w = compile(doc);
    const drawn = view(w).vertices?.slice();
    expect(drawn).toBeDefined();
    run(w, 40);
    const l0 = doc.layers[0];
    const asFire: Scene = { ...doc, layers: [{ ...l0, material: 'fire' }] };
    patchWorld(w, asFire);
    expect(w.layers[0].strokes[0].doc).toBe(l0.strokes[0]);
    let v = view(w);
    expect(v.vertices).toBeNull();
    expect(v.triangles?.every((i) => i < v.count)).toBe(true);
    run(w, 20);
    expect(view(w).vertices).toBeNull();
    const asCloth: Scene = { ...doc, layers: [{ ...l0, material: 'cloth' }] };
    patchWorld(w, asCloth);
    v = view(w);
    expect(v.vertices).not.toBeNull();
    // Again a mesh, started from its drawn shape.
    expect(Array.from(v.vertices ?? [])).toEqual(Array.from(drawn ?? []));
    run(w, 5);
    expect(view(w).vertices?.length).toBe(drawn?.length);
  });

  it('a colour change of a meshed stroke keeps its vertex positions', () => {
    const doc = oneLayer({ material: 'cloth', strokes: [filled()], brushes: [gust] });
    const w = compile(doc);
    const drawn = view(w).vertices?.slice() ?? new Float64Array(0);
    run(w, 60);
    const before = view(w).vertices?.slice() ?? new Float64Array(0);
    // It moved, so keeping and restarting differ.
    expect(before.some((x, i) => Math.abs(x - drawn[i]) > 0.5)).toBe(true);
    const l0 = doc.layers[0];
    const recoloured: Scene = {
      ...doc,
      layers: [{ ...l0, strokes: [{ ...l0.strokes[0], color: '#000000', fill: '#2563eb' }] }],
    };
    patchWorld(w, recoloured);
    const v = view(w);
    expect(v.color).toBe('#000000');
    expect(v.fill).toBe('#2563eb');
    expect(Array.from(v.vertices ?? [])).toEqual(Array.from(before));
  });
});

describe('blendFrame and meshes', () => {
  it('weight 1 gives the target’s vertices exactly; weight 0 the frame', () => {
    const w = compile(oneLayer({ ...CLOTH, strokes: [filled()], brushes: [gust] }));
    run(w, 30);
    const target = captureShape(frameOf(w));
    const goal = target.layers[0].strokes[0].vertices;
    expect(goal).not.toBeNull();
    if (!goal) return;
    run(w, 40);
    const frame = frameOf(w);
    const own = frame.layers[0].strokes[0].vertices?.slice() ?? new Float64Array(0);
    expect(own.some((x, i) => x !== goal[i])).toBe(true);

    expect(blendFrame(frame, target, 0)).toBe(frame);

    const full = blendFrame(frame, target, 1).layers[0].strokes[0];
    expect(Array.from(full.vertices ?? [])).toEqual(Array.from(goal));
    expect(Array.from(full.xy)).toEqual(Array.from(goal.subarray(0, full.count * 2)));
    // The frame's own arrays are left alone.
    expect(Array.from(frame.layers[0].strokes[0].vertices ?? [])).toEqual(Array.from(own));

    const half = blendFrame(frame, target, 0.5).layers[0].strokes[0].vertices;
    expect(half?.length).toBe(goal.length);
    for (let i = 0; i < goal.length; i++) expect(half?.[i]).toBeCloseTo((own[i] + goal[i]) / 2, 9);
  });
});

describe('static meshed strokes', () => {
  it('move with the layer’s motion script, interior vertices too', () => {
    const motion = {
      points: [
        [0, 0, 0],
        [30, 40, -20],
        [60, -10, 15],
      ] as [number, number, number][],
      speed: 1,
    };
    const doc = filled({ dynamic: false });
    const w = compile(oneLayer({ ...CLOTH, motion, strokes: [doc], brushes: [gust] }));
    const home = compileStrokeAt(doc, { x: 0, y: 0 });
    const n = home.vertexCount;
    expect(n).toBeGreaterThan(home.count);
    const offset = { x: 0, y: 0 };
    for (let f = 1; f <= 75; f++) {
      step(w);
      motionOffset(motion, f, offset);
      const xy = view(w).vertices ?? new Float64Array(0);
      expect(xy.length).toBe(n * 2);
      let off = 0;
      for (let i = 0; i < n; i++)
        if (
          xy[i * 2] !== home.s.home[i * 2] + offset.x ||
          xy[i * 2 + 1] !== home.s.home[i * 2 + 1] + offset.y
        )
          off++;
      expect(off).toBe(0);
    }
    // The script did move it.
    expect(offset.x !== 0 || offset.y !== 0).toBe(true);
  });
});

describe('the elastic pull of a mesh', () => {
  it('takes every vertex, interior too, toward its drawn place moved with the layer', () => {
    // The layer jumps to (40, 20) at frame 1 and stays there.
    const motion = {
      points: [
        [0, 0, 0],
        [1, 40, 20],
        [10_000, 40, 20],
      ] as [number, number, number][],
      speed: 1,
    };
    const w = compile(
      oneLayer({ stretch: 14, rigidity: 0.02, elasticity: 0.2, motion, strokes: [filled()] }),
    );
    const st = w.layers[0].strokes[0];
    expect(st.vertexCount).toBeGreaterThan(st.count);
    run(w, 120);
    const xy = view(w).vertices ?? new Float64Array(0);
    let worst = 0;
    for (let i = 0; i < st.vertexCount; i++) {
      worst = Math.max(worst, Math.abs(xy[i * 2] - st.s.home[i * 2] - 40));
      worst = Math.max(worst, Math.abs(xy[i * 2 + 1] - st.s.home[i * 2 + 1] - 20));
    }
    // 0.8¹²⁰ of the 45 px jump is left.
    expect(worst).toBeLessThan(1e-6);
  });
});
