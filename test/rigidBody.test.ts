import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { formatSceneError, loadScene } from '../src/core/load/loadScene.ts';
import type { Layer, Scene, Stroke } from '../src/core/format/scene.ts';
import { brush, layer, scene, stroke } from './support/makeScene.ts';

/** A leaf: a closed almond about (cx, cy), 60 px long, pointing along +x. */
function leaf(cx: number, cy: number, over: Partial<Stroke> = {}): Stroke {
  const points: [number, number][] = [];
  for (let k = 0; k < 16; k++) {
    const a = (k / 16) * 2 * Math.PI;
    points.push([cx + 30 * Math.cos(a), cy + 12 * Math.sin(a) * Math.abs(Math.sin(a)) ** 0.3]);
  }
  return stroke({ id: 'leaf', points, closed: true, rigidBody: true, ...over });
}

/** A stream: wind along y = 200 from left to right, and a swirl above it that turns what passes. */
function stream(strokes: Stroke[], over: Partial<Layer> = {}): Scene {
  return scene({
    width: 800,
    height: 400,
    layers: [
      layer({
        strokes,
        brushes: [
          brush({
            id: 'w',
            particle: 'wind',
            path: [
              [0, 210],
              [800, 210],
            ],
            interval: 10,
            speed: 3,
            size: 50,
          }),
          brush({
            id: 's',
            particle: 'swirl',
            path: [
              [0, 190],
              [800, 190],
            ],
            interval: 30,
            speed: 2,
            size: 40,
          }),
        ],
        ...over,
      }),
    ],
  });
}

function verts(w: World, stroke = 0): Float64Array {
  const st = w.layers[0].strokes[stroke];
  return st.s.xy.slice(0, st.vertexCount * 2);
}

/** The largest |distance now − distance drawn| over all vertex pairs. */
function pairError(w: World, stroke = 0): number {
  const st = w.layers[0].strokes[stroke];
  const { xy, home } = st.s;
  let worst = 0;
  for (let i = 0; i < st.vertexCount; i++) {
    for (let j = i + 1; j < st.vertexCount; j++) {
      const d = Math.hypot(xy[j * 2] - xy[i * 2], xy[j * 2 + 1] - xy[i * 2 + 1]);
      const d0 = Math.hypot(home[j * 2] - home[i * 2], home[j * 2 + 1] - home[i * 2 + 1]);
      worst = Math.max(worst, Math.abs(d - d0));
    }
  }
  return worst;
}

/** The body's turn from its drawn pose, in degrees, from its first and a far vertex. */
function turn(w: World, stroke = 0, a = 0, b = 8): number {
  const { xy, home } = w.layers[0].strokes[stroke].s;
  const now = Math.atan2(xy[b * 2 + 1] - xy[a * 2 + 1], xy[b * 2] - xy[a * 2]);
  const then = Math.atan2(home[b * 2 + 1] - home[a * 2 + 1], home[b * 2] - home[a * 2]);
  const d = ((now - then) * 180) / Math.PI;
  return Math.abs(((d + 540) % 360) - 180);
}

function centroid(w: World, stroke = 0): [number, number] {
  const st = w.layers[0].strokes[stroke];
  let x = 0;
  let y = 0;
  for (let i = 0; i < st.vertexCount; i++) {
    x += st.s.xy[i * 2];
    y += st.s.xy[i * 2 + 1];
  }
  return [x / st.vertexCount, y / st.vertexCount];
}

describe('a rigid body', () => {
  it('keeps its drawn shape exactly over 3000 frames while the flow carries and turns it', () => {
    const w = compile(stream([leaf(100, 200)]));
    const [x0, y0] = centroid(w);
    const count = w.layers[0].strokes[0].count;
    let worst = 0;
    let travel = 0;
    let maxTurn = 0;
    for (let f = 0; f < 3000; f++) {
      step(w);
      worst = Math.max(worst, pairError(w));
      const [x, y] = centroid(w);
      travel = Math.max(travel, Math.hypot(x - x0, y - y0));
      maxTurn = Math.max(maxTurn, turn(w));
    }
    expect(worst).toBeLessThan(1e-6);
    expect(travel).toBeGreaterThan(50);
    expect(maxTurn).toBeGreaterThan(10);
    // Never resampled: it keeps its drawn samples.
    expect(w.layers[0].strokes[0].count).toBe(count);
  });

  it('pinned by one anchored sample, keeps the pin in place and turns about it', () => {
    // A lantern: a closed square hanging below its pin at the top, in the wind.
    const lantern = stroke({
      id: 'lantern',
      points: [
        [300, 180],
        [330, 210],
        [330, 250],
        [270, 250],
        [270, 210],
      ],
      closed: true,
      rigidBody: true,
      anchors: [[0, 0]],
    });
    const w = compile(stream([lantern]));
    const st = w.layers[0].strokes[0];
    expect(st.anchoredCount).toBe(1);
    const pin = [...st.s.home.slice(0, 2)];
    let maxTurn = 0;
    let worst = 0;
    for (let f = 0; f < 1500; f++) {
      step(w);
      expect(st.s.xy[0]).toBe(pin[0]);
      expect(st.s.xy[1]).toBe(pin[1]);
      worst = Math.max(worst, pairError(w));
      maxTurn = Math.max(maxTurn, turn(w, 0, 0, 2));
    }
    expect(worst).toBeLessThan(1e-6);
    expect(maxTurn).toBeGreaterThan(5);
  });

  it('pinned on a layer with a motion script, its pin rides with the layer', () => {
    const motion = {
      points: [
        [0, 0, 0],
        [100, 80, -20],
      ] as [number, number, number][],
      speed: 1,
    };
    const w = compile(stream([leaf(300, 200, { anchors: [[0, 0]] })], { motion }));
    const st = w.layers[0].strokes[0];
    expect(st.anchoredCount).toBe(1);
    for (let f = 0; f < 100; f++) step(w);
    const { x, y } = w.layers[0].offset;
    expect(Math.hypot(x, y)).toBeGreaterThan(50);
    expect(st.s.xy[0]).toBe(st.s.home[0] + x);
    expect(st.s.xy[1]).toBe(st.s.home[1] + y);
    expect(pairError(w)).toBeLessThan(1e-9);
  });

  it('held by two anchored samples, stays where it was drawn', () => {
    const w = compile(stream([leaf(100, 200, { anchors: [[0, 0.1]] })]));
    expect(w.layers[0].strokes[0].anchoredCount).toBeGreaterThanOrEqual(2);
    const drawn = verts(w);
    for (let f = 0; f < 300; f++) step(w);
    expect(verts(w)).toEqual(drawn);
  });

  it('rigidBody false steps bit for bit like a stroke without the field', () => {
    const without = leaf(100, 200);
    delete without.rigidBody;
    const a = compile(stream([without]));
    const b = compile(stream([{ ...without, rigidBody: false }]));
    for (let f = 0; f < 400; f++) {
      step(a);
      step(b);
    }
    expect(verts(b)).toEqual(verts(a));
    // And the setting does something: a rigid leaf ends elsewhere.
    const c = compile(stream([{ ...without, rigidBody: true }]));
    for (let f = 0; f < 400; f++) step(c);
    expect(verts(c)).not.toEqual(verts(a));
  });

  it('meshed (filled), moves all its vertices and keeps its triangles congruent', () => {
    const w = compile(stream([leaf(100, 200, { fill: '#4d7c0f' })], { swing: 0.5 }));
    const st = w.layers[0].strokes[0];
    expect(st.meshed).toBe(true);
    expect(st.vertexCount).toBeGreaterThan(st.count);
    const tri = () => Array.from(frameOf(w).layers[0].strokes[0].triangles ?? []);
    const triangles = tri();
    expect(triangles.length).toBeGreaterThan(0);
    const { home } = st.s;
    const side = (xy: Float64Array, a: number, b: number) =>
      Math.hypot(xy[b * 2] - xy[a * 2], xy[b * 2 + 1] - xy[a * 2 + 1]);
    const area = (xy: Float64Array, a: number, b: number, c: number) =>
      (xy[b * 2] - xy[a * 2]) * (xy[c * 2 + 1] - xy[a * 2 + 1]) -
      (xy[c * 2] - xy[a * 2]) * (xy[b * 2 + 1] - xy[a * 2 + 1]);
    let worst = 0;
    const [x0] = centroid(w);
    for (let f = 0; f < 1000; f++) {
      step(w);
      const { xy } = st.s;
      for (let t = 0; t < triangles.length; t += 3) {
        const [a, b, c] = triangles.slice(t, t + 3);
        worst = Math.max(
          worst,
          Math.abs(side(xy, a, b) - side(home, a, b)),
          Math.abs(side(xy, b, c) - side(home, b, c)),
          Math.abs(side(xy, c, a) - side(home, c, a)),
        );
        // Not mirrored: each triangle keeps its orientation.
        expect(Math.sign(area(xy, a, b, c))).toBe(Math.sign(area(home, a, b, c)));
      }
    }
    expect(tri()).toEqual(triangles);
    expect(worst).toBeLessThan(1e-6);
    expect(pairError(w)).toBeLessThan(1e-6);
    expect(centroid(w)[0] - x0).toBeGreaterThan(20);
  });

  it('with swing, carries momentum: keeps moving after the push stops', () => {
    const w = compile(stream([leaf(100, 200)], { swing: 0.9 }));
    for (let f = 0; f < 120; f++) step(w);
    // The push stops: every brush is gone (patched out, particles with them).
    const calm: Scene = { ...w.scene, layers: [{ ...w.scene.layers[0], brushes: [] }] };
    patchWorld(w, calm);
    expect(w.layers[0].particles.count).toBe(0);
    const [x0] = centroid(w);
    step(w);
    const [x1] = centroid(w);
    for (let f = 0; f < 20; f++) step(w);
    const [x2] = centroid(w);
    expect(x1 - x0).toBeGreaterThan(0.05);
    expect(x2 - x1).toBeGreaterThan(0.5);
    expect(pairError(w)).toBeLessThan(1e-6);
    // Without swing it stops where the last push left it.
    const still = compile(stream([leaf(100, 200)]));
    for (let f = 0; f < 120; f++) step(still);
    patchWorld(still, { ...still.scene, layers: [{ ...still.scene.layers[0], brushes: [] }] });
    const [s0] = centroid(still);
    for (let f = 0; f < 20; f++) step(still);
    expect(centroid(still)[0]).toBe(s0);
  });
});

describe('a rigid body under bad input', () => {
  it('a vertex made NaN or infinite: the body goes back to its drawn shape, finite', () => {
    for (const bad of [NaN, Infinity, -Infinity]) {
      const w = compile(stream([leaf(100, 200)]));
      for (let f = 0; f < 50; f++) step(w);
      w.layers[0].strokes[0].s.xy[4] = bad;
      step(w);
      expect(verts(w).every(Number.isFinite)).toBe(true);
      expect(pairError(w)).toBeLessThan(1e-9);
      for (let f = 0; f < 50; f++) step(w);
      expect(verts(w).every(Number.isFinite)).toBe(true);
    }
  });

  it('a static stroke with rigidBody stays static', () => {
    const w = compile(stream([leaf(100, 200, { dynamic: false })]));
    expect(w.layers[0].strokes[0].rigidBody).toBe(false);
    const drawn = verts(w);
    for (let f = 0; f < 100; f++) step(w);
    expect(verts(w)).toEqual(drawn);
  });
});

describe('rigidBody in the file', () => {
  const file = (s: Record<string, unknown>) => ({
    format: 'energy-brushes-scene',
    version: 1,
    width: 100,
    height: 100,
    layers: [{ id: 'l1', strokes: [{ id: 's1', points: [[1, 2]], ...s }] }],
  });

  it('is optional: the loader fills in false', () => {
    const r = loadScene(file({}));
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.scene.layers[0].strokes[0].rigidBody).toBe(false);
    const t = loadScene(file({ rigidBody: true }));
    expect(t.ok && t.scene.layers[0].strokes[0].rigidBody).toBe(true);
  });

  it.each([['yes'], [1], [null], [{}]])('refuses %j with its JSON path', (value) => {
    const r = loadScene(file({ rigidBody: value }));
    expect(r.ok).toBe(false);
    if (r.ok) return;
    expect(r.errors.map(formatSceneError)).toEqual([
      expect.stringMatching(/^layers\[0\]\.strokes\[0\]\.rigidBody: must be true or false/),
    ]);
  });
});

describe('patching rigidBody on a running world', () => {
  it('turned on, a mesh snaps to the rigid fit of its current shape; off, the flow bends it', () => {
    const s = stream([leaf(100, 200, { fill: '#4d7c0f', rigidBody: false })], { stretch: 2 });
    const w = compile(s);
    const st0 = w.layers[0].strokes[0];
    for (let f = 0; f < 200; f++) step(w);
    expect(pairError(w)).toBeGreaterThan(0.1);
    const before = centroid(w);
    const on = (v: boolean): Scene => ({
      ...s,
      layers: [{ ...s.layers[0], strokes: [{ ...s.layers[0].strokes[0], rigidBody: v }] }],
    });
    patchWorld(w, on(true));
    // The same stroke state, kept where the flow had carried it, now its drawn shape.
    expect(w.layers[0].strokes[0]).toBe(st0);
    expect(pairError(w)).toBeLessThan(1e-9);
    const after = centroid(w);
    expect(Math.hypot(after[0] - before[0], after[1] - before[1])).toBeLessThan(1);
    for (let f = 0; f < 200; f++) step(w);
    expect(pairError(w)).toBeLessThan(1e-6);
    patchWorld(w, on(false));
    expect(w.layers[0].strokes[0]).toBe(st0);
    for (let f = 0; f < 200; f++) step(w);
    // Bent again, if only a little (the layer's rigidity holds an unpainted mesh's form).
    expect(pairError(w)).toBeGreaterThan(1e-5);
  });

  it('turned on, a line starts again from its drawn shape', () => {
    const s = stream([leaf(100, 200, { rigidBody: false })]);
    const w = compile(s);
    for (let f = 0; f < 200; f++) step(w);
    const doc = { ...s.layers[0].strokes[0], rigidBody: true };
    patchWorld(w, { ...s, layers: [{ ...s.layers[0], strokes: [doc] }] });
    expect(pairError(w)).toBe(0);
    for (let f = 0; f < 300; f++) step(w);
    expect(pairError(w)).toBeLessThan(1e-6);
    expect(Number.isFinite(centroid(w)[0])).toBe(true);
  });
});
