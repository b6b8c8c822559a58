/**
 * The liveliness yardstick of issue 22 (bench/liveliness.ts), on frames built by
 * hand whose figures are known: a still picture, a line swinging with a known
 * amplitude, waves running out along a strand and back in, a flag moved rigidly, a
 * looped and a folded strand, and rendered frames that do or do not change. The
 * issue's targets on the examples are not asserted here (they are printed by
 * bench/quality.ts).
 */
import { describe, expect, it } from 'vitest';
import {
  createLivelinessMeter,
  crossesItself,
  inkChange,
  type Liveliness,
  type LivelinessOptions,
} from '../bench/liveliness.ts';
import { defaultLayer, emptyScene, type Frame, type StrokeView } from '../src/core/index.ts';

const FPS = 60;

/** A stroke's view as a world hands it out. `anchored`: indices of anchored samples. */
function view(
  id: string,
  xy: ArrayLike<number>,
  { closed = false, meshed = false, dynamic = true, anchored = [] as number[] } = {},
): StrokeView {
  const count = xy.length / 2;
  const flags = new Uint8Array(count);
  for (const i of anchored) flags[i] = 1;
  const points = Float64Array.from(xy);
  return {
    id,
    layer: 'l',
    dynamic,
    closed,
    count,
    xy: points,
    width: new Float64Array(count).fill(4),
    anchored: flags,
    rigid: new Uint8Array(count),
    color: '#000000',
    opacity: 1,
    fill: null,
    vertices: meshed ? points : null,
    texture: null,
    tint: null,
    triangles: null,
  };
}

/** A one-layer frame of 400×300 px on white. */
function frameWith(frame: number, strokes: StrokeView[]): Frame {
  return {
    frame,
    width: 400,
    height: 300,
    background: '#ffffff',
    layers: [
      {
        id: 'l',
        name: 'L',
        visible: true,
        running: true,
        strokes,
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

/**
 * Feeds frames 0 … `frames` of `strokesAt(t)` to a meter whose window is all of
 * them after frame 0, for a one-layer scene of the given material.
 */
function measure(
  strokesAt: (t: number) => StrokeView[],
  frames: number,
  { material = 'custom', ink = false }: { material?: string; ink?: boolean } = {},
): Liveliness {
  const scene = {
    ...emptyScene(),
    fps: FPS,
    layers: [{ ...defaultLayer('l', 'L'), material }],
  };
  const options: LivelinessOptions = { seconds: frames / FPS, window: [0, frames / FPS], ink };
  const meter = createLivelinessMeter({ scene }, options);
  for (let t = 0; t <= frames; t++) meter.add(frameWith(t, strokesAt(t)));
  return meter.result();
}

/** `count` points evenly along the segment from (x0, y0) to (x1, y1). */
function segment(x0: number, y0: number, x1: number, y1: number, count: number): number[] {
  const xy: number[] = [];
  for (let i = 0; i < count; i++) {
    const f = i / (count - 1);
    xy.push(x0 + (x1 - x0) * f, y0 + (y1 - y0) * f);
  }
  return xy;
}

/** Points 6 px apart along a polyline through `corners` (the sample spacing), closed or not. */
function sampled(corners: [number, number][], closed = false): number[] {
  const xy: number[] = [];
  const ends = closed ? [...corners, corners[0]] : corners;
  for (let k = 0; k + 1 < ends.length; k++) {
    const [ax, ay] = ends[k];
    const [bx, by] = ends[k + 1];
    const steps = Math.round(Math.hypot(bx - ax, by - ay) / 6);
    for (let i = 0; i < steps; i++)
      xy.push(ax + ((bx - ax) * i) / steps, ay + ((by - ay) * i) / steps);
  }
  if (!closed) xy.push(...ends[ends.length - 1]);
  return xy;
}

/** Moves every point of xy by (dx, dy). */
function shifted(xy: number[], dx: number, dy: number): number[] {
  return xy.map((v, k) => v + (k % 2 === 0 ? dx : dy));
}

/** A 300×180 flag outline with its pole (left side) anchored; pole top at (50, 60). */
function flag(): { xy: number[]; anchored: number[] } {
  const xy = sampled(
    [
      [50, 60],
      [350, 60],
      [350, 240],
      [50, 240],
    ],
    true,
  );
  const anchored: number[] = [];
  for (let i = 0; i < xy.length / 2; i++) if (xy[i * 2] === 50) anchored.push(i);
  return { xy, anchored };
}

/** A strand of 51 points from (50, 150) to (350, 150), anchored at its first 3 samples. */
const STRAND = segment(50, 150, 350, 150, 51);
const STRAND_ANCHOR = [0, 1, 2];

/** The strand displaced across by y(x, t); its anchor stays put. */
function wavyStrand(y: (x: number, t: number) => number, t: number): StrokeView {
  const xy = STRAND.map((v, k) => (k % 2 === 0 ? v : v + y(STRAND[k - 1] - 50, t)));
  return view('strand', xy, { anchored: STRAND_ANCHOR });
}

describe('the liveliness yardstick', () => {
  it('scores a still picture 0 everywhere', () => {
    const { xy, anchored } = flag();
    const still = () => [
      view('flag', xy, { closed: true, meshed: true, anchored }),
      view('strand', STRAND, { anchored: STRAND_ANCHOR }),
      view('smoke', segment(50, 280, 350, 280, 40), { anchored: [0, 39] }),
    ];
    const r = measure(still, 150, { ink: true });
    expect(r.frames).toBe(150);
    const [layer] = r.layers;
    expect(layer.rms).toBe(0);
    expect(layer.flags).toHaveLength(1);
    expect(layer.flags[0].flySwing).toBe(0);
    expect(layer.flags[0].waviness).toBe(0);
    expect(layer.flags[0].travel.direction).toBe(0);
    expect(layer.strands).toHaveLength(1);
    expect(layer.tipSwing).toEqual({ min: 0, median: 0, max: 0 });
    expect(layer.strands[0].travel).toEqual({ lag: NaN, direction: 0, pairs: 0 });
    expect(layer.persistentLoops).toBe(0);
    expect(layer.stubs).toBe(0);
    expect(r.inkPairs).toBe(2);
    expect(r.inkChange).toBe(0);
  });

  it('gives the rms of a line swinging with amplitude A, resampled every frame', () => {
    const A = 6;
    const period = 30;
    // A line 300 px wide moving up and down as one: every point's variance is A²/2. Its
    // sample count changes every frame, as resampling does; a static stroke beside it
    // counts neither in the size nor in the points.
    const strokes = (t: number) => {
      const dy = A * Math.sin((2 * Math.PI * t) / period);
      return [
        view('line', segment(50, 100 + dy, 350, 100 + dy, t === 0 ? 51 : t % 2 ? 67 : 37)),
        view('post', segment(0, 0, 0, 300, 2), { dynamic: false }),
      ];
    };
    const [layer] = measure(strokes, 4 * period).layers;
    expect(layer.size).toBe(300);
    expect(layer.points).toBe(51);
    expect(layer.rms).toBeCloseTo(A / Math.SQRT2 / 300, 9);
  });

  it('skips layers without a dynamic stroke', () => {
    const r = measure(() => [view('post', segment(0, 0, 0, 300, 2), { dynamic: false })], 10);
    expect(r.layers).toEqual([]);
  });

  // A wave 400 px long with a period of 80 frames (5 px a frame), growing from the
  // anchor: stations 50 px apart see it 10 frames apart.
  const A = 8;
  const k = (2 * Math.PI) / 400;
  const w = (2 * Math.PI) / 80;
  const grow = (x: number) => x / 300;

  it('finds waves running out along a strand (+1), back in (−1), or standing (0)', () => {
    const out = measure(
      (t) => [wavyStrand((x, t) => A * grow(x) * Math.sin(k * x - w * t), t)],
      240,
    );
    const outward = out.layers[0].strands[0].travel;
    expect(outward.direction).toBe(1);
    expect(outward.lag).toBeGreaterThan(8);
    expect(outward.lag).toBeLessThan(12);
    expect(out.layers[0].travelOutward).toBe(1);

    const back = measure(
      (t) => [wavyStrand((x, t) => A * grow(x) * Math.sin(k * x + w * t), t)],
      240,
    );
    expect(back.layers[0].strands[0].travel.direction).toBe(-1);
    expect(back.layers[0].strands[0].travel.lag).toBeLessThan(-8);
    expect(back.layers[0].travelOutward).toBe(0);

    const standing = measure(
      (t) => [wavyStrand((x, t) => A * grow(x) * Math.sin(k * x) * Math.cos(w * t), t)],
      240,
    );
    expect(standing.layers[0].strands[0].travel.direction).toBe(0);
  });

  it("measures a strand tip's swing, whatever its direction", () => {
    // The tip (x = 300 from the anchor) swings ±A across: 2A peak to peak.
    const r = measure((t) => [wavyStrand((x, t) => A * grow(x) * Math.sin(-w * t), t)], 240);
    expect(r.layers[0].kind).toBe('strand');
    expect(r.layers[0].strands[0].tipSwing).toBeCloseTo((2 * A) / 300, 9);
  });

  it("gives a flag moved rigidly along a diagonal its fly edge's swing, and no waves", () => {
    const { xy, anchored } = flag();
    const a = 12;
    const period = 40;
    const strokes = (t: number) => {
      const s = a * Math.sin((2 * Math.PI * t) / period);
      return [
        view('flag', shifted(xy, 0.6 * s, 0.8 * s), { closed: true, meshed: true, anchored }),
      ];
    };
    const [layer] = measure(strokes, 3 * period).layers;
    expect(layer.kind).toBe('cloth');
    const [f] = layer.flags;
    expect(f.length).toBe(300);
    // Peak to peak 2a along (0.6, 0.8), over a flag 300 px long.
    expect(f.flySwing).toBeCloseTo((2 * a) / 300, 9);
    expect(f.waviness).toBeCloseTo(0, 9);
    expect(f.travel.direction).toBe(0);
    // Every point wanders a/√2 from its mean; the flag is 300 px wide.
    expect(layer.rms).toBeCloseTo(a / Math.SQRT2 / 300, 9);
  });

  it('finds waves running from the pole to the fly edge of a flag', () => {
    const { xy, anchored } = flag();
    const strokes = (t: number) => {
      const moved = xy.map((v, i) => {
        if (i % 2 === 0) return v;
        const x = xy[i - 1] - 50;
        return v + A * grow(x) * Math.sin(k * x - w * t);
      });
      return [view('flag', moved, { closed: true, meshed: true, anchored })];
    };
    const [f] = measure(strokes, 240).layers[0].flags;
    expect(f.travel.direction).toBe(1);
    expect(f.travel.lag).toBeGreaterThan(8);
    expect(f.travel.lag).toBeLessThan(12);
    // The edges wave: their largest offset from their chords is several px of 180.
    expect(f.waviness).toBeGreaterThan(2 / 180);
  });

  it('counts a strand that stays looped, and one folded back onto its root', () => {
    const looped = sampled([
      [50, 150],
      [250, 150],
      [250, 200],
      [200, 200],
      [200, 100],
    ]);
    const folded = sampled([
      [50, 150],
      [250, 150],
      [250, 160],
      [70, 160],
    ]);
    const straight = STRAND;
    expect(crossesItself(looped, looped.length / 2)).toBe(true);
    expect(crossesItself(folded, folded.length / 2)).toBe(false);
    expect(crossesItself(straight, straight.length / 2)).toBe(false);
    // A hook whose end passes beyond its first segment's end, across its line only.
    expect(crossesItself([0, 0, 100, 0, 130, 30, 95, -20], 4)).toBe(false);
    expect(crossesItself([0, 0, 100, 0, 130, 30, 60, -20], 4)).toBe(true);

    const strand = (id: string, xy: number[]) => view(id, xy, { anchored: [0, 1] });
    const r = measure(() => [strand('looped', looped), strand('folded', folded)], 100, {
      material: 'strand',
    });
    expect(r.layers[0].persistentLoops).toBe(1);
    expect(r.layers[0].stubs).toBe(1);
    expect(r.layers[0].strands.map((s) => [s.loopFrames, s.stubFrames])).toEqual([
      [1, 0],
      [0, 1],
    ]);

    // Looped in 40 frames of 100: a passing loop, not a persistent one.
    const passing = measure((t) => [strand('s', t <= 40 ? looped : straight)], 100);
    expect(passing.layers[0].strands[0].loopFrames).toBe(0.4);
    expect(passing.layers[0].persistentLoops).toBe(0);
  });

  it('measures the share of ink pixels that change', () => {
    const white = [255, 255, 255, 255];
    const picture = (inked: number[]) => {
      const px = new Uint8ClampedArray(100 * 4).fill(255);
      for (const p of inked) px.set([0, 0, 0, 255], p * 4);
      return px;
    };
    const a = picture([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
    expect(inkChange(a, a, white)).toBe(0);
    // Ten pixels inked in both, ten more in one: 10 of 20 ink pixels change.
    expect(inkChange(a, picture([...Array(20).keys()]), white)).toBe(0.5);
    // A change of 24/255 or less is no change; one just over it is.
    const faint = picture([]).fill(231);
    expect(inkChange(picture([]), faint, white)).toBe(0);
    expect(inkChange(picture([]), faint.fill(230), white)).toBe(1);
  });

  it('renders frames and finds no ink change in a still scene, some in a moving one', () => {
    const still = measure(() => [view('line', STRAND)], 150, { ink: true });
    expect(still.inkPairs).toBe(2);
    expect(still.inkChange).toBe(0);
    const moving = measure((t) => [view('line', shifted(STRAND, 0, 4 * t))], 150, { ink: true });
    expect(moving.inkPairs).toBe(2);
    expect(moving.inkChange).toBeGreaterThan(0.2);
    expect(measure(() => [view('line', STRAND)], 10).inkChange).toBeNull();
  });
});
