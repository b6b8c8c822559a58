import { describe, expect, it } from 'vitest';
import { compile, frameOf, step, type Frame, type StrokeView } from '../src/core/index.ts';
import {
  createLottieBuilder,
  fitSimilarity,
  resample,
  TEXTURE_TOLERANCE,
} from '../src/export/lottie.ts';
import { brush, layer, line, scene, stroke } from './support/makeScene.ts';

// Lottie export: each stroke a shape layer whose path is key-framed on every frame,
// with one vertex count per stroke (Lottie interpolates only between equal counts).

function bake(
  doc: ReturnType<typeof scene>,
  frames: number,
  scale = 1,
  images: Map<string, { width: number; height: number }> | null = null,
) {
  const world = compile(doc);
  const lottie = createLottieBuilder({ fps: doc.fps, scale, images });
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

  it('keys a tinted line’s colour every frame at its samples’ mean, and says so', () => {
    const tinted = scene({
      layers: [
        layer({
          strokes: [stroke({ id: 't', points: line(100, 300, 200), color: '#000000' })],
          brushes: [
            brush({
              path: [
                [200, 400],
                [200, 0],
              ],
              strength: 0,
              size: 80,
              interval: 4,
              speed: 6,
              tint: { stops: [{ at: 0, color: '#ff0000', opacity: 0.5 }], amount: 1, recovery: 0 },
            }),
          ],
        }),
      ],
    });
    const world = compile(tinted);
    const lottie = createLottieBuilder({ fps: 60, scale: 1, images: null });
    const means: number[][] = [];
    for (let f = 0; f < 60; f++) {
      if (f > 0) step(world);
      const s = frameOf(world).layers[0].strokes[0];
      const m = [0, 0];
      for (let i = 0; s.tint && i < s.count; i++) {
        m[0] += s.tint[i * 5] / s.count; // red, premultiplied by the mix (own is black)
        m[1] += s.tint[i * 5 + 4] / s.count;
      }
      means.push(s.tint ? m : [0, 1]);
      lottie.add(frameOf(world));
    }
    const { json, warnings } = lottie.finish();
    const st = items(json.layers[0])[1] as unknown as {
      c: { a: number; k: { t: number; s: number[] }[] };
      o: { a: number; k: { t: number; s: number[] }[] };
    };
    expect(st.c.a).toBe(1);
    expect(st.c.k).toHaveLength(60);
    expect(st.c.k[59].s[0]).toBeGreaterThan(0.2);
    for (const f of [0, 30, 59]) {
      expect(st.c.k[f].s[0]).toBeCloseTo(means[f][0], 3);
      expect(st.o.k[f].s[0]).toBeCloseTo(100 * means[f][1], 1);
    }
    expect(warnings).toContain(
      'stroke t: its colour change is drawn in one colour a frame, its mean along the stroke',
    );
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

// Textures: an image layer when the mesh moves rigidly (a fitted similarity per frame,
// within TEXTURE_TOLERANCE px), otherwise left out with a warning that says how far.
describe('Lottie export: textures', () => {
  const IMAGE = 'data:image/png;base64,texture';
  const images = new Map([[IMAGE, { width: 80, height: 60 }]]);
  const box: [number, number][] = [
    [40, 40],
    [120, 40],
    [120, 100],
    [40, 100],
  ];
  const texture = { image: IMAGE, x: 40, y: 40, width: 80, height: 60 };

  type Prop = { a: 0 | 1; k: unknown };
  /** A property's value at frame f: still, or the key of that frame. */
  const at = (p: Prop, f: number): number[] => {
    if (p.a === 0) return (Array.isArray(p.k) ? p.k : [p.k]) as number[];
    return (p.k as { t: number; s: number[] }[]).find((k) => k.t === f)!.s;
  };
  /** Where the image layer's transform puts image pixel (x, y) at frame f. */
  function place(ks: Record<string, Prop>, f: number, x: number, y: number): [number, number] {
    const [px, py] = at(ks.p, f);
    const r = (at(ks.r, f)[0] * Math.PI) / 180;
    const [sx, sy] = at(ks.s, f).map((v) => v / 100);
    const [ax, ay] = at(ks.a, f);
    const u = (x - ax) * sx;
    const v = (y - ay) * sy;
    return [px + u * Math.cos(r) - v * Math.sin(r), py + u * Math.sin(r) + v * Math.cos(r)];
  }

  it('exports the texture of a stroke carried rigidly by its layer as a masked image layer, placed on the mesh', () => {
    const doc = scene({
      layers: [
        layer({
          motion: {
            points: [
              [0, 0, 0],
              [10, 40, -20],
            ],
            speed: 1,
          },
          strokes: [
            // Under the texture, but its line is drawn over it, as every line of a layer is.
            stroke({ id: 'h', points: line(20, 200, 70), dynamic: false }),
            stroke({
              id: 't',
              points: box,
              closed: true,
              fill: '#ffcc00',
              dynamic: false,
              texture,
            }),
            // Filled, never near the texture: one layer, under it.
            stroke({
              id: 'far',
              points: box.map(([x, y]): [number, number] => [x + 300, y + 200]),
              closed: true,
              fill: '#00ff00',
              dynamic: false,
            }),
          ],
        }),
      ],
    });
    const world = compile(doc);
    const lottie = createLottieBuilder({ fps: 60, scale: 2, images });
    const meshes: { xy: number[]; uv: number[] }[] = [];
    for (let f = 0; f < 12; f++) {
      if (f > 0) step(world);
      const s = frameOf(world).layers[0].strokes[1];
      meshes.push({ xy: Array.from(s.xy), uv: Array.from(s.texture!.uv) });
      lottie.add(frameOf(world));
    }
    const { json, warnings } = lottie.finish();
    expect(warnings).toEqual([]);
    // Fills below the image, the lines above it, as the renderer draws them.
    expect(json.layers.map((l) => [l.nm, l.ty])).toEqual([
      ['l1/t', 4],
      ['l1/h', 4],
      ['l1/t/texture', 2],
      ['l1/far', 4],
      ['l1/t/fill', 4],
      ['background', 1],
    ]);
    expect(json.assets).toEqual([{ id: 'image_0', w: 80, h: 60, u: '', p: IMAGE, e: 1 }]);
    const image = json.layers[2] as Record<string, unknown>;
    expect(image).toMatchObject({ refId: 'image_0', hasMask: true, ip: 0, op: 12 });
    expect(items(json.layers[0]).map((i) => i.ty)).toEqual(['sh', 'st', 'tr']);
    expect(items(json.layers[3]).map((i) => i.ty)).toEqual(['sh', 'st', 'fl', 'tr']);
    expect(items(json.layers[4]).map((i) => i.ty)).toEqual(['sh', 'fl', 'tr']);
    // The mask is the outline on the image: the whole 80×60 image here.
    const mask = (image.masksProperties as { pt: { k: { v: number[][]; c: boolean } } }[])[0];
    expect(mask.pt.k.c).toBe(true);
    const xs = mask.pt.k.v.map((p) => p[0]);
    const ys = mask.pt.k.v.map((p) => p[1]);
    expect([Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)]).toEqual([
      0, 80, 0, 60,
    ]);
    // Every sample lands where the mesh has it (×2 output scale), on every frame.
    const ks = image.ks as Record<string, Prop>;
    expect(ks.p.a).toBe(1);
    let worst = 0;
    for (const [f, { xy, uv }] of meshes.entries()) {
      for (let i = 0; i < xy.length; i += 2) {
        const [x, y] = place(ks, f, uv[i] * 80, uv[i + 1] * 60);
        worst = Math.max(worst, Math.hypot(x - 2 * xy[i], y - 2 * xy[i + 1]));
      }
    }
    expect(worst).toBeLessThan(0.02);
    // It did move: the layer's motion carried it.
    const moved = 2 * (meshes[11].xy[1] - meshes[0].xy[1]);
    expect(Math.abs(moved)).toBeGreaterThan(2);
    expect(at(ks.p, 11)[1] - at(ks.p, 0)[1]).toBeCloseTo(moved, 1);
  });

  it('follows a mesh that turns and grows, the short way round past 180°', () => {
    // Hand-made frames: the texture's rectangle turned by 170° + 4° a frame and scaled.
    const frames = 8;
    const lottie = createLottieBuilder({ fps: 30, scale: 1, images });
    const uv = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0]);
    const expected: [number, number, number][] = [];
    for (let f = 0; f < frames; f++) {
      const angle = ((170 + 4 * f) * Math.PI) / 180;
      const k = 1 + 0.05 * f;
      const xy = new Float64Array(uv.length);
      for (let i = 0; i < uv.length; i += 2) {
        const x = uv[i] * 80;
        const y = uv[i + 1] * 60;
        xy[i] = 300 + k * (x * Math.cos(angle) - y * Math.sin(angle));
        xy[i + 1] = 200 + k * (x * Math.sin(angle) + y * Math.cos(angle));
      }
      expected.push([170 + 4 * f, 100 * k, 300]);
      lottie.add(handMadeFrame(f, { uv, xy, image: IMAGE }));
    }
    const { json, warnings } = lottie.finish();
    expect(warnings).toEqual([]);
    const ks = json.layers.find((l) => l.ty === 2)!.ks as Record<string, Prop>;
    for (const [f, [deg, pct, x]] of expected.entries()) {
      expect(at(ks.r, f)[0]).toBeCloseTo(deg, 2);
      expect(at(ks.s, f)[0]).toBeCloseTo(pct, 2);
      expect(at(ks.p, f)[0]).toBeCloseTo(x, 2);
    }
  });

  it('leaves out the texture of a flapping flag, saying how far its mesh bends', () => {
    const doc = scene({
      layers: [
        layer({
          rigidity: 0,
          strokes: [
            stroke({
              id: 'flag',
              points: box,
              closed: true,
              texture,
              // The pole side holds; the rest waves.
              anchors: [[0.62, 1]],
            }),
          ],
          brushes: [
            brush({
              path: [
                [20, 70],
                [300, 70],
              ],
              particle: 'swirl',
              size: 50,
              interval: 6,
              speed: 4,
              strength: 3,
            }),
          ],
        }),
      ],
    });
    const { json, warnings } = bake(doc, 90, 1, images);
    expect(json.layers.some((l) => l.ty === 2)).toBe(false);
    expect(json.assets).toEqual([]);
    expect(warnings).toHaveLength(1);
    const m =
      /^stroke flag: its texture is left out: its mesh bends ([\d.]+) px from a rigid motion \(frame \d+\), and a Lottie image moves only as a whole \(within 1 px\)$/.exec(
        warnings[0],
      );
    expect(m, warnings[0]).not.toBeNull();
    expect(Number(m![1])).toBeGreaterThan(TEXTURE_TOLERANCE);
    // Its line stays.
    expect(json.layers.map((l) => l.nm)).toEqual(['l1/flag', 'background']);
  });

  it('leaves out a texture whose image was not decoded', () => {
    const doc = scene({
      layers: [layer({ strokes: [stroke({ id: 't', points: box, closed: true, texture })] })],
    });
    expect(bake(doc, 2).warnings).toEqual([
      'stroke t: its texture is left out: its image was not decoded',
    ]);
  });

  it('fits a similarity by least squares: exact for a rigid motion, the worst residual otherwise', () => {
    const uv = [0, 0, 1, 0, 1, 1, 0, 1];
    const out = new Float64Array(4);
    // Turned 90°, moved by (5, 7): [a, b] = [0, 1].
    const turned = [5, 7, 5, 17, -5, 17, -5, 7];
    expect(fitSimilarity(uv, 10, 10, turned, 4, out)).toBeLessThan(1e-9);
    expect(Array.from(out).map((v) => Math.round(v * 1e9) / 1e9)).toEqual([0, 1, 5, 7]);
    // One corner pulled 4 px out: a quarter of it stays with the fit, the rest is residual.
    const pulled = [0, 0, 10, 0, 14, 10, 0, 10];
    const r = fitSimilarity(uv, 10, 10, pulled, 4, out);
    expect(r).toBeGreaterThan(1.5);
    expect(r).toBeLessThan(4);
    expect(fitSimilarity(uv, 10, 10, [NaN, 0, 1, 1, 2, 2, 3, 3], 4, out)).toBeNaN();
  });
});

/** One layer, one closed textured stroke with no line width: a frame as the core hands it out. */
function handMadeFrame(
  frame: number,
  mesh: { uv: Float64Array; xy: Float64Array; image: string },
): Frame {
  const count = mesh.xy.length / 2;
  const s: StrokeView = {
    id: 'm',
    layer: 'l1',
    dynamic: true,
    closed: true,
    count,
    xy: mesh.xy,
    width: new Float64Array(count).fill(1),
    anchored: new Uint8Array(count),
    rigid: new Uint8Array(count),
    color: '#000000',
    opacity: 1,
    fill: null,
    vertices: mesh.xy,
    texture: { image: mesh.image, uv: mesh.uv },
    triangles: Uint32Array.from([0, 1, 2, 0, 2, 3]),
    tint: null,
  };
  return {
    frame,
    width: 640,
    height: 480,
    background: '#ffffff',
    layers: [
      {
        id: 'l1',
        name: 'L',
        visible: true,
        running: true,
        strokes: [s],
        brushes: [],
        forces: [],
        particles: [],
      },
    ],
    velocityAt: (_l, _x, _y, out) => {
      out.x = 0;
      out.y = 0;
    },
  };
}
