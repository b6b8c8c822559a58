/**
 * Swing (inertia.ts): a layer's free samples keep a share of last frame's motion,
 * p* = p + swing·v before the push, v = p′ − p after the constraints. 0 is the
 * paper's first-order step bit for bit; above it a pushed strand coasts on after the
 * push and swings past its rest; the carried step is capped, anchors never move, and
 * velocities ride through resampling, cloning and patching.
 */
import { describe, expect, it } from 'vitest';
import {
  cloneWorld,
  compile,
  loadScene,
  patchWorld,
  reset,
  step,
  type EnergyBrush,
  type Layer,
  type Scene,
  type Stage,
  type World,
} from '../src/core/index.ts';
import {
  carryMomentum,
  enableInertia,
  MAX_CARRIED_SPEED,
  measureVelocity,
} from '../src/core/sim/inertia.ts';
import { compileStroke, type StrokeState } from '../src/core/strokes/strokeState.ts';
import { resampleStroke } from '../src/core/strokes/resample.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

/**
 * A strand along y = 200 from x = 100 to 400, anchored over its first 5 %, and one
 * wind particle (interval 1000) blowing down across it at x = 300 until its path ends.
 */
function pushedStrand(over: Partial<Layer>, push: Partial<EnergyBrush> = {}): Scene {
  return scene({
    layers: [
      layer({
        strokes: [stroke({ points: line(100, 400, 200, 50), anchors: [[0, 0.05]] })],
        brushes: [
          brush({
            path: [
              [300, 120],
              [300, 240],
            ],
            interval: 1000,
            ...push,
          }),
        ],
        ...over,
      }),
    ],
  });
}

/**
 * Something of everything on one layer: an anchored line with a rigid run, a filled
 * (meshed) loop anchored on one side, a free line, a wind and a swirl.
 */
function mixedScene(over: Partial<Layer>): Scene {
  return scene({
    layers: [
      layer({
        elasticity: 0.01,
        strokes: [
          stroke({
            id: 'line',
            points: line(60, 560, 120),
            anchors: [[0, 0.05]],
            rigid: [[0.4, 0.5]],
          }),
          stroke({
            id: 'cloth',
            points: [
              [200, 220],
              [380, 220],
              [380, 330],
              [200, 330],
            ],
            closed: true,
            fill: '#dc2626',
            anchors: [[0, 0.02]],
          }),
          stroke({ id: 'free', points: line(80, 300, 420) }),
        ],
        brushes: [
          brush({
            id: 'wind',
            path: [
              [40, 160],
              [600, 300],
            ],
            interval: 9,
            speed: 4,
            strength: 2,
            size: 90,
          }),
          brush({
            id: 'swirl',
            particle: 'swirl',
            path: [
              [500, 440],
              [100, 380],
            ],
            interval: 15,
            strength: 1.5,
            size: 80,
          }),
        ],
        ...over,
      }),
    ],
  });
}

function run(w: World, frames: number, probe?: (stage: Stage) => void): void {
  for (let f = 0; f < frames; f++) step(w, probe);
}

/** Every stroke's vertex positions, end to end. */
function positions(w: World): Float64Array {
  return joined(w, (st) => st.s.xy);
}

/** Every stroke's velocities, end to end (none: an empty array). */
function velocities(w: World): Float64Array {
  return joined(w, (st) => st.s.vel);
}

/** Two numbers per vertex of every stroke, from `of` (strokes without it left out). */
function joined(w: World, of: (st: StrokeState) => Float64Array | null): Float64Array {
  const strokes = w.layers.flatMap((l) => l.strokes).filter((st) => of(st) !== null);
  const out = new Float64Array(strokes.reduce((n, st) => n + st.vertexCount * 2, 0));
  let at = 0;
  for (const st of strokes) {
    out.set((of(st) as Float64Array).subarray(0, st.vertexCount * 2), at);
    at += st.vertexCount * 2;
  }
  return out;
}

/** The first index at which two arrays of doubles differ in their bits, or −1. */
function firstDifference(a: Float64Array, b: Float64Array): number {
  if (a.length !== b.length) return Math.min(a.length, b.length);
  const ua = new Uint32Array(a.buffer, a.byteOffset, a.length * 2);
  const ub = new Uint32Array(b.buffer, b.byteOffset, b.length * 2);
  for (let i = 0; i < ua.length; i++) if (ua[i] !== ub[i]) return i >> 1;
  return -1;
}

/** The strand's farthest sample below y = 200 (the push's side) and above it (the other). */
function strandSides(w: World): { below: number; above: number } {
  const st = w.layers[0].strokes[0];
  let below = 0;
  let above = 0;
  for (let i = 0; i < st.count; i++) {
    const d = st.s.xy[i * 2 + 1] - 200;
    below = Math.max(below, d);
    above = Math.max(above, -d);
  }
  return { below, above };
}

/** Run a pushed strand; its sides per frame, and the first frame after which no particle is left. */
function pushAndWatch(doc: Scene, frames: number) {
  const w = compile(doc);
  const sides: { below: number; above: number }[] = [];
  let gone = -1;
  for (let f = 0; f < frames; f++) {
    step(w);
    sides.push(strandSides(w));
    if (gone < 0 && w.layers[0].particles.count === 0) gone = f;
  }
  return { sides, gone };
}

describe('swing 0', () => {
  it('is the paper’s step bit for bit: the same positions as a layer without the field, for 300 frames', () => {
    const without = compile(mixedScene({}));
    const zero = compile(mixedScene({ swing: 0 }));
    const some = compile(mixedScene({ swing: 0.01 }));
    expect(without.layers[0].doc.swing).toBeUndefined();
    // Its two stages move nothing: positions after each are those before, bit for bit.
    let before: Float64Array = new Float64Array(0);
    let stagesMoved = 0;
    const watch = (stage: Stage) => {
      if (stage === 'move' || stage === 'rigidity') before = positions(zero);
      if (stage === 'inertia' || stage === 'velocity')
        if (firstDifference(positions(zero), before) !== -1) stagesMoved++;
    };
    for (let f = 0; f < 300; f++) {
      step(without);
      step(zero, watch);
      step(some);
      if (f % 50 === 49)
        expect(firstDifference(positions(zero), positions(without)), `frame ${f}`).toBe(-1);
    }
    expect(stagesMoved).toBe(0);
    // No inertia state is made for a layer that does not swing.
    for (const st of zero.layers[0].strokes) expect(st.s.vel).toBeNull();
    // The comparison would see a swing of 0.01.
    expect(firstDifference(positions(some), positions(without))).not.toBe(-1);
  });
});

describe('a pushed strand', () => {
  it('coasts on in the push’s direction after the push ends with swing 0.8, and stops with 0', () => {
    const coast = (swing: number) => {
      const { sides, gone } = pushAndWatch(pushedStrand({ swing }), 120);
      expect(gone).toBeGreaterThan(20);
      const pushed = sides[gone - 1].below; // the last frame a particle pushed
      const later = Math.max(...sides.slice(gone).map((s) => s.below));
      return { pushed, gain: later - pushed };
    };
    const still = coast(0);
    const swinging = coast(0.8);
    expect(still.pushed).toBeGreaterThan(40);
    expect(swinging.pushed).toBeGreaterThan(40);
    // A first-order step has no memory: once nothing pushes, the strand goes no farther.
    expect(still.gain).toBeLessThanOrEqual(0.05);
    expect(swinging.gain).toBeGreaterThan(2);
  });

  it('swings past its drawn line under an elastic pull with swing 0.8; with 0 it comes back without crossing', () => {
    const overshoot = (swing: number) => {
      const doc = pushedStrand({ swing, elasticity: 0.05 }, { strength: 4 });
      const { sides, gone } = pushAndWatch(doc, 300);
      const before = Math.max(...sides.slice(0, gone).map((s) => s.below));
      const after = sides.slice(gone);
      return {
        pushed: before,
        crossed: Math.max(...after.map((s) => s.above)),
        settled: after[after.length - 1],
      };
    };
    const still = overshoot(0);
    const swinging = overshoot(0.8);
    expect(still.pushed).toBeGreaterThan(50);
    expect(swinging.pushed).toBeGreaterThan(50);
    expect(still.crossed).toBeLessThan(0.1);
    // Underdamped: the first swing back goes past the line by several percent of the push.
    expect(swinging.crossed).toBeGreaterThan(0.05 * swinging.pushed);
    // And both come to rest on the line (swing < 1 is damped).
    for (const r of [still, swinging]) {
      expect(r.settled.below).toBeLessThan(0.1);
      expect(r.settled.above).toBeLessThan(0.1);
    }
  });
});

describe('the carried step', () => {
  it('under strong brushes with swing 0.98 for 1200 frames: at most swing·MAX_CARRIED_SPEED, anchors still, all finite', () => {
    const swing = 0.98;
    const doc = mixedScene({ swing, elasticity: 0, stretch: 2 });
    for (const b of doc.layers[0].brushes) {
      b.strength *= 10;
      b.speed = 12;
    }
    const w = compile(doc);
    const strokes = w.layers[0].strokes;
    const home = strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2));
    let before: Float64Array[] = [];
    let worstCarried = 0;
    let anchorMoves = 0;
    let notFinite = 0;
    run(w, 1200, (stage) => {
      if (stage === 'move') before = strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2));
      if (stage === 'inertia') {
        strokes.forEach((st, k) => {
          const { xy, anchored } = st.s;
          for (let i = 0; i < st.vertexCount; i++) {
            const d = Math.hypot(
              xy[i * 2] - before[k][i * 2],
              xy[i * 2 + 1] - before[k][i * 2 + 1],
            );
            if (anchored[i] && d !== 0) anchorMoves++;
            worstCarried = Math.max(worstCarried, d);
          }
        });
      }
      if (stage === 'triangulate') {
        strokes.forEach((st, k) => {
          const { xy, anchored, vel } = st.s;
          for (let i = 0; i < st.vertexCount * 2; i++) {
            if (!Number.isFinite(xy[i]) || !Number.isFinite(vel?.[i] ?? NaN)) notFinite++;
            // No motion script: an anchored sample stays where it was drawn.
            if (anchored[i >> 1] && xy[i] !== home[k][i]) anchorMoves++;
          }
        });
      }
    });
    expect(notFinite).toBe(0);
    expect(anchorMoves).toBe(0);
    expect(worstCarried).toBeLessThanOrEqual(swing * MAX_CARRIED_SPEED + 1e-9);
    // The cap was reached: the brushes moved samples faster than it.
    expect(worstCarried).toBeGreaterThan(0.99 * swing * MAX_CARRIED_SPEED);
  });
});

describe('carryMomentum and measureVelocity', () => {
  /** A straight free line of samples 6 px apart along y = 0, with velocities at rest. */
  function restingLine() {
    const st = compileStroke(stroke({ points: line(0, 60, 0), anchors: [[0, 0.05]] }));
    enableInertia(st);
    return st;
  }

  it('move each free sample by swing·v, capping v at MAX_CARRIED_SPEED, and measure v′ = p′ − p', () => {
    const st = restingLine();
    const { xy, anchored } = st.s;
    const vel = st.s.vel as Float64Array;
    expect(anchored[0]).toBe(1);
    expect(anchored[3]).toBe(0);
    const start = xy.slice(0, st.count * 2);
    vel[0] = 5; // anchored: never moved
    vel[1] = 5;
    vel[2 * 3] = 1.5;
    vel[2 * 3 + 1] = -2;
    vel[2 * 4] = 30; // 50 px a frame, over the cap: carried at the cap, same direction
    vel[2 * 4 + 1] = 40;
    carryMomentum(st, 0.5);
    expect(xy[0]).toBe(start[0]);
    expect(xy[1]).toBe(start[1]);
    expect(xy[6]).toBeCloseTo(start[6] + 0.75, 12);
    expect(xy[7]).toBeCloseTo(start[7] - 1, 12);
    const dx = xy[8] - start[8];
    const dy = xy[9] - start[9];
    expect(Math.hypot(dx, dy)).toBeCloseTo(0.5 * MAX_CARRIED_SPEED, 12);
    expect(dy / dx).toBeCloseTo(40 / 30, 12);
    // A sample without velocity stays put.
    expect(xy[10]).toBe(start[10]);
    // The frame's start positions are kept; after the constraints v′ = p′ − p.
    expect(Array.from(vel.subarray(0, st.count * 2))).toEqual(Array.from(start));
    xy[10] += 2;
    xy[11] -= 1;
    measureVelocity(st);
    expect(vel[10]).toBe(2);
    expect(vel[11]).toBe(-1);
    expect(vel[6]).toBeCloseTo(0.75, 12);
    expect(vel[0]).toBe(0);
  });

  it('in a world, v is the whole frame’s motion up to resampling, constraints included', () => {
    const w = compile(mixedScene({ swing: 0.8 }));
    const strokes = w.layers[0].strokes;
    let start: Float64Array[] = [];
    let constrained: Float64Array[] = [];
    let wrong = 0;
    let moving = 0;
    run(w, 120, (stage) => {
      const xy = () => strokes.map((st) => st.s.xy.slice(0, st.vertexCount * 2));
      if (stage === 'move') start = xy();
      if (stage === 'rigidity') constrained = xy();
      if (stage !== 'velocity') return;
      strokes.forEach((st, k) => {
        const vel = st.s.vel as Float64Array;
        for (let i = 0; i < st.vertexCount * 2; i++) {
          if (vel[i] !== constrained[k][i] - start[k][i]) wrong++;
          if (st.s.anchored[i >> 1] && vel[i] !== 0) wrong++;
          if (Math.abs(vel[i]) > 0.5) moving++;
        }
      });
    });
    expect(wrong).toBe(0);
    expect(moving).toBeGreaterThan(100);
  });

  // BUG (src/core/sim/inertia.ts, the cap in carryMomentum): a NaN or infinite velocity
  // gets k = 0, but NaN·0 and ∞·0 are NaN, so the sample's position becomes NaN
  // instead of the velocity being dropped as the comment says. Marked as failing
  // until it is fixed; then drop `.fails`.
  it('drops a NaN or infinite velocity: the sample stays where it is', () => {
    const st = restingLine();
    const { xy } = st.s;
    const vel = st.s.vel as Float64Array;
    const start = xy.slice(0, st.count * 2);
    vel[2 * 3] = NaN;
    vel[2 * 3 + 1] = 1;
    vel[2 * 4] = Infinity;
    vel[2 * 5 + 1] = -Infinity;
    carryMomentum(st, 0.8);
    for (const i of [3, 4, 5]) {
      expect(xy[i * 2]).toBe(start[i * 2]);
      expect(xy[i * 2 + 1]).toBe(start[i * 2 + 1]);
    }
  });
});

describe('inertia runs', () => {
  it('are deterministic: two worlds stepped in turn agree bit for bit, and so does one reset', () => {
    const doc = mixedScene({ swing: 0.85 });
    const a = compile(doc);
    const b = compile(structuredClone(doc));
    for (let f = 0; f < 240; f++) {
      step(a);
      step(b);
    }
    expect(firstDifference(positions(a), positions(b))).toBe(-1);
    expect(velocities(a).length).toBeGreaterThan(0);
    expect(firstDifference(velocities(a), velocities(b))).toBe(-1);
    reset(b);
    for (const st of b.layers[0].strokes) expect(st.s.vel).toBeNull();
    const c = compile(doc);
    run(b, 120);
    run(c, 120);
    expect(firstDifference(positions(b), positions(c))).toBe(-1);
  });
});

describe('velocities through resampling', () => {
  /** A free line from x = 0 to 60 along y = 0, then stretched to twice its length along x. */
  function stretchedLine() {
    const st = compileStroke(stroke({ points: line(0, 60, 0), anchors: [[0, 0.01]] }));
    enableInertia(st);
    for (let i = 0; i < st.count; i++) st.s.xy[i * 2] *= 2;
    return st;
  }

  it('a line moving as one keeps that velocity on every new sample', () => {
    const st = stretchedLine();
    const n = st.count;
    const vel = st.s.vel as Float64Array;
    for (let i = 0; i < n; i++) {
      vel[i * 2] = 1.5;
      vel[i * 2 + 1] = -2;
    }
    resampleStroke(st);
    expect(st.count).toBeGreaterThan(1.8 * n);
    const out = st.s.vel as Float64Array;
    for (let i = 0; i < st.count; i++) {
      expect(out[i * 2]).toBe(1.5);
      expect(out[i * 2 + 1]).toBe(-2);
    }
  });

  it('a line turning about its start gives each new sample the velocity of where it is', () => {
    const st = stretchedLine();
    const vel = st.s.vel as Float64Array;
    // Rotation about the origin by a small angle a: v = a·(−y, x) = (0, a·x) on y = 0.
    const a = 0.01;
    for (let i = 0; i < st.count; i++) vel[i * 2 + 1] = a * st.s.xy[i * 2];
    resampleStroke(st);
    const { xy } = st.s;
    const out = st.s.vel as Float64Array;
    for (let i = 0; i < st.count; i++) {
      expect(out[i * 2]).toBe(0);
      expect(out[i * 2 + 1]).toBeCloseTo(a * xy[i * 2], 12);
    }
  });

  it('a line that grows in a swirl keeps finite velocities, within the speeds it had', () => {
    const doc = scene({
      layers: [
        layer({
          swing: 0.9,
          stretch: 0, // nothing holds its length: the swirl draws it out
          strokes: [stroke({ points: line(150, 450, 240), anchors: [[0, 0.03]] })],
          brushes: [
            brush({
              particle: 'swirl',
              path: [
                [100, 240],
                [500, 240],
              ],
              interval: 6,
              strength: 3,
              size: 120,
            }),
          ],
        }),
      ],
    });
    const w = compile(doc);
    const st0 = w.layers[0].strokes[0];
    const drawnCount = st0.count;
    let fastest = 0;
    let beyond = 0;
    let notFinite = 0;
    run(w, 200, (stage) => {
      const st = w.layers[0].strokes[0];
      const vel = st.s.vel;
      if (!vel) return;
      if (stage === 'velocity') {
        fastest = 0;
        for (let i = 0; i < st.count; i++)
          fastest = Math.max(fastest, Math.hypot(vel[i * 2], vel[i * 2 + 1]));
      }
      if (stage === 'resample') {
        for (let i = 0; i < st.count; i++) {
          const v = Math.hypot(vel[i * 2], vel[i * 2 + 1]);
          if (!Number.isFinite(v)) notFinite++;
          // A new sample's velocity is between two old ones': no faster than the fastest.
          if (v > fastest * (1 + 1e-12) + 1e-12) beyond++;
        }
      }
    });
    const st = w.layers[0].strokes[0];
    expect(st.count).toBeGreaterThan(1.5 * drawnCount);
    expect(notFinite).toBe(0);
    expect(beyond).toBe(0);
    // Both buffers carry velocities (resampling swaps them), and they are not one array.
    expect(st.s.vel).not.toBeNull();
    expect(st.spare.vel).not.toBeNull();
    expect(st.s.vel).not.toBe(st.spare.vel);
  });
});

describe('velocities in copies and patches', () => {
  it('cloneWorld copies them: a copy, whole or trimmed and made whole, steps as the world', () => {
    const w = compile(mixedScene({ swing: 0.85 }));
    run(w, 90);
    const copy = cloneWorld(w);
    const whole = cloneWorld(cloneWorld(w, true));
    const st = w.layers[0].strokes[0];
    expect(copy.layers[0].strokes[0].s.vel).not.toBe(st.s.vel);
    expect(firstDifference(velocities(copy), velocities(w))).toBe(-1);
    const before = velocities(w);
    run(copy, 60);
    // Stepping the copy leaves the world's velocities alone.
    expect(firstDifference(velocities(w), before)).toBe(-1);
    run(whole, 60);
    run(w, 60);
    expect(firstDifference(positions(copy), positions(w))).toBe(-1);
    expect(firstDifference(positions(whole), positions(w))).toBe(-1);
    expect(firstDifference(velocities(whole), velocities(w))).toBe(-1);
  });

  it('patchWorld keeps them for an unchanged or restyled stroke, and starts a reshaped one at rest', () => {
    const doc = pushedStrand({ swing: 0.8 });
    const a = compile(doc);
    const b = compile(doc);
    run(a, 30);
    run(b, 30);
    // Mid-push: the strand is moving.
    expect(Math.max(...velocities(a).map(Math.abs))).toBeGreaterThan(1);
    const restyled = structuredClone(doc);
    restyled.layers[0].strokes[0].color = '#ff0000';
    patchWorld(b, restyled);
    run(a, 40);
    run(b, 40);
    expect(firstDifference(positions(b), positions(a))).toBe(-1);

    const reshaped = structuredClone(restyled);
    reshaped.layers[0].strokes[0].anchors = [[0, 0.1]];
    run(b, 1); // moving again
    patchWorld(b, reshaped);
    const st = b.layers[0].strokes[0];
    const vel = st.s.vel;
    if (vel) for (let i = 0; i < st.count * 2; i++) expect(vel[i]).toBe(0);
    let before = new Float64Array(0);
    let carried = 0;
    run(b, 1, (stage) => {
      const xy = b.layers[0].strokes[0].s.xy;
      if (stage === 'move') before = xy.slice();
      if (stage === 'inertia')
        for (let i = 0; i < xy.length; i++) carried += Math.abs(xy[i] - before[i]);
    });
    expect(carried).toBe(0);
  });
});

describe('swing turned off and on again', () => {
  it('drops what the strokes carried: turned on again, they start at rest', () => {
    const doc = pushedStrand({ swing: 0.8 });
    const world = compile(doc);
    run(world, 30);
    // Mid-push: the strand carries motion.
    expect(Math.max(...velocities(world).map(Math.abs))).toBeGreaterThan(1);
    const off = structuredClone(doc);
    off.layers[0].swing = 0;
    patchWorld(world, off);
    run(world, 1);
    expect(world.layers[0].strokes[0].s.vel).toBeNull();
    patchWorld(world, doc);
    let before = new Float64Array(0);
    let carried = 0;
    run(world, 1, (stage) => {
      const xy = world.layers[0].strokes[0].s.xy;
      if (stage === 'move') before = xy.slice();
      if (stage === 'inertia')
        for (let i = 0; i < xy.length; i++) carried += Math.abs(xy[i] - before[i]);
    });
    expect(carried).toBe(0);
  });
});

describe('swing in the file', () => {
  const doc = {
    format: 'energy-brushes-scene',
    version: 1,
    width: 400,
    height: 300,
    layers: [{ strokes: [] }],
  };

  it('defaults to 0 and keeps a value in 0..1', () => {
    const ok = loadScene(doc);
    expect(ok.ok && ok.scene.layers[0].swing).toBe(0);
    const some = loadScene({ ...doc, layers: [{ strokes: [], swing: 0.35 }] });
    expect(some.ok && some.scene.layers[0].swing).toBe(0.35);
  });

  it('is refused at its path when not a number in 0..1', () => {
    for (const swing of [NaN, Infinity, -Infinity, -0.1, 1.5, 'a', null]) {
      const bad = loadScene({ ...doc, layers: [{ strokes: [], swing }] });
      expect(bad.ok, String(swing)).toBe(false);
      if (!bad.ok) expect(bad.errors.map((e) => e.path)).toEqual(['layers[0].swing']);
    }
  });
});
