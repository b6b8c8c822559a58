/**
 * Fold (strokeMesh.ts, stretchMesh): a layer's meshes become cloth rather than card.
 * Inner edges shorter than their rest take (1 − fold) of their correction, every
 * sweep takes each triangle fold of the way back to its rest area, and every fourth
 * sweep holds each free vertex on a tether to its nearest anchored vertex. Fold 0 is
 * the old stretch, bit for bit.
 */
import { describe, expect, it } from 'vitest';
import {
  compile,
  loadScene,
  MATERIAL_NAMES,
  MATERIALS,
  step,
  type Layer,
  type Point,
  type Scene,
  type World,
} from '../src/core/index.ts';
import { compileStrokeAt } from '../src/core/sim/world.ts';
import {
  createStrokeMesh,
  stretchMesh,
  TETHER_SLACK,
  type StrokeMesh,
} from '../src/core/strokes/strokeMesh.ts';
import { signedArea } from '../src/core/strokes/meshInterior.ts';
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

/** A flag's cloth, 300 × 180 px, filled, anchored along its left (pole) side. */
const FLAG = stroke({
  id: 'flag',
  points: rect(200, 140, 300, 180),
  closed: true,
  fill: '#dc2626',
  anchors: [
    [0, 0.01],
    [0.76, 1],
  ],
});

/**
 * The Cloth recipe as fold and tethers were tuned with it (commit 58adb0c), written
 * out so that a re-tuned recipe does not change what is tested.
 */
const CLOTH: Partial<Layer> = {
  material: 'cloth',
  stretch: 12,
  rigidity: 0,
  elasticity: 0.005,
  flutter: 0.7,
  swing: 0.8,
  fold: 0.9,
};

/** A wind of strength 1 (20 times the flag tests' breeze) across the flag's middle. */
const STRONG_WIND = brush({
  id: 'wind',
  path: [
    [120, 230],
    [760, 230],
  ],
  interval: 14,
  speed: 4,
  strength: 1,
  size: 130,
});

function flagScene(over: Partial<Layer>): Scene {
  return scene({
    width: 800,
    height: 600,
    layers: [layer({ strokes: [FLAG], brushes: [STRONG_WIND], ...over })],
  });
}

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

/** Triangles whose signed area has left the sign of their rest area. */
function flipped(mesh: StrokeMesh, xy: Float64Array): number {
  let n = 0;
  for (let t = 0; t < mesh.restArea.length; t++)
    if (!(triArea(xy, mesh.triangles, t) / mesh.restArea[t] > 0)) n++;
  return n;
}

/** The first index at which two arrays of doubles differ in their bits, or −1. */
function firstDifference(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return Math.min(a.length, b.length);
  const ua = new Uint32Array(a.buffer, a.byteOffset, a.length * 2);
  const ub = new Uint32Array(b.buffer, b.byteOffset, b.length * 2);
  for (let i = 0; i < ua.length; i++) if (ua[i] !== ub[i]) return i >> 1;
  return -1;
}

const vertices = (w: World): Float64Array => {
  const st = w.layers[0].strokes[0];
  return st.s.xy.slice(0, st.vertexCount * 2);
};

/**
 * The mesh stretch as it was before fold (commit 758c6c1^, strokeMesh.ts): each edge's
 * ends toward its rest length, all of the correction on the free end.
 */
function stretchBeforeFold(
  mesh: StrokeMesh,
  xy: Float64Array,
  anchored: Uint8Array,
  iterations: number,
): void {
  const { edges, edgeRest } = mesh;
  for (let it = 0; it < iterations; it++) {
    for (let e = 0; e < edgeRest.length; e++) {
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

describe('fold 0', () => {
  it('is the stretch from before fold, bit for bit, on a crumpled cloth far past its tethers', () => {
    const st = compileStrokeAt(FLAG, { x: 0, y: 0 });
    const mesh = st.mesh as StrokeMesh;
    const { anchored } = st.s;
    const random = rng(22);
    const crumpled = st.s.xy.slice(0, st.vertexCount * 2);
    for (let i = 0; i < st.vertexCount; i++) {
      if (anchored[i]) continue;
      crumpled[i * 2] += 60 + 8 * random();
      crumpled[i * 2 + 1] += 8 * random();
    }
    for (const iterations of [1, 5, 12]) {
      const old = crumpled.slice();
      stretchBeforeFold(mesh, old, anchored, iterations);
      const zero = crumpled.slice();
      stretchMesh(mesh, zero, anchored, iterations, 0);
      const omitted = crumpled.slice();
      stretchMesh(mesh, omitted, anchored, iterations);
      expect(firstDifference(zero, old), `${iterations} sweeps`).toBe(-1);
      expect(firstDifference(omitted, old), `${iterations} sweeps`).toBe(-1);
      const some = crumpled.slice();
      stretchMesh(mesh, some, anchored, iterations, 0.01);
      expect(firstDifference(some, old)).not.toBe(-1);
    }
  });

  it('in a world: a mesh in a wind moves as on a layer without the field', () => {
    const small = stroke({ ...FLAG, points: rect(200, 180, 150, 90) });
    const doc = (over: Partial<Layer>) =>
      flagScene({ stretch: 2, rigidity: 0.1, strokes: [small], ...over });
    const without = compile(doc({}));
    const zero = compile(doc({ fold: 0 }));
    const some = compile(doc({ fold: 0.01 }));
    expect(without.layers[0].strokes[0].mesh).not.toBeNull();
    for (let f = 0; f < 200; f++) {
      step(without);
      step(zero);
      step(some);
    }
    expect(firstDifference(vertices(zero), vertices(without))).toBe(-1);
    // The comparison would see a fold of 0.01.
    expect(firstDifference(vertices(some), vertices(without))).not.toBe(-1);
  });
});

describe('the Cloth recipe in a strong wind', () => {
  it('flips no triangle, keeps its area within 15 %, its anchors still and its vertices near their tethers, for 600 frames', () => {
    const w = compile(flagScene(CLOTH));
    const st = w.layers[0].strokes[0];
    const mesh = st.mesh as StrokeMesh;
    const n = st.vertexCount;
    const drawn = st.s.xy.slice(0, n * 2);
    const restArea = Math.abs(signedArea(drawn, st.count));
    let flips = 0;
    let smallest = Infinity;
    let largest = 0;
    let anchorMoves = 0;
    let farthest = 0; // distance from the tether's anchor over the tether's length
    let moved = 0;
    for (let f = 0; f < 600; f++) {
      step(w);
      const xy = st.s.xy;
      flips += flipped(mesh, xy);
      const area = Math.abs(signedArea(xy, st.count)) / restArea;
      smallest = Math.min(smallest, area);
      largest = Math.max(largest, area);
      for (let i = 0; i < n; i++) {
        if (st.s.anchored[i] && (xy[i * 2] !== drawn[i * 2] || xy[i * 2 + 1] !== drawn[i * 2 + 1]))
          anchorMoves++;
        moved = Math.max(
          moved,
          Math.hypot(xy[i * 2] - drawn[i * 2], xy[i * 2 + 1] - drawn[i * 2 + 1]),
        );
        const a = mesh.tetherTo[i];
        if (a < 0) continue;
        const d = Math.hypot(xy[i * 2] - xy[a * 2], xy[i * 2 + 1] - xy[a * 2 + 1]);
        farthest = Math.max(farthest, d / mesh.tetherLength[i]);
      }
    }
    expect(flips).toBe(0);
    expect(smallest).toBeGreaterThan(0.85);
    expect(largest).toBeLessThan(1.15);
    expect(anchorMoves).toBe(0);
    // The tethers are held every fourth sweep and the edges' sweeps after the last
    // hold may pull a vertex past it: no exact bound at the end of a frame, but the
    // cloth keeps its length (without tethers its fly reaches several times it).
    expect(farthest).toBeLessThan(1.25);
    // The wind did move the cloth (else all of the above would hold trivially).
    expect(moved).toBeGreaterThan(20);
  });

  it('as card (fold 0) the same wind flips triangles', () => {
    const w = compile(flagScene({ ...CLOTH, fold: 0 }));
    const st = w.layers[0].strokes[0];
    let flips = 0;
    for (let f = 0; f < 120; f++) {
      step(w);
      flips += flipped(st.mesh as StrokeMesh, st.s.xy);
    }
    expect(flips).toBeGreaterThan(0);
  });
});

describe('stretchMesh with fold', () => {
  /** Two triangles over the unit square's corners 0–3: its diagonal (0, 2) is inner. */
  function square(): { mesh: StrokeMesh; rest: Float64Array } {
    const rest = Float64Array.of(0, 0, 10, 0, 10, 10, 0, 10);
    const tris = Uint32Array.of(0, 1, 2, 0, 2, 3);
    const mesh = createStrokeMesh(rest, 4, tris, 2, new Uint8Array(4), null, 4);
    return { mesh, rest };
  }

  /** The mesh with only edge e, no triangles and no tethers: stretchMesh is that edge's projection. */
  function oneEdge(mesh: StrokeMesh, e: number): StrokeMesh {
    return {
      ...mesh,
      edges: mesh.edges.slice(e * 2, e * 2 + 2),
      edgeRest: mesh.edgeRest.slice(e, e + 1),
      edgeInner: mesh.edgeInner.slice(e, e + 1),
      triangles: new Uint32Array(0),
      restArea: new Float64Array(0),
      tetherTo: new Int32Array(mesh.tetherTo.length).fill(-1),
    };
  }

  it('tells the inner edges from the outline’s', () => {
    const { mesh } = square();
    const inner: string[] = [];
    for (let e = 0; e < mesh.edgeRest.length; e++)
      if (mesh.edgeInner[e]) inner.push(`${mesh.edges[e * 2]}-${mesh.edges[e * 2 + 1]}`);
    expect(inner).toEqual(['0-2']);
    expect(mesh.edgeRest.length).toBe(5);
  });

  it('gives a shortened inner edge 1 − fold of its correction, a stretched one or the outline’s all of it', () => {
    const { mesh, rest } = square();
    const edgeOf = (a: number, b: number) => {
      for (let e = 0; e < mesh.edgeRest.length; e++)
        if (mesh.edges[e * 2] === a && mesh.edges[e * 2 + 1] === b) return e;
      throw new Error(`no edge ${a}-${b}`);
    };
    const anchored = new Uint8Array(4);
    /** Edge (a, b)'s length after one projection with its ends set `scale` × their rest apart. */
    const after = (a: number, b: number, scale: number, fold: number) => {
      const e = edgeOf(a, b);
      const xy = rest.slice();
      const mx = (rest[a * 2] + rest[b * 2]) / 2;
      const my = (rest[a * 2 + 1] + rest[b * 2 + 1]) / 2;
      for (const i of [a, b]) {
        xy[i * 2] = mx + (rest[i * 2] - mx) * scale;
        xy[i * 2 + 1] = my + (rest[i * 2 + 1] - my) * scale;
      }
      stretchMesh(oneEdge(mesh, e), xy, anchored, 1, fold);
      return Math.hypot(xy[b * 2] - xy[a * 2], xy[b * 2 + 1] - xy[a * 2 + 1]) / mesh.edgeRest[e];
    };
    // Inner (the diagonal), shortened to half: 10 % of the way back with fold 0.9.
    expect(after(0, 2, 0.5, 0.9)).toBeCloseTo(0.5 + 0.1 * 0.5, 12);
    expect(after(0, 2, 0.5, 1)).toBeCloseTo(0.5, 12);
    expect(after(0, 2, 0.5, 0)).toBeCloseTo(1, 12);
    // Inner, stretched: all the way back.
    expect(after(0, 2, 1.5, 0.9)).toBeCloseTo(1, 12);
    // The outline, shortened: all the way back.
    expect(after(0, 1, 0.5, 0.9)).toBeCloseTo(1, 12);
  });

  it('takes a squashed triangle back toward its rest area, keeping its orientation', () => {
    const { mesh, rest } = square();
    const areaOnly: StrokeMesh = {
      ...mesh,
      edges: new Uint32Array(0),
      edgeRest: new Float64Array(0),
      edgeInner: new Uint8Array(0),
      triangles: mesh.triangles.slice(0, 3),
      restArea: mesh.restArea.slice(0, 1),
    };
    const a0 = mesh.restArea[0];
    for (const fold of [0.5, 0.9]) {
      const xy = rest.slice();
      xy[2 * 2 + 1] = 1; // corner 2 pushed toward the edge (0, 1): a tenth of the area
      const before = triArea(xy, mesh.triangles, 0);
      expect(before / a0).toBeCloseTo(0.1, 12);
      stretchMesh(areaOnly, xy, new Uint8Array(4), 1, fold);
      const now = triArea(xy, mesh.triangles, 0);
      // A linearized step: about fold of the way back, never past the rest area.
      expect(Math.sign(now)).toBe(Math.sign(a0));
      expect((now - before) / (a0 - before)).toBeGreaterThan(0.8 * fold);
      expect(Math.abs(now)).toBeLessThanOrEqual(Math.abs(a0) * (1 + 1e-12));
    }
  });

  it('leaves a cloth at rest exactly where it is', () => {
    const st = compileStrokeAt(FLAG, { x: 0, y: 0 });
    const mesh = st.mesh as StrokeMesh;
    const xy = st.s.xy.slice(0, st.vertexCount * 2);
    const before = xy.slice();
    stretchMesh(mesh, xy, st.s.anchored, 12, 0.9);
    expect(firstDifference(xy, before)).toBe(-1);
  });
});

describe('tethers', () => {
  it('tie each free vertex to its nearest anchored vertex at rest, with TETHER_SLACK of slack', () => {
    const st = compileStrokeAt(FLAG, { x: 0, y: 0 });
    const mesh = st.mesh as StrokeMesh;
    const { home, anchored } = st.s;
    const n = st.vertexCount;
    const anchors: number[] = [];
    for (let i = 0; i < n; i++) if (anchored[i]) anchors.push(i);
    expect(anchors.length).toBeGreaterThan(20);
    expect(n - anchors.length).toBeGreaterThan(500);
    const dist = (i: number, a: number) =>
      Math.hypot(home[i * 2] - home[a * 2], home[i * 2 + 1] - home[a * 2 + 1]);
    let wrong = 0;
    for (let i = 0; i < n; i++) {
      const a = mesh.tetherTo[i];
      if (anchored[i]) {
        if (a !== -1) wrong++;
        continue;
      }
      const nearest = Math.min(...anchors.map((k) => dist(i, k)));
      // Ties may go either way: the distance is what must be the least.
      if (a < 0 || !anchored[a] || Math.abs(dist(i, a) - nearest) > 1e-9) wrong++;
      if (Math.abs(mesh.tetherLength[i] - nearest * TETHER_SLACK) > 1e-9) wrong++;
    }
    expect(wrong).toBe(0);
  });

  it('are none in a mesh without an anchor, which folds without them', () => {
    const loose = stroke({ ...FLAG, anchors: [] });
    const st = compileStrokeAt(loose, { x: 0, y: 0 });
    const mesh = st.mesh as StrokeMesh;
    expect(Array.from(mesh.tetherTo).every((a) => a === -1)).toBe(true);
    const w = compile(flagScene({ ...CLOTH, strokes: [loose] }));
    for (let f = 0; f < 60; f++) step(w);
    expect(vertices(w).every(Number.isFinite)).toBe(true);
  });

  it('put a vertex past its tether back on the tether’s circle, toward its anchor, and leave the rest', () => {
    const st = compileStrokeAt(FLAG, { x: 0, y: 0 });
    const full = st.mesh as StrokeMesh;
    // Tethers alone: no edges, no triangles.
    const mesh: StrokeMesh = {
      ...full,
      edges: new Uint32Array(0),
      edgeRest: new Float64Array(0),
      edgeInner: new Uint8Array(0),
      triangles: new Uint32Array(0),
      restArea: new Float64Array(0),
    };
    const n = st.vertexCount;
    const xy = st.s.xy.slice(0, n * 2);
    // Blow the free half of the cloth 40 px to the right and 25 down: the far part
    // goes past its tethers, the part near the pole (tethers of a few px) too.
    for (let i = 0; i < n; i++) {
      if (st.s.anchored[i]) continue;
      xy[i * 2] += 40;
      xy[i * 2 + 1] += 25;
    }
    const before = xy.slice();
    stretchMesh(mesh, xy, st.s.anchored, 1, 0.9);
    let pulled = 0;
    let wrong = 0;
    for (let i = 0; i < n; i++) {
      const a = mesh.tetherTo[i];
      if (a < 0) {
        if (xy[i * 2] !== before[i * 2] || xy[i * 2 + 1] !== before[i * 2 + 1]) wrong++;
        continue;
      }
      const l = mesh.tetherLength[i];
      const d0 = Math.hypot(before[i * 2] - xy[a * 2], before[i * 2 + 1] - xy[a * 2 + 1]);
      const d = Math.hypot(xy[i * 2] - xy[a * 2], xy[i * 2 + 1] - xy[a * 2 + 1]);
      if (d0 <= l) {
        if (xy[i * 2] !== before[i * 2] || xy[i * 2 + 1] !== before[i * 2 + 1]) wrong++;
        continue;
      }
      pulled++;
      if (Math.abs(d - l) > 1e-9 * l) wrong++;
      // Along the line to its anchor: the direction from the anchor is kept.
      const cross =
        (xy[i * 2] - xy[a * 2]) * (before[i * 2 + 1] - xy[a * 2 + 1]) -
        (xy[i * 2 + 1] - xy[a * 2 + 1]) * (before[i * 2] - xy[a * 2]);
      if (Math.abs(cross) > 1e-9 * d * d0) wrong++;
    }
    expect(wrong).toBe(0);
    expect(pulled).toBeGreaterThan(0.5 * n);
  });
});

describe('fold in the file and in the recipes', () => {
  const doc = {
    format: 'energy-brushes-scene',
    version: 1,
    width: 400,
    height: 300,
    layers: [{ strokes: [] }],
  };

  it('defaults to 0 and keeps a value in 0..1', () => {
    const ok = loadScene(doc);
    expect(ok.ok && ok.scene.layers[0].fold).toBe(0);
    const some = loadScene({ ...doc, layers: [{ strokes: [], fold: 0.9 }] });
    expect(some.ok && some.scene.layers[0].fold).toBe(0.9);
  });

  it('is refused at its path when not a number in 0..1', () => {
    for (const fold of [NaN, Infinity, -Infinity, -0.1, 1.5, 'a', null]) {
      const bad = loadScene({ ...doc, layers: [{ strokes: [], fold }] });
      expect(bad.ok, String(fold)).toBe(false);
      if (!bad.ok) expect(bad.errors.map((e) => e.path)).toEqual(['layers[0].fold']);
    }
  });

  it('every material recipe sets swing and fold in 0..1, and loads as a layer’s settings unchanged', () => {
    for (const name of MATERIAL_NAMES) {
      const { label, ...settings } = MATERIALS[name];
      expect(label.length).toBeGreaterThan(0);
      for (const k of ['swing', 'fold'] as const) {
        expect(settings[k], `${name}.${k}`).toBeGreaterThanOrEqual(0);
        expect(settings[k], `${name}.${k}`).toBeLessThanOrEqual(1);
      }
      const r = loadScene({ ...doc, layers: [{ strokes: [], material: name, ...settings }] });
      expect(r.ok, name).toBe(true);
      if (r.ok) expect(r.scene.layers[0]).toMatchObject({ material: name, ...settings });
    }
  });
});
