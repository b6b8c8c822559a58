import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { loadScene } from '../src/core/load/loadScene.ts';
import { defaultForce } from '../src/core/format/sceneDefaults.ts';
import type { StaticForce } from '../src/core/format/scene.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

// Static forces (gravity, steady wind, attractor, repeller): the physics they promise
// and the file format that carries them.

const force = (over: Partial<StaticForce> & Pick<StaticForce, 'kind'>): StaticForce => ({
  ...defaultForce('f1', over.kind),
  ...over,
});

function xy(world: World, layerIndex = 0, strokeIndex = 0): number[] {
  const s = frameOf(world).layers[layerIndex].strokes[strokeIndex];
  return Array.from(s.xy);
}

describe('gravity', () => {
  it('a strand anchored at one end hangs straight down from it and comes to rest', () => {
    const strand = stroke({ points: line(200, 320, 100, 6), anchors: [[0, 0.02]] });
    const world = compile(
      scene({
        layers: [
          layer({
            stretch: 8,
            rigidity: 0,
            strokes: [strand],
            forces: [force({ kind: 'gravity' })],
          }),
        ],
      }),
    );
    for (let i = 0; i < 2000; i++) step(world);
    const p = xy(world);
    const before = p.slice();
    step(world);
    const after = xy(world);
    // At rest: a step moves no sample by more than a hundredth of a px.
    for (let i = 0; i < p.length; i++) expect(Math.abs(after[i] - before[i])).toBeLessThan(0.01);
    // Straight down from the anchor, every sample below the last, about as long as drawn.
    const n = p.length / 2;
    for (let i = 0; i < n; i++) expect(Math.abs(p[2 * i] - 200)).toBeLessThan(1.5);
    for (let i = 1; i < n; i++) expect(p[2 * i + 1]).toBeGreaterThan(p[2 * i - 1]);
    expect(p[2 * n - 1] - 100).toBeGreaterThan(120 * 0.95);
    expect(p[2 * n - 1] - 100).toBeLessThan(120 * 1.1);
  });

  it('pulls the way it points, t_g·strength px a step', () => {
    const world = compile(
      scene({
        layers: [
          layer({
            stretch: 0,
            strokes: [stroke({ points: line(100, 160, 100) })],
            forces: [force({ kind: 'gravity', direction: [3, -4], strength: 20 })],
          }),
        ],
      }),
    );
    const p0 = xy(world);
    step(world);
    const p1 = xy(world);
    for (let i = 0; i < p0.length; i += 2) {
      expect(p1[i] - p0[i]).toBeCloseTo(0.1 * 20 * 0.6, 9);
      expect(p1[i + 1] - p0[i + 1]).toBeCloseTo(0.1 * 20 * -0.8, 9);
    }
  });
});

describe('composition with energy brushes', () => {
  const doc = scene({
    layers: [
      layer({
        stretch: 0,
        rigidity: 0,
        strokes: [stroke({ points: line(200, 400, 300, 6) })],
        brushes: [
          brush({
            particle: 'wind',
            path: [
              [300, 420],
              [300, 150],
            ],
            interval: 2,
            speed: 8,
          }),
        ],
      }),
    ],
  });

  /** The displacement the influence stage gives each sample in the step after `warm` steps. */
  function influenceStep(world: World): number[] {
    let before: number[] = [];
    let moved: number[] = [];
    step(world, (stage) => {
      if (stage === 'move') before = xy(world);
      if (stage === 'influence') moved = xy(world).map((v, k) => v - before[k]);
    });
    return moved;
  }

  it('the displacement under gravity and a wind brush is the sum of the two', () => {
    const gravity = force({ kind: 'gravity', direction: [1, 2], strength: 7 });
    const brushOnly = compile(doc);
    const both = compile(doc);
    // The same state in both: the brush's particles have reached the stroke.
    for (let i = 0; i < 40; i++) {
      step(brushOnly);
      step(both);
    }
    patchWorld(both, { ...doc, layers: [{ ...doc.layers[0], forces: [gravity] }] });
    const w = influenceStep(brushOnly);
    const sum = influenceStep(both);
    expect(Math.max(...w.map(Math.abs))).toBeGreaterThan(0.05);
    const g = [0.7 / Math.sqrt(5), 1.4 / Math.sqrt(5)];
    for (let k = 0; k < w.length; k++) expect(sum[k]).toBeCloseTo(w[k] + g[k % 2], 9);
  });
});

describe('attractor, repeller, steady wind', () => {
  function oneStep(
    f: StaticForce,
    points: [number, number][],
  ): { before: number[]; after: number[] } {
    const world = compile(
      scene({ layers: [layer({ stretch: 0, strokes: [stroke({ points })], forces: [f] })] }),
    );
    const before = xy(world);
    step(world);
    return { before, after: xy(world) };
  }

  it('an attractor pulls the samples within its reach toward its point; a repeller pushes', () => {
    const points: [number, number][] = [
      [140, 100],
      [160, 100],
      [300, 100],
    ];
    for (const kind of ['attractor', 'repeller'] as const) {
      const { before, after } = oneStep(
        force({ kind, path: [[100, 100]], size: 80, strength: 30 }),
        points,
      );
      const dx = after[0] - before[0];
      // Within reach: toward (−x) or away (+x), along the line to the point.
      expect(kind === 'attractor' ? dx < -0.1 : dx > 0.1).toBe(true);
      expect(Math.abs(after[1] - before[1])).toBeLessThan(1e-9);
      // Beyond reach (200 px away): untouched.
      const last = after.length - 2;
      expect(after[last]).toBe(before[last]);
    }
  });

  it('a steady wind blows along its path near it and not beyond its size', () => {
    const world = compile(
      scene({
        layers: [
          layer({
            stretch: 0,
            strokes: [
              stroke({ id: 'near', points: line(100, 130, 210) }),
              stroke({ id: 'far', points: line(100, 130, 300) }),
            ],
            forces: [
              force({
                kind: 'wind',
                path: [
                  [0, 200],
                  [400, 200],
                ],
                size: 50,
                strength: 40,
              }),
            ],
          }),
        ],
      }),
    );
    const near = xy(world, 0, 0);
    const far = xy(world, 0, 1);
    step(world);
    // 10 px off the path: along +x by t_g·s·(1 − 10/50) = 3.2 px, no sideways push.
    const nearAfter = xy(world, 0, 0);
    for (let i = 0; i < near.length; i += 2) {
      expect(nearAfter[i] - near[i]).toBeCloseTo(3.2, 6);
      expect(nearAfter[i + 1]).toBeCloseTo(near[i + 1], 9);
    }
    // 100 px off it: still.
    expect(xy(world, 0, 1)).toEqual(far);
  });

  it('points and paths move with the layer motion', () => {
    const world = compile(
      scene({
        layers: [
          layer({
            stretch: 0,
            motion: {
              points: [
                [0, 0, 0],
                [1, 200, 0],
                [1000, 200, 0],
              ],
              speed: 1,
            },
            strokes: [
              stroke({
                points: [
                  [310, 100],
                  [320, 100],
                ],
                dynamic: true,
              }),
            ],
            forces: [force({ kind: 'attractor', path: [[100, 100]], size: 40, strength: 30 })],
          }),
        ],
      }),
    );
    step(world);
    const f = frameOf(world).layers[0].forces[0];
    expect(Array.from(f.path)).toEqual([300, 100]);
    // The sample 10 px right of the moved point is pulled toward it (−x).
    const before = xy(world);
    step(world);
    expect(xy(world)[0]).toBeLessThan(before[0]);
  });

  it('a force added to a running world acts from the next step (patchWorld)', () => {
    const doc = scene({
      layers: [layer({ stretch: 0, strokes: [stroke({ points: line(0, 60, 50) })] })],
    });
    const world = compile(doc);
    step(world);
    const before = xy(world);
    const withGravity = {
      ...doc,
      layers: [{ ...doc.layers[0], forces: [force({ kind: 'gravity', strength: 10 })] }],
    };
    patchWorld(world, withGravity);
    step(world);
    const after = xy(world);
    expect(after[1] - before[1]).toBeCloseTo(1, 9);
    // The field view sees it too.
    const v = { x: 0, y: 0 };
    frameOf(world).velocityAt(0, 10, 10, v);
    expect(v).toEqual({ x: 0, y: 10 });
  });
});

describe('static forces in the scene file', () => {
  const file = (forces: unknown) => ({
    format: 'energy-brushes-scene',
    version: 1,
    layers: [{ id: 'l1', forces }],
  });

  it('are optional, default to none, and get an id when they lack one', () => {
    const none = loadScene({ format: 'energy-brushes-scene', version: 1, layers: [{}] });
    expect(none.ok && none.scene.layers[0].forces).toEqual([]);
    const r = loadScene(file([{ kind: 'gravity' }, { kind: 'attractor', path: [[5, 6]] }]));
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    expect(r.scene.layers[0].forces).toEqual([
      { id: 'f1', kind: 'gravity', strength: 10, direction: [0, 1], path: [], size: 80 },
      { id: 'f2', kind: 'attractor', strength: 10, direction: [0, 1], path: [[5, 6]], size: 80 },
    ]);
    expect(r.warnings.map((w) => w.path)).toEqual([
      'layers[0].forces[0].id',
      'layers[0].forces[1].id',
    ]);
  });

  it('name the JSON path of each bad value', () => {
    const r = loadScene(
      file([
        { id: 'a', kind: 'wind', path: [[0, 0]] },
        { id: 'b', kind: 'gravity', direction: [0, 0] },
        { id: 'c', kind: 'magnet' },
        { id: 'a', kind: 'repeller' },
        { id: 'e', kind: 'attractor', path: [[0, 0]], size: -3, strength: 'x' },
      ]),
    );
    expect(r.ok).toBe(false);
    if (r.ok) return;
    const paths = r.errors.map((e) => e.path);
    expect(paths).toEqual(
      expect.arrayContaining([
        'layers[0].forces[0].path',
        'layers[0].forces[1].direction',
        'layers[0].forces[2].kind',
        'layers[0].forces[3].id',
        'layers[0].forces[3].path',
        'layers[0].forces[4].size',
        'layers[0].forces[4].strength',
      ]),
    );
  });

  it('round-trip through save and load unchanged', async () => {
    const { saveScene } = await import('../src/core/load/loadScene.ts');
    const doc = scene({
      layers: [
        layer({
          forces: [
            force({
              kind: 'wind',
              path: [
                [0, 0],
                [10, 5],
              ],
              size: 30,
              strength: -4,
            }),
            force({ id: 'f2', kind: 'gravity', direction: [0.5, 1] }),
          ],
        }),
      ],
    });
    const r = loadScene(JSON.parse(saveScene(doc)));
    expect(r.ok && r.scene.layers[0].forces).toEqual(doc.layers[0].forces);
  });
});
