import { describe, expect, it } from 'vitest';
import { compile, frameOf, step } from '../src/core/index.ts';
import { createLottieBuilder, resample } from '../src/export/lottie.ts';
import { layer, line, scene, stroke } from './support/makeScene.ts';

// Lottie export: each stroke a shape layer whose path is key-framed on every frame,
// with one vertex count per stroke (Lottie interpolates only between equal counts).

function bake(doc: ReturnType<typeof scene>, frames: number, scale = 1) {
  const world = compile(doc);
  const lottie = createLottieBuilder({ fps: doc.fps, scale });
  const samples: number[][] = [];
  for (let f = 0; f < frames; f++) {
    if (f > 0) step(world);
    const fr = frameOf(world);
    samples.push(Array.from(fr.layers[0].strokes[0].xy.slice(0, 2)));
    lottie.add(fr);
  }
  return { ...lottie.finish(), samples };
}

type Shape = { v: [number, number][]; i: unknown[]; o: unknown[]; c: boolean };
type Key = { t: number; s: Shape[] };
type Item = { ty: string; ks?: { k: Key[] }; c?: { k: number[] }; w?: { k: number } };

const items = (l: Record<string, unknown>) => (l.shapes as { it: Item[] }[])[0].it;

describe('Lottie export', () => {
  const doc = scene({
    width: 200,
    height: 100,
    background: '#112233',
    layers: [
      layer({
        strokes: [
          stroke({ id: 'a', points: line(20, 180, 50), color: 'red', width: 4 }),
          stroke({
            id: 'b',
            points: [
              [50, 20],
              [150, 20],
              [150, 80],
              [50, 80],
            ],
            closed: true,
            fill: 'rgb(0 128 255 / 50%)',
          }),
        ],
        forces: [{ id: 'g', kind: 'gravity', strength: 10, direction: [0, 1], path: [], size: 80 }],
      }),
    ],
  });

  it('keys every stroke path on every frame, with one vertex count, where the samples are', () => {
    const { json, samples } = bake(doc, 12, 2);
    expect([json.w, json.h, json.fr, json.op]).toEqual([400, 200, 60, 12]);
    // Last drawn first (Lottie's top layer), background solid last.
    expect(json.layers.map((l) => l.nm)).toEqual(['l1/b', 'l1/a', 'background']);
    expect(json.layers[2]).toMatchObject({ ty: 1, sc: '#112233', sw: 400, sh: 200 });
    const keys = items(json.layers[1])[0].ks!.k;
    expect(keys.map((k) => k.t)).toEqual([...Array(12).keys()]);
    const counts = new Set(keys.map((k) => k.s[0].v.length));
    expect(counts.size).toBe(1);
    // The first vertex is the first sample, scaled: gravity pulls it 1 px a frame.
    for (const [f, k] of keys.entries()) {
      expect(k.s[0].v[0][0]).toBeCloseTo(2 * samples[f][0], 1);
      expect(k.s[0].v[0][1]).toBeCloseTo(2 * samples[f][1], 1);
    }
    expect(keys[11].s[0].v[0][1] - keys[0].s[0].v[0][1]).toBeCloseTo(2 * 11, 0);
  });

  it('writes the line as a stroke and a fill as a fill, in their colours and opacity', () => {
    const { json } = bake(doc, 2);
    const line = items(json.layers[1]);
    expect(line.map((i) => i.ty)).toEqual(['sh', 'st', 'tr']);
    expect(line[1].c!.k).toEqual([1, 0, 0, 1]);
    expect(line[1].w!.k).toBe(4);
    const box = items(json.layers[0]);
    expect(box.map((i) => i.ty)).toEqual(['sh', 'st', 'fl', 'tr']);
    expect(box[2]).toMatchObject({ c: { k: [0, 0.502, 1, 1] }, o: { k: 50 } });
    expect(box[0].ks!.k[0].s[0].c).toBe(true);
  });

  it('warns where Lottie cannot follow: varying width, textures', () => {
    const pressured = scene({
      layers: [
        layer({
          strokes: [
            stroke({
              id: 'p',
              points: [
                [0, 0, 0.2],
                [50, 0, 1],
              ],
            }),
          ],
        }),
      ],
    });
    expect(bake(pressured, 1).warnings).toEqual([
      'stroke p: its varying width is drawn at its mean',
    ]);
  });

  it('resamples a polyline evenly by arc length, closed ones round to the start', () => {
    const open = resample(Float64Array.from([0, 0, 10, 0, 10, 10]), 5, false);
    expect(open).toEqual([
      [0, 0],
      [5, 0],
      [10, 0],
      [10, 5],
      [10, 10],
    ]);
    const closed = resample(Float64Array.from([0, 0, 10, 0, 10, 10, 0, 10]), 4, true);
    expect(closed).toEqual([
      [0, 0],
      [10, 0],
      [10, 10],
      [0, 10],
    ]);
  });
});
