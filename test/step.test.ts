import { describe, expect, it } from 'vitest';
import { compile, frameOf, reset, step, STAGES, type World } from '../src/core/sim/world.ts';
import { keyframeAt, compileParticle } from '../src/core/particles/energyBrush.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';
import type { Scene } from '../src/core/format/scene.ts';

function run(w: World, frames: number): void {
  for (let f = 0; f < frames; f++) step(w);
}

function positions(w: World, layerIndex = 0, strokeIndex = 0): number[] {
  const st = frameOf(w).layers[layerIndex].strokes[strokeIndex];
  return Array.from(st.xy);
}

function particles(w: World, layerIndex = 0) {
  return frameOf(w).layers[layerIndex].particles;
}

/** A stroke across a vertical smoke brush, anchored at both ends (the paper's Figure 13). */
function smokeScene(extra: Partial<Scene> = {}): Scene {
  return scene({
    layers: [
      layer({
        strokes: [
          stroke({
            points: line(100, 500, 300),
            anchors: [
              [0, 0.05],
              [0.95, 1],
            ],
          }),
        ],
        brushes: [
          brush({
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
    ...extra,
  });
}

describe('energy brushes', () => {
  it('emit every `interval` frames and travel `speed` px per frame along the path', () => {
    const w = compile(
      scene({
        layers: [
          layer({
            brushes: [
              brush({
                path: [
                  [0, 0],
                  [100, 0],
                  [100, 100],
                ],
                interval: 10,
                speed: 4,
              }),
            ],
          }),
        ],
      }),
    );
    step(w);
    expect(particles(w).length).toBe(1);
    expect(particles(w)[0].x).toBeCloseTo(4);
    run(w, 9);
    expect(particles(w).length).toBe(1);
    step(w);
    expect(particles(w).length).toBe(2);
    // After 30 steps the first particle has covered 120 px: round the corner, 20 px down.
    run(w, 19);
    const first = particles(w)[0];
    expect(first.x).toBeCloseTo(100);
    expect(first.y).toBeCloseTo(20);
    expect(first.dx).toBeCloseTo(0);
    expect(first.dy).toBeCloseTo(1);
  });

  it('kill particles at the end of the path', () => {
    const w = compile(
      scene({
        layers: [
          layer({
            brushes: [
              brush({
                path: [
                  [0, 0],
                  [30, 0],
                ],
                interval: 100,
                speed: 3,
              }),
            ],
          }),
        ],
      }),
    );
    run(w, 9);
    expect(particles(w).length).toBe(1);
    run(w, 1);
    expect(particles(w).length).toBe(0);
  });

  it('without randomness the particle pattern repeats with period `interval`', () => {
    const w = compile(
      scene({
        layers: [
          layer({
            brushes: [
              brush({
                path: [
                  [0, 0],
                  [400, 0],
                ],
                interval: 7,
                speed: 2.5,
              }),
            ],
          }),
        ],
      }),
    );
    run(w, 200); // past the time a particle needs to cross
    const a = particles(w).map((p) => [p.x, p.y, p.size, p.strength]);
    run(w, 7);
    const b = particles(w).map((p) => [p.x, p.y, p.size, p.strength]);
    expect(b).toEqual(a);
  });

  it('randomness varies particles, and adding a brush leaves another brush’s stream as it was', () => {
    const noisy = brush({
      id: 'a',
      path: [
        [0, 0],
        [400, 0],
      ],
      randomness: { interval: 0.3, speed: 0.3, strength: 0.3, size: 0.3 },
    });
    const one = compile(scene({ layers: [layer({ brushes: [noisy] })] }));
    const two = compile(
      scene({
        layers: [
          layer({
            brushes: [
              brush({
                id: 'z',
                path: [
                  [0, 50],
                  [400, 50],
                ],
              }),
              noisy,
            ],
          }),
        ],
      }),
    );
    run(one, 120);
    run(two, 120);
    const mine = (w: World) =>
      particles(w)
        .filter((p) => p.brush === 'a')
        .map((p) => [p.x, p.size, p.strength]);
    expect(mine(two)).toEqual(mine(one));
    const sizes = new Set(mine(one).map((p) => p[1]));
    expect(sizes.size).toBeGreaterThan(3);
  });

  it('fade in and out ramp size over the particle’s progress', () => {
    const w = compile(
      scene({
        layers: [
          layer({
            brushes: [
              brush({
                path: [
                  [0, 0],
                  [100, 0],
                ],
                interval: 1000,
                speed: 1,
                fade: { size: { in: 0.5, out: 0.2 } },
              }),
            ],
          }),
        ],
      }),
    );
    run(w, 25);
    expect(particles(w)[0].size).toBeCloseTo(60 * 0.5);
    run(w, 25);
    expect(particles(w)[0].size).toBeCloseTo(60);
    run(w, 40);
    expect(particles(w)[0].size).toBeCloseTo(60 * 0.5);
  });

  it('time-varying particles switch key-frames at their lifetimes, in order', () => {
    const field = (vy: number) => [0, vy, 0, vy, 0, vy, 0, vy];
    const cp = compileParticle({
      id: 'x',
      name: 'X',
      color: '#f0f',
      resolution: 2,
      keyframes: [
        { lifetime: 3, field: field(1) },
        { lifetime: 2, field: field(-1) },
        { lifetime: 4, field: field(0.5) },
      ],
    });
    expect([0, 1, 2, 2.99, 3, 4, 5, 8, 9].map((a) => keyframeAt(cp, a))).toEqual([
      0, 0, 0, 0, 1, 1, 2, 2, 0,
    ]);
  });

  it('a custom particle pushes a sample the way its grid says, along the brush direction', () => {
    const n = 2;
    const up = [0, 1, 0, 1, 0, 1, 0, 1]; // local +y everywhere: along travel
    const sc = scene({
      particles: [
        {
          id: 'up',
          name: 'Up',
          color: '#f0f',
          resolution: n,
          keyframes: [{ lifetime: 5, field: up }],
        },
      ],
      layers: [
        layer({
          stretch: 0,
          strokes: [
            stroke({
              points: [
                [200, 105],
                [200.001, 105],
              ],
            }),
          ],
          brushes: [
            brush({
              particle: 'up',
              path: [
                [100, 100],
                [400, 100],
              ],
              interval: 1000,
              speed: 2,
              strength: 0.5,
            }),
          ],
        }),
      ],
    });
    const w = compile(sc);
    run(w, 60);
    const xy = positions(w);
    // The brush runs left to right, so the sample is pushed right (+x) and not up or down.
    expect(xy[0]).toBeGreaterThan(210);
    expect(Math.abs(xy[1] - 105)).toBeLessThan(1e-6);
  });
});

describe('the step', () => {
  it('runs its stages in the documented order', () => {
    const w = compile(smokeScene());
    const seen: string[] = [];
    step(w, (s) => seen.push(s));
    expect(seen).toEqual([...STAGES]);
  });

  it('a smoke brush moves the stroke, anchored samples stay exactly put', () => {
    const w = compile(smokeScene());
    const before = positions(w);
    const anchored = Array.from(frameOf(w).layers[0].strokes[0].anchored);
    run(w, 120);
    const st = frameOf(w).layers[0].strokes[0];
    const mid = st.count >> 1;
    expect(st.xy[mid * 2 + 1]).toBeLessThan(290); // smoke rises: up is −y
    // The first and last anchored samples are exactly where they were drawn.
    expect(st.xy[0]).toBe(before[0]);
    expect(st.xy[1]).toBe(before[1]);
    expect(st.xy[st.count * 2 - 2]).toBe(before[before.length - 2]);
    expect(st.anchored[0]).toBe(anchored[0]);
  });

  it('static strokes never move; other layers are never touched', () => {
    const sc = smokeScene();
    sc.layers[0].strokes.push(stroke({ id: 's2', points: line(100, 500, 310), dynamic: false }));
    sc.layers.push(
      layer({ id: 'l2', strokes: [stroke({ id: 's3', points: line(100, 500, 300) })] }),
    );
    const w = compile(sc);
    const stat = positions(w, 0, 1);
    const other = positions(w, 1, 0);
    run(w, 100);
    expect(positions(w, 0, 1)).toEqual(stat);
    expect(positions(w, 1, 0)).toEqual(other);
  });

  it('a layer that is not running stays still', () => {
    const sc = smokeScene();
    sc.layers[0].running = false;
    const w = compile(sc);
    const before = positions(w);
    run(w, 50);
    expect(positions(w)).toEqual(before);
    expect(particles(w).length).toBe(0);
  });

  it('reset returns to the document’s shapes', () => {
    const w = compile(smokeScene());
    const before = positions(w);
    run(w, 80);
    expect(positions(w)).not.toEqual(before);
    reset(w);
    expect(w.frame).toBe(0);
    expect(positions(w)).toEqual(before);
    expect(particles(w).length).toBe(0);
  });

  it('the motion script moves anchors, static strokes and brushes; emitted particles keep their path', () => {
    const sc = smokeScene();
    sc.layers[0].motion = {
      points: [
        [0, 0, 0],
        [100, 100, 0],
      ],
      speed: 1,
    };
    sc.layers[0].strokes.push(stroke({ id: 'st', points: line(100, 200, 400), dynamic: false }));
    const w = compile(sc);
    run(w, 50);
    const f = frameOf(w);
    expect(f.layers[0].strokes[0].xy[0]).toBeCloseTo(100 + 50);
    expect(f.layers[0].strokes[1].xy[0]).toBeCloseTo(100 + 50);
    expect(f.layers[0].brushes[0].path[0]).toBeCloseTo(300 + 50);
    // The first particle was emitted at offset ≈ 1 px and stays on that path.
    expect(f.layers[0].particles[0].x).toBeCloseTo(301);
    // The newest was emitted later, further right.
    expect(f.layers[0].particles.at(-1)!.x).toBeGreaterThan(340);
  });

  it('fills are meshed once, with interior vertices, and keep their triangles as they move', () => {
    const sc = smokeScene();
    sc.layers[0].strokes = [
      stroke({
        points: [
          [250, 250],
          [350, 250],
          [350, 350],
          [250, 350],
        ],
        closed: true,
        fill: '#f00',
        anchors: [[0, 0.1]],
      }),
    ];
    const w = compile(sc);
    const f0 = frameOf(w).layers[0].strokes[0];
    const vertices = f0.vertices!.length / 2;
    expect(vertices).toBeGreaterThan(f0.count + 50); // a 100 px square holds a lattice
    expect(Array.from(f0.vertices!.subarray(0, f0.count * 2))).toEqual(Array.from(f0.xy));
    // Euler: a triangulated disk of V vertices, B of them on its boundary, has 2V − B − 2 triangles.
    expect(f0.triangles!.length / 3).toBe(2 * vertices - f0.count - 2);
    const triangles = f0.triangles!.slice();
    const before = f0.vertices!.slice();
    run(w, 60);
    const f1 = frameOf(w).layers[0].strokes[0];
    expect(f1.count).toBe(f0.count);
    expect(Array.from(f1.triangles!)).toEqual(Array.from(triangles));
    let moved = 0;
    for (let i = f1.count; i < vertices; i++)
      moved = Math.max(moved, Math.abs(f1.vertices![2 * i + 1] - before[2 * i + 1]));
    expect(moved).toBeGreaterThan(1); // the flow moves interior vertices too
  });

  it('a self-intersecting filled outline does not crash', () => {
    const sc = scene({
      layers: [
        layer({
          strokes: [
            stroke({
              points: [
                [0, 0],
                [100, 100],
                [100, 0],
                [0, 100],
              ],
              closed: true,
              fill: '#0f0',
            }),
          ],
          brushes: [
            brush({
              particle: 'swirl',
              path: [
                [50, 0],
                [50, 100],
              ],
            }),
          ],
        }),
      ],
    });
    const w = compile(sc);
    run(w, 30);
    expect(frameOf(w).layers[0].strokes[0].triangles!.length).toBeGreaterThan(0);
  });

  it('velocityAt reports the live field', () => {
    const w = compile(smokeScene());
    run(w, 40);
    const p = particles(w)[0];
    const v = { x: 0, y: 0 };
    frameOf(w).velocityAt(0, p.x, p.y, v);
    expect(v.y).toBeLessThan(0); // smoke rises toward −y, the brush's direction
    frameOf(w).velocityAt(0, 5000, 5000, v);
    expect(v).toEqual({ x: 0, y: 0 });
  });
});

describe('textured strokes', () => {
  it('get texture coordinates from the placement, pinned to the mesh’s vertices', () => {
    const texture = {
      image: 'data:image/png;base64,iVBORw0KGgo=',
      x: 100,
      y: 100,
      width: 200,
      height: 100,
    };
    const sc = scene({
      layers: [
        layer({
          stretch: 0,
          rigidity: 0,
          strokes: [
            stroke({
              points: [
                [120, 110],
                [280, 110],
                [280, 190],
                [120, 190],
              ],
              closed: true,
              texture,
              anchors: [[0, 0.02]],
            }),
          ],
          brushes: [
            brush({
              particle: 'swirl',
              path: [
                [150, 150],
                [250, 150],
              ],
              strength: 0.5,
              size: 50,
            }),
          ],
        }),
      ],
    });
    const w = compile(sc);
    const f0 = frameOf(w).layers[0].strokes[0];
    const v0 = f0.vertices!;
    const n = v0.length / 2;
    expect(f0.texture!.uv.length).toBe(2 * n);
    for (let i = 0; i < n; i++) {
      expect(f0.texture!.uv[i * 2]).toBeCloseTo((v0[i * 2] - 100) / 200);
      expect(f0.texture!.uv[i * 2 + 1]).toBeCloseTo((v0[i * 2 + 1] - 100) / 100);
    }
    const uv0 = f0.texture!.uv.slice();
    expect(f0.triangles!.length).toBeGreaterThan(0);
    run(w, 60);
    const f1 = frameOf(w).layers[0].strokes[0];
    // The picture stays pinned: the same coordinates on the same vertices, wherever they went.
    expect(f1.count).toBe(f0.count);
    expect(Array.from(f1.texture!.uv)).toEqual(Array.from(uv0));
    let off = 0;
    for (let i = 0; i < n; i++)
      off = Math.max(off, Math.abs(uv0[i * 2] - (f1.vertices![i * 2] - 100) / 200));
    expect(off).toBeGreaterThan(0.01); // the shape moved
  });
});
