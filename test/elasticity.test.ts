import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type Layer } from '../src/core/index.ts';
import { brush, layer, scene, stroke } from './support/makeScene.ts';

/** A line along y = 200 anchored at its left end, with one wind brush blowing down across it. */
function pushedLine(over: Partial<Layer>) {
  return scene({
    layers: [
      layer({
        strokes: [
          stroke({
            points: [
              [100, 200],
              [400, 200],
            ],
            anchors: [[0, 0.05]],
          }),
        ],
        brushes: [
          brush({
            path: [
              [300, 120],
              [300, 300],
            ],
            interval: 1000, // one particle only
            speed: 3,
            size: 60,
          }),
        ],
        ...over,
      }),
    ],
  });
}

/** Largest distance of the stroke's samples from y = 200. */
function sag(w: ReturnType<typeof compile>): number {
  const v = frameOf(w).layers[0].strokes[0];
  let d = 0;
  for (let i = 0; i < v.count; i++) d = Math.max(d, Math.abs(v.xy[2 * i + 1] - 200));
  return d;
}

describe('elastic pull', () => {
  it('brings a pushed stroke back to its drawn shape; without it the push stays', () => {
    const pushed = (elasticity: number) => {
      const w = compile(pushedLine({ elasticity }));
      for (let t = 0; t < 70; t++) step(w); // the particle has crossed the line and gone
      const after = sag(w);
      for (let t = 0; t < 400; t++) step(w);
      return { after, later: sag(w) };
    };
    const none = pushed(0);
    const some = pushed(0.03);
    expect(none.after).toBeGreaterThan(5);
    // (The bending term straightens the drawn-straight line a little on its own.)
    expect(none.later).toBeGreaterThan(0.75 * none.after);
    expect(some.after).toBeGreaterThan(2);
    expect(some.later).toBeLessThan(0.05 * some.after);
  });

  it('pulls toward the drawn place moved by the layer’s motion', () => {
    // A script that holds the layer 50 px lower throughout.
    const motion = {
      points: [
        [0, 0, 50],
        [100, 0, 50],
      ] as [number, number, number][],
      speed: 1,
    };
    const doc = pushedLine({ elasticity: 0.05, brushes: [], motion });
    const w = compile(doc);
    for (let t = 0; t < 400; t++) step(w);
    const v = frameOf(w).layers[0].strokes[0];
    for (let i = 0; i < v.count; i++) expect(v.xy[2 * i + 1]).toBeCloseTo(250, 3);
  });

  it('keeps a periodically pushed scene moving instead of settling', () => {
    // A brush emitting every 30 frames across a strand anchored at one end: without
    // the pull the strand is blown out of the brush's path and stays there; with it,
    // the motion per frame late in the run is as large as early on.
    const doc = (elasticity: number) =>
      scene({
        layers: [
          layer({
            elasticity,
            strokes: [
              stroke({
                points: [
                  [100, 200],
                  [500, 200],
                ],
                anchors: [[0, 0.03]],
              }),
            ],
            brushes: [
              brush({
                path: [
                  [300, 100],
                  [300, 320],
                ],
                interval: 30,
                size: 60,
              }),
            ],
          }),
        ],
      });
    const motion = (elasticity: number) => {
      const w = compile(doc(elasticity));
      let prev = Float64Array.from(frameOf(w).layers[0].strokes[0].xy);
      const perFrame: number[] = [];
      for (let t = 0; t < 1200; t++) {
        step(w);
        const v = frameOf(w).layers[0].strokes[0];
        let d = 0;
        const n = Math.min(v.count, prev.length / 2);
        for (let i = 0; i < n; i++)
          d += Math.abs(v.xy[2 * i] - prev[2 * i]) + Math.abs(v.xy[2 * i + 1] - prev[2 * i + 1]);
        perFrame.push(d / n);
        prev = Float64Array.from(v.xy);
      }
      const mean = (a: number, b: number) =>
        perFrame.slice(a, b).reduce((s, x) => s + x, 0) / (b - a);
      return mean(1000, 1200) / mean(120, 300);
    };
    expect(motion(0)).toBeLessThan(0.2);
    expect(motion(0.02)).toBeGreaterThan(0.5);
  });

  it('pulls by arc length: a stroke stretched along itself is drawn back to its length', () => {
    // A free line, stretched to twice its length along itself (as a flow might), with
    // no stretch constraint: the pull alone brings it back onto the drawn segment.
    const doc = pushedLine({ elasticity: 0.05, stretch: 0, brushes: [] });
    doc.layers[0].strokes[0].anchors = [[0, 0.02]];
    const w = compile(doc);
    const st = w.layers[0].strokes[0];
    for (let i = 0; i < st.count; i++) st.s.xy[2 * i] = 100 + (st.s.xy[2 * i] - 100) * 2;
    for (let t = 0; t < 400; t++) step(w);
    const v = frameOf(w).layers[0].strokes[0];
    expect(v.xy[2 * (v.count - 1)]).toBeCloseTo(400, 1);
    for (let i = 0; i < v.count; i++) expect(v.xy[2 * i + 1]).toBeCloseTo(200, 6);
  });
});
