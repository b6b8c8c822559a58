import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type World } from '../src/core/sim/world.ts';
import { patchWorld } from '../src/core/sim/patchWorld.ts';
import { PARTICLE_PRESETS, presetParticle } from '../src/core/particles/particlePresets.ts';
import type { CustomParticle, Scene } from '../src/core/format/scene.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

/** A uniform field: every node of an n = 2 grid carries (vx, vy), so bilinear lookup gives it everywhere. */
const uniform = (vx: number, vy: number) => [vx, vy, vx, vy, vx, vy, vx, vy];

/** One slow particle of `particle` travelling +x along y = 200 (interval long enough for just one). */
function oneParticle(particle: CustomParticle, strokes = false): Scene {
  return scene({
    particles: [particle],
    layers: [
      layer({
        stretch: 0,
        rigidity: 0,
        strokes: strokes ? [stroke({ id: 's', points: line(100, 300, 215, 6) })] : [],
        brushes: [
          brush({
            particle: particle.id,
            path: [
              [100, 200],
              [600, 200],
            ],
            interval: 100_000,
            speed: 1,
            size: 40,
            strength: 1,
          }),
        ],
      }),
    ],
  });
}

/** The velocity at the (single) live particle's centre, in scene coordinates. */
function velocityAtParticle(w: World): { x: number; y: number } {
  const f = frameOf(w);
  const q = f.layers[0].particles[0];
  const v = { x: 0, y: 0 };
  f.velocityAt(0, q.x, q.y, v);
  return v;
}

const angle = (v: { x: number; y: number }) => Math.atan2(v.y, v.x);

describe('time-varying (key-framed) particles in the world', () => {
  it('switch fields exactly at the lifetimes’ boundaries, in order, and repeat', () => {
    // Travel is +x: local +y is scene +x, local +x is scene −y (see influence.ts).
    const w = compile(
      oneParticle({
        id: 'k',
        name: 'K',
        color: '#f0f',
        resolution: 2,
        keyframes: [
          { lifetime: 4, field: uniform(1, 0) }, // scene up (−y)
          { lifetime: 3, field: uniform(-1, 0) }, // scene down (+y)
          { lifetime: 5, field: uniform(0, 1) }, // scene +x
        ],
      }),
    );
    const seen: string[] = [];
    for (let k = 1; k <= 15; k++) {
      step(w);
      // After k steps the particle's age is k frames.
      const v = velocityAtParticle(w);
      seen.push(v.y < -1e-9 ? 'up' : v.y > 1e-9 ? 'down' : v.x > 1e-9 ? 'forward' : '?');
    }
    expect(seen).toEqual([
      ...['up', 'up', 'up'], // ages 1–3: key-frame 0 (0 ≤ age < 4)
      ...['down', 'down', 'down'], // ages 4–6: key-frame 1 (4 ≤ age < 7)
      ...['forward', 'forward', 'forward', 'forward', 'forward'], // ages 7–11: key-frame 2
      ...['up', 'up', 'up', 'up'], // ages 12–15: the sequence repeats
    ]);
  });

  it('the explosion preset changes its emit direction abruptly at each lifetime, not in between', () => {
    const preset = PARTICLE_PRESETS.find((p) => p.id === 'explosion')!;
    const particle = presetParticle(preset);
    const ends = particle.keyframes.map((_, i) =>
      particle.keyframes.slice(0, i + 1).reduce((s, k) => s + k.lifetime, 0),
    );
    const w = compile(oneParticle(particle));
    const angles: number[] = [];
    for (let k = 1; k <= ends[2]; k++) {
      step(w);
      angles.push(angle(velocityAtParticle(w)));
    }
    const turn = (a: number, b: number) => {
      const d = Math.abs(a - b) % (2 * Math.PI);
      return Math.min(d, 2 * Math.PI - d);
    };
    for (let k = 1; k < angles.length; k++) {
      const age = k + 1;
      const boundary = ends.includes(age);
      // Within a key-frame the particle only slides a pixel along: the direction barely turns.
      if (boundary) expect(turn(angles[k - 1], angles[k])).toBeGreaterThan(Math.PI / 4);
      else expect(turn(angles[k - 1], angles[k])).toBeLessThan(0.2);
    }
  });

  it('a key-framed particle moves a stroke differently in each key-frame', () => {
    const w = compile(
      oneParticle(
        {
          id: 'k',
          name: 'K',
          color: '#f0f',
          resolution: 2,
          keyframes: [
            { lifetime: 10, field: uniform(1, 0) },
            { lifetime: 10, field: uniform(-1, 0) },
          ],
        },
        true,
      ),
    );
    const meanY = () => {
      const s = frameOf(w).layers[0].strokes[0];
      let sum = 0;
      for (let i = 0; i < s.count; i++) sum += s.xy[2 * i + 1];
      return sum / s.count;
    };
    const y0 = meanY();
    for (let k = 0; k < 9; k++) step(w);
    const y1 = meanY();
    for (let k = 0; k < 10; k++) step(w);
    const y2 = meanY();
    expect(y1).toBeLessThan(y0 - 0.5); // pushed up
    expect(y2).toBeGreaterThan(y1 + 0.5); // then back down
  });
});

describe('patchWorld with edited particles', () => {
  const up: CustomParticle = {
    id: 'p',
    name: 'P',
    color: '#f0f',
    resolution: 2,
    keyframes: [{ lifetime: 1, field: uniform(1, 0) }],
  };
  const flipped: CustomParticle = { ...up, keyframes: [{ lifetime: 1, field: uniform(-1, 0) }] };

  it('a changed particle acts at once on the brushes that use it, keeping their live particles', () => {
    const doc = oneParticle(up);
    const w = compile(doc);
    for (let k = 0; k < 10; k++) step(w);
    expect(velocityAtParticle(w).y).toBeLessThan(0);
    const before = frameOf(w).layers[0].particles.map((q) => [q.x, q.y]);
    // Only the particle changes: the layer object is the same (an immer edit of `particles`).
    patchWorld(w, { ...doc, particles: [flipped] });
    expect(frameOf(w).layers[0].particles.map((q) => [q.x, q.y])).toEqual(before);
    step(w);
    expect(velocityAtParticle(w).y).toBeGreaterThan(0);
  });

  it('also when the layer changed in the same edit', () => {
    const doc = oneParticle(up);
    const w = compile(doc);
    for (let k = 0; k < 10; k++) step(w);
    const layer0 = { ...doc.layers[0], stretch: 1 };
    patchWorld(w, { ...doc, particles: [flipped], layers: [layer0] });
    expect(frameOf(w).layers[0].particles).toHaveLength(1);
    step(w);
    expect(velocityAtParticle(w).y).toBeGreaterThan(0);
  });

  it('a particle given more key-frames plays them for the particles already on their way', () => {
    const doc = oneParticle(up);
    const w = compile(doc);
    for (let k = 0; k < 4; k++) step(w); // age 4
    const two: CustomParticle = {
      ...up,
      keyframes: [
        { lifetime: 2, field: uniform(1, 0) },
        { lifetime: 100, field: uniform(0, 1) },
      ],
    };
    patchWorld(w, { ...doc, particles: [two] });
    step(w); // age 5: past the first key-frame
    const v = velocityAtParticle(w);
    expect(v.x).toBeGreaterThan(0);
    expect(Math.abs(v.y)).toBeLessThan(1e-9);
  });
});
