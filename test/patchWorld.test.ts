import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { parseSceneText } from '../src/core/index.ts';
import { addVelocity, packParticleItems } from '../src/core/particles/influence.ts';
import { buildParticleGrid, createParticleGrid } from '../src/core/particles/particleGrid.ts';
import { addForceVelocity } from '../src/core/sim/staticForces.ts';
import { compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';
import type { Scene } from '../src/core/format/scene.ts';

function base(): Scene {
  return scene({
    layers: [
      layer({
        strokes: [stroke({ id: 'a', points: line(100, 500, 300), anchors: [[0, 0.05]] })],
        brushes: [
          brush({
            id: 'w',
            particle: 'smoke',
            path: [
              [300, 450],
              [300, 50],
            ],
            strength: 0.3,
          }),
        ],
      }),
    ],
  });
}

function run(w: World, n: number) {
  for (let i = 0; i < n; i++) step(w);
}

const xy = (w: World, l = 0, s = 0) => Array.from(frameOf(w).layers[l].strokes[s].xy);

describe('patchWorld', () => {
  it('an identical document changes nothing: the run continues as if untouched', () => {
    const doc = base();
    const a = compile(doc);
    const b = compile(doc);
    run(a, 50);
    run(b, 50);
    patchWorld(b, doc);
    run(a, 30);
    run(b, 30);
    expect(xy(b)).toEqual(xy(a));
  });

  it('a brush parameter change keeps the live particles and the shape, and takes effect', () => {
    const doc = base();
    const w = compile(doc);
    run(w, 60);
    const before = xy(w);
    const count = frameOf(w).layers[0].particles.length;
    const edited = structuredClone(doc);
    edited.layers[0].strokes = doc.layers[0].strokes; // unchanged stroke, same reference
    edited.layers[0].brushes[0].strength = 0.9;
    patchWorld(w, edited);
    expect(xy(w)).toEqual(before);
    expect(frameOf(w).layers[0].particles.length).toBe(count);
    step(w);
    expect(frameOf(w).layers[0].particles[0].strength).toBeCloseTo(0.9);
  });

  it('adding a stroke keeps the others where they are; removing a brush removes its particles', () => {
    const doc = base();
    const w = compile(doc);
    run(w, 60);
    const before = xy(w);
    const edited: Scene = {
      ...doc,
      layers: [
        {
          ...doc.layers[0],
          strokes: [...doc.layers[0].strokes, stroke({ id: 'b', points: line(100, 500, 200) })],
          brushes: [],
        },
      ],
    };
    patchWorld(w, edited);
    expect(xy(w, 0, 0)).toEqual(before);
    expect(frameOf(w).layers[0].strokes.length).toBe(2);
    expect(frameOf(w).layers[0].particles.length).toBe(0);
    run(w, 10);
    expect(xy(w, 0, 1)).toEqual(
      Array.from(compile(edited).layers[0].strokes[1].s.xy.subarray(0, xy(w, 0, 1).length)),
    );
  });

  it('a style change keeps the stroke’s current shape; a geometry change starts it from its drawn shape', () => {
    const doc = base();
    const w = compile(doc);
    run(w, 60);
    const moved = xy(w);
    const restyled: Scene = structuredClone(doc);
    restyled.layers[0].brushes = doc.layers[0].brushes;
    restyled.layers[0].strokes[0].color = '#ff0000';
    patchWorld(w, restyled);
    expect(xy(w)).toEqual(moved);
    expect(frameOf(w).layers[0].strokes[0].color).toBe('#ff0000');
    const reshaped: Scene = structuredClone(restyled);
    reshaped.layers[0].strokes[0].anchors = [[0, 1]];
    patchWorld(w, reshaped);
    expect(xy(w)).toEqual(
      Array.from(compile(reshaped).layers[0].strokes[0].s.xy.subarray(0, moved.length)).slice(
        0,
        xy(w).length,
      ),
    );
  });

  it('a new layer starts from its drawn shapes and its brushes start emitting now', () => {
    const doc = base();
    const w = compile(doc);
    run(w, 100);
    const edited: Scene = {
      ...doc,
      layers: [
        ...doc.layers,
        layer({
          id: 'l2',
          brushes: [
            brush({
              id: 'n',
              path: [
                [0, 0],
                [600, 0],
              ],
            }),
          ],
        }),
      ],
    };
    patchWorld(w, edited);
    step(w);
    expect(frameOf(w).layers[1].particles.length).toBe(1);
  });
});

describe('patchWorld and the velocity field view', () => {
  // The field view asks frameOf(world).velocityAt between an edit and the next step
  // (paused, Show velocity field on): it must see the particles the edit left.
  const medium = (): Scene => {
    const r = parseSceneText(readFileSync('bench/scenes/medium.json', 'utf8'));
    if (!r.ok) throw new Error('bench/scenes/medium.json does not load');
    return r.scene;
  };
  const fieldSum = (w: World, l: number): number => {
    const f = frameOf(w);
    const v = { x: 0, y: 0 };
    let sum = 0;
    for (let y = 0; y < f.height; y += 8) {
      for (let x = 0; x < f.width; x += 8) {
        f.velocityAt(l, x, y, v);
        sum += Math.abs(v.x) + Math.abs(v.y);
      }
    }
    return sum;
  };

  it('is zero at once when a layer loses its brushes, custom particles included', () => {
    const doc = medium();
    const w = compile(doc);
    run(w, 120);
    expect(fieldSum(w, 0)).toBeGreaterThan(0);
    const [first, ...rest] = doc.layers;
    patchWorld(w, { ...doc, layers: [{ ...first, brushes: [] }, ...rest] });
    expect(w.layers[0].particles.count).toBe(0);
    expect(fieldSum(w, 0)).toBe(0);
    // The other layers' fields are as before the edit.
    expect(fieldSum(w, 1)).toBeGreaterThan(0);
  });

  it('reads the particles left when one brush of several goes', () => {
    const doc = medium();
    const w = compile(doc);
    run(w, 120);
    const [first, ...rest] = doc.layers;
    patchWorld(w, { ...doc, layers: [{ ...first, brushes: first.brushes.slice(1) }, ...rest] });
    const left = w.layers[0];
    expect(left.particles.count).toBeGreaterThan(0);
    // The same velocities as from a grid built afresh over the particles left.
    const grid = createParticleGrid();
    buildParticleGrid(grid, left.particles);
    packParticleItems(grid, left.particles);
    const f = frameOf(w);
    const got = { x: 0, y: 0 };
    const want = { x: 0, y: 0 };
    let nonzero = 0;
    for (let y = 0; y < f.height; y += 8) {
      for (let x = 0; x < f.width; x += 8) {
        f.velocityAt(0, x, y, got);
        want.x = 0;
        want.y = 0;
        addVelocity(left.brushes, left.particles, grid, x, y, want);
        addForceVelocity(left.forces, x, y, left.offset.x, left.offset.y, want);
        expect(got).toEqual(want);
        if (got.x !== 0 || got.y !== 0) nonzero++;
      }
    }
    expect(nonzero).toBeGreaterThan(50);
  });

  it('does not throw when a brush leaves its custom particle, or the particle loses key-frames', () => {
    const doc = medium();
    const w = compile(doc);
    run(w, 120);
    // The custom "burst" brush of layer 0 now emits smoke: its live particles still
    // carry the custom field until the next step.
    const [first, ...rest] = doc.layers;
    const brushes = first.brushes.map((b) =>
      b.particle === 'burst' ? { ...b, particle: 'smoke' } : b,
    );
    patchWorld(w, { ...doc, layers: [{ ...first, brushes }, ...rest] });
    expect(Number.isFinite(fieldSum(w, 0))).toBe(true);
    run(w, 1);
    expect(Number.isFinite(fieldSum(w, 0))).toBe(true);

    // Burst redefined with one key-frame: particles in their second one have none.
    const w2 = compile(doc);
    run(w2, 120);
    const burst = doc.particles[0];
    expect(burst.keyframes.length).toBe(2);
    patchWorld(w2, { ...doc, particles: [{ ...burst, keyframes: burst.keyframes.slice(0, 1) }] });
    expect(Number.isFinite(fieldSum(w2, 1))).toBe(true);
    run(w2, 1);
    expect(fieldSum(w2, 1)).toBeGreaterThan(0);
  });
});
