import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type Scene, type World } from '../src/core/index.ts';
import { Checkpoints } from '../src/playback/checkpoints.ts';
import { loadExample } from './support/examples.ts';

/**
 * The player's seek: a world from a snapshot, stepped on, must equal the world
 * compiled and stepped straight to the same frame, bit for bit; otherwise seek(n)
 * would show something that playing to n never does.
 */

/** Every sample and particle position and size, as exact bits. */
function fingerprint(w: World): string {
  const f = frameOf(w);
  const parts: number[] = [f.frame];
  for (const l of f.layers) {
    for (const s of l.strokes) parts.push(s.count, ...s.xy);
    for (const p of l.particles) parts.push(p.x, p.y, p.size, p.strength);
  }
  return Buffer.from(Float64Array.from(parts).buffer).toString('base64');
}

function straightTo(scene: Scene, frame: number): World {
  const w = compile(scene);
  while (w.frame < frame) step(w);
  return w;
}

describe('Checkpoints', () => {
  for (const name of ['smoke', 'fire', 'torch']) {
    it(`seeks on ${name} equal stepping from frame 0, in any order`, () => {
      const scene = loadExample(name);
      const cp = new Checkpoints(scene, 30, 4);
      let current: World | null = null;
      // Forward, back past a snapshot, back to 0, far ahead (the budget thins them).
      for (const target of [75, 40, 95, 0, 61, 200, 31]) {
        current = cp.worldAt(target, current);
        expect(current.frame).toBe(target);
        expect(fingerprint(current)).toBe(fingerprint(straightTo(scene, target)));
      }
      expect(cp.frames.length).toBeLessThanOrEqual(4);
    });
  }

  it('steps the current world forward instead of copying an older snapshot', () => {
    const scene = loadExample('smoke');
    const cp = new Checkpoints(scene, 10);
    const w = cp.worldAt(25);
    expect(cp.worldAt(28, w)).toBe(w);
    // Behind the current world: a copy, and the current one is left as it was.
    const back = cp.worldAt(12, w);
    expect(back).not.toBe(w);
    expect(w.frame).toBe(28);
  });

  it('a snapshot is a copy: stepping the world after keeping it leaves the snapshot alone', () => {
    const scene = loadExample('water');
    const cp = new Checkpoints(scene, 1000);
    const w = straightTo(scene, 50);
    const before = fingerprint(w);
    cp.keep(w);
    for (let i = 0; i < 20; i++) step(w);
    expect(fingerprint(cp.worldAt(50))).toBe(before);
  });

  it('keeps snapshots at its interval, within its budget', () => {
    const cp = new Checkpoints(loadExample('flag'), 10, 5);
    cp.worldAt(40);
    expect(cp.frames).toEqual([10, 20, 30, 40]);
    cp.worldAt(120);
    expect(cp.frames.length).toBeLessThanOrEqual(5);
    expect(cp.frames.every((f) => f % 10 === 0)).toBe(true);
  });
});
