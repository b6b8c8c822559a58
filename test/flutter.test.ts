/**
 * Flutter (issue 11, "motion that lives"): a layer's flow particles tilt their push
 * off their travel, to a side that swings from one emission to the next, so that a
 * wind along a flag makes it wave instead of only stretching it.
 */
import { describe, expect, it } from 'vitest';
import { flagScene, FLAG } from '../bench/qualityScenes.ts';
import {
  compile,
  frameOf,
  loadScene,
  MATERIALS,
  patchWorld,
  step,
  type Scene,
  type World,
} from '../src/core/index.ts';
import { brush, layer, scene } from './support/makeScene.ts';

/** One straight default wind brush along +x, on a layer with `flutter`. */
function windOnly(flutter: number): Scene {
  return scene({
    layers: [
      layer({
        flutter,
        brushes: [
          brush({
            path: [
              [0, 300],
              [1200, 300],
            ],
          }),
        ],
      }),
    ],
  });
}

/** The live particles' directions, oldest first. */
function directions(w: World): [number, number][] {
  return frameOf(w).layers[0].particles.map((p) => [p.dx, p.dy]);
}

describe('flutter', () => {
  it('leaves particles pushing along their travel when it is 0', () => {
    const w = compile(windOnly(0));
    for (let t = 0; t < 200; t++) step(w);
    const d = directions(w);
    expect(d.length).toBeGreaterThan(10);
    for (const [dx, dy] of d) {
      expect(dx).toBe(1);
      expect(dy).toBe(0);
    }
  });

  it('tilts each push by up to atan(flutter), to sides that swing over four particle sizes, at full strength', () => {
    const flutter = 0.8;
    const w = compile(windOnly(flutter));
    for (let t = 0; t < 200; t++) step(w);
    const d = directions(w);
    // A default brush emits every 12 frames at 3 px a frame, size 60: the sides swing
    // by 2π·36/240 from one particle to the next.
    const stepPhase = (2 * Math.PI * 36) / 240;
    const sides = d.map(([dx, dy]) => {
      expect(Math.hypot(dx, dy)).toBeCloseTo(1, 12);
      expect(dx).toBeGreaterThan(0); // still a wind along +x
      return dy / dx / flutter; // tan of the tilt over flutter: the particle's side
    });
    for (const s of sides) expect(Math.abs(s)).toBeLessThanOrEqual(1 + 1e-12);
    expect(Math.max(...sides)).toBeGreaterThan(0.9);
    expect(Math.min(...sides)).toBeLessThan(-0.9);
    // Consecutive particles are one phase step apart on the sine: sin(a+h) + sin(a−h) = 2 cos h · sin a.
    for (let i = 1; i + 1 < sides.length; i++)
      expect(sides[i - 1] + sides[i + 1]).toBeCloseTo(2 * Math.cos(stepPhase) * sides[i], 9);
  });

  it('keeps its phase when the brush is edited while it plays', () => {
    const run = (edit: boolean) => {
      const doc = windOnly(0.8);
      const w = compile(doc);
      for (let t = 0; t < 100; t++) step(w);
      if (edit) {
        const changed = structuredClone(doc);
        changed.layers[0].brushes[0].strength = 1; // the same value, a new document
        patchWorld(w, changed);
      }
      for (let t = 0; t < 100; t++) step(w);
      return directions(w);
    };
    expect(run(true)).toEqual(run(false));
  });

  it('makes a cloth in one wind brush along it wave: its fly edge goes up and down, and keeps going', () => {
    /** Height of the fly edge's middle (the outline's sample nearest its drawn place) per frame. */
    const flyHeights = (flutter: number) => {
      const doc = flagScene({ ...MATERIALS.cloth, flutter });
      const w = compile(doc);
      const drawn = frameOf(w).layers[0].strokes[0];
      let k = 0;
      let best = Infinity;
      for (let i = 0; i < drawn.count; i++) {
        const d = Math.hypot(
          drawn.xy[2 * i] - (FLAG.x + FLAG.width),
          drawn.xy[2 * i + 1] - (FLAG.y + FLAG.height / 2),
        );
        if (d < best) [best, k] = [d, i];
      }
      const ys: number[] = [];
      for (let t = 0; t < 1800; t++) {
        step(w);
        ys.push(frameOf(w).layers[0].strokes[0].xy[2 * k + 1]);
      }
      return ys;
    };
    /** Peak-to-peak swing, and the number of turns (up to down or back) over s 20–30. */
    const swing = (ys: number[]) => {
      const late = ys.slice(1200);
      let turns = 0;
      for (let i = 2; i < late.length; i++)
        if ((late[i] - late[i - 1]) * (late[i - 1] - late[i - 2]) < 0) turns++;
      return { range: Math.max(...late) - Math.min(...late), turns };
    };
    const still = swing(flyHeights(0));
    const waving = swing(flyHeights(0.8));
    expect(still.range).toBeLessThan(1);
    expect(waving.range).toBeGreaterThan(8);
    // A wave of 80 frames: 7.5 periods in 10 s at 60 fps, two turns each (a jitter
    // would add many more).
    expect(waving.turns).toBeGreaterThanOrEqual(12);
    expect(waving.turns).toBeLessThanOrEqual(24);
  });
});

describe('flutter in the file', () => {
  it('defaults to 0 and is refused outside 0..1 at its path', () => {
    const doc = {
      format: 'energy-brushes-scene',
      version: 1,
      width: 400,
      height: 300,
      layers: [{ strokes: [] }],
    };
    const ok = loadScene(doc);
    expect(ok.ok && ok.scene.layers[0].flutter).toBe(0);
    const bad = loadScene({ ...doc, layers: [{ strokes: [], flutter: 2 }] });
    expect(bad.ok).toBe(false);
    if (!bad.ok) expect(bad.errors.map((e) => e.path)).toContain('layers[0].flutter');
  });
});
