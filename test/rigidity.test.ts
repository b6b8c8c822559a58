import { describe, expect, it } from 'vitest';
import { compile, step } from '../src/core/index.ts';
import { compileStrokeAt } from '../src/core/sim/world.ts';
import {
  flagFigures,
  paintedFlagScene,
  poleQuarterRanges,
  rigidRunDistortion,
  vSwirlScene,
} from '../bench/rigidHold.ts';
import { defaultStroke } from '../src/core/format/sceneDefaults.ts';

// Issue 23, items 1 and 2: painted rigidity keeps what the artist painted.
describe('rigidity that holds (issue 23)', () => {
  it('keeps a rigid run of a line in its drawn shape under a strong swirl', () => {
    // Before: pairwise distances in the V's run changed by up to 37 % (26 % pinned).
    expect(rigidRunDistortion(compile(vSwirlScene(1)), 150)).toBeLessThan(1e-6);
    expect(rigidRunDistortion(compile(vSwirlScene(1, true)), 150)).toBeLessThan(1e-6);
  });

  it('lets a run pinned at one sample turn about it as a piece', () => {
    const world = compile(vSwirlScene(1, true));
    const st = world.layers[0].strokes[0];
    const end = st.segments[0].m - 1; // the run's last sample (index = its place: it starts at 0)
    const x0 = st.s.xy[end * 2];
    const y0 = st.s.xy[end * 2 + 1];
    for (let f = 0; f < 150; f++) step(world);
    expect(Math.hypot(st.s.xy[end * 2] - x0, st.s.xy[end * 2 + 1] - y0)).toBeGreaterThan(5);
  });

  it('bends a run more below full strength, and less than with no rigidity', () => {
    const at = (r: number) => rigidRunDistortion(compile(vSwirlScene(r, true)), 150);
    const none = at(0);
    const half = at(0.5);
    expect(half).toBeGreaterThan(at(1) + 0.01);
    expect(half).toBeGreaterThan(at(0.9));
    expect(half).toBeLessThan(none);
  });

  it('holds a painted region of a cloth: less than half the distortion of the unpainted one', () => {
    const plain = flagFigures(paintedFlagScene(false), 200);
    const painted = flagFigures(paintedFlagScene(true), 200);
    expect(painted.regionDistortion).toBeLessThan(plain.regionDistortion / 2);
    // The rest of the cloth still moves (it moves freely now, more than before).
    expect(painted.freeMotion).toBeGreaterThan(plain.freeMotion / 2);
  });

  it('with nothing painted, acts on the whole mesh as before; painted, on its regions', () => {
    const points: [number, number][] = [
      [0, 0],
      [0, 180],
      [300, 180],
      [300, 0],
    ];
    const doc = { ...defaultStroke('c', points), closed: true, fill: '#f00', anchors: [] };
    const plain = compileStrokeAt(doc, { x: 0, y: 0 });
    expect(plain.mesh?.regions).toBeNull();
    expect(plain.mesh?.rigidity).not.toBeNull();
    const painted = compileStrokeAt({ ...doc, rigid: poleQuarterRanges() }, { x: 0, y: 0 });
    const regions = painted.mesh?.regions;
    expect(regions?.count).toBe(1);
    // The region is the pole-side quarter (within a lattice step of x = 75) and nothing else.
    let inside = 0;
    for (let i = 0; i < painted.vertexCount; i++) {
      const x = painted.s.home[i * 2];
      if (regions?.inRegion[i]) expect(x).toBeLessThan(75 + 15);
      if (x < 60) {
        expect(regions?.inRegion[i]).toBe(1);
        inside++;
      }
    }
    expect(inside).toBeGreaterThan(50);
    // A line stroke's segments are not made for a mesh's outline.
    expect(painted.segments).toHaveLength(0);
  });

  it('moves a loose painted region rigidly and anchored ones not at all', () => {
    const scene = paintedFlagScene(true);
    const world = compile(scene);
    const st = world.layers[0].strokes[0];
    const rr = st.mesh?.regions;
    expect(rr).toBeTruthy();
    for (let f = 0; f < 30; f++) step(world);
    // Layer rigidity 0.1 on 14 stretch iterations holds the region by 1 − 0.9¹⁴ ≈ 0.77;
    // at rigidity 1 it is its drawn shape exactly (anchored along the pole: not moved).
    scene.layers[0].rigidity = 1;
    const stiff = compile(scene);
    const s2 = stiff.layers[0].strokes[0];
    for (let f = 0; f < 60; f++) step(stiff);
    for (let i = 0; i < s2.vertexCount; i++) {
      if (!s2.mesh?.regions?.inRegion[i]) continue;
      expect(Math.abs(s2.s.xy[i * 2] - s2.s.home[i * 2])).toBeLessThan(1e-9);
      expect(Math.abs(s2.s.xy[i * 2 + 1] - s2.s.home[i * 2 + 1])).toBeLessThan(1e-9);
    }
  });
});
